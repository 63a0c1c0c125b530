// The Bullet collision world: home, the gripper in a wall / the ceiling / an object, the held
// object, and the touched-cell bitset against the exact per-cell check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "shelf_rearrangement/collision/collision_world.h"
#include "shelf_rearrangement/grasps/grasp_set.h"
#include "test_support.h"

using namespace shelf;

namespace {

// Tool pose of the grasp rule (horizontal approach at `yaw`) with the tool point at p.
Eigen::Isometry3d toolAt(CollisionWorld& world, const Eigen::Vector3d& p, double yaw) {
  GraspGenerator gen(world, test::config().grasp, test::config().collision);
  Eigen::Isometry3d t = gen.toolTarget(Eigen::Vector2d(p.x(), p.y()), yaw, 0.0);
  t.translation() = p;
  return t;
}

bool solveAt(CollisionWorld& world, const Eigen::Vector3d& p, double yaw, JointVector& q) {
  std::mt19937_64 rng(7);
  return world.kinematics().solve(toolAt(world, p, yaw), world.kinematics().robot().home(), rng, q, 60);
}

// Every test's world: the default config and robot.
class Collision : public ::testing::Test {
 protected:
  // Sets the arm to an IK solution with the tool point at p, approaching straight in; false
  // when there is none.
  bool placeToolAt(const Eigen::Vector3d& p) {
    JointVector q;
    if (!solveAt(world, p, 0.0, q)) return false;
    world.setConfiguration(q);
    return true;
  }
  // `uniform` configurations drawn from the joint limits, then `in_shelf` IK solutions with the
  // tool somewhere in the region the roadmap samples densely.
  std::vector<JointVector> sampleConfigurations(std::size_t uniform, std::size_t in_shelf) {
    const auto robot = test::robot();
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const RoadmapSettings& rm = c.roadmap;
    std::vector<JointVector> configs;
    while (configs.size() < uniform) configs.push_back(uniformConfiguration(*robot, rng));
    int attempts = 0;
    while (configs.size() < uniform + in_shelf && attempts < 20000) {
      ++attempts;
      const Eigen::Vector3d p = rm.biased_region_min.array() + (rm.biased_region_max - rm.biased_region_min).array() *
                                                                   Eigen::Array3d(u(rng), u(rng), u(rng));
      const double yaw = c.grasp.approach_yaws[rng() % c.grasp.approach_yaws.size()];
      JointVector q;
      if (world.kinematics().solve(toolAt(world, p, yaw), uniformConfiguration(*robot, rng), rng, q, 5))
        configs.push_back(q);
    }
    EXPECT_EQ(configs.size(), uniform + in_shelf);
    return configs;
  }
  // The grasps of a cell in the middle of the shelf, by the grasp rule.
  PositionGrasps middleCellGrasps() { return gen.generate(s.grid.center(middle_cell), 3); }

  const Config& c = test::config();
  const Scene& s = c.scene;
  CollisionWorld world{s, test::robot(), c.ik};
  GraspGenerator gen{world, c.grasp, c.collision};
  const int middle_cell = s.grid.index(1, 10);
};

}  // namespace

TEST_F(Collision, HomeIsValidAgainstTheShelf) {
  world.setConfiguration(test::robot()->home());
  EXPECT_TRUE(world.robotValid(0.0));
  EXPECT_TRUE(world.robotValid(c.collision.safety_margin));
  // At home the arm is outside the shelf: it touches no cell and no goal object.
  EXPECT_TRUE(world.armCells(c.collision.safety_margin).none());
  std::vector<Eigen::Vector2d> goals;
  for (int c : s.goal_cells) goals.push_back(s.grid.center(c));
  EXPECT_TRUE(world.clearOfObjects(goals.data(), static_cast<int>(goals.size()), c.collision.safety_margin));
  EXPECT_TRUE(
      world.valid(goals.data(), static_cast<int>(goals.size()), c.collision.safety_margin, c.collision.max_held_tilt));
}

TEST_F(Collision, GripperInTheCeilingIsDetected) {
  // Tool point on the ceiling plate's mid-plane, in the middle of the shelf.
  ASSERT_TRUE(placeToolAt(Eigen::Vector3d(1.0, -0.1, 1.5375)));
  EXPECT_NEAR((world.toolPose().translation() - Eigen::Vector3d(1.0, -0.1, 1.5375)).norm(), 0.0, 1e-3);
  EXPECT_FALSE(world.robotValid(0.0));
  // Control: the same approach 0.12 lower (well inside the free interior) is valid.
  ASSERT_TRUE(placeToolAt(Eigen::Vector3d(1.0, -0.1, 1.40)));
  EXPECT_TRUE(world.robotValid(0.0));
}

TEST_F(Collision, GripperInASideWallIsDetected) {
  // Tool point on the right wall's mid-plane (y = -0.7475), approaching straight in.
  ASSERT_TRUE(placeToolAt(Eigen::Vector3d(1.0, -0.7475, 1.30)));
  EXPECT_FALSE(world.robotValid(0.0));
}

TEST_F(Collision, GripperInsideAnObjectIsDetectedAndTheHeldObjectIsClear) {
  const int cell = middle_cell;
  const PositionGrasps pg = middleCellGrasps();
  ASSERT_FALSE(pg.grasps.empty());
  const HeldObject held = test::heldObject();
  for (const Grasp& g : pg.grasps) {
    const Eigen::Vector2d approach(std::cos(g.yaw), std::sin(g.yaw));
    const Eigen::Vector2d at = s.grid.center(cell);
    world.setConfiguration(g.q_grasp);
    EXPECT_TRUE(world.robotValid(c.collision.safety_margin));
    // The open gripper surrounds an object at its grasp without touching it ...
    EXPECT_TRUE(world.clearOfObjects(&at, 1, 0.0));
    // ... but one 4 cm nearer the robot stands in the palm.
    const Eigen::Vector2d in_palm = at - 0.04 * approach;
    EXPECT_FALSE(world.clearOfObjects(&in_palm, 1, 0.0)) << "yaw " << g.yaw;
    EXPECT_FALSE(world.armCells(0.0).none());
    // The held object, whole, stands on the surface at the grasp: within the margin of the
    // support, so only a lift may start there (on_support), and it is upright.
    const double tilt = c.collision.max_held_tilt;
    world.setConfiguration(g.q_grasp, &held);
    EXPECT_LT(world.heldTilt(), c.ik.orientation_tolerance + 1e-9);
    EXPECT_FALSE(world.heldValid(c.collision.safety_margin, tilt));
    EXPECT_TRUE(world.heldValid(c.collision.safety_margin, tilt, true));
    EXPECT_TRUE(world.heldCells(0.0).test(cell));  // exactly where the object stood
    // Lifted, it is clear of the shelf and of the arm by the margin.
    world.setConfiguration(g.q_lifted, &held);
    EXPECT_TRUE(world.heldValid(c.collision.safety_margin, tilt));
    // And with an object in its place elsewhere: the held cylinder touches a neighbour that
    // overlaps it.
    const Eigen::Vector2d overlapping = at + Eigen::Vector2d(0.0, 0.05);
    EXPECT_FALSE(world.clearOfObjects(&overlapping, 1, 0.0));
  }
}

// A lift may rest the held object on the surface, not push it in: 2 mm below the grasp (more
// than the 0.5 mm the IK's tolerance allows, on top of IK's own error) the support is hit even
// on_support.
TEST_F(Collision, TheHeldObjectMayRestOnTheSupportButNotSinkIntoIt) {
  const PositionGrasps pg = middleCellGrasps();
  ASSERT_FALSE(pg.grasps.empty());
  const Grasp& g = pg.grasps.front();
  const HeldObject held = test::heldObject();
  std::mt19937_64 rng(5);
  JointVector sunk;
  ASSERT_TRUE(
      world.kinematics().solve(gen.toolTarget(s.grid.center(middle_cell), g.yaw, 0.0, -0.002), g.q_grasp, rng, sunk));
  world.setConfiguration(sunk, &held);
  ASSERT_LT(world.toolPose().translation().z(), graspZ(s, c.grasp) - 0.0015);
  EXPECT_FALSE(world.heldValid(c.collision.safety_margin, c.collision.max_held_tilt, true));
  EXPECT_FALSE(world.heldValid(0.0, c.collision.max_held_tilt, true));
}

// Rolling the wrist tilts the held object: past max_held_tilt it is not valid, whatever it
// clears; within the bound it is.
TEST_F(Collision, TheHeldObjectIsKeptUprightWithinTheBound) {
  const PositionGrasps pg = middleCellGrasps();
  ASSERT_FALSE(pg.grasps.empty());
  const HeldObject held = test::heldObject();
  const double bound = c.collision.max_held_tilt;
  for (const Grasp& g : pg.grasps) {
    const int last = static_cast<int>(g.q_pregrasp.size()) - 1;
    for (const double roll : {0.5 * bound, 2.0 * bound}) {
      JointVector q = g.q_pregrasp;
      q[last] += q[last] + roll <= test::robot()->upper()[last] ? roll : -roll;
      world.setConfiguration(q, &held);
      EXPECT_NEAR(world.heldTilt(), roll, 0.01) << "yaw " << g.yaw;
      EXPECT_EQ(world.heldValid(c.collision.safety_margin, bound), roll < bound) << "yaw " << g.yaw;
      EXPECT_TRUE(world.heldValid(c.collision.safety_margin, M_PI / 2)) << "yaw " << g.yaw;
    }
  }
}

TEST_F(Collision, TouchedCellBitsetAgreesWithExactCheck) {
  const std::vector<JointVector> configs = sampleConfigurations(500, 500);
  long disagreements = 0, touched = 0;
  for (double margin : {0.0, c.collision.safety_margin}) {
    for (const JointVector& q : configs) {
      world.setConfiguration(q);
      const CellMask m = world.armCells(margin);
      for (int c = 0; c < s.grid.size(); ++c) {
        const Eigen::Vector2d at = s.grid.center(c);
        const bool exact = !world.clearOfObjects(&at, 1, margin);
        if (m.test(c) != exact) ++disagreements;
        touched += exact;
      }
      for (int c = s.grid.size(); c < static_cast<int>(kMaxCells); ++c) EXPECT_FALSE(m.test(c));
    }
  }
  EXPECT_EQ(disagreements, 0);
  // The sample is meaningful: the in-shelf half touches many cells.
  EXPECT_GT(touched, 1000);
}

// A link's shapes are placed when a query first looks at them: whichever query comes first after
// a new configuration, it answers as it does after armCells (which places every shape).
TEST_F(Collision, EachQueryAnswersTheSameWhenItIsTheFirstAfterAConfiguration) {
  const std::vector<JointVector> configs = sampleConfigurations(150, 150);
  const HeldObject held = test::heldObject();
  const double margin = c.collision.safety_margin;
  std::vector<Eigen::Vector2d> goals;
  for (int cell : s.goal_cells) goals.push_back(s.grid.center(cell));
  const int n = static_cast<int>(goals.size());
  CollisionWorld first{s, test::robot(), c.ik};
  int blocked = 0, invalid = 0, held_invalid = 0;
  for (const JointVector& q : configs) {
    world.setConfiguration(q, &held);
    (void)world.armCells(margin);
    const bool robot_valid = world.robotValid(margin);
    const bool clear = world.clearOfObjects(goals.data(), n, margin);
    const bool held_valid = world.heldValid(margin, M_PI);
    std::vector<BoxCorners> corners, first_corners;
    BoxCorners held_corners, first_held_corners;
    world.boxCorners(corners, held_corners);
    invalid += !robot_valid;
    blocked += !clear;
    held_invalid += !held_valid;

    first.setConfiguration(q, &held);
    EXPECT_EQ(first.robotValid(margin), robot_valid);
    first.setConfiguration(q, &held);
    EXPECT_EQ(first.clearOfObjects(goals.data(), n, margin), clear);
    first.setConfiguration(q, &held);
    EXPECT_EQ(first.heldValid(margin, M_PI), held_valid);
    first.setConfiguration(q, &held);
    first.boxCorners(first_corners, first_held_corners);
    ASSERT_EQ(first_corners.size(), corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (int k = 0; k < 8; ++k) EXPECT_LT((first_corners[i][k] - corners[i][k]).norm(), 1e-12);
  }
  // Both answers of each query occur in the sample.
  EXPECT_GT(invalid, 10);
  EXPECT_LT(invalid, 290);
  EXPECT_GT(blocked, 10);
  EXPECT_LT(blocked, 290);
  EXPECT_GT(held_invalid, 10);
  EXPECT_LT(held_invalid, 290);
}
