// Trajectory timing: the profile on synthetic paths against the analytic trapezoid and triangle,
// and a real plan's timed samples differentiated numerically against the joint limits and
// replayed through the independent validator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "shelf_rearrangement/motion/time_parameterization.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/validation/solution_validator.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

constexpr int kDof = 8;

JointVector joints(std::initializer_list<double> head) {
  JointVector q = JointVector::Zero(kDof);
  int j = 0;
  for (double v : head) q[j++] = v;
  return q;
}

TimingLimits uniformLimits(double v, double a, double period = 0.02) {
  TimingLimits l;
  l.velocity = JointVector::Constant(kDof, v);
  l.acceleration = JointVector::Constant(kDof, a);
  l.sample_period = period;
  return l;
}

// The rest-to-rest time of a straight motion by `d`: the path fraction u in [0, 1] may move at
// most min_j v_j / |d_j| fast and accelerate at most min_j a_j / |d_j|.
double analyticTime(const JointVector& d, const TimingLimits& l) {
  double v = std::numeric_limits<double>::infinity(), a = v;
  for (int j = 0; j < d.size(); ++j)
    if (d[j] != 0.0) {
      v = std::min(v, l.velocity[j] / std::abs(d[j]));
      a = std::min(a, l.acceleration[j] / std::abs(d[j]));
    }
  return v * v / a <= 1.0 ? 1.0 / v + v / a : 2.0 / std::sqrt(a);
}

// Differentiates the sampled positions numerically and checks them against the limits: times
// strictly increase from 0 no more than a sample period apart, the mean velocity of every interval
// and the mean acceleration between neighbouring intervals stay within each joint's limits (up to
// the rounding of the differences), the reported velocities agree with the positions (on a
// constant-acceleration interval the mean velocity is the mean of its end velocities), and the
// trajectory starts and ends at rest.
void expectWithinLimits(const std::vector<TrajectorySample>& x, const TimingLimits& l) {
  ASSERT_GE(x.size(), 2u);
  EXPECT_EQ(x.front().t, 0.0);
  EXPECT_EQ(x.front().qd.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(x.back().qd.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(x.back().qdd.cwiseAbs().maxCoeff(), 0.0);
  const double rounding = 8.0 * std::numeric_limits<double>::epsilon() * 4.0;  // |q| < 4 rad
  std::vector<JointVector> v;
  double worst_v = 0.0, worst_a = 0.0, worst_mismatch = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double h = x[i + 1].t - x[i].t;
    ASSERT_GT(h, 0.0) << "times not strictly increasing at sample " << i;
    ASSERT_LE(h, l.sample_period * (1.0 + 1e-9)) << "samples " << i << " and " << i + 1 << " too far apart";
    v.push_back((x[i + 1].q - x[i].q) / h);
    const double v_tol = rounding / h;
    for (int j = 0; j < kDof; ++j) {
      EXPECT_LE(std::abs(v.back()[j]), l.velocity[j] * (1.0 + 1e-9) + v_tol) << "joint " << j << " at sample " << i;
      EXPECT_LE(std::abs(x[i].qd[j]), l.velocity[j] * (1.0 + 1e-9)) << "reported velocity, joint " << j;
      EXPECT_LE(std::abs(x[i].qdd[j]), l.acceleration[j] * (1.0 + 1e-9)) << "reported acceleration, joint " << j;
      worst_v = std::max(worst_v, std::abs(v.back()[j]) / l.velocity[j]);
    }
    const double mismatch = (v.back() - 0.5 * (x[i].qd + x[i + 1].qd)).cwiseAbs().maxCoeff();
    worst_mismatch = std::max(worst_mismatch, mismatch);
    EXPECT_LE(mismatch, 1e-6 + v_tol) << "reported velocities disagree with the positions at sample " << i;
    if (i == 0) continue;
    const double h_prev = x[i].t - x[i - 1].t, span = 0.5 * (h_prev + h);
    const double a_tol = (rounding / h + rounding / h_prev) / span;
    const JointVector a = (v[i] - v[i - 1]) / span;
    for (int j = 0; j < kDof; ++j) {
      // A velocity jump would show here as an acceleration far above the limit.
      EXPECT_LE(std::abs(a[j]), l.acceleration[j] * (1.0 + 1e-6) + a_tol) << "joint " << j << " at sample " << i;
      worst_a = std::max(worst_a, std::abs(a[j]) / l.acceleration[j]);
    }
  }
  std::cout << "[timing] " << x.size() << " samples over " << x.back().t << " s; highest velocity " << 100.0 * worst_v
            << "% and acceleration " << 100.0 * worst_a << "% of a limit (finite differences); velocity mismatch "
            << worst_mismatch << " rad/s\n";
}

}  // namespace

TEST(TimeParameterization, StraightSegmentTakesTheAnalyticTrapezoidTime) {
  const TimingLimits l = uniformLimits(1.0, 2.0);
  // Reaches the speed limit: 3 rad at 1 rad/s with 0.5 s ramps takes 3 + 0.5 s.
  const JointVector a = joints({0.1, -0.2}), b = joints({3.1, 0.8});
  const std::vector<TrajectorySample> x = timeParameterize({a, b}, l);
  EXPECT_NEAR(x.back().t, 3.5, 1e-12);
  EXPECT_NEAR(x.back().t, analyticTime(b - a, l), 1e-12);
  EXPECT_EQ(x.back().q, b);
  // The leading joint cruises at its limit; the other moves in proportion.
  const auto mid = std::min_element(x.begin(), x.end(), [](const TrajectorySample& p, const TrajectorySample& q) {
    return std::abs(p.t - 1.75) < std::abs(q.t - 1.75);
  });
  EXPECT_NEAR(mid->qd[0], 1.0, 1e-12);
  EXPECT_NEAR(mid->qd[1], 1.0 / 3.0, 1e-12);
  expectWithinLimits(x, l);
}

TEST(TimeParameterization, ShortSegmentTakesTheAnalyticTriangleTime) {
  const TimingLimits l = uniformLimits(1.0, 2.0);
  // 0.2 rad never reaches 1 rad/s: accelerate half way, decelerate the rest, 2 sqrt(0.2 / 2) s.
  const std::vector<TrajectorySample> x = timeParameterize({joints({0.0}), joints({0.2})}, l);
  EXPECT_NEAR(x.back().t, 2.0 * std::sqrt(0.1), 1e-12);
  double peak = 0.0;
  for (const TrajectorySample& s : x) peak = std::max(peak, s.qd[0]);
  EXPECT_NEAR(peak, std::sqrt(0.2 * 2.0), 1e-12);  // reached at the breakpoint, which is a sample
  expectWithinLimits(x, l);
}

TEST(TimeParameterization, EachJointsOwnLimitsBind) {
  // Joint 1 is slow, joint 0 accelerates least: the speed comes from one, the ramps from the other.
  TimingLimits l = uniformLimits(1.0, 2.0);
  l.velocity[1] = 0.1;
  l.acceleration[1] = 5.0;
  const JointVector d = joints({1.0, 0.5});
  const std::vector<TrajectorySample> x = timeParameterize({JointVector::Zero(kDof), d}, l);
  // u moves at most min(1 / 1, 0.1 / 0.5) = 0.2 per second, accelerates at most min(2, 10) = 2.
  EXPECT_NEAR(x.back().t, 1.0 / 0.2 + 0.2 / 2.0, 1e-12);
  EXPECT_NEAR(x.back().t, analyticTime(d, l), 1e-12);
  expectWithinLimits(x, l);
}

TEST(TimeParameterization, CollinearDenseWaypointsTimeAsTheirTwoEnds) {
  const TimingLimits l = uniformLimits(1.0, 2.0);
  const JointVector a = joints({0.3, -1.0, 0.5, 0.0, 0.2}), b = joints({-0.9, 1.4, 0.5, 0.7, -0.4});
  std::vector<JointVector> dense;
  for (int i = 0; i <= 240; ++i) dense.push_back(a + (b - a) * (i / 240.0));  // 0.01 rad apart at most
  const std::vector<TrajectorySample> two = timeParameterize({a, b}, l), many = timeParameterize(dense, l);
  EXPECT_NEAR(many.back().t, two.back().t, 1e-9);
  EXPECT_NEAR(two.back().t, analyticTime(b - a, l), 1e-12);
  // No stop inside: only the ends are at rest.
  int at_rest = 0;
  for (const TrajectorySample& s : many) at_rest += s.qd.norm() == 0.0;
  EXPECT_EQ(at_rest, 2);
  // Every waypoint is a sample, so the chords between samples lie on the path.
  for (const JointVector& w : dense)
    EXPECT_TRUE(std::any_of(many.begin(), many.end(), [&](const TrajectorySample& s) { return s.q == w; }));
  expectWithinLimits(many, l);
}

TEST(TimeParameterization, StopsAtACornerAndNowhereElse) {
  const TimingLimits l = uniformLimits(1.0, 2.0, 0.05);
  const JointVector a = joints({0.0, 0.0}), b = joints({1.0, 0.0}), c = joints({1.0, 0.4});
  const JointVector ab = (a + b) / 2;  // a collinear waypoint: no stop
  const std::vector<TrajectorySample> x = timeParameterize({a, ab, b, c}, l);
  EXPECT_NEAR(x.back().t, analyticTime(b - a, l) + analyticTime(c - b, l), 1e-12);
  const auto at_b = std::find_if(x.begin(), x.end(), [&](const TrajectorySample& s) { return s.q == b; });
  ASSERT_NE(at_b, x.end());
  EXPECT_EQ(at_b->qd.norm(), 0.0);
  const auto at_ab = std::find_if(x.begin(), x.end(), [&](const TrajectorySample& s) { return s.q == ab; });
  ASSERT_NE(at_ab, x.end());
  EXPECT_NEAR(at_ab->qd[0], 1.0, 1e-12);  // mid-way along 1 rad with 0.5 s ramps: cruising
  expectWithinLimits(x, l);
}

TEST(TimeParameterization, DegeneratePaths) {
  const TimingLimits l = uniformLimits(1.0, 2.0);
  EXPECT_TRUE(timeParameterize(std::vector<JointVector>{}, l).empty());
  const JointVector q = joints({0.5});
  const std::vector<TrajectorySample> still = timeParameterize({q, q, q}, l);
  ASSERT_EQ(still.size(), 1u);
  EXPECT_EQ(still[0].q, q);
  EXPECT_EQ(still[0].t, 0.0);
}

// A real plan on the small roadmap, timed with the scene's limits.
TEST(TimeParameterization, RealPlanKeepsTheLimitsAndReplaysCleanInTheValidator) {
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
  RearrangementPlanner planner(c, test::robot(), test::smallRoadmap());
  PlanResult plan;
  Instance inst;
  const std::vector<std::pair<int, unsigned>> candidates = {{5, 2}, {5, 3}, {4, 1}, {4, 3}};
  for (const auto& [n, seed] : candidates) {
    inst = generateInstance(s, n, seed);
    PlanRequest req;
    req.local_only = true;
    req.time_limit = 30;
    plan = planner.plan(inst, req);
    if (plan.solved()) break;
  }
  ASSERT_TRUE(plan.solved()) << plan.message;
  const TimingLimits limits = timingLimits(c.motion, *test::robot());
  const std::vector<TrajectorySample> x = timeParameterize(plan.solution, limits);
  EXPECT_EQ(plan.stats.execution_seconds, x.back().t);
  expectWithinLimits(x, limits);

  // The robot is at rest wherever the gripper takes or releases the object.
  int changes = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i].holding != x[i - 1].holding) {
      ++changes;
      EXPECT_EQ(x[i].qd.norm(), 0.0) << "moving at sample " << i << " where the grip changes";
    }
  EXPECT_EQ(changes, 2 * static_cast<int>(plan.solution.motions.size()));

  // Every sample lies on a piece of the segment it says it belongs to.
  for (const TrajectorySample& p : x) {
    const std::vector<JointVector>& w = plan.solution.motions[p.motion].segments[p.segment].waypoints;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < w.size(); ++k) {
      const JointVector d = w[k + 1] - w[k];
      const double u = d.squaredNorm() > 0 ? std::clamp((p.q - w[k]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
      nearest = std::min(nearest, (w[k] + u * d - p.q).norm());
    }
    if (w.size() == 1) nearest = (w[0] - p.q).norm();
    EXPECT_LT(nearest, 1e-9) << "sample at " << p.t << " s is off motion " << p.motion << " segment " << p.segment;
  }

  // The samples as the plan's waypoints (each segment's samples and the next one, where the
  // segment ends) pass the independent validator: the chords between samples are checked motion.
  Solution timed = plan.solution;
  std::size_t i = 0;
  for (int m = 0; m < static_cast<int>(timed.motions.size()); ++m)
    for (int g = 0; g < static_cast<int>(timed.motions[m].segments.size()); ++g) {
      std::vector<JointVector>& w = timed.motions[m].segments[g].waypoints;
      w.clear();
      for (; i < x.size() && x[i].motion == m && x[i].segment == g; ++i) w.push_back(x[i].q);
      if (i < x.size())
        w.push_back(x[i].q);
      else if (w.empty())
        w.push_back(x.back().q);
    }
  ASSERT_EQ(i, x.size()) << "samples out of the plan's order";
  const ValidationReport v = validateSolution(s, c.grasp, c.validator, test::robot(), inst, timed);
  std::cout << "[timing] " << plan.solution.motions.size() << " motions, execution " << plan.stats.execution_seconds
            << " s; timed replay: " << v.message << "\n";
  EXPECT_TRUE(v.valid) << v.message;
}
