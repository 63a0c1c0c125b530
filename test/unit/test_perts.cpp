// Tests of PERTS, the global planner with buffers, on a synthetic motion oracle: one-buffer
// plans, dropping needless buffer visits, the search after the first plan, unsolvable instances,
// reproducibility, and the grasp model's part in the search.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shelf_rearrangement/task/perts.h"
#include "synthetic_cases.h"

namespace shelf {
namespace {

using test::fewestBuffers;
using test::firstPlanSettings;
using test::forModelCases;
using test::HiddenBlockOnFirstPlan;
using test::ModelCase;
using test::monotone;
using test::OneBuffer;
using test::pertsSearchingOn;
using test::replays;
using test::SyntheticOracle;

TEST(Perts, OneBufferInstanceSolvedWithOneBuffer) {
  for (int method = 0; method < 3; ++method)
    for (unsigned seed = 1; seed <= 30; ++seed) {
      OneBuffer hb;
      std::unique_ptr<MonotoneSolver> local;
      if (method == 0) local = std::make_unique<CirsSolver>(hb.oracle);
      if (method == 1) local = std::make_unique<DfsDpSolver>(hb.oracle);
      if (method == 2) local = std::make_unique<MrsSolver>(hb.oracle);
      SCOPED_TRACE(std::string(local->name()) + " seed " + std::to_string(seed));
      PlannerSettings opt = firstPlanSettings();
      Perts perts(hb.scene, hb.inst, hb.oracle, *local, opt, seed);
      const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
      const PertsResult r = perts.solve(start, goal, hb.oracle.home(), Deadline::in(5.0));
      ASSERT_TRUE(r.solved());
      EXPECT_EQ(r.stats.buffers, 1);
      EXPECT_EQ(r.stats.buffer_lower_bound, 1);
      EXPECT_EQ(r.solution.buffers(hb.inst.size()), 1);
      EXPECT_EQ(r.solution.motions.size(), 4u);
      EXPECT_TRUE(replays(hb.oracle, start, goal, hb.oracle.home(), r.solution));
      EXPECT_GE(r.perturbations, 1);
      EXPECT_EQ(r.stats.moves_tried, static_cast<long>(hb.oracle.stats().moves_planned));
      // The buffer is a free non-goal cell and object 1 is the one parked.
      bool parked_one = false;
      for (const Motion& m : r.solution.motions)
        if (m.to != goal.where[m.object]) {
          EXPECT_GE(m.to, 3);
          parked_one = m.object == 1;
        }
      EXPECT_TRUE(parked_one);
    }
}

// A plan made of the given (object, target) moves, planned one after the other by the oracle.
Solution planOf(SyntheticOracle& oracle, Arrangement a, std::initializer_list<std::pair<int, int16_t>> moves) {
  Solution s;
  JointVector q = oracle.home();
  for (const auto& [object, to] : moves) {
    Motion m;
    EXPECT_TRUE(oracle.move(a, object, to, q, Deadline::never(), m));
    a.where[object] = to;
    q = m.end();
    s.motions.push_back(std::move(m));
  }
  return s;
}

TEST(Perts, DropBuffersRemovesVisitsThePlanDoesNotNeed) {
  // Free objects: both buffer visits can go.
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 3);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, /*random=*/false);
  CirsSolver cirs(oracle);
  Perts perts(scene, inst, oracle, cirs, firstPlanSettings(), 1);
  const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
  Solution s = planOf(oracle, start, {{0, 5}, {1, 6}, {1, 1}, {2, 2}, {0, 0}});
  long moves = 0;
  EXPECT_EQ(perts.dropBuffers(s, start, goal, oracle.home(), Deadline::in(5.0), moves), 2);
  EXPECT_EQ(s.buffers(inst.size()), 0);
  EXPECT_GT(moves, 0);
  EXPECT_TRUE(replays(oracle, start, goal, oracle.home(), s));
}

TEST(Perts, DropBuffersKeepsTheVisitTheInstanceNeeds) {
  // The one-buffer instance with a second, needless visit (object 2's): only that one goes.
  OneBuffer hb;
  CirsSolver cirs(hb.oracle);
  Perts perts(hb.scene, hb.inst, hb.oracle, cirs, firstPlanSettings(), 1);
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  Solution s = planOf(hb.oracle, start, {{2, 4}, {1, 5}, {0, 0}, {1, 1}, {2, 2}});
  ASSERT_TRUE(replays(hb.oracle, start, goal, hb.oracle.home(), s));
  long moves = 0;
  EXPECT_EQ(perts.dropBuffers(s, start, goal, hb.oracle.home(), Deadline::in(5.0), moves), 1);
  EXPECT_EQ(s.buffers(hb.inst.size()), 1);
  EXPECT_TRUE(replays(hb.oracle, start, goal, hb.oracle.home(), s));
  for (const Motion& m : s.motions)
    if (m.to != goal.where[m.object]) {
      EXPECT_EQ(m.object, 1);
    }
}

TEST(Perts, SearchingOnAfterTheFirstPlanNeverAddsBuffers) {
  Scene scene = test::syntheticScene();
  // Grasps that often touch free cells: buffers get in the way, which the lower bound does not
  // see, so first plans are not always as short as the bound and there is something to improve.
  test::SyntheticParams params;
  params.p_other_cell = 0.25;
  int tried = 0, improved = 0, first_total = 0, final_total = 0, bound_total = 0;
  for (unsigned seed = 1000; seed < 1400 && tried < 30; ++seed) {
    const int n = 5 + static_cast<int>(seed % 4);
    Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    if (monotone(scene, inst, seed, params)) continue;
    ++tried;
    SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed, true, params);
    const PertsResult r = pertsSearchingOn(scene, inst, o, seed, /*drop_buffers=*/false);  // the search alone
    if (!r.solved()) continue;
    EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution)) << "seed " << seed;
    EXPECT_LE(r.stats.buffers, r.stats.first_plan_buffers) << "seed " << seed;
    EXPECT_GE(r.stats.buffers, 1);
    improved += r.stats.buffers < r.stats.first_plan_buffers;
    bound_total += r.stats.buffer_lower_bound;
    first_total += r.stats.first_plan_buffers;
    final_total += r.stats.buffers;
  }
  std::printf(
      "[ synthetic ] PERTS(CIRS) searching on after its first plan: %d of %d instances improved, buffers %d -> %d "
      "(lower bound %d)\n",
      improved, tried, first_total, final_total, bound_total);
  EXPECT_GT(improved, 0);
}

// After the first plan, a search with an unbounded move budget ends on its own once every
// perturbation it may draw has been tried. While the best plan has max(1, bound) + 1 buffers or
// more, the root stays selectable, so only the stop after many idle draws can end the search
// before the deadline.
TEST(Perts, SearchAfterTheFirstPlanEndsWhenNothingIsLeftToTry) {
  const Scene scene = test::syntheticScene(2, 4);  // 8 cells: few perturbations to try
  test::SyntheticParams params;
  params.p_goal_cell = 0.3;
  params.p_other_cell = 0.25;  // buffers in the way, which the bound ignores: loose bounds
  params.p_start_blocker = 0.2;
  int checked = 0;
  for (unsigned seed = 1; seed <= 400 && checked < 3; ++seed) {
    Instance inst = test::syntheticInstance(scene, 4 + static_cast<int>(seed % 2));
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed, true, params);
    CirsSolver cirs(o);
    PlannerSettings opt = firstPlanSettings();
    opt.perts_improve_effort = 1e9;  // never the budget
    opt.perts_drop_buffers = false;
    Perts perts(scene, inst, o, cirs, opt, seed);
    // PERTS finds no plan for some of these instances, and before a first plan only the deadline
    // ends its search: a short first run leaves them out.
    if (!perts.solve(start, goal, o.home(), Deadline::in(1.0)).solved()) continue;
    const Deadline deadline = Deadline::in(20.0);
    const PertsResult r = perts.solve(start, goal, o.home(), deadline);
    if (!r.solved() || r.stats.buffers - 1 < std::max(1, r.stats.buffer_lower_bound))
      continue;  // the root left the search
    ++checked;
    EXPECT_FALSE(deadline.expired()) << "seed " << seed << ": the search ran to the deadline";
    EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution)) << "seed " << seed;
  }
  EXPECT_EQ(checked, 3);
}

TEST(Perts, ProvablyUnsolvableEndsAtOnce) {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 4);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, false);
  oracle.setGrasps(0, Arrangement::kAtStart, {});  // object 0 can never be picked
  CirsSolver cirs(oracle);
  Perts perts(scene, inst, oracle, cirs, firstPlanSettings(), 1);
  const PertsResult r =
      perts.solve(Arrangement::start(inst), Arrangement::goal(inst), oracle.home(), Deadline::in(60.0));
  EXPECT_EQ(r.status, PlanStatus::BlockedInEveryOrder);
  EXPECT_EQ(r.stats.buffer_lower_bound, BufferBound::kUnreachable);
  EXPECT_EQ(r.perturbation_attempts, 0);
}

TEST(Perts, UnsolvableEndsAtDeadline) {
  // The one-buffer instance with no grasp on any free cell: it needs a buffer and none can be
  // used, which the bound (blind to buffers) cannot see, so the search runs to its deadline.
  OneBuffer hb;
  for (int16_t c = static_cast<int16_t>(hb.inst.size()); c < hb.scene.grid.size(); ++c)
    for (int k = 0; k < hb.inst.size(); ++k) hb.oracle.setGrasps(k, c, {});
  CirsSolver cirs(hb.oracle);
  Perts perts(hb.scene, hb.inst, hb.oracle, cirs, firstPlanSettings(), 1);
  const double limit = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const PertsResult r =
      perts.solve(Arrangement::start(hb.inst), Arrangement::goal(hb.inst), hb.oracle.home(), Deadline::in(limit));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, PlanStatus::TimeLimit);
  EXPECT_EQ(r.stats.buffer_lower_bound, 1);
  EXPECT_GE(secs, limit - 0.05);
  EXPECT_LT(secs, limit + 1.0);
  EXPECT_GT(r.perturbation_attempts, 0);
}

TEST(Perts, SameSeedSamePlan) {
  Scene scene = test::syntheticScene();
  int checked = 0;
  for (unsigned seed = 1; seed <= 200 && checked < 5; ++seed) {
    const int n = 6;
    Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    if (monotone(scene, inst, seed)) continue;  // only non-monotone instances
    std::vector<std::pair<int, int>> plans[2];
    bool solved[2] = {false, false};
    for (int rep = 0; rep < 2; ++rep) {
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed);
      CirsSolver cirs(o);
      PlannerSettings opt = firstPlanSettings();
      opt.perts_max_perturbations = 300;
      Perts perts(scene, inst, o, cirs, opt, 7);
      const PertsResult r = perts.solve(start, goal, o.home(), Deadline::in(10.0));
      solved[rep] = r.solved();
      for (const Motion& m : r.solution.motions) plans[rep].push_back({m.object, m.to});
      if (r.solved()) {
        EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution));
      }
    }
    if (!solved[0] && !solved[1]) continue;
    EXPECT_EQ(solved[0], solved[1]);
    EXPECT_EQ(plans[0], plans[1]);
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(Perts, RandomNonMonotoneInstances) {
  Scene scene = test::syntheticScene();
  int tried = 0, solved = 0, buffers = 0;
  long cirs_moves = 0, dfs_moves = 0;
  for (unsigned seed = 1000; seed < 1400 && tried < 30; ++seed) {
    const int n = 5 + static_cast<int>(seed % 4);  // 5..8
    Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    if (monotone(scene, inst, seed)) continue;  // not of interest here
    ++tried;
    for (int method = 0; method < 2; ++method) {
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed);
      std::unique_ptr<MonotoneSolver> local = makeMonotoneSolver(method == 0 ? "CIRS" : "DFS_DP", o);
      ASSERT_TRUE(local);
      PlannerSettings opt = firstPlanSettings();
      opt.perts_max_perturbations = 400;
      Perts perts(scene, inst, o, *local, opt, seed);
      const PertsResult r = perts.solve(start, goal, o.home(), Deadline::in(2.0));
      EXPECT_EQ(r.stats.moves_tried, static_cast<long>(o.stats().moves_planned));
      (method == 0 ? cirs_moves : dfs_moves) += r.stats.moves_tried;
      if (!r.solved()) continue;
      EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution)) << "seed " << seed;
      EXPECT_GE(r.stats.buffers, 1);
      EXPECT_GE(r.stats.buffers, r.stats.buffer_lower_bound) << "seed " << seed;
      if (method == 0) {
        ++solved;
        buffers += r.stats.buffers;
      }
    }
  }
  std::printf(
      "[ synthetic ] PERTS(CIRS) on %d non-monotone instances: %d solved, mean buffers %.2f; "
      "move() calls PERTS(CIRS) %ld vs PERTS(DFS_DP) %ld\n",
      tried, solved, solved ? static_cast<double>(buffers) / solved : 0.0, cirs_moves, dfs_moves);
  EXPECT_GE(tried, 10);
  EXPECT_GE(solved, tried / 2);
}

// The search after the first plan is bounded by moves planned, not by seconds: the same seed
// gives the same plan, with the same number of moves tried, however busy the machine.
TEST(Perts, SearchAfterTheFirstPlanIsReproducible) {
  Scene scene = test::syntheticScene();
  test::SyntheticParams params;
  params.p_other_cell = 0.25;
  int compared = 0;
  for (unsigned seed = 1000; seed < 1400 && compared < 5; ++seed) {
    Instance inst = test::syntheticInstance(scene, 5 + static_cast<int>(seed % 4));
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    PertsResult runs[2];
    for (PertsResult& r : runs) {
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed, true, params);
      CirsSolver cirs(o);
      PlannerSettings opt = firstPlanSettings();
      opt.perts_improve_effort = 3.0;
      Perts perts(scene, inst, o, cirs, opt, seed);
      r = perts.solve(start, goal, o.home(), Deadline::in(60.0));
    }
    if (!runs[0].solved() || runs[0].stats.first_plan_buffers == 0) continue;  // monotone: nothing to search on for
    ++compared;
    ASSERT_TRUE(runs[1].solved()) << "seed " << seed;
    EXPECT_EQ(runs[0].stats.moves_tried, runs[1].stats.moves_tried) << "seed " << seed;
    EXPECT_EQ(runs[0].stats.buffers, runs[1].stats.buffers) << "seed " << seed;
    ASSERT_EQ(runs[0].solution.motions.size(), runs[1].solution.motions.size()) << "seed " << seed;
    for (std::size_t m = 0; m < runs[0].solution.motions.size(); ++m) {
      EXPECT_EQ(runs[0].solution.motions[m].object, runs[1].solution.motions[m].object) << "seed " << seed;
      EXPECT_EQ(runs[0].solution.motions[m].to, runs[1].solution.motions[m].to) << "seed " << seed;
    }
  }
  EXPECT_EQ(compared, 5);
}

// PERTS reports the fewest buffers the grasp model leaves possible (model_buffer_bound). With
// the synthetic oracle the model is exact, so that is the optimum of PERTS's moves: never above
// the plan's buffers, and above the relaxed bound where buffers get in the way.
TEST(Perts, ReportsTheGraspModelsFewestBuffers) {
  Scene scene = test::syntheticScene();
  int above_bound = 0;
  const int tried = forModelCases(scene, 20, [&](unsigned seed, ModelCase& mc, GraspModelSearch& model) {
    std::vector<GraspModelSearch::Action> plan;
    int optimum = std::max(1, mc.bound.remaining(mc.start));
    if (fewestBuffers(model, mc.inst.size(), optimum, plan) != GraspModelSearch::Outcome::Found) return false;
    CirsSolver cirs(mc.oracle);
    PlannerSettings opt = firstPlanSettings();
    opt.perts_model_move_budget = 100000;
    Perts perts(scene, mc.inst, mc.oracle, cirs, opt, seed);
    const PertsResult r = perts.solve(mc.start, mc.goal, mc.oracle.home(), Deadline::in(10.0));
    EXPECT_TRUE(r.solved()) << "seed " << seed;
    if (!r.solved() || r.stats.model_buffer_bound < 0) return false;  // monotone: the model was not asked
    EXPECT_EQ(r.stats.model_buffer_bound, optimum) << "seed " << seed;
    EXPECT_LE(r.stats.model_buffer_bound, r.stats.buffers) << "seed " << seed;
    EXPECT_GE(r.stats.model_buffer_bound, r.stats.buffer_lower_bound) << "seed " << seed;
    above_bound += r.stats.model_buffer_bound > std::max(1, r.stats.buffer_lower_bound);
    return true;
  });
  std::printf("[ synthetic ] grasp model's fewest buffers above the relaxed bound on %d of %d instances\n", above_bound,
              tried);
  EXPECT_GE(tried, 15);
  EXPECT_GT(above_bound, 0);
}

TEST(Perts, GraspModelCandidatesComeBeforePerturbations) {
  HiddenBlockOnFirstPlan hb;
  ASSERT_GE(hb.mover, 0);
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  CirsSolver cirs(hb.oracle);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_model_move_budget = 1000;
  Perts perts(hb.scene, hb.inst, hb.oracle, cirs, opt, 1);
  const PertsResult r = perts.solve(start, goal, hb.oracle.home(), Deadline::in(10.0));
  ASSERT_TRUE(r.solved());
  EXPECT_GE(r.stats.model_plan_buffers, 1);
  EXPECT_LE(r.stats.buffers, r.stats.model_plan_buffers);
  EXPECT_EQ(r.stats.model_conflicts, 1);
  EXPECT_EQ(r.stats.model_buffer_bound, 1);  // the hidden block leaves a plan with one buffer
  EXPECT_EQ(r.stats.moves_tried, static_cast<long>(hb.oracle.stats().moves_planned));
  EXPECT_TRUE(replays(hb.oracle, start, goal, hb.oracle.home(), r.solution));
}

// Two objects, each blocking the other's goal move from their starts, which no grasp shows
// (with thorough_clears, only for the quick moves).
struct MutualBlockage {
  explicit MutualBlockage(bool thorough_clears)
      : scene(test::syntheticScene()),
        inst(test::syntheticInstance(scene, 2)),
        oracle(test::goalCells(inst), scene.grid.size(), 1, /*random=*/false),
        start(Arrangement::start(inst)),
        goal(Arrangement::goal(inst)) {
    oracle.addHiddenBlock(0, goal.where[0], 1, Arrangement::kAtStart, thorough_clears);
    oracle.addHiddenBlock(1, goal.where[1], 0, Arrangement::kAtStart, thorough_clears);
  }
  PertsResult solve(const PlannerSettings& settings) {
    CirsSolver cirs(oracle);
    Perts perts(scene, inst, oracle, cirs, settings, 1);
    return perts.solve(start, goal, oracle.home(), Deadline::in(10.0));
  }
  bool replaysClean(const Solution& plan) { return replays(oracle, start, goal, oracle.home(), plan); }

  Scene scene;
  Instance inst;
  SyntheticOracle oracle;
  Arrangement start, goal;
};

// Both objects block each other's goal move from their starts, which no grasp shows: the grasp
// bound says 0, the complete monotone search that fails proves 1. The model's plan has one
// buffer, and as a perturbation adds one, nothing is left to search for, even with an unlimited
// budget after it.
TEST(Perts, AFailedMonotoneSearchProvesOneBuffer) {
  MutualBlockage mb(/*thorough_clears=*/false);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_model_move_budget = 1000;
  opt.perts_improve_effort = 1e9;  // never the budget
  opt.perts_drop_buffers = false;
  const PertsResult r = mb.solve(opt);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.stats.buffer_lower_bound, 1);
  EXPECT_EQ(r.stats.model_plan_buffers, 1);
  EXPECT_EQ(r.stats.buffers, 1);
  EXPECT_EQ(r.perturbation_attempts, 0);
  EXPECT_TRUE(mb.replaysClean(r.solution));
}

// The same mutual blockage, but the thorough moves get through it (a way the roadmap lacks): the
// failed monotone search raises the roadmap's bound to 1, and the grasp model, asked from the
// relaxation's own count, finds the plan without buffers.
TEST(Perts, TheGraspModelAsksForThePlanWithoutBuffers) {
  MutualBlockage mb(/*thorough_clears=*/true);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_model_move_budget = 1000;
  const PertsResult r = mb.solve(opt);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.stats.relaxation_buffer_bound, 0);
  EXPECT_EQ(r.stats.buffer_lower_bound, 1);
  EXPECT_EQ(r.stats.model_plan_buffers, 0);
  EXPECT_EQ(r.stats.model_buffer_bound, 0);
  EXPECT_EQ(r.stats.buffers, 0);
  EXPECT_EQ(r.solution.motions.size(), 2u);
  mb.oracle.setThorough(true);  // the replay checks the moves as they were planned
  EXPECT_TRUE(mb.replaysClean(r.solution));
}

// With the synthetic oracle the grasps are the whole truth, so the grasp model's fewest buffers
// are the optimum of PERTS's moves. The proof after the plan reaches it: never above the plan's
// buffers, above the relaxation's bound on some instances, and off (perts_prove_checks 0) it is
// the relaxation's bound.
TEST(Perts, ProvesThePlanOptimalUpToTheGraspModelsOptimum) {
  Scene scene = test::syntheticScene();
  int raised = 0, optimal = 0;
  const int tried = forModelCases(scene, 20, [&](unsigned seed, ModelCase& mc, GraspModelSearch& model) {
    std::vector<GraspModelSearch::Action> plan;
    int optimum = std::max(0, mc.bound.remaining(mc.start));
    if (fewestBuffers(model, mc.inst.size(), optimum, plan) != GraspModelSearch::Outcome::Found || optimum == 0)
      return false;
    PlannerSettings opt = firstPlanSettings();
    opt.perts_prove_checks = 10000000;
    CirsSolver cirs(mc.oracle);
    const PertsResult r = Perts(scene, mc.inst, mc.oracle, cirs, opt, seed)
                              .solve(mc.start, mc.goal, mc.oracle.home(), Deadline::in(10.0));
    EXPECT_TRUE(r.solved()) << "seed " << seed;
    if (!r.solved()) return false;
    EXPECT_EQ(r.stats.proven_buffer_bound, std::min(optimum, r.stats.buffers)) << "seed " << seed;
    EXPECT_GE(r.stats.proven_buffer_bound, r.stats.relaxation_buffer_bound) << "seed " << seed;
    raised += r.stats.proven_buffer_bound > r.stats.relaxation_buffer_bound;
    optimal += r.stats.proven_buffer_bound == r.stats.buffers;
    opt.perts_prove_checks = 0;
    CirsSolver again(mc.oracle);
    const PertsResult off = Perts(scene, mc.inst, mc.oracle, again, opt, seed)
                                .solve(mc.start, mc.goal, mc.oracle.home(), Deadline::in(10.0));
    EXPECT_EQ(off.stats.proven_buffer_bound, std::max(0, off.stats.relaxation_buffer_bound)) << "seed " << seed;
    return true;
  });
  std::printf("[ synthetic ] proof raised the relaxation's bound on %d of %d instances, %d plans proven optimal\n",
              raised, tried, optimal);
  EXPECT_GE(tried, 15);
  EXPECT_GT(raised, 0);
  EXPECT_GT(optimal, 0);
}

// A blockage no grasp shows stays out of the proof: the model has a plan without buffers, so the
// plan's one buffer is not proven needed.
TEST(Perts, AProofNeverClaimsWhatTheGraspsDoNotShow) {
  MutualBlockage mb(/*thorough_clears=*/false);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_prove_checks = 1000000;
  const PertsResult r = mb.solve(opt);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.stats.buffers, 1);
  EXPECT_EQ(r.stats.proven_buffer_bound, 0);
}

}  // namespace
}  // namespace shelf
