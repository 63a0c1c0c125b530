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

TEST(BufferBound, GivesUpOnTooManyObjectsOrAPassedDeadline) {
  const Scene scene = test::syntheticScene(4, 6);
  for (const int n : {BufferBound::kMaxObjects + 1, BufferBound::kMaxObjects}) {
    const Instance inst = test::syntheticInstance(scene, n);
    SyntheticOracle oracle(test::goalCells(inst), scene.grid.size(), 1);
    BufferBound bound;
    // 3^13 states take far longer than the 4096 steps between looks at the clock.
    bound.build(oracle, Arrangement::start(inst), Arrangement::goal(inst), Deadline::in(0.0));
    EXPECT_FALSE(bound.available()) << n << " objects";
    EXPECT_EQ(bound.remaining(Arrangement::start(inst)), 0);
    EXPECT_EQ(bound.optimalBufferMoves(Arrangement::start(inst)), 0u);
  }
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
