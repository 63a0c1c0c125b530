// Tests of the monotone solvers (mRS, DFS_DP, CIRS) on a synthetic motion oracle: agreement on
// random instances, partial trees of unsolvable ones, deadlines and the solver factory.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "shelf_rearrangement/task/monotone_solver.h"
#include "synthetic_cases.h"

namespace shelf {
namespace {

using test::OneBuffer;
using test::replays;
using test::runSolver;
using test::SolverRun;
using test::SyntheticOracle;

TEST(MonotoneSolver, RandomInstancesAllSolversAgree) {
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
  std::printf(
      "[ synthetic ] %d instances, %d monotone-solvable; move() calls: mRS %ld, DFS_DP %ld, CIRS %ld "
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

TEST(MonotoneSolver, UnsolvableMonotoneLeavesPartialTree) {
  OneBuffer hb;
  const Arrangement start = Arrangement::start(hb.inst), goal = Arrangement::goal(hb.inst);
  MrsSolver mrs(hb.oracle);
  DfsDpSolver dfs(hb.oracle);
  CirsSolver cirs(hb.oracle);
  for (MonotoneSolver* s :
       {static_cast<MonotoneSolver*>(&mrs), static_cast<MonotoneSolver*>(&dfs), static_cast<MonotoneSolver*>(&cirs)}) {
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

TEST(MonotoneSolver, SolversHonourTheDeadline) {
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

TEST(MonotoneSolver, SolverFactory) {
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

}  // namespace
}  // namespace shelf
