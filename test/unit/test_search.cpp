// Tests of the rearrangement search (mRS, DFS_DP, CIRS, PERTS) on a synthetic motion oracle.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "shelf_rearrangement/task/grasp_model_search.h"
#include "shelf_rearrangement/task/invalidity_detector.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/perts.h"
#include "shelf_rearrangement/task/search_tree.h"
#include "synthetic_oracle.h"

namespace shelf {
namespace {

using test::SyntheticGrasp;
using test::SyntheticOracle;

// PERTS as these tests run it unless they say otherwise: the first plan is returned, and no
// grasp-model candidates are planned first (the shipped config asks for both).
PlannerSettings firstPlanSettings() {
  PlannerSettings s;
  s.perts_improve_effort = 0.0;
  s.perts_model_move_budget = 0;
  return s;
}

CellMask cells(std::initializer_list<int> cs) {
  CellMask m;
  for (int c : cs) m.set(static_cast<std::size_t>(c));
  return m;
}

// Replays a solution against the oracle's ground truth: every move feasible where it happens,
// each motion starting where the last ended, the final arrangement the goal.
::testing::AssertionResult replays(SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
                                   const JointVector& q0, const Solution& s) {
  Arrangement a = start;
  JointVector q = q0;
  for (std::size_t k = 0; k < s.motions.size(); ++k) {
    const Motion& m = s.motions[k];
    if (m.from != a.where[m.object]) return ::testing::AssertionFailure() << "move " << k << " from wrong place";
    if (!oracle.feasible(a, m.object, m.to)) return ::testing::AssertionFailure() << "move " << k << " infeasible";
    if (!m.start().isApprox(q) && !(m.start() - q).isZero())
      return ::testing::AssertionFailure() << "move " << k << " does not start where the last ended";
    a.where[m.object] = m.to;
    q = m.end();
  }
  if (a != goal) return ::testing::AssertionFailure() << "final arrangement is not the goal";
  return ::testing::AssertionSuccess();
}

struct SolverRun {
  SolveResult r;
  long oracle_moves = 0;
  int tree_size = 0;
  Solution solution;
};

SolverRun runSolver(MonotoneSolver& solver, SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal,
              const Deadline& deadline = Deadline::never()) {
  oracle.resetStats();
  SearchTree tree;
  const int root = tree.addRoot(start, oracle.home());
  SolverRun run;
  run.r = solver.solve(tree, root, goal, deadline);
  run.oracle_moves = oracle.stats().moves_planned;
  run.tree_size = tree.size();
  if (run.r.solved) run.solution = tree.traceBack(run.r.goal_node);
  return run;
}

// The hand-made non-monotone instance: object 0 cannot be picked while 1 is at its start and
// cannot be placed while 1 is at its goal; 1 must visit a buffer. Object 2 is free.
struct OneBuffer {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 3);
  SyntheticOracle oracle{test::goalCells(inst), scene.grid.size(), 1, /*random=*/false};
  OneBuffer() {
    oracle.setGrasps(0, Arrangement::kAtStart, {SyntheticGrasp{CellMask{}, 1u << 1}});
    oracle.setGrasps(0, 0, {SyntheticGrasp{cells({1}), 0}});
  }
};

TEST(InvalidityTest, PaperExampleHittingSets) {
  // C_4^1 = {o2}, C_4^2 = {o1}, C_4^3 = {o3, o5}  ->  {o1, o2, o3}, {o1, o2, o5}
  std::vector<uint32_t> out;
  ASSERT_TRUE(InvalidityDetector::minimalHittingSets({1u << 2, 1u << 1, (1u << 3) | (1u << 5)}, 100, out));
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0], (1u << 1) | (1u << 2) | (1u << 3));
  EXPECT_EQ(out[1], (1u << 1) | (1u << 2) | (1u << 5));
  // Non-minimal products are dropped: {1,2} x {1} -> {1}
  ASSERT_TRUE(InvalidityDetector::minimalHittingSets({(1u << 1) | (1u << 2), 1u << 1}, 100, out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], 1u << 1);
  // An empty colliding set means no constraint; a blow-up falls back to none.
  EXPECT_FALSE(InvalidityDetector::minimalHittingSets({1u << 1, 0u}, 100, out));
  std::vector<uint32_t> big;
  for (int k = 0; k < 8; ++k) big.push_back(3u << (2 * k));  // 2^8 = 256 minimal sets
  EXPECT_FALSE(InvalidityDetector::minimalHittingSets(big, 100, out));
  EXPECT_TRUE(InvalidityDetector::minimalHittingSets(big, 256, out));
  EXPECT_EQ(out.size(), 256u);
}

TEST(InvalidityTest, PickAndPlaceSides) {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 4);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, false);
  // Object 0 at its start: grasps blocked by goals of {1} and {2, 3}  ->  {1,2}, {1,3}.
  oracle.setGrasps(0, Arrangement::kAtStart, {{cells({1}), 0}, {cells({2, 3, 10}), 0}});
  // Object 0 at its goal: one grasp touches nothing that is a goal  ->  no place-side constraint.
  oracle.setGrasps(0, 0, {{cells({3}), 0}, {cells({10}), 0}});
  // Object 3 at its goal: blocked by goal of 2 only  ->  {2}.
  oracle.setGrasps(3, 3, {{cells({2}), 0}});
  InvalidityDetector d;
  d.build(oracle, Arrangement::start(inst), Arrangement::goal(inst));
  ASSERT_EQ(d.constraintSets(0).size(), 2u);
  EXPECT_EQ(d.constraintSets(0)[0], 0b0110u);
  EXPECT_EQ(d.constraintSets(0)[1], 0b1010u);
  ASSERT_EQ(d.constraintSets(3).size(), 1u);
  EXPECT_EQ(d.constraintSets(3)[0], 0b0100u);
  EXPECT_TRUE(d.constraintSets(1).empty());
  // Moving 2 while 1 is at goal and 0 unmoved dooms 0; with 0 already placed it does not.
  EXPECT_TRUE(d.invalidMove(2, 0b0010u));
  EXPECT_FALSE(d.invalidMove(2, 0b1011u));
  EXPECT_TRUE(d.invalidMove(2, 0b1010u));
  // Moving 2 while 3 is unmoved dooms 3 (place side).
  EXPECT_TRUE(d.invalidMove(2, 0b0000u));
  EXPECT_FALSE(d.invalidMove(2, 0b1001u));
  EXPECT_FALSE(d.invalidMove(1, 0b0000u));
  EXPECT_TRUE(d.doomed(0b0110u));
  EXPECT_FALSE(d.doomed(0b0001u));
}

TEST(SearchTest, RandomInstancesAllSolversAgree) {
  Scene scene = test::syntheticScene();
  int instances = 0, solvable = 0;
  long cirs_moves = 0, dfs_moves = 0, mrs_moves = 0, pruned = 0;
  long cirs_solvable = 0, dfs_solvable = 0;
  for (unsigned seed = 1; seed <= 240; ++seed) {
    const int n = 4 + static_cast<int>(seed % 5);  // 4..8
    Instance inst = test::syntheticInstance(scene, n);
    SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), seed);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    MrsSolver mrs(oracle);
    DfsDpSolver dfs(oracle);
    CirsSolver cirs(oracle);
    const SolverRun a = runSolver(mrs, oracle, start, goal);
    const SolverRun b = runSolver(dfs, oracle, start, goal);
    const SolverRun c = runSolver(cirs, oracle, start, goal);
    ++instances;
    SCOPED_TRACE("seed " + std::to_string(seed) + " n " + std::to_string(n));
    EXPECT_EQ(b.r.solved, a.r.solved);  // both complete
    EXPECT_EQ(c.r.solved, a.r.solved);  // CIRS never prunes a solvable instance
    if (a.r.solved) {
      ++solvable;
      EXPECT_EQ(static_cast<int>(a.solution.motions.size()), n);
      EXPECT_EQ(static_cast<int>(b.solution.motions.size()), n);
      EXPECT_EQ(static_cast<int>(c.solution.motions.size()), n);
      EXPECT_TRUE(replays(oracle, start, goal, oracle.home(), a.solution));
      EXPECT_TRUE(replays(oracle, start, goal, oracle.home(), b.solution));
      EXPECT_TRUE(replays(oracle, start, goal, oracle.home(), c.solution));
    } else {
      EXPECT_FALSE(b.r.timed_out);
      EXPECT_GE(b.tree_size, 1);
    }
    // Pruning removes only doomed subtrees and the order is the same: never more move calls.
    EXPECT_LE(c.oracle_moves, b.oracle_moves);
    EXPECT_EQ(c.r.moves_tried, c.oracle_moves);
    cirs_moves += c.oracle_moves;
    dfs_moves += b.oracle_moves;
    mrs_moves += a.oracle_moves;
    pruned += c.r.pruned_moves;
    if (a.r.solved) {
      cirs_solvable += c.oracle_moves;
      dfs_solvable += b.oracle_moves;
    }
  }
  const double ratio = static_cast<double>(cirs_moves) / static_cast<double>(dfs_moves);
  std::printf("[ synthetic ] %d instances, %d monotone-solvable; move() calls: mRS %ld, DFS_DP %ld, CIRS %ld "
              "(CIRS/DFS_DP = %.3f), CIRS pruned %ld moves\n",
              instances, solvable, mrs_moves, dfs_moves, cirs_moves, ratio, pruned);
  std::printf("[ synthetic ] on the monotone-solvable ones only: DFS_DP %ld, CIRS %ld (ratio %.3f)\n", dfs_solvable,
              cirs_solvable, static_cast<double>(cirs_solvable) / static_cast<double>(dfs_solvable));
  EXPECT_GE(instances, 200);
  EXPECT_GT(solvable, 20);
  EXPECT_LT(solvable, instances - 20);
  EXPECT_GT(pruned, 0);
  EXPECT_LE(ratio, 1.0);
}

TEST(SearchTest, UnsolvableMonotoneLeavesPartialTree) {
  OneBuffer hb;
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  MrsSolver mrs(hb.oracle);
  DfsDpSolver dfs(hb.oracle);
  CirsSolver cirs(hb.oracle);
  for (MonotoneSolver* s : {static_cast<MonotoneSolver*>(&mrs), static_cast<MonotoneSolver*>(&dfs),
                            static_cast<MonotoneSolver*>(&cirs)}) {
    SCOPED_TRACE(s->name());
    const SolverRun run = runSolver(*s, hb.oracle, start, goal);
    EXPECT_FALSE(run.r.solved);
    EXPECT_FALSE(run.r.timed_out);
    EXPECT_EQ(run.r.goal_node, -1);
    EXPECT_GT(run.tree_size, 1);  // reachable arrangements kept for the global planner
  }
  // CIRS sees that 0 cannot be placed once 1 is at its goal: it never plans that move.
  const SolverRun c = runSolver(cirs, hb.oracle, start, goal);
  const SolverRun d = runSolver(dfs, hb.oracle, start, goal);
  EXPECT_GT(c.r.pruned_moves, 0);
  EXPECT_LT(c.oracle_moves, d.oracle_moves);
}

TEST(SearchTest, MonotoneSolversHonourDeadline) {
  // 12 objects, object 0 can never move: mRS would backtrack over 11! orders.
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 12);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, false);
  oracle.setGrasps(0, Arrangement::kAtStart, {});
  MrsSolver mrs(oracle);
  const auto t0 = std::chrono::steady_clock::now();
  const SolverRun run = runSolver(mrs, oracle, Arrangement::start(inst), Arrangement::goal(inst), Deadline::in(0.3));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(run.r.solved);
  EXPECT_TRUE(run.r.timed_out);
  EXPECT_LT(secs, 0.3 + 1.0);
}

TEST(PertsTest, BufferBoundOfTheOneBufferInstance) {
  OneBuffer hb;
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  BufferBound bound;
  bound.build(hb.oracle, start, goal, Deadline::never());
  ASSERT_TRUE(bound.available());
  EXPECT_EQ(bound.remaining(start), 1);
  EXPECT_EQ(bound.optimalBufferMoves(start), 1u << 1);  // object 1 is the one to park
  Arrangement parked = start;
  parked.where[1] = 5;
  EXPECT_EQ(bound.remaining(parked), 0);
  Arrangement blocked = start;  // 1 at its goal while 0 stands: 1 must leave it and come back
  blocked.where[1] = goal.where[1];
  EXPECT_EQ(bound.remaining(blocked), 2);
}

TEST(PertsTest, OneBufferInstanceSolvedWithOneBuffer) {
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

TEST(PertsTest, DropBuffersRemovesVisitsThePlanDoesNotNeed) {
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

TEST(PertsTest, DropBuffersKeepsTheVisitTheInstanceNeeds) {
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

TEST(PertsTest, SearchingOnAfterTheFirstPlanNeverAddsBuffers) {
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
    {
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed, true, params);
      DfsDpSolver dfs(o);
      if (runSolver(dfs, o, start, goal).r.solved) continue;
    }
    ++tried;
    SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed, true, params);
    CirsSolver cirs(o);
    PlannerSettings opt = firstPlanSettings();
    opt.perts_drop_buffers = false;  // the search alone
    opt.perts_improve_effort = 20.0;
    Perts perts(scene, inst, o, cirs, opt, seed);
    const PertsResult r = perts.solve(start, goal, o.home(), Deadline::in(2.0));
    if (!r.solved()) continue;
    EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution)) << "seed " << seed;
    EXPECT_LE(r.stats.buffers, r.stats.first_plan_buffers) << "seed " << seed;
    EXPECT_GE(r.stats.buffers, 1);
    improved += r.stats.buffers < r.stats.first_plan_buffers;
    bound_total += r.stats.buffer_lower_bound;
    first_total += r.stats.first_plan_buffers;
    final_total += r.stats.buffers;
  }
  std::printf("[ synthetic ] PERTS(CIRS) searching on after its first plan: %d of %d instances improved, buffers %d -> %d "
              "(lower bound %d)\n",
              improved, tried, first_total, final_total, bound_total);
  EXPECT_GT(improved, 0);
}

// After the first plan, a search with an unbounded move budget ends on its own once every
// perturbation it may draw has been tried. While the best plan has max(1, bound) + 1 buffers or
// more, the root stays selectable, so only the stop after many idle draws can end the search
// before the deadline.
TEST(PertsTest, SearchAfterTheFirstPlanEndsWhenNothingIsLeftToTry) {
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
    if (!r.solved() || r.stats.buffers - 1 < std::max(1, r.stats.buffer_lower_bound)) continue;  // the root left the search
    ++checked;
    EXPECT_FALSE(deadline.expired()) << "seed " << seed << ": the search ran to the deadline";
    EXPECT_TRUE(replays(o, start, goal, o.home(), r.solution)) << "seed " << seed;
  }
  EXPECT_EQ(checked, 3);
}

TEST(PertsTest, ProvablyUnsolvableEndsAtOnce) {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 4);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, false);
  oracle.setGrasps(0, Arrangement::kAtStart, {});  // object 0 can never be picked
  CirsSolver cirs(oracle);
  Perts perts(scene, inst, oracle, cirs, firstPlanSettings(), 1);
  const PertsResult r = perts.solve(Arrangement::start(inst), Arrangement::goal(inst), oracle.home(), Deadline::in(60.0));
  EXPECT_EQ(r.status, PlanStatus::BlockedInEveryOrder);
  EXPECT_EQ(r.stats.buffer_lower_bound, BufferBound::kUnreachable);
  EXPECT_EQ(r.perturbation_attempts, 0);
}

TEST(PertsTest, UnsolvableEndsAtDeadline) {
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

TEST(PertsTest, SameSeedSamePlan) {
  Scene scene = test::syntheticScene();
  int checked = 0;
  for (unsigned seed = 1; seed <= 200 && checked < 5; ++seed) {
    const int n = 6;
    Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    {  // only non-monotone instances
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed);
      DfsDpSolver dfs(o);
      if (runSolver(dfs, o, start, goal).r.solved) continue;
    }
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

TEST(PertsTest, RandomNonMonotoneInstances) {
  Scene scene = test::syntheticScene();
  int tried = 0, solved = 0, buffers = 0;
  long cirs_moves = 0, dfs_moves = 0;
  for (unsigned seed = 1000; seed < 1400 && tried < 30; ++seed) {
    const int n = 5 + static_cast<int>(seed % 4);  // 5..8
    Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    {
      SyntheticOracle o(test::goalCells(inst), scene.grid.size(), seed);
      DfsDpSolver dfs(o);
      if (runSolver(dfs, o, start, goal).r.solved) continue;  // monotone: not of interest here
    }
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
  std::printf("[ synthetic ] PERTS(CIRS) on %d non-monotone instances: %d solved, mean buffers %.2f; "
              "move() calls PERTS(CIRS) %ld vs PERTS(DFS_DP) %ld\n",
              tried, solved, solved ? static_cast<double>(buffers) / solved : 0.0, cirs_moves, dfs_moves);
  EXPECT_GE(tried, 10);
  EXPECT_GE(solved, tried / 2);
}

TEST(SearchTest, SolverFactory) {
  SyntheticOracle o({0}, 4, 1, false);
  EXPECT_STREQ(makeMonotoneSolver("CIRS", o)->name(), "CIRS");
  EXPECT_STREQ(makeMonotoneSolver("dfsdp", o)->name(), "DFSDP");
  EXPECT_STREQ(makeMonotoneSolver("DFS_DP", o)->name(), "DFSDP");
  EXPECT_STREQ(makeMonotoneSolver("mRS", o)->name(), "mRS");
  EXPECT_EQ(makeMonotoneSolver("astar", o), nullptr);
  // The names the front ends show are the solvers' own.
  EXPECT_EQ(monotoneSolverName("cirs"), "CIRS");
  EXPECT_EQ(monotoneSolverName("dfs-dp"), "DFSDP");
  EXPECT_EQ(monotoneSolverName("MRS"), "mRS");
  EXPECT_EQ(monotoneSolverName(""), "");
  EXPECT_EQ(monotoneSolverName("astar"), "");
}

// The search after the first plan is bounded by moves planned, not by seconds: the same seed
// gives the same plan, with the same number of moves tried, however busy the machine.
TEST(PertsTest, SearchAfterTheFirstPlanIsReproducible) {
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

}  // namespace
}  // namespace shelf

namespace shelf {
namespace {

// Whether the model's actions are a plan in the synthetic oracle's ground truth.
::testing::AssertionResult feasiblePlan(SyntheticOracle& oracle, Arrangement a, const Arrangement& goal,
                                        const std::vector<GraspModelSearch::Action>& plan) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (!oracle.feasible(a, plan[i].object, plan[i].to)) return ::testing::AssertionFailure() << "action " << i << " infeasible";
    a.where[plan[i].object] = plan[i].to;
  }
  if (a != goal) return ::testing::AssertionFailure() << "the actions do not end at the goal";
  return ::testing::AssertionSuccess();
}

int bufferVisits(const std::vector<GraspModelSearch::Action>& plan, const Arrangement& goal) {
  int visits = 0;
  for (const GraspModelSearch::Action& a : plan) visits += a.to != goal.where[a.object];
  return visits;
}

// A synthetic instance for the model's tests: grasps that often touch free cells, so buffers get
// in the way and the bound is often loose.
struct ModelCase {
  Instance inst;
  Arrangement start, goal;
  SyntheticOracle oracle;
  BufferBound bound;
  static test::SyntheticParams params() {
    test::SyntheticParams p;
    p.p_other_cell = 0.25;
    return p;
  }
  ModelCase(const Scene& scene, unsigned seed)
      : inst(test::syntheticInstance(scene, 5 + static_cast<int>(seed % 4))),
        start(Arrangement::start(inst)),
        goal(Arrangement::goal(inst)),
        oracle(test::goalCells(inst), scene.grid.size(), seed, true, params()) {
    bound.build(oracle, start, goal, Deadline::never());
  }
};

// The model's plan with the fewest buffers, `buffers` or more: the outcome of the last search,
// and in `buffers` the count it was asked for.
GraspModelSearch::Outcome fewestBuffers(GraspModelSearch& model, int most, int& buffers,
                                        std::vector<GraspModelSearch::Action>& plan) {
  GraspModelSearch::Outcome outcome = GraspModelSearch::Outcome::NoPlan;
  for (; buffers <= most; ++buffers) {
    outcome = model.find(buffers, 100000000, Deadline::never(), plan);
    if (outcome != GraspModelSearch::Outcome::NoPlan) break;
  }
  return outcome;
}

TEST(GraspModelTest, OneBufferInstanceNeedsExactlyOne) {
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
TEST(GraspModelTest, ExactOnSyntheticInstancesAndNeverBeatenByPerts) {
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
    CirsSolver cirs(o);
    PlannerSettings opt = firstPlanSettings();
    opt.perts_improve_effort = 20.0;
    Perts perts(scene, inst, o, cirs, opt, seed);
    const PertsResult r = perts.solve(start, goal, o.home(), Deadline::in(2.0));
    if (!r.solved()) continue;
    EXPECT_LE(buffers, r.stats.buffers) << "seed " << seed;
    fewer += buffers < r.stats.buffers;
    model_total += buffers;
    perts_total += r.stats.buffers;
    bound_total += bound.remaining(start);
  }
  std::printf("[ synthetic ] grasp model on %d non-monotone instances: buffers %d (PERTS alone %d, lower bound %d), "
              "fewer than PERTS on %d\n",
              tried, model_total, perts_total, bound_total, fewer);
  EXPECT_GE(tried, 15);
}

// Calls fn(seed, case, model) on the synthetic model cases from seed 1000 on whose bound allows
// a plan, until fn has counted `wanted` of them (it returns whether it counted one) or the seeds
// run out. Returns the count.
template <class Fn>
int forModelCases(const Scene& scene, int wanted, Fn fn) {
  int counted = 0;
  for (unsigned seed = 1000; seed < 1400 && counted < wanted; ++seed) {
    ModelCase mc(scene, seed);
    if (mc.bound.remaining(mc.start) == BufferBound::kUnreachable) continue;
    GraspModelSearch model(scene, mc.inst, mc.oracle, mc.start, mc.goal, mc.bound);
    counted += fn(seed, mc, model);
  }
  return counted;
}

// PERTS reports the fewest buffers the grasp model leaves possible (model_buffer_bound). With
// the synthetic oracle the model is exact, so that is the optimum of PERTS's moves: never above
// the plan's buffers, and above the relaxed bound where buffers get in the way.
TEST(PertsTest, ReportsTheGraspModelsFewestBuffers) {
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

// The memo a search keeps for the next with as many buffers: the arrangements off the plan it
// found led nowhere, and the next search skips them, so it finds the same plan with fewer checks
// where the first had to back up.
TEST(GraspModelTest, ASecondSearchSkipsWhatTheFirstShowedLeadsNowhere) {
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

// A blockage no grasp shows, met by the model's first plan for the one-buffer instance: its
// first move fails while another object stands at its start. (A conflict holds for the place
// the mover is picked from: a blockage of a move from a buffer would be learnt once per buffer.)
struct HiddenBlockOnFirstPlan : OneBuffer {
  int mover = -1, blocker = -1;
  HiddenBlockOnFirstPlan() {
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    BufferBound bound;
    bound.build(oracle, start, goal, Deadline::never());
    GraspModelSearch model(scene, inst, oracle, start, goal, bound);
    std::vector<GraspModelSearch::Action> plan;
    if (model.find(1, 100000, Deadline::never(), plan) != GraspModelSearch::Outcome::Found) return;
    mover = plan.front().object;
    blocker = mover == 0 ? 1 : 0;
    oracle.addHiddenBlock(mover, plan.front().to, blocker, Arrangement::kAtStart);
  }
};

TEST(GraspModelTest, LearnsAFailureTheGraspsDoNotShow) {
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
    for (; i < plan.size() && hb.oracle.feasible(a, plan[i].object, plan[i].to); ++i) a.where[plan[i].object] = plan[i].to;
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

TEST(PertsTest, GraspModelCandidatesComeBeforePerturbations) {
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


// Both objects block each other's goal move from their starts, which no grasp shows: the grasp
// bound says 0, the complete monotone search that fails proves 1. The model's plan has one
// buffer, and as a perturbation adds one, nothing is left to search for, even with an unlimited
// budget after it.
TEST(PertsTest, AFailedMonotoneSearchProvesOneBuffer) {
  Scene scene = test::syntheticScene();
  Instance inst = test::syntheticInstance(scene, 2);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, /*random=*/false);
  const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
  oracle.addHiddenBlock(0, goal.where[0], 1, Arrangement::kAtStart);
  oracle.addHiddenBlock(1, goal.where[1], 0, Arrangement::kAtStart);
  CirsSolver cirs(oracle);
  PlannerSettings opt = firstPlanSettings();
  opt.perts_model_move_budget = 1000;
  opt.perts_improve_effort = 1e9;  // never the budget
  opt.perts_drop_buffers = false;
  Perts perts(scene, inst, oracle, cirs, opt, 1);
  const PertsResult r = perts.solve(start, goal, oracle.home(), Deadline::in(10.0));
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.stats.buffer_lower_bound, 1);
  EXPECT_EQ(r.stats.model_plan_buffers, 1);
  EXPECT_EQ(r.stats.buffers, 1);
  EXPECT_EQ(r.perturbation_attempts, 0);
  EXPECT_TRUE(replays(oracle, start, goal, oracle.home(), r.solution));
}

}  // namespace
}  // namespace shelf
