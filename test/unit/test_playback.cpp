// Playback of a timed plan: the configuration between samples, which object is held when, where
// the others stand, the plans it refuses, and a real plan whose carried objects never jump.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "shelf_rearrangement/motion/playback.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/planning.h"
#include "small_roadmap.h"
#include "test_support.h"

using namespace shelf;

namespace {

JointVector homePlus(double offset) {
  JointVector q = test::robot()->home();
  q[0] += offset;
  return q;
}

TrajectorySample sample(double t, int motion, bool holding, double offset) {
  TrajectorySample s;
  s.q = homePlus(offset);
  s.qd = s.qdd = JointVector::Zero(s.q.size());
  s.t = t;
  s.motion = motion;
  s.holding = holding;
  return s;
}

// Two objects at made-up starts; object 1 moves to cell 3, then object 0 to cell 5. Each move
// holds its object over one piece: motion 0 from t = 1 to 2, motion 1 from t = 4 to 5.
struct TwoMoves {
  Instance instance;
  Solution solution;
  std::vector<TrajectorySample> samples;
  TwoMoves() {
    instance.source = "two moves";
    for (int k = 0; k < 2; ++k) {
      ObjectSpec o;
      o.id = 10 + k;
      o.start = Eigen::Vector2d(0.6 + 0.1 * k, -0.1 * k);
      instance.objects.push_back(o);
    }
    solution.motions.resize(2);
    solution.motions[0].object = 1;
    solution.motions[0].to = 3;
    solution.motions[1].object = 0;
    solution.motions[1].to = 5;
    samples = {sample(0, 0, false, 0.0), sample(1, 0, true, 0.1),  sample(2, 0, false, 0.2), sample(3, 1, false, 0.3),
               sample(4, 1, true, 0.4),  sample(5, 1, false, 0.5), sample(6, 1, false, 0.6)};
  }
};

Playback built(const TwoMoves& plan) {
  Playback playback;
  std::string why;
  EXPECT_TRUE(Playback::build(plan.solution, plan.samples, plan.instance, playback, why)) << why;
  return playback;
}

}  // namespace

TEST(Playback, ConfigurationIsLinearBetweenSamplesAndClampedOutside) {
  const TwoMoves plan;
  JointVector q;
  configurationAt(plan.samples, -1.0, q);
  EXPECT_EQ(q, plan.samples.front().q);
  configurationAt(plan.samples, 99.0, q);
  EXPECT_EQ(q, plan.samples.back().q);
  configurationAt(plan.samples, 2.0, q);
  EXPECT_EQ(q, plan.samples[2].q);
  configurationAt(plan.samples, 2.25, q);
  EXPECT_NEAR(q[0], homePlus(0.225)[0], 1e-12);
  EXPECT_EQ(q.tail(q.size() - 1), plan.samples[2].q.tail(q.size() - 1));
}

TEST(Playback, CarriesFollowTheHoldingPieces) {
  const TwoMoves plan;
  const Playback playback = built(plan);
  ASSERT_EQ(playback.carries().size(), 2u);
  EXPECT_EQ(playback.carries()[0].object, 1);
  EXPECT_EQ(playback.carries()[0].t_pick, 1.0);
  EXPECT_EQ(playback.carries()[0].t_place, 2.0);
  EXPECT_EQ(playback.carries()[0].to_cell, 3);
  EXPECT_EQ(playback.carries()[1].object, 0);
  EXPECT_EQ(playback.carries()[1].t_pick, 4.0);
  EXPECT_EQ(playback.carries()[1].t_place, 5.0);
  EXPECT_EQ(playback.duration(), 6.0);
}

TEST(Playback, StateShowsTheHeldObjectInTheGripperAndTheOthersWhereTheyStand) {
  const Config& c = test::config();
  const Scene& scene = c.scene;
  Kinematics kin(test::robot(), c.ik);
  const TwoMoves plan;
  const Playback playback = built(plan);
  const Eigen::Vector2d start0 = plan.instance.objects[0].start, start1 = plan.instance.objects[1].start;
  PlaybackState state;

  playback.stateAt(0.5, scene, c.grasp, kin, state);  // before the first pick
  EXPECT_EQ(state.objects.held, -1);
  ASSERT_EQ(state.objects.positions.size(), 2u);
  EXPECT_EQ(state.objects.positions[0], start0);
  EXPECT_EQ(state.objects.positions[1], start1);

  playback.stateAt(1.5, scene, c.grasp, kin, state);  // object 1 in the gripper
  EXPECT_EQ(state.objects.held, 1);
  JointVector q;
  configurationAt(plan.samples, 1.5, q);
  EXPECT_EQ(state.q, q);
  EXPECT_TRUE(state.objects.held_pose.isApprox(heldObjectPose(scene, c.grasp, kin.toolPose(q)), 1e-12));
  EXPECT_EQ(state.objects.positions[0], start0);

  playback.stateAt(3.0, scene, c.grasp, kin, state);  // object 1 put down on cell 3
  EXPECT_EQ(state.objects.held, -1);
  EXPECT_EQ(state.objects.positions[1], scene.grid.center(3));
  EXPECT_EQ(state.objects.positions[0], start0);

  playback.stateAt(4.0, scene, c.grasp, kin, state);  // object 0 leaves the surface
  EXPECT_EQ(state.objects.held, 0);
  EXPECT_EQ(state.objects.positions[1], scene.grid.center(3));

  playback.stateAt(100.0, scene, c.grasp, kin, state);  // after the end: all put down, the last configuration
  EXPECT_EQ(state.objects.held, -1);
  EXPECT_EQ(state.objects.positions[0], scene.grid.center(5));
  EXPECT_EQ(state.objects.positions[1], scene.grid.center(3));
  EXPECT_EQ(state.q, plan.samples.back().q);

  playback.stateAt(-1.0, scene, c.grasp, kin, state);  // a state filled before is overwritten whole
  EXPECT_EQ(state.objects.positions[0], start0);
  EXPECT_EQ(state.objects.positions[1], start1);
  EXPECT_EQ(state.q, plan.samples.front().q);
}

TEST(Playback, RefusesPlansItCannotShow) {
  const TwoMoves good;
  Playback playback;
  std::string why;

  TwoMoves one_sample;
  one_sample.samples.resize(1);
  EXPECT_FALSE(Playback::build(one_sample.solution, one_sample.samples, one_sample.instance, playback, why));
  EXPECT_FALSE(why.empty());

  TwoMoves standing_still;
  standing_still.samples[3].t = standing_still.samples[2].t;
  why.clear();
  EXPECT_FALSE(
      Playback::build(standing_still.solution, standing_still.samples, standing_still.instance, playback, why));
  EXPECT_FALSE(why.empty());

  TwoMoves never_held;
  never_held.samples[4].holding = false;
  EXPECT_FALSE(Playback::build(never_held.solution, never_held.samples, never_held.instance, playback, why));

  TwoMoves unknown_object;
  unknown_object.solution.motions[1].object = 2;
  EXPECT_FALSE(
      Playback::build(unknown_object.solution, unknown_object.samples, unknown_object.instance, playback, why));

  EXPECT_TRUE(Playback::build(good.solution, good.samples, good.instance, playback, why)) << why;
}

// Held the way the grasps take it (the tool's up axis vertical, the tool point at the grasp
// height), the object's centre is where it stands.
TEST(Playback, HeldObjectAtTheGraspHeightStandsOnTheSurface) {
  const Config& c = test::config();
  const Scene& scene = c.scene;
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = Eigen::Quaterniond::FromTwoVectors(c.grasp.tool_up_axis, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  tool.translation() = Eigen::Vector3d(0.7, 0.05, graspZ(scene, c.grasp));
  const Eigen::Isometry3d held = heldObjectPose(scene, c.grasp, tool);
  EXPECT_TRUE(held.translation().isApprox(Eigen::Vector3d(0.7, 0.05, scene.objectCenterZ()), 1e-12));
  EXPECT_TRUE((held.rotation() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

// A real plan on the small roadmap: every carried object leaves from where it stood and arrives
// over its target cell (within the 1 cm the node warns beyond), and at the end every object
// stands at its goal.
TEST(Playback, RealPlanCarriesObjectsWithoutJumps) {
  const Config& c = test::smallConfig();
  const Scene& s = c.scene;
  RearrangementPlanner planner(c, test::robot(), test::smallRoadmap());
  PlanResult plan;
  Instance inst;
  for (unsigned seed : {2u, 3u, 1u}) {
    inst = generateInstance(s, 4, seed);
    PlanRequest req;
    req.local_only = true;
    req.time_limit = 30;
    plan = planner.plan(inst, req);
    if (plan.solved()) break;
  }
  ASSERT_TRUE(plan.solved()) << plan.message;
  Playback playback;
  std::string why;
  ASSERT_TRUE(Playback::build(plan.solution, planner.timeParameterize(plan.solution), inst, playback, why)) << why;
  ASSERT_EQ(playback.carries().size(), plan.solution.motions.size());

  Kinematics kin(test::robot(), c.ik);
  for (const Playback::CarryOffset& o : playback.carryOffsets(s, c.grasp, kin)) {
    EXPECT_LT(o.at_pick, 0.01) << "object " << o.object << " jumps at its pick";
    EXPECT_LT(o.at_place, 0.01) << "object " << o.object << " jumps at its place";
  }
  PlaybackState state;
  playback.stateAt(playback.duration(), s, c.grasp, kin, state);
  EXPECT_EQ(state.objects.held, -1);
  for (int k = 0; k < inst.size(); ++k)
    EXPECT_TRUE(state.objects.positions[k].isApprox(inst.objects[k].goal, 1e-9)) << "object " << k;
}
