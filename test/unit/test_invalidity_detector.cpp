// Tests of the invalidity detector (CIRS's pruning): minimal hitting sets of the colliding
// sets, and the pick- and place-side constraints built from a synthetic oracle's grasps.
#include <gtest/gtest.h>

#include "shelf_rearrangement/task/invalidity_detector.h"
#include "synthetic_cases.h"

namespace shelf {
namespace {

using test::cells;
using test::SyntheticOracle;

TEST(InvalidityDetector, PaperExampleHittingSets) {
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

TEST(InvalidityDetector, PickAndPlaceSides) {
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

}  // namespace
}  // namespace shelf
