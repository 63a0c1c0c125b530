// The exact motion checker: its verdict on a straight motion is the collision world's verdict
// on every waypoint at the check step (with and without the held object, with and without the
// statics), it skips the start when told it is checked, and it counts every configuration posed.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "shelf_rearrangement/collision/motion_checker.h"
#include "shelf_rearrangement/util/interpolation.h"
#include "test_support.h"

using namespace shelf;

namespace {

// Random motions from home into the shelf and between random postures: many of them collide
// with the shelf or the objects somewhere along the way, many do not.
std::vector<std::pair<JointVector, JointVector>> randomMotions(const RobotModel& robot, int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<JointVector, JointVector>> out;
  for (int i = 0; i < count; ++i) {
    const JointVector a = i % 2 ? robot.home() : uniformConfiguration(robot, rng);
    const JointVector b = uniformConfiguration(robot, rng);
    out.emplace_back(a, a + (b - a) * 0.4);
  }
  return out;
}

// The verdict waypoint by waypoint, straight from the collision world.
bool replayValid(CollisionWorld& world, const JointVector& a, const JointVector& b,
                 const std::vector<Eigen::Vector2d>& objects, bool holding, MotionChecker::Statics statics) {
  const CollisionSettings& c = test::config().collision;
  const HeldObject held = test::heldObject();
  const int n = interpolationSegments(a, b, c.check_step);
  for (int i = 0; i <= n; ++i) {
    world.setConfiguration(a + (b - a) * (static_cast<double>(i) / n), holding ? &held : nullptr);
    if (statics == MotionChecker::Statics::All && !world.robotValid(c.safety_margin)) return false;
    if (holding && statics != MotionChecker::Statics::None && !world.heldValid(c.safety_margin, c.max_held_tilt))
      return false;
    if (!world.clearOfObjects(objects.data(), static_cast<int>(objects.size()), c.safety_margin)) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> someObjects(const Scene& s) {
  std::vector<Eigen::Vector2d> xy;
  for (int c = 0; c < s.grid.size(); c += 5) xy.push_back(s.grid.center(c));
  return xy;
}

}  // namespace

TEST(MotionChecker, AgreesWithTheWorldAtEveryWaypoint) {
  const Scene& s = test::scene();
  CollisionWorld world(s, test::robot(), test::config().ik), replay(s, test::robot(), test::config().ik);
  MotionChecker checker(world, test::config().collision, test::heldObject());
  const std::vector<Eigen::Vector2d> xy = someObjects(s);
  const StandingObjects objects{xy.data(), static_cast<int>(xy.size())};
  int valid = 0, invalid = 0;
  for (const auto& [a, b] : randomMotions(*test::robot(), 60, 11)) {
    for (const bool holding : {false, true})
      for (const auto statics :
           {MotionChecker::Statics::None, MotionChecker::Statics::All, MotionChecker::Statics::HeldOnly}) {
        const bool expected = replayValid(replay, a, b, xy, holding, statics);
        EXPECT_EQ(checker.segmentValid(a, b, objects, holding, statics), expected);
        (expected ? valid : invalid)++;
      }
  }
  // Both verdicts occur, or the comparison says little.
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 20);
}

TEST(MotionChecker, TheStaticsAreCheckedOnlyWhenAsked) {
  const Scene& s = test::scene();
  CollisionWorld world(s, test::robot(), test::config().ik);
  MotionChecker checker(world, test::config().collision, test::heldObject());
  std::mt19937_64 rng(3);
  // A configuration in the shelf's structure: invalid with the statics, valid without them when
  // no object stands anywhere.
  JointVector q;
  for (int tries = 0; tries < 1000; ++tries) {
    q = uniformConfiguration(*test::robot(), rng);
    world.setConfiguration(q);
    if (!world.robotValid(test::config().collision.safety_margin)) break;
  }
  ASSERT_FALSE(checker.configurationValid(q, StandingObjects(), false, MotionChecker::Statics::All));
  EXPECT_TRUE(checker.configurationValid(q, StandingObjects(), false, MotionChecker::Statics::None));
  EXPECT_TRUE(checker.segmentValid(q, q, StandingObjects(), false, MotionChecker::Statics::None));
}

TEST(MotionChecker, CountsEveryConfigurationPosed) {
  const Scene& s = test::scene();
  CollisionWorld world(s, test::robot(), test::config().ik);
  MotionChecker checker(world, test::config().collision, test::heldObject());
  const JointVector home = test::robot()->home();
  JointVector b = home;
  b[0] += 10.5 * test::config().collision.check_step;  // 11 segments: 12 waypoints
  const int n = checker.segments(home, b);
  ASSERT_EQ(n, 11);
  // Home and a small turn of the base stay clear of the shelf: every waypoint is visited.
  ASSERT_TRUE(checker.segmentValid(home, b, StandingObjects(), false, MotionChecker::Statics::All));
  EXPECT_EQ(checker.checks(), n + 1);
  // A start already checked is not checked again.
  ASSERT_TRUE(checker.segmentValid(home, b, StandingObjects(), false, MotionChecker::Statics::All, true));
  EXPECT_EQ(checker.checks(), 2 * n + 1);
  // A pose for a caller's own queries is counted too, and is waypoint i of n.
  checker.poseAt(home, b, 3, n, false);
  EXPECT_EQ(checker.checks(), 2 * n + 2);
  CollisionWorld direct(s, test::robot(), test::config().ik);
  direct.setConfiguration(home + (b - home) * (3.0 / n));
  EXPECT_TRUE(world.toolPose().isApprox(direct.toolPose(), 1e-12));
}
