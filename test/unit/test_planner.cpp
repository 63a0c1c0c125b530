// The rearrangement planners through RearrangementPlanner on the small roadmap:
// monotone solvers agreeing, CIRS never pruning a solution, PERTS with one buffer, budgets,
// the validator catching a colliding waypoint, and reproducibility.
#include <gtest/gtest.h>

#include <atomic>
#include <iostream>
#include <memory>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"
#include "shelf_rearrangement/scene/arrangement.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "shelf_rearrangement/validation/solution_validator.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

class Planner : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    planner_ = new RearrangementPlanner(test::smallConfig(), test::robot(), test::smallRoadmap());
  }
  static void TearDownTestSuite() {
    delete planner_;
    planner_ = nullptr;
  }
  static PlanResult run(const Instance& inst, const std::string& method, bool local_only, double time_limit,
                        unsigned seed = 1) {
    PlanRequest r;
    r.method = method;
    r.local_only = local_only;
    r.time_limit = time_limit;
    r.seed = seed;
    return planner_->plan(inst, r);
  }
  static RearrangementPlanner* planner_;
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
};
RearrangementPlanner* Planner::planner_ = nullptr;

std::string summary(const PlanResult& r) {
  std::ostringstream out;
  out << r.method << ": solved " << r.solved() << " found " << r.found() << " actions " << r.stats.actions
      << " buffers " << r.stats.buffers << " " << r.stats.planning_seconds << " s, queries "
      << r.stats.motion.motion_queries << " (" << r.message << ")";
  return out.str();
}

// Generated instances CIRS solved monotonically on the small roadmap (objects, seed), found as
// `rearrange bench --experiment monotone --objects 3-5 --max-seeds 12 --methods CIRS,mRS` finds
// them with the small roadmap's scene; the tests use those it solves in this run (the roadmap is
// rebuilt per run).
const std::vector<std::pair<int, unsigned>> kMonotoneCandidates = {{5, 2}, {5, 3}, {5, 7}, {4, 1}, {4, 3}, {5, 11}};

void expectSameMotions(const Solution& a, const Solution& b) {
  test::expectEachSame(a.motions, b.motions, [](const Motion& x, const Motion& y) {
    EXPECT_EQ(x.object, y.object);
    EXPECT_EQ(x.from, y.from);
    EXPECT_EQ(x.to, y.to);
    test::expectEachSame(x.segments, y.segments, [](const TrajectorySegment& f, const TrajectorySegment& g) {
      EXPECT_EQ(f.kind, g.kind);
      EXPECT_EQ(f.holding, g.holding);
      EXPECT_EQ(f.waypoints, g.waypoints);
    });
  });
}

// Two objects on front-row cells, each standing on the other's goal: one needs a buffer.
Instance swapInstance(const Scene& s) {
  const int a = s.grid.index(0, 8), b = s.grid.index(0, 12);
  Instance inst;
  inst.source = "hand-made swap";
  inst.objects = {test::objectSpec(s, 0, s.grid.center(b), a), test::objectSpec(s, 1, s.grid.center(a), b)};
  validateInstance(inst, s);
  return inst;
}

}  // namespace

TEST_F(Planner, MonotoneInstancesSolvedByAllThreeWithOneMovePerObject) {
  int found = 0;
  for (const auto& [n, seed] : kMonotoneCandidates) {
    if (found == 3) break;
    const Instance inst = generateInstance(s, n, seed);
    const PlanResult cirs = run(inst, "CIRS", true, 30);
    std::cout << "[monotone] n " << n << " seed " << seed << " " << summary(cirs) << "\n";
    if (!cirs.solved()) continue;
    ++found;
    EXPECT_EQ(cirs.stats.actions, n);
    EXPECT_EQ(cirs.stats.buffers, 0);
    for (const char* method : {"DFSDP", "mRS"}) {
      const PlanResult r = run(inst, method, true, 60);
      std::cout << "[monotone]   " << summary(r) << "\n";
      EXPECT_TRUE(r.solved()) << method << " on n " << n << " seed " << seed << ": " << r.message;
      EXPECT_EQ(r.stats.actions, cirs.stats.actions) << method;
      EXPECT_EQ(r.stats.buffers, 0) << method;
      EXPECT_EQ(r.method, method);
    }
  }
  EXPECT_GE(found, 2) << "too few candidate instances solved monotonically by CIRS";
}

TEST_F(Planner, CirsNeverPrunesASolvableInstance) {
  const std::vector<std::pair<int, unsigned>> instances = {{3, 1}, {3, 2}, {3, 3}, {4, 1}, {4, 2},
                                                           {4, 3}, {4, 4}, {5, 2}, {5, 3}, {5, 4}};
  int solvable = 0, unsolvable = 0;
  for (const auto& [n, seed] : instances) {
    const Instance inst = generateInstance(s, n, seed);
    const PlanResult m = run(inst, "mRS", true, 30);
    if (!m.solved()) {
      EXPECT_NE(m.status, PlanStatus::TimeLimit) << "mRS must be exhaustive here (n " << n << " seed " << seed << ")";
      ++unsolvable;
      continue;
    }
    ++solvable;
    const PlanResult c = run(inst, "CIRS", true, 30);
    EXPECT_TRUE(c.solved()) << "CIRS pruned n " << n << " seed " << seed << ": " << c.message;
    EXPECT_EQ(c.stats.actions, n);
    EXPECT_LE(c.stats.moves_tried, m.stats.moves_tried) << "n " << n << " seed " << seed;
  }
  std::cout << "[prune] instances solvable by mRS " << solvable << ", not " << unsolvable << "\n";
  EXPECT_GE(solvable, 6);
}

TEST_F(Planner, PertsSolvesASwapWithExactlyOneBuffer) {
  const Instance inst = swapInstance(s);
  const PlanResult local = run(inst, "CIRS", true, 20);
  EXPECT_EQ(local.status, PlanStatus::NoMonotonePlan) << "a swap is not monotone";
  const PlanResult r = run(inst, "CIRS", false, 60);
  std::cout << "[swap] " << summary(r) << "\n";
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.method, "PERTS(CIRS)");
  EXPECT_EQ(r.stats.actions, 3);
  EXPECT_EQ(r.stats.buffers, 1);
  // Each object stands where the other is to be placed: the exact checks of the placing
  // motions against the other's start prove that one buffer is needed.
  EXPECT_EQ(r.stats.buffer_lower_bound, 1);
  ASSERT_EQ(r.buffer_cells.size(), 1u);
  EXPECT_NE(r.buffer_cells[0], inst.objects[0].goal_cell);
  EXPECT_NE(r.buffer_cells[0], inst.objects[1].goal_cell);
}

// The progress hook sees the search as it goes (stages in order, moves counted up, the best
// plan's buffers) and changes nothing: the same plan as without it.
TEST_F(Planner, ProgressReportsTheStagesOfPertsAndLeavesThePlanAlone) {
  const Instance inst = swapInstance(s);
  std::vector<PlanProgress> seen;
  PlanRequest request;
  request.time_limit = 60;
  const PlanResult plain = planner_->plan(inst, request);
  request.on_progress = [&seen](const PlanProgress& p) { seen.push_back(p); };
  const PlanResult r = planner_->plan(inst, request);
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.order, plain.order);
  EXPECT_EQ(r.buffer_cells, plain.buffer_cells);
  EXPECT_EQ(r.stats.moves_tried, plain.stats.moves_tried);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front().stage, PlanStage::MonotoneSearch);
  EXPECT_EQ(seen.back().stage, PlanStage::Validating);
  EXPECT_EQ(seen.back().best_buffers, 1);
  bool searched_for_buffers = false;
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(static_cast<int>(seen[i].stage), static_cast<int>(seen[i - 1].stage)) << "report " << i;
    EXPECT_GE(seen[i].moves_tried, seen[i - 1].moves_tried) << "report " << i;
    searched_for_buffers |= seen[i].stage == PlanStage::GraspModel || seen[i].stage == PlanStage::Perturbations;
  }
  EXPECT_TRUE(searched_for_buffers) << "a swap needs a buffer: the grasp model or a perturbation";
  EXPECT_GT(seen.back().moves_tried, 0);
}

// A cancel flag raised during the search (here from the progress callback, on the planning
// thread, after a few moves) ends it where it polls its deadline, saying it was cancelled; one
// raised before the plan stops it before any search.
TEST_F(Planner, ACancelledSearchStopsAndSaysSo) {
  std::atomic<bool> cancel{false};
  PlanRequest request;
  request.time_limit = 600;
  request.cancel = &cancel;
  long moves_at_cancel = -1;
  request.on_progress = [&](const PlanProgress& p) {
    if (!cancel && p.moves_tried >= 3) {
      cancel = true;
      moves_at_cancel = p.moves_tried;
    }
  };
  const Instance hard = generateInstance(s, 10, 1);
  const PlanResult r = planner_->plan(hard, request);
  ASSERT_GE(moves_at_cancel, 3);
  EXPECT_EQ(r.status, PlanStatus::TimeLimit) << r.message;
  EXPECT_EQ(r.message, "cancelled");
  std::cout << "[cancel] moves tried " << r.stats.moves_tried << " after the cancel at " << moves_at_cancel << "\n";

  request.on_progress = nullptr;
  const PlanResult before = planner_->plan(swapInstance(s), request);
  EXPECT_EQ(before.status, PlanStatus::TimeLimit);
  EXPECT_EQ(before.message, "cancelled");
  EXPECT_EQ(before.stats.moves_tried, 0);

  // The validator stops too (a plan is validated whole, so only a cancel stops it).
  const PlanResult solved = run(swapInstance(s), "CIRS", false, 60);
  ASSERT_TRUE(solved.solved()) << solved.message;
  const std::atomic<bool> lowered{false};
  EXPECT_TRUE(validateSolution(s, test::smallConfig().grasp, test::smallConfig().validator, test::robot(),
                               swapInstance(s), solved.solution, Deadline::never().cancelledBy(&lowered))
                  .valid);
  const ValidationReport stopped =
      validateSolution(s, test::smallConfig().grasp, test::smallConfig().validator, test::robot(), swapInstance(s),
                       solved.solution, Deadline::never().cancelledBy(&cancel));
  EXPECT_FALSE(stopped.valid);
  EXPECT_EQ(stopped.message, "stopped before the end");
}

// Arrangement::kAbsent takes an object out of the scene for the motion layer (how the grasp
// model finds which objects make a move fail): in the swap, object 0 cannot be placed on its
// goal while object 1 stands there, and can once object 1 is absent; the motion found is valid
// with object 1 nowhere.
TEST_F(Planner, AnAbsentObjectIsOutOfTheWay) {
  const Instance inst = swapInstance(s);
  CollisionWorld world(s, test::robot(), c.ik);
  ManipulationPlanner oracle(test::smallRoadmap(), world, c.manipulation(), inst, 1);
  Arrangement a = Arrangement::start(inst);
  const int16_t goal0 = static_cast<int16_t>(inst.objects[0].goal_cell);
  Motion m;
  EXPECT_FALSE(oracle.move(a, 0, goal0, oracle.home(), Deadline::in(30), m));
  a.where[1] = Arrangement::kAbsent;
  ASSERT_TRUE(oracle.move(a, 0, goal0, oracle.home(), Deadline::in(30), m));
  Instance alone = inst;
  alone.objects.resize(1);
  Solution one;
  one.motions.push_back(m);
  const ValidationReport v = validateSolution(s, c.grasp, c.validator, test::robot(), alone, one);
  EXPECT_TRUE(v.valid) << v.message;
}

// An object that no grasp reaches where it stands, or a goal no grasp reaches: proved
// unsolvable before any search, and the message names the object.
TEST_F(Planner, UngraspableObjectIsReportedAtOnce) {
  const int corner = s.grid.index(6, 0);  // x 1.25, y -0.605: no grasp reaches it
  ASSERT_NEAR(s.grid.center(corner).x(), 1.25, 1e-9);
  ASSERT_NEAR(s.grid.center(corner).y(), -0.605, 1e-9);
  ASSERT_TRUE(test::smallRoadmap().cell_grasps[corner].grasps.empty());
  const Eigen::Vector2d elsewhere = s.grid.center(s.grid.index(2, 10));
  Instance a, b;
  a.source = "object in the corner";
  a.objects = {test::objectSpec(s, 0, s.grid.center(s.grid.index(0, 0)), s.grid.index(0, 4)),
               test::objectSpec(s, 7, s.grid.center(corner), s.grid.index(0, 10))};
  b.source = "goal in the corner";
  b.objects = {test::objectSpec(s, 3, elsewhere, corner)};
  for (const auto& [inst, id, why] :
       {std::tuple{&a, 7, PlanStatus::NoGraspAtStart}, std::tuple{&b, 3, PlanStatus::NoGraspAtGoal}}) {
    validateInstance(*inst, s);
    for (const char* method : {"CIRS", "mRS"}) {
      const PlanResult r = run(*inst, method, false, 30.0);
      std::cout << "[unsolvable] " << inst->source << ": " << summary(r) << "\n";
      EXPECT_EQ(r.status, why) << inst->source << " " << method << ": " << r.message;
      EXPECT_TRUE(r.unsolvable()) << inst->source << " " << method;
      // For people: which object.
      EXPECT_EQ(r.message.rfind("object " + std::to_string(id) + " has no grasp", 0), 0u) << r.message;
      EXPECT_EQ(r.stats.motion.motion_queries, 0) << "searched although no plan can exist";
    }
  }
}

// Searches that cannot finish in their budget (generated 10-object instances, 1 s) end within
// 1 s of it, unsolved, saying why.
TEST_F(Planner, SearchEndsAtItsBudget) {
  constexpr double kBudget = 1.0;
  int cut = 0;
  for (unsigned seed = 1; seed <= 12 && cut < 3; ++seed) {
    const Instance inst = generateInstance(s, 10, seed);
    for (const char* method : {"CIRS", "mRS"}) {
      const PlanResult r = run(inst, method, false, kBudget);
      if (r.unsolvable() || r.solved()) continue;
      std::cout << "[budget] seed " << seed << ": " << summary(r) << "\n";
      EXPECT_LE(r.stats.planning_seconds, kBudget + 1.0) << "seed " << seed << " " << method;
      EXPECT_NE(r.status, PlanStatus::Invalid) << "seed " << seed << " " << method << ": " << r.message;
      EXPECT_FALSE(r.message.empty());
      cut += r.status == PlanStatus::TimeLimit;
    }
  }
  EXPECT_GT(cut, 0) << "no search ran into its budget: the instances are too easy to test it";
}

TEST_F(Planner, ValidatorRejectsAWaypointMovedIntoAnObject) {
  // A real plan with at least two moves.
  PlanResult plan;
  Instance inst;
  for (const auto& [n, seed] : kMonotoneCandidates) {
    inst = generateInstance(s, n, seed);
    plan = run(inst, "CIRS", true, 30);
    if (plan.solved()) break;
  }
  ASSERT_TRUE(plan.solved());
  ASSERT_TRUE(validateSolution(s, c.grasp, c.validator, test::robot(), inst, plan.solution).valid);
  ASSERT_GE(plan.solution.motions.size(), 2u);

  // Find a motion m >= 1, a piece (w_i, w_i+1) of its transit and a grasp configuration (of any
  // cell) that penetrates one of the objects standing during motion m by the validator's own
  // check, while the straight pieces to and from it are clear of the shelf (so the first
  // failure can only be the object).
  IndependentCollisionCheck shelf_only(s, c.grasp, test::robot(), inst.size());
  const auto shelf_clear = [&](const JointVector& a, const JointVector& b) {
    const int n = interpolationSegments(a, b, c.validator.step);
    for (int i = 0; i <= n; ++i)
      if (!shelf_only.collision(a + (b - a) * (static_cast<double>(i) / n)).empty()) return false;
    return true;
  };
  const LabeledRoadmap& rm = test::smallRoadmap();
  JointVector bad;
  std::string contact;
  int m = -1, piece = -1, candidates = 0;
  Arrangement before = Arrangement::start(inst);
  for (int mi = 1; mi < static_cast<int>(plan.solution.motions.size()) && contact.empty(); ++mi) {
    const Motion& prev = plan.solution.motions[mi - 1];
    before.where[prev.object] = prev.to;
    const int moved = plan.solution.motions[mi].object;
    IndependentCollisionCheck with_objects(s, c.grasp, test::robot(), inst.size());
    for (int k = 0; k < inst.size(); ++k) with_objects.setObject(k, positionOf(s, inst, before, k), k != moved);
    const std::vector<JointVector>& wps = plan.solution.motions[mi].segments.front().waypoints;
    for (int i = 0; i + 1 < static_cast<int>(wps.size()) && contact.empty(); ++i)
      for (int c = 0; c < s.grid.size() && contact.empty(); ++c)
        for (const Grasp& g : rm.cell_grasps[c].grasps) {
          const std::string hit = with_objects.collision(g.q_grasp);
          if (hit.empty()) continue;
          ++candidates;
          if (!shelf_clear(wps[i], g.q_grasp) || !shelf_clear(g.q_grasp, wps[i + 1])) continue;
          contact = hit;
          bad = g.q_grasp;
          m = mi;
          piece = i;
          break;
        }
  }
  ASSERT_FALSE(contact.empty()) << "no grasp configuration collides with an object reachable shelf-free (" << candidates
                                << " colliding candidates)";

  Solution broken = plan.solution;
  TrajectorySegment& transit = broken.motions[m].segments.front();
  ASSERT_EQ(transit.kind, TrajectorySegment::Kind::Transit);
  ASSERT_FALSE(transit.holding);
  // The planted configuration between the transit's waypoints `piece` and `piece + 1`.
  transit.waypoints.insert(transit.waypoints.begin() + piece + 1, bad);
  const ValidationReport v = validateSolution(s, c.grasp, c.validator, test::robot(), inst, broken);
  std::cout << "[validator] contact at the planted waypoint: " << contact << "; report: " << v.message << "\n";
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.motion, m) << v.message;
  EXPECT_EQ(v.segment, 0) << v.message;
  EXPECT_GE(v.waypoint, piece);
  EXPECT_LE(v.waypoint, piece + 1);
  EXPECT_NE(v.message.find("object"), std::string::npos) << v.message;
  EXPECT_NE(v.message.find("motion " + std::to_string(m)), std::string::npos) << v.message;
}

TEST_F(Planner, SameSeedSamePlan) {
  const Instance inst = swapInstance(s);
  const PlanResult a = run(inst, "CIRS", false, 60, 17), b = run(inst, "CIRS", false, 60, 17);
  ASSERT_TRUE(a.solved()) << a.message;
  ASSERT_TRUE(b.solved()) << b.message;
  EXPECT_EQ(a.order, b.order);
  EXPECT_EQ(a.buffer_cells, b.buffer_cells);
  expectSameMotions(a.solution, b.solution);
  // And a monotone one.
  const Instance mono = generateInstance(s, 5, 3);
  const PlanResult c = run(mono, "CIRS", false, 30, 4), d = run(mono, "CIRS", false, 30, 4);
  EXPECT_EQ(c.status, d.status);
  if (c.solved() && d.solved()) expectSameMotions(c.solution, d.solution);
}

// After every move of a plan the robot can get home among the objects as they then stand: it is
// never left trapped, which is what keeps a move's outcome independent of the moves before it.
TEST_F(Planner, RobotCanGetHomeAfterEveryMove) {
  CollisionWorld world(s, test::robot(), c.ik);
  int moves = 0;
  std::vector<Instance> instances{swapInstance(s)};
  for (const auto& [n, seed] : kMonotoneCandidates) instances.push_back(generateInstance(s, n, seed));
  for (const Instance& inst : instances) {
    const PlanResult r = run(inst, "CIRS", false, 30);
    if (!r.solved()) continue;
    RoadmapPlanner planner(test::smallRoadmap(), world, c.roadmap_query, c.collision, test::heldObject());
    std::vector<Eigen::Vector2d> starts;
    for (const ObjectSpec& o : inst.objects) starts.push_back(o.start);
    planner.setOffGridObjects(starts);
    Arrangement a = Arrangement::start(inst);
    for (const Motion& m : r.solution.motions) {
      a.where[m.object] = m.to;
      std::array<Eigen::Vector2d, kMaxObjects> xy;
      const SceneObjects objects = objectsOf(s, inst, a, -1, xy);
      std::vector<JointVector> path;
      EXPECT_TRUE(planner.query(m.end(), r.solution.motions.front().start(), objects, MotionMode::Transit,
                                Deadline::in(30), path))
          << inst.source << ": trapped after moving object " << m.object << " to cell " << m.to;
      ++moves;
    }
  }
  EXPECT_GE(moves, 10);
}

// Plans are shortcut once they are found (ManipulationPlanner::smooth), not move by move during
// the search. Smoothing keeps every plan valid, every move's ends and the straight grasp motions
// as they were, and never lengthens a roadmap path; on these plans it shortens some.
TEST_F(Planner, SmoothingKeepsPlansValidAndShortensPaths) {
  CollisionWorld world(s, test::robot(), c.ik);
  const auto length = [](const std::vector<JointVector>& w) {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < w.size(); ++i) sum += (w[i + 1] - w[i]).norm();
    return sum;
  };
  int plans = 0, shortened = 0, paths = 0;
  for (const auto& [n, seed] : kMonotoneCandidates) {
    const Instance inst = generateInstance(s, n, seed);
    ManipulationPlanner oracle(test::smallRoadmap(), world, c.manipulation(), inst, 5);
    CirsSolver cirs(oracle);
    SearchTree tree;
    const Arrangement start = Arrangement::start(inst);
    const SolveResult r =
        cirs.solve(tree, tree.addRoot(start, oracle.home()), Arrangement::goal(inst), Deadline::in(30));
    if (!r.solved) continue;
    ++plans;
    const Solution raw = tree.traceBack(r.goal_node);
    Solution smoothed = raw, past_deadline = raw;
    oracle.smooth(smoothed, start, Deadline::never());
    // Past the deadline the plan is returned as found.
    oracle.smooth(past_deadline, start, Deadline::in(0.0));
    for (std::size_t m = 0; m < raw.motions.size(); ++m)
      for (std::size_t g = 0; g < raw.motions[m].segments.size(); ++g)
        EXPECT_EQ(past_deadline.motions[m].segments[g].waypoints, raw.motions[m].segments[g].waypoints);
    const ValidationReport before = validateSolution(s, c.grasp, c.validator, test::robot(), inst, raw);
    const ValidationReport after = validateSolution(s, c.grasp, c.validator, test::robot(), inst, smoothed);
    EXPECT_TRUE(before.valid) << inst.source << ": " << before.message;
    EXPECT_TRUE(after.valid) << inst.source << ": " << after.message;
    ASSERT_EQ(raw.motions.size(), smoothed.motions.size());
    for (std::size_t m = 0; m < raw.motions.size(); ++m) {
      const Motion &x = raw.motions[m], &y = smoothed.motions[m];
      EXPECT_EQ(x.start(), y.start());
      EXPECT_EQ(x.end(), y.end());
      ASSERT_EQ(x.segments.size(), y.segments.size());
      for (std::size_t g = 0; g < x.segments.size(); ++g) {
        const TrajectorySegment &a = x.segments[g], &b = y.segments[g];
        EXPECT_EQ(a.waypoints.front(), b.waypoints.front());
        EXPECT_EQ(a.waypoints.back(), b.waypoints.back());
        if (a.kind == TrajectorySegment::Kind::Transfer) {
          EXPECT_EQ(a.waypoints[1], b.waypoints[1]) << "retreat kept";
        }
        if (a.kind != TrajectorySegment::Kind::Transit && a.kind != TrajectorySegment::Kind::Transfer) {
          EXPECT_EQ(a.waypoints, b.waypoints) << "straight motions are not smoothed";
          continue;
        }
        ++paths;
        EXPECT_LE(length(b.waypoints), length(a.waypoints) + 1e-9);
        shortened += length(b.waypoints) < length(a.waypoints) - 1e-6;
      }
    }
  }
  std::cout << "[smooth] plans " << plans << ", roadmap paths " << paths << ", shortened " << shortened << "\n";
  EXPECT_GE(plans, 2);
  EXPECT_GT(shortened, 0);
}

// Thorough moves (ManipulationPlanner::setThorough) ask the sampling planner for the paths the
// roadmap has not got. On the small roadmap they make every move the roadmap makes and more, and
// each such move replays clean against the validator's own collision check: every piece at the
// validator's step, the other objects where they stand, the moved one in hand while held.
TEST_F(Planner, ThoroughMovesReachWhatTheRoadmapMisses) {
  CollisionWorld world(s, test::robot(), c.ik);
  IndependentCollisionCheck check(s, c.grasp, test::robot(), kMaxObjects);
  int plain_moves = 0, thorough_only = 0, pieces = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const Instance inst = generateInstance(s, 10, seed);
    ManipulationPlanner plain(test::smallRoadmap(), world, c.manipulation(), inst, seed),
        thorough(test::smallRoadmap(), world, c.manipulation(), inst, seed);
    thorough.setThorough(true);
    const Arrangement start = Arrangement::start(inst);
    for (int object = 0; object < inst.size(); ++object) {
      const int16_t goal = static_cast<int16_t>(inst.objects[object].goal_cell);
      Motion by_roadmap, by_sampling;
      const bool ok = plain.move(start, object, goal, plain.home(), Deadline::in(60), by_roadmap);
      const bool thorough_ok = thorough.move(start, object, goal, thorough.home(), Deadline::in(120), by_sampling);
      plain_moves += ok;
      EXPECT_TRUE(thorough_ok || !ok) << inst.source << ": object " << object << " moves on the roadmap only";
      if (!thorough_ok || ok) continue;
      ++thorough_only;
      EXPECT_EQ(by_sampling.start(), thorough.home());
      for (int k = 0; k < inst.size(); ++k) check.setObject(k, inst.objects[k].start, k != object);
      JointVector at = by_sampling.start();
      for (const TrajectorySegment& seg : by_sampling.segments) {
        check.setHolding(seg.holding);
        EXPECT_EQ(seg.waypoints.front(), at) << "segments do not join";
        for (std::size_t i = 0; i + 1 < seg.waypoints.size(); ++i) {
          const JointVector &a = seg.waypoints[i], &b = seg.waypoints[i + 1];
          const int n = interpolationSegments(a, b, c.validator.step);
          for (int j = 0; j <= n; ++j) {
            // The grasp and the release: the held object stands on the support (as the validator).
            using Kind = TrajectorySegment::Kind;
            check.setHeldOnSupport((seg.kind == Kind::Lift && i == 0 && j == 0) ||
                                   (seg.kind == Kind::Lower && i + 2 == seg.waypoints.size() && j == n));
            const std::string hit = check.collision(a + (b - a) * (static_cast<double>(j) / n));
            EXPECT_TRUE(hit.empty()) << inst.source << ", object " << object << ", " << kindName(seg.kind) << ": "
                                     << hit;
          }
          ++pieces;
        }
        at = seg.waypoints.back();
      }
    }
    EXPECT_GT(thorough.stats().sampling_queries, 0);
    EXPECT_EQ(plain.stats().sampling_queries, 0);
  }
  std::cout << "[thorough] start-to-goal moves from home, 3 instances of 10 objects: roadmap " << plain_moves
            << ", thorough only " << thorough_only << " (" << pieces << " pieces replayed)\n";
  EXPECT_GT(thorough_only, 0);  // the test exercises the sampling planner's paths
}
