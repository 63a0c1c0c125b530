// Integration test of planner_node's scene side against a real master: instance services,
// marker counts per namespace, bad requests, joint_states.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>

#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/task/config.h"

namespace {

struct Listener {
  std::mutex m;
  std::vector<std::pair<ros::WallTime, visualization_msgs::MarkerArray>> scenes;
  sensor_msgs::JointState joints;
  int joint_count = 0;
  void onScene(const visualization_msgs::MarkerArray& a) {
    std::lock_guard<std::mutex> l(m);
    scenes.emplace_back(ros::WallTime::now(), a);
  }
  void onJoints(const sensor_msgs::JointState& j) {
    std::lock_guard<std::mutex> l(m);
    joints = j;
    ++joint_count;
  }
};

std::map<std::string, int> countByNs(const visualization_msgs::MarkerArray& a) {
  std::map<std::string, int> n;
  for (const auto& m : a.markers)
    if (m.action == visualization_msgs::Marker::ADD) ++n[m.ns];
  return n;
}

class SceneMarkers : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string scene_file;
    ros::NodeHandle("~").param<std::string>("scene_file", scene_file, shelf::defaultScenePath());
    config = shelf::loadConfig(scene_file);
    scene_sub = nh.subscribe("/planner_node/scene", 10, &Listener::onScene, &listener);
    joint_sub = nh.subscribe("/joint_states", 10, &Listener::onJoints, &listener);
    ASSERT_TRUE(ros::service::waitForService("/planner_node/generate_instance", ros::Duration(30)));
    ASSERT_TRUE(ros::service::waitForService("/planner_node/load_instance", ros::Duration(5)));
  }
  ros::NodeHandle nh;
  shelf::Config config;
  const shelf::Scene& scene = config.scene;
  Listener listener;
  ros::Subscriber scene_sub, joint_sub;
};

bool callGenerate(int objects, int seed, shelf_rearrangement::GenerateInstance& srv) {
  srv.request.objects = objects;
  srv.request.seed = seed;
  return ros::service::call("/planner_node/generate_instance", srv);
}

TEST_F(SceneMarkers, GenerateInstancePublishesMarkers) {
  ros::Duration(0.5).sleep();  // let the latched start-up scene arrive first
  const ros::WallTime called = ros::WallTime::now();
  shelf_rearrangement::GenerateInstance srv;
  ASSERT_TRUE(callGenerate(8, 1, srv));
  EXPECT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.objects, 8);

  visualization_msgs::MarkerArray got;
  bool found = false;
  for (int i = 0; i < 100 && !found; ++i) {
    ros::Duration(0.05).sleep();
    std::lock_guard<std::mutex> l(listener.m);
    for (const auto& s : listener.scenes)
      if (s.first >= called && !s.second.markers.empty() &&
          s.second.markers.front().action == visualization_msgs::Marker::DELETEALL) {
        got = s.second;
        found = true;
      }
  }
  ASSERT_TRUE(found) << "no scene with DELETEALL after generate_instance";
  auto n = countByNs(got);
  EXPECT_EQ(n["shelf"], int(scene.obstacles.size()));
  EXPECT_EQ(n["objects"], 8);
  EXPECT_EQ(n["goals"], 8);
  EXPECT_EQ(n["grid"], 1);
  EXPECT_EQ(n["status"], 1);
  for (const auto& m : got.markers) {
    if (m.ns == "grid") {
      EXPECT_EQ(int(m.points.size()), scene.grid.size());
    }
  }
  for (const auto& m : got.markers) EXPECT_EQ(m.header.frame_id, "base_link");
}

TEST_F(SceneMarkers, BadRequestsFailAndNodeStaysUp) {
  shelf_rearrangement::LoadInstance missing;
  missing.request.instance_file = "/tmp/shelf_rearrangement_no_such_instance.yaml";
  ASSERT_TRUE(ros::service::call("/planner_node/load_instance", missing));
  EXPECT_FALSE(missing.response.success);
  EXPECT_NE(missing.response.message.find(missing.request.instance_file), std::string::npos)
      << missing.response.message;

  const std::string bad = "/tmp/shelf_rearrangement_malformed_instance.yaml";
  {
    std::ofstream f(bad);
    f << "objects: [{id: 0, start: [0.9], goal: oops}\n  - : ][\n";
  }
  shelf_rearrangement::LoadInstance malformed;
  malformed.request.instance_file = bad;
  ASSERT_TRUE(ros::service::call("/planner_node/load_instance", malformed));
  EXPECT_FALSE(malformed.response.success);
  EXPECT_NE(malformed.response.message.find(bad), std::string::npos) << malformed.response.message;
  std::remove(bad.c_str());

  shelf_rearrangement::GenerateInstance too_many;
  ASSERT_TRUE(callGenerate(500, 1, too_many));
  EXPECT_FALSE(too_many.response.success);
  EXPECT_FALSE(too_many.response.message.empty());

  shelf_rearrangement::GenerateInstance again;  // the node still answers
  ASSERT_TRUE(callGenerate(6, 2, again));
  EXPECT_TRUE(again.response.success) << again.response.message;
  EXPECT_EQ(again.response.objects, 6);
}

TEST_F(SceneMarkers, JointStatesNamePlanningJoints) {
  for (int i = 0; i < 100; ++i) {
    ros::Duration(0.05).sleep();
    std::lock_guard<std::mutex> l(listener.m);
    if (listener.joint_count >= 3) break;
  }
  std::lock_guard<std::mutex> l(listener.m);
  ASSERT_GE(listener.joint_count, 3);
  EXPECT_EQ(listener.joints.name, config.robot.planning_joints);
  EXPECT_EQ(listener.joints.position.size(), config.robot.planning_joints.size());
  EXPECT_EQ(listener.joints.name.size(), 8u);
}

}  // namespace
