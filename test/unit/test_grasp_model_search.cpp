// Tests of the grasp model search (plans with the fewest buffers the grasps allow) on a synthetic
// motion oracle: exactness, the memo between searches, and failures learnt from the oracle.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <deque>
#include <map>
#include <vector>

#include "shelf_rearrangement/task/grasp_model_search.h"
#include "shelf_rearrangement/task/perts.h"
#include "synthetic_cases.h"

namespace shelf {
namespace {

using test::bufferVisits;
using test::feasiblePlan;
using test::fewestBuffers;
using test::firstPlanSettings;
using test::forModelCases;
using test::HiddenBlockOnFirstPlan;
using test::ModelCase;
using test::OneBuffer;
using test::pertsSearchingOn;
using test::SyntheticOracle;

TEST(GraspModelSearch, OneBufferInstanceNeedsExactlyOne) {
  OneBuffer hb;
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  BufferBound bound;
  bound.build(hb.oracle, start, goal, Deadline::never());
  GraspModelSearch model(hb.scene, hb.inst, hb.oracle, start, goal, bound);
  std::vector<GraspModelSearch::Action> plan;
  EXPECT_EQ(model.find(0, 100000, Deadline::never(), plan), GraspModelSearch::Outcome::NoPlan);
  ASSERT_EQ(model.find(1, 100000, Deadline::never(), plan), GraspModelSearch::Outcome::Found);
  ASSERT_EQ(plan.size(), 4u);
  EXPECT_EQ(bufferVisits(plan, goal), 1);
  EXPECT_TRUE(feasiblePlan(hb.oracle, start, goal, plan));
  EXPECT_EQ(model.find(1, 1, Deadline::never(), plan), GraspModelSearch::Outcome::OutOfBudget);
}

// With the synthetic oracle the grasps are the whole truth, so the model is exact: each plan it
// finds is feasible, and as it searches PERTS's moves completely, PERTS finds none with fewer
// buffers.
TEST(GraspModelSearch, ExactOnSyntheticInstancesAndNeverBeatenByPerts) {
  Scene scene = test::syntheticScene();
  int tried = 0, fewer = 0, model_total = 0, perts_total = 0, bound_total = 0;
  for (unsigned seed = 1000; seed < 1400 && tried < 25; ++seed) {
    ModelCase mc(scene, seed);
    const Instance& inst = mc.inst;
    const Arrangement &start = mc.start, &goal = mc.goal;
    SyntheticOracle& o = mc.oracle;
    const BufferBound& bound = mc.bound;
    if (bound.remaining(start) == BufferBound::kUnreachable) continue;
    GraspModelSearch model(scene, inst, o, start, goal, bound);
    std::vector<GraspModelSearch::Action> plan;
    int buffers = bound.remaining(start);
    const GraspModelSearch::Outcome outcome = fewestBuffers(model, inst.size(), buffers, plan);
    ASSERT_NE(outcome, GraspModelSearch::Outcome::OutOfBudget) << "seed " << seed;
    if (outcome != GraspModelSearch::Outcome::Found || buffers == 0) continue;  // unsolvable or monotone
    ++tried;
    EXPECT_TRUE(feasiblePlan(o, start, goal, plan)) << "seed " << seed;
    EXPECT_EQ(bufferVisits(plan, goal), buffers) << "seed " << seed;
    const PertsResult r = pertsSearchingOn(scene, inst, o, seed, /*drop_buffers=*/true);
    if (!r.solved()) continue;
    EXPECT_LE(buffers, r.stats.buffers) << "seed " << seed;
    fewer += buffers < r.stats.buffers;
    model_total += buffers;
    perts_total += r.stats.buffers;
    bound_total += bound.remaining(start);
  }
  std::printf(
      "[ synthetic ] grasp model on %d non-monotone instances: buffers %d (PERTS alone %d, lower bound %d), "
      "fewer than PERTS on %d\n",
      tried, model_total, perts_total, bound_total, fewer);
  EXPECT_GE(tried, 15);
}

// The fewest buffer visits of PERTS's moves in the oracle's ground truth, by a 0-1 breadth-first
// search over every arrangement that costs at most `most` (-1: more than that).
int trueFewestBuffers(SyntheticOracle& oracle, const Scene& scene, const Arrangement& start, const Arrangement& goal,
                      int most) {
  CellMask goals;
  for (int k = 0; k < goal.count; ++k) goals.set(static_cast<std::size_t>(goal.where[k]));
  std::map<std::array<int16_t, kMaxObjects>, int> cost{{start.where, 0}};
  std::deque<std::pair<Arrangement, int>> open{{start, 0}};
  while (!open.empty()) {
    const auto [a, c] = open.front();
    open.pop_front();
    if (cost[a.where] < c) continue;
    if (a == goal) return c;
    for (int k = 0; k < a.count; ++k) {
      if (a.where[k] == goal.where[k]) continue;
      for (int16_t to = 0; to < scene.grid.size(); ++to) {
        const bool to_goal = to == goal.where[k];
        if ((!to_goal && goals.test(static_cast<std::size_t>(to))) || to == a.where[k]) continue;
        const int next_cost = c + (to_goal ? 0 : 1);
        if (next_cost > most || !oracle.feasible(a, k, to)) continue;
        Arrangement next = a;
        next.where[k] = to;
        const auto it = cost.find(next.where);
        if (it != cost.end() && it->second <= next_cost) continue;
        cost[next.where] = next_cost;
        if (to_goal)
          open.push_front({next, next_cost});
        else
          open.push_back({next, next_cost});
      }
    }
  }
  return -1;
}

// The search prunes with the bound, with objects at their goals in the way of all grasps of
// another, and never parks an object twice in a row: none of it loses a plan. On instances of up
// to six objects, its fewest buffers are those of a search through every arrangement.
TEST(GraspModelSearch, FewestBuffersAreThoseOfASearchThroughEveryArrangement) {
  Scene scene = test::syntheticScene();
  int with_buffers = 0;
  const int compared = forModelCases(scene, 40, [&](unsigned seed, ModelCase& mc, GraspModelSearch& model) {
    if (mc.inst.size() > 6) return false;
    std::vector<GraspModelSearch::Action> plan;
    int buffers = 0;
    const GraspModelSearch::Outcome outcome = fewestBuffers(model, 2, buffers, plan);
    EXPECT_NE(outcome, GraspModelSearch::Outcome::OutOfBudget) << "seed " << seed;
    const int truth = trueFewestBuffers(mc.oracle, scene, mc.start, mc.goal, 2);
    EXPECT_EQ(outcome == GraspModelSearch::Outcome::Found ? buffers : -1, truth) << "seed " << seed;
    with_buffers += truth > 0;
    return true;
  });
  EXPECT_GE(compared, 20);
  EXPECT_GE(with_buffers, 5);
}

// A narrow search tries a few buffer moves at each arrangement: what it finds is a plan, within
// the buffers asked for, and its search through fewer moves proves no plan absent.
TEST(GraspModelSearch, ANarrowSearchFindsPlansAndProvesNoneAbsent) {
  Scene scene = test::syntheticScene();
  int found = 0, not_found = 0;
  const int compared = forModelCases(scene, 20, [&](unsigned seed, ModelCase& mc, GraspModelSearch& model) {
    int fewest = std::max(0, mc.bound.remaining(mc.start));
    std::vector<GraspModelSearch::Action> plan;
    if (fewestBuffers(model, mc.inst.size(), fewest, plan) != GraspModelSearch::Outcome::Found) return false;
    for (const GraspModelSearch::Breadth breadth : {GraspModelSearch::Breadth{1, 1}, GraspModelSearch::Breadth{2, 2}})
      for (int buffers = std::max(0, fewest - 1); buffers <= fewest + 1; ++buffers) {
        const GraspModelSearch::Outcome outcome = model.find(buffers, 100000000, Deadline::never(), plan, breadth);
        EXPECT_NE(outcome, GraspModelSearch::Outcome::NoPlan) << "seed " << seed;
        if (outcome != GraspModelSearch::Outcome::Found) {
          ++not_found;
          continue;
        }
        ++found;
        EXPECT_TRUE(feasiblePlan(mc.oracle, mc.start, mc.goal, plan)) << "seed " << seed;
        EXPECT_LE(bufferVisits(plan, mc.goal), buffers) << "seed " << seed;
        EXPECT_GE(bufferVisits(plan, mc.goal), fewest) << "seed " << seed;
      }
    return true;
  });
  EXPECT_EQ(compared, 20);
  EXPECT_GT(found, 0);
  EXPECT_GT(not_found, 0);  // below the fewest, at least
}

// The memo a search keeps for the next with as many buffers: the arrangements off the plan it
// found led nowhere, and the next search skips them, so it finds the same plan with fewer checks
// where the first had to back up.
TEST(GraspModelSearch, ASecondSearchSkipsWhatTheFirstShowedLeadsNowhere) {
  Scene scene = test::syntheticScene();
  int cheaper = 0;
  const int compared = forModelCases(scene, 15, [&](unsigned seed, ModelCase& mc, GraspModelSearch& model) {
    std::vector<GraspModelSearch::Action> first, second;
    int buffers = std::max(1, mc.bound.remaining(mc.start));
    if (fewestBuffers(model, mc.inst.size(), buffers, first) != GraspModelSearch::Outcome::Found) return false;
    const long first_checks = model.checksMade();
    EXPECT_EQ(model.find(buffers, 100000000, Deadline::never(), second), GraspModelSearch::Outcome::Found)
        << "seed " << seed;
    EXPECT_EQ(first.size(), second.size()) << "seed " << seed;
    for (std::size_t i = 0; i < std::min(first.size(), second.size()); ++i) {
      EXPECT_EQ(first[i].object, second[i].object) << "seed " << seed;
      EXPECT_EQ(first[i].to, second[i].to) << "seed " << seed;
    }
    EXPECT_LE(model.checksMade(), first_checks) << "seed " << seed;
    cheaper += model.checksMade() < first_checks;
    return true;
  });
  EXPECT_EQ(compared, 15);
  EXPECT_GT(cheaper, 0);
}

TEST(GraspModelSearch, LearnsAFailureTheGraspsDoNotShow) {
  HiddenBlockOnFirstPlan hb;
  ASSERT_GE(hb.mover, 0);
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  BufferBound bound;
  bound.build(hb.oracle, start, goal, Deadline::never());
  GraspModelSearch model(hb.scene, hb.inst, hb.oracle, start, goal, bound);
  std::vector<GraspModelSearch::Action> plan;
  long moves = 0;
  bool feasible = false;
  for (int buffers = 1, round = 0; buffers <= hb.inst.size() && round < 20 && !feasible; ++round) {
    const GraspModelSearch::Outcome outcome = model.find(buffers, 100000, Deadline::never(), plan);
    ASSERT_NE(outcome, GraspModelSearch::Outcome::OutOfBudget);
    if (outcome == GraspModelSearch::Outcome::NoPlan) {
      ++buffers;
      continue;
    }
    Arrangement a = start;
    std::size_t i = 0;
    for (; i < plan.size() && hb.oracle.feasible(a, plan[i].object, plan[i].to); ++i)
      a.where[plan[i].object] = plan[i].to;
    feasible = i == plan.size();
    if (feasible) break;
    const long before = moves;
    model.learnFailure(a, plan[i].object, plan[i].to, hb.oracle.home(), Deadline::never(), moves);
    EXPECT_EQ(moves - before, hb.inst.size() - 1);  // one move() per other object
  }
  EXPECT_TRUE(feasible);
  ASSERT_EQ(model.conflicts(), 1);  // learnt once, it covers every arrangement with the blocker there
  EXPECT_EQ(model.conflict(0).objects, 1u << hb.blocker);  // reduced to the object that blocks
  EXPECT_TRUE(feasiblePlan(hb.oracle, start, goal, plan));
}

}  // namespace
}  // namespace shelf
