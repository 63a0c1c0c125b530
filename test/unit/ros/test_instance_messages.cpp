// Instances from ShelfObjects messages without a master: positions through the frame's
// transform, goals by cell or by position, the checks and messages of an instance file; and the
// object frames of standing and carried objects.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "instance_messages.h"
#include "shelf_rearrangement/util/input_error.h"
#include "test_support.h"

using namespace shelf_ros;

namespace {

// A quarter turn about z and a shift: (x, y) in the message's frame is (tx - y, ty + x) in the planning frame.
geometry_msgs::Transform quarterTurn(double tx, double ty) {
  geometry_msgs::Transform t;
  t.translation.x = tx;
  t.translation.y = ty;
  t.translation.z = 0.7;
  t.rotation.z = std::sin(M_PI / 4);
  t.rotation.w = std::cos(M_PI / 4);
  return t;
}

geometry_msgs::Transform identity() {
  geometry_msgs::Transform t;
  t.rotation.w = 1.0;
  return t;
}

shelf_rearrangement::ShelfObject object(int id, double x, double y) {
  shelf_rearrangement::ShelfObject o;
  o.id = id;
  o.position.x = x;
  o.position.y = y;
  return o;
}

std::string errorOf(const shelf_rearrangement::ShelfObjects& msg) {
  try {
    toInstance(msg, identity(), shelf::test::scene(), "msg");
  } catch (const shelf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InstanceMessages, PositionsGoThroughTheTransformAndGoalsComeFromCellsOrPositions) {
  const shelf::Scene& s = shelf::test::scene();
  const shelf::Instance drawn = shelf::generateInstance(s, 2, 1);
  const double tx = 0.3, ty = -0.2;
  shelf_rearrangement::ShelfObjects msg;
  for (const shelf::ObjectSpec& o : drawn.objects) {
    // Where the planning frame's (x, y) is in the turned frame: (y - ty, tx - x).
    shelf_rearrangement::ShelfObject m = object(o.id, o.start.y() - ty, tx - o.start.x());
    m.goal_position.x = o.goal.y() - ty;
    m.goal_position.y = tx - o.goal.x();
    msg.objects.push_back(m);
  }
  msg.objects[0].has_goal_cell = true;
  msg.objects[0].goal_cell = drawn.objects[0].goal_cell;
  msg.objects[0].goal_position = geometry_msgs::Point();  // not read for a goal by cell
  const shelf::Instance inst = toInstance(msg, quarterTurn(tx, ty), s, "camera");
  EXPECT_EQ(inst.source, "camera");
  ASSERT_EQ(inst.size(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(inst.objects[k].id, drawn.objects[k].id);
    EXPECT_NEAR((inst.objects[k].start - drawn.objects[k].start).norm(), 0.0, 1e-9) << k;
    EXPECT_NEAR((inst.objects[k].goal - drawn.objects[k].goal).norm(), 0.0, 1e-9) << k;
    EXPECT_EQ(inst.objects[k].goal_cell, drawn.objects[k].goal_cell) << k;
  }
}

TEST(InstanceMessages, BadObjectsGetTheMessagesOfAnInstanceFile) {
  // The objects of test/data/bad_instances/overlapping.yaml and outside_shelf.yaml.
  shelf_rearrangement::ShelfObjects overlapping, outside, bad_cell, empty;
  overlapping.objects = {object(2, 1.0, 0.0), object(5, 1.04, 0.02)};
  outside.objects = {object(0, 1.0, 0.0), object(7, 0.80, 0.2)};
  for (auto* msg : {&overlapping, &outside}) {
    msg->objects[0].goal_position.x = 0.89;
    msg->objects[0].goal_position.y = -0.605;
    msg->objects[1].goal_position.x = 0.89;
    msg->objects[1].goal_position.y = -0.365;
  }
  EXPECT_EQ(errorOf(overlapping), "msg: objects[1] (id 5).start: overlaps object id 2");
  EXPECT_EQ(errorOf(outside), "msg: objects[1] (id 7).start: outside the shelf");
  bad_cell = overlapping;
  bad_cell.objects[1].has_goal_cell = true;
  bad_cell.objects[1].goal_cell = shelf::test::scene().grid.size();
  EXPECT_EQ(errorOf(bad_cell).rfind("msg: objects[1].goal_cell: no such cell", 0), 0u) << errorOf(bad_cell);
  EXPECT_EQ(errorOf(empty), "msg: objects: no objects");
}

TEST(InstanceMessages, ObjectFramesStandOrFollowTheGripper) {
  const shelf::Scene& s = shelf::test::scene();
  const shelf::Instance inst = shelf::generateInstance(s, 3, 1);
  shelf::ObjectPlacement placement;
  for (const shelf::ObjectSpec& o : inst.objects) placement.positions.push_back(o.start);
  placement.held = 1;
  placement.held_pose.translation() = Eigen::Vector3d(0.5, 0.1, 1.2);
  std::vector<geometry_msgs::TransformStamped> frames;
  fillObjectFrames(s, inst, placement, "base", ros::Time(3.0), frames);
  ASSERT_EQ(frames.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(frames[k].child_frame_id, "object_" + std::to_string(inst.objects[k].id));
    EXPECT_EQ(frames[k].header.frame_id, "base");
    EXPECT_EQ(frames[k].header.stamp, ros::Time(3.0));
  }
  EXPECT_DOUBLE_EQ(frames[0].transform.translation.x, inst.objects[0].start.x());
  EXPECT_DOUBLE_EQ(frames[0].transform.translation.y, inst.objects[0].start.y());
  EXPECT_DOUBLE_EQ(frames[0].transform.translation.z, s.objectCenterZ());
  EXPECT_DOUBLE_EQ(frames[1].transform.translation.x, 0.5);
  EXPECT_DOUBLE_EQ(frames[1].transform.translation.z, 1.2);
  EXPECT_DOUBLE_EQ(frames[2].transform.rotation.w, 1.0);
}

// A measured shelf moves the scene by its translation; one turned beyond the limit is refused.
TEST(InstanceMessages, AShelfPoseGivesItsOffsetOrIsRefusedWhenTurned) {
  geometry_msgs::Transform t;
  t.translation.x = 0.03;
  t.translation.y = -0.02;
  t.translation.z = 0.01;
  const auto turn = [&](double degrees, const Eigen::Vector3d& axis) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()));
    t.rotation.x = q.x();
    t.rotation.y = q.y();
    t.rotation.z = q.z();
    t.rotation.w = q.w();
  };
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::string why;
  turn(0.0, Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(shelfOffset(t, offset, why)) << why;
  EXPECT_TRUE(offset.isApprox(Eigen::Vector3d(0.03, -0.02, 0.01)));
  turn(0.4, Eigen::Vector3d(1, 1, 0));
  EXPECT_TRUE(shelfOffset(t, offset, why)) << why;
  turn(2.0, Eigen::Vector3d::UnitZ());
  EXPECT_FALSE(shelfOffset(t, offset, why));
  EXPECT_NE(why.find("turned by 2 degrees"), std::string::npos) << why;
}
