// Tests of the lower bound on buffers (BufferBound) against the exact optimum of small synthetic
// instances, found by breadth-first search over every arrangement.
#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <vector>

#include "shelf_rearrangement/task/buffer_bound.h"
#include "synthetic_cases.h"

namespace shelf {
namespace {

using test::OneBuffer;
using test::SyntheticOracle;

constexpr int kNoPlan = -1;

// Fewest buffer visits of any plan (moves - objects), or kNoPlan: BFS over arrangements, each
// object at its start or on any cell, moves checked by the oracle's ground truth.
int fewestBuffers(SyntheticOracle& oracle, const Arrangement& start, const Arrangement& goal, int cells) {
  const int n = start.count;
  auto code = [&](const Arrangement& a) {
    long c = 0;
    for (int k = n - 1; k >= 0; --k) c = c * (cells + 1) + (a.where[k] + 1);
    return c;
  };
  long states = 1;
  for (int k = 0; k < n; ++k) states *= cells + 1;
  std::vector<int> moves(static_cast<std::size_t>(states), -1);
  std::deque<Arrangement> queue{start};
  moves[static_cast<std::size_t>(code(start))] = 0;
  while (!queue.empty()) {
    const Arrangement a = queue.front();
    queue.pop_front();
    const int d = moves[static_cast<std::size_t>(code(a))];
    if (a == goal) return d - n;
    for (int k = 0; k < n; ++k)
      for (int16_t c = 0; c < cells; ++c) {
        if (c == a.where[k] || !oracle.feasible(a, k, c)) continue;
        Arrangement b = a;
        b.where[k] = c;
        int& m = moves[static_cast<std::size_t>(code(b))];
        if (m >= 0) continue;
        m = d + 1;
        queue.push_back(b);
      }
  }
  return kNoPlan;
}

TEST(BufferBound, NeverAboveTheFewestBuffersAPlanNeeds) {
  const Scene scene = test::syntheticScene(2, 4);  // 8 cells: the exhaustive search stays small
  test::SyntheticParams params;
  params.p_goal_cell = 0.3;
  params.p_start_blocker = 0.2;
  int instances = 0, needing = 0, positive = 0, tight = 0, unsolvable = 0, proved_unsolvable = 0, checked_moves = 0;
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const int n = 4 + static_cast<int>(seed % 2);
    const Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), seed, true, params);
    BufferBound bound;
    bound.build(oracle, start, goal, Deadline::never());
    ASSERT_TRUE(bound.available());
    const int truth = fewestBuffers(oracle, start, goal, scene.grid.size());
    const int lower = bound.remaining(start);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++instances;
    if (truth == kNoPlan) {
      ++unsolvable;
      proved_unsolvable += lower == BufferBound::kUnreachable;
      continue;
    }
    EXPECT_NE(lower, BufferBound::kUnreachable) << "a plan with " << truth << " buffers exists";
    EXPECT_LE(lower, truth);
    EXPECT_EQ(bound.remaining(goal), 0);
    needing += truth > 0;
    positive += lower > 0;
    tight += lower == truth;
    // A buffer visit the bound calls optimal lowers the bound by exactly one.
    const uint32_t optimal = bound.optimalBufferMoves(start);
    if (lower == 0) {
      EXPECT_EQ(optimal, 0u);
    }
    for (int k = 0; k < n; ++k)
      if (optimal >> k & 1u) {
        Arrangement parked = start;
        parked.where[k] = static_cast<int16_t>(scene.grid.size() - 1);  // not a goal cell
        EXPECT_EQ(bound.remaining(parked), lower - 1) << "object " << k;
        ++checked_moves;
      }
  }
  std::printf(
      "[ synthetic ] buffer lower bound on %d instances: %d need buffers, the bound is positive on %d and "
      "exact on %d of %d solvable; %d of %d unsolvable proved so\n",
      instances, needing, positive, tight, instances - unsolvable, proved_unsolvable, unsolvable);
  // The instances exercise the bound: some need buffers and it sees some of them.
  EXPECT_GE(needing, 20);
  EXPECT_GE(positive, 10);
  EXPECT_GE(checked_moves, 10);
}

TEST(BufferBound, GivesUpOnAPassedDeadline) {
  const Scene scene = test::syntheticScene(4, 6);
  for (const int n : {13, kMaxObjects}) {
    const Instance inst = test::syntheticInstance(scene, n);
    SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1);
    BufferBound bound;
    bound.build(oracle, Arrangement::start(inst), Arrangement::goal(inst), Deadline::in(0.0));
    EXPECT_FALSE(bound.available()) << n << " objects";
    EXPECT_EQ(bound.remaining(Arrangement::start(inst)), 0);
    EXPECT_EQ(bound.optimalBufferMoves(Arrangement::start(inst)), 0u);
  }
}

// Two swaps that never touch: object 0 needs 1 parked, and 2 needs 3 parked (as in
// OfTheOneBufferInstance). Solved apart, the groups' optima add up; with groups of one object the
// blockers between them are ignored and the bound falls to 0, no longer exact.
TEST(BufferBound, IndependentGroupsAddUp) {
  const Scene scene = test::syntheticScene();
  const Instance inst = test::syntheticInstance(scene, 4);
  SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1, /*random=*/false);
  for (int k : {0, 2}) {
    oracle.setGrasps(k, Arrangement::kAtStart, {test::SyntheticGrasp{CellMask{}, 1u << (k + 1)}});
    oracle.setGrasps(k, static_cast<int16_t>(k), {test::SyntheticGrasp{test::cells({k + 1}), 0}});
  }
  const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
  BufferBound whole, single(1);
  whole.build(oracle, start, goal, Deadline::never());
  single.build(oracle, start, goal, Deadline::never());
  ASSERT_TRUE(whole.available() && single.available());
  EXPECT_TRUE(whole.exact());
  EXPECT_EQ(whole.largestGroup(), 2);
  EXPECT_EQ(whole.remaining(start), 2);
  EXPECT_EQ(whole.optimalBufferMoves(start), (1u << 1) | (1u << 3));
  Arrangement one_parked = start;
  one_parked.where[3] = 7;
  EXPECT_EQ(whole.remaining(one_parked), 1);
  EXPECT_EQ(whole.optimalBufferMoves(one_parked), 1u << 1);
  EXPECT_FALSE(single.exact());
  EXPECT_EQ(single.largestGroup(), 1);
  EXPECT_EQ(single.remaining(start), 0);
}

// Groups split below their size (here at most two objects a part) lose the blockers between the
// parts: the bound stays at most the exact one (and so at most any plan's), never calls an
// unsolvable instance solvable where the exact one does not, and says it is no longer exact.
TEST(BufferBound, SplitGroupsStayALowerBound) {
  const Scene scene = test::syntheticScene(2, 4);
  test::SyntheticParams params;
  params.p_goal_cell = 0.3;
  params.p_start_blocker = 0.2;
  int split = 0, weaker = 0;
  for (unsigned seed = 1; seed <= 200; ++seed) {
    const int n = 4 + static_cast<int>(seed % 2);
    const Instance inst = test::syntheticInstance(scene, n);
    const Arrangement start = Arrangement::start(inst), goal = Arrangement::goal(inst);
    SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), seed, true, params);
    BufferBound whole, parts(2);
    whole.build(oracle, start, goal, Deadline::never());
    parts.build(oracle, start, goal, Deadline::never());
    ASSERT_TRUE(whole.available() && parts.available());
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_TRUE(whole.exact());
    EXPECT_LE(parts.largestGroup(), 2);
    const int exact = whole.remaining(start), lower = parts.remaining(start);
    EXPECT_EQ(parts.remaining(goal), 0);
    if (parts.exact()) {
      EXPECT_EQ(lower, exact);
      continue;
    }
    ++split;
    if (exact == BufferBound::kUnreachable) continue;
    EXPECT_NE(lower, BufferBound::kUnreachable);
    EXPECT_LE(lower, exact);
    weaker += lower < exact;
  }
  std::printf("[ synthetic ] split into pairs, %d of 200 bounds lose exactness and %d are weaker\n", split, weaker);
  EXPECT_GE(split, 100);
  EXPECT_GE(weaker, 20);
}

TEST(BufferBound, OfTheOneBufferInstance) {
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

}  // namespace
}  // namespace shelf
