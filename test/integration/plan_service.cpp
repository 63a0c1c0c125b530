// Integration test of planner_node's planning side against a real master: ~plan on an 8-object
// instance, the trajectory it returns and latches, ~execute playback, and bad requests.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <future>
#include <map>
#include <mutex>

#include "planner_client.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/Plan.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/task/config.h"

namespace {

using shelf_test::callPlan;
using shelf_test::drawnRequest;

struct Listener {
  std::mutex m;
  trajectory_msgs::JointTrajectory traj;
  int traj_count = 0;
  sensor_msgs::JointState joints;
  int joints_count = 0;
  bool record_objects = false;
  std::map<int, std::vector<geometry_msgs::Point>> object_track;  // object id -> distinct positions
  std::map<int, geometry_msgs::Point> object_last;                // object id -> latest position
  void onScene(const visualization_msgs::MarkerArray& a) {
    std::lock_guard<std::mutex> l(m);
    if (!record_objects) return;
    for (const auto& mk : a.markers) {
      if (mk.ns != "objects" || mk.action != visualization_msgs::Marker::ADD) continue;
      auto& track = object_track[mk.id];
      const auto& p = mk.pose.position;
      if (track.empty() ||
          std::hypot(std::hypot(track.back().x - p.x, track.back().y - p.y), track.back().z - p.z) > 1e-4)
        track.push_back(p);
      object_last[mk.id] = p;
    }
  }
  void onTraj(const trajectory_msgs::JointTrajectory& t) {
    std::lock_guard<std::mutex> l(m);
    traj = t;
    ++traj_count;
  }
  void onJoints(const sensor_msgs::JointState& j) {
    std::lock_guard<std::mutex> l(m);
    joints = j;
    ++joints_count;
  }
};

// Waits until done() holds (checked under the listener's lock) or `seconds` pass; says which.
// Deadlines are generous: they only bound how long a broken node can hang the test, and a
// shared, loaded machine may be slow to build the roadmap or to deliver messages.
template <class Done>
bool waitFor(Listener& listener, double seconds, Done done) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (true) {
    {
      std::lock_guard<std::mutex> l(listener.m);
      if (done()) return true;
    }
    if (ros::WallTime::now() > until) return false;
    ros::WallDuration(0.05).sleep();
  }
}

class PlanService : public ::testing::Test {
 protected:
  static void SetUpTestCase() {
    std::string scene_file;
    ros::NodeHandle("~").param<std::string>("scene_file", scene_file, shelf::defaultScenePath());
    config = new shelf::Config(shelf::loadConfig(scene_file));
    robot = shelf::RobotModel::load(config->robot);
  }
  void SetUp() override {
    traj_sub = nh.subscribe("/planner_node/trajectory", 1, &Listener::onTraj, &listener);
    joint_sub = nh.subscribe("/joint_states", 50, &Listener::onJoints, &listener);
    scene_sub = nh.subscribe("/planner_node/scene", 50, &Listener::onScene, &listener);
    ASSERT_TRUE(ros::service::waitForService("/planner_node/plan", ros::Duration(30)));
    ASSERT_TRUE(ros::service::waitForService("/planner_node/execute", ros::Duration(5)));
    ASSERT_TRUE(shelf_test::waitForPlannerReady(300)) << "planner_node never said it is ready to plan";
  }

  // Each helper's fatal failures end the test (ASSERT_NO_FATAL_FAILURE at the call).

  // Within the joint limits, strictly increasing in time, from rest to rest; the response gives
  // the duration.
  void checkTrajectory(const trajectory_msgs::JointTrajectory& t, double execution_seconds) {
    EXPECT_EQ(t.joint_names, config->robot.planning_joints);
    EXPECT_EQ(t.joint_names, robot->jointNames());
    ASSERT_GE(t.points.size(), 2u);
    for (std::size_t i = 0; i < t.points.size(); ++i) {
      const auto& p = t.points[i];
      ASSERT_EQ(p.positions.size(), t.joint_names.size());
      ASSERT_EQ(p.velocities.size(), t.joint_names.size());
      ASSERT_EQ(p.accelerations.size(), t.joint_names.size());
      for (std::size_t j = 0; j < p.positions.size(); ++j) {
        EXPECT_GE(p.positions[j], robot->lower()[j] - 1e-9) << "point " << i << " joint " << t.joint_names[j];
        EXPECT_LE(p.positions[j], robot->upper()[j] + 1e-9) << "point " << i << " joint " << t.joint_names[j];
      }
      if (i > 0) {
        EXPECT_GT(p.time_from_start, t.points[i - 1].time_from_start) << "point " << i;
      }
    }
    EXPECT_GE(t.points.front().time_from_start.toSec(), 0.0);
    for (std::size_t j = 0; j < t.joint_names.size(); ++j) {
      EXPECT_EQ(t.points.front().velocities[j], 0.0) << t.joint_names[j];
      EXPECT_EQ(t.points.back().velocities[j], 0.0) << t.joint_names[j];
    }
    EXPECT_NEAR(execution_seconds, t.points.back().time_from_start.toSec(), 1e-6);
  }

  // The same trajectory is latched on ~trajectory.
  void checkLatched(const trajectory_msgs::JointTrajectory& t) {
    waitFor(listener, 30, [&] { return listener.traj_count > 0 && listener.traj.points.size() == t.points.size(); });
    std::lock_guard<std::mutex> l(listener.m);
    EXPECT_EQ(listener.traj.points.size(), t.points.size());
    EXPECT_EQ(listener.traj.joint_names, t.joint_names);
  }

  // Whether joint_states show t's last point (called under the listener's lock).
  bool atLastPoint(const trajectory_msgs::JointTrajectory& t) const {
    if (listener.joints.name != t.joint_names || listener.joints.position.size() != t.joint_names.size()) return false;
    for (std::size_t j = 0; j < t.joint_names.size(); ++j)
      if (std::abs(listener.joints.position[j] - t.points.back().positions[j]) > 1e-6) return false;
    return true;
  }

  // ~execute plays t back (faster, at the launch file's playback_rate), recording the object
  // markers, and stops at the last point.
  void playBackToTheEnd(const trajectory_msgs::JointTrajectory& t) {
    double playback_rate = 1.0;
    ros::param::get("/planner_node/playback_rate", playback_rate);
    {
      std::lock_guard<std::mutex> l(listener.m);
      listener.record_objects = true;
    }
    std_srvs::Trigger exec;
    ASSERT_TRUE(ros::service::call("/planner_node/execute", exec));
    ASSERT_TRUE(exec.response.success) << exec.response.message;
    // Playback ends at the last point and stays there. It runs on the wall clock, so it is over
    // duration / playback_rate seconds after ~execute; joint_states then show the last point (the
    // deadline allows a loaded machine a minute to deliver them). The plan may end where it began,
    // so the wait starts only then.
    ros::WallDuration(t.points.back().time_from_start.toSec() / playback_rate).sleep();
    ASSERT_TRUE(waitFor(listener, 60, [&] { return atLastPoint(t); }))
        << "joint_states never reached the trajectory's last point";
    // ... and keep coming while the node is idle (robot_state_publisher needs them for RViz).
    int seen = 0;
    {
      std::lock_guard<std::mutex> l(listener.m);
      seen = listener.joints_count;
    }
    EXPECT_TRUE(waitFor(listener, 10, [&] { return listener.joints_count > seen + 3; })) << "joint_states stopped";
    std::lock_guard<std::mutex> l(listener.m);
    EXPECT_TRUE(atLastPoint(t)) << "the robot left the last point after playback";
  }

  // robot_state_publisher's tool frame (from the URDF) agrees with the library's kinematics at
  // the last point, so the carried markers drawn from the library line up with the robot in RViz.
  // Its newest transform may still be one from just before the end: read until it settles.
  void checkToolFrame(const trajectory_msgs::JointTrajectory& t, tf2_ros::Buffer& tf_buffer) {
    shelf::Kinematics kin(robot, config->ik);
    shelf::JointVector q(robot->dof());
    for (int j = 0; j < robot->dof(); ++j) q[j] = t.points.back().positions[j];
    const Eigen::Vector3d ee = kin.toolPose(q).translation();
    Eigen::Vector3d from_tf = Eigen::Vector3d::Constant(std::nan(""));
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10);
    const auto settled = [&] { return (from_tf - ee).cwiseAbs().maxCoeff() <= 1e-3; };  // false while NaN
    while (!settled() && ros::WallTime::now() < until) {
      try {
        const auto tf = tf_buffer.lookupTransform(config->robot.base_link, config->robot.tool_link, ros::Time(0),
                                                  ros::Duration(1.0));
        from_tf = {tf.transform.translation.x, tf.transform.translation.y, tf.transform.translation.z};
      } catch (const tf2::TransformException&) {
      }
      ros::WallDuration(0.05).sleep();
    }
    EXPECT_NEAR(from_tf.x(), ee.x(), 1e-3);
    EXPECT_NEAR(from_tf.y(), ee.y(), 1e-3);
    EXPECT_NEAR(from_tf.z(), ee.z(), 1e-3);
  }

  // Every moved object's marker travels with the gripper rather than jumping from start to
  // target: besides where it stood and where it ends, at least one pose in between per move.
  // (How many frames a move gets depends on the machine's load during fast playback, so the
  // count asked for is the least that shows travel, not a frame rate.)
  void checkObjectsTravel(const std::vector<int>& order) {
    std::lock_guard<std::mutex> l(listener.m);
    std::map<int, int> moves;
    for (int id : order) ++moves[id];
    for (const auto& [id, n] : moves) {
      const auto& track = listener.object_track[id];
      EXPECT_GE(int(track.size()), 2 + n) << "object " << id << " moved " << n << " times";
      ASSERT_FALSE(track.empty());
      // The latest pose, not the track's last distinct one: a placed pose within 0.1 mm of the
      // held pose just before it is not a new track point.
      EXPECT_NEAR(listener.object_last[id].z, config->scene.objectCenterZ(), 1e-6)
          << "object " << id << " ends standing";
    }
  }

  ros::NodeHandle nh;
  Listener listener;
  ros::Subscriber traj_sub, joint_sub, scene_sub;
  static shelf::Config* config;
  static std::shared_ptr<const shelf::RobotModel> robot;
};
shelf::Config* PlanService::config = nullptr;
std::shared_ptr<const shelf::RobotModel> PlanService::robot;

TEST_F(PlanService, PlansEightObjectsAndPlaysBack) {
  auto srv = callPlan(drawnRequest(8, 1, 40));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.objects, 8);
  EXPECT_GE(srv.response.actions, 8);
  EXPECT_EQ(srv.response.buffers, srv.response.actions - 8);
  EXPECT_EQ(int(srv.response.order.size()), srv.response.actions);
  const auto& t = srv.response.trajectory;
  ASSERT_NO_FATAL_FAILURE(checkTrajectory(t, srv.response.execution_seconds));
  checkLatched(t);
  tf2_ros::Buffer tf_buffer;  // listening from before the playback on
  tf2_ros::TransformListener tf_listener(tf_buffer);
  ASSERT_NO_FATAL_FAILURE(playBackToTheEnd(t));
  checkToolFrame(t, tf_buffer);
  checkObjectsTravel(srv.response.order);
}

TEST_F(PlanService, BadRequestsFailAndNodeStaysUp) {
  auto unknown = drawnRequest(8, 1, 10);
  unknown.method = "NOPE";
  auto a = callPlan(unknown);
  EXPECT_FALSE(a.response.success);
  EXPECT_NE(a.response.message.find("NOPE"), std::string::npos) << a.response.message;

  shelf_rearrangement::Plan::Request missing;
  missing.instance_file = "/tmp/shelf_rearrangement_no_such_plan_instance.yaml";
  auto b = callPlan(missing);
  EXPECT_FALSE(b.response.success);
  EXPECT_NE(b.response.message.find(missing.instance_file), std::string::npos) << b.response.message;

  auto negative = drawnRequest(8, 1, -1);
  EXPECT_FALSE(callPlan(negative).response.success);
  auto too_many = drawnRequest(99, 1, 10);
  EXPECT_FALSE(callPlan(too_many).response.success);

  // A plan requested while one runs is refused; so is replacing the instance.
  auto big = drawnRequest(12, 3, 4);
  auto first = std::async(std::launch::async, [&] { return callPlan(big); });
  ros::WallDuration(0.3).sleep();
  if (first.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    shelf_rearrangement::Plan second;
    second.request = drawnRequest(8, 1, 10);
    ASSERT_TRUE(ros::service::call("/planner_node/plan", second));
    EXPECT_FALSE(second.response.success);
    EXPECT_NE(second.response.message.find("running"), std::string::npos) << second.response.message;
    shelf_rearrangement::GenerateInstance gen;
    gen.request.objects = 4;
    gen.request.seed = 1;
    ASSERT_TRUE(ros::service::call("/planner_node/generate_instance", gen));
    EXPECT_FALSE(gen.response.success);
  }
  first.wait();

  // The node still answers.
  shelf_rearrangement::GenerateInstance gen;
  gen.request.objects = 6;
  gen.request.seed = 2;
  ASSERT_TRUE(ros::service::call("/planner_node/generate_instance", gen));
  EXPECT_TRUE(gen.response.success) << gen.response.message;
  std_srvs::Trigger exec;  // the instance changed: no plan to play
  ASSERT_TRUE(ros::service::call("/planner_node/execute", exec));
  EXPECT_FALSE(exec.response.success);
}

}  // namespace
