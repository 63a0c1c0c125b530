#pragma once
// planner_node: the ROS 1 shell around the shelf_rearrangement library. It shows the scene and
// the current instance as markers, answers the instance and planning services, plays a plan
// back, and publishes joint_states (home when idle) for robot_state_publisher. The node only
// wires parameters, services, topics and a timer to the library (planning, playback) and to
// the message building (plan_messages.h, scene_markers.h); it hard-codes no geometry.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "instance_editor.h"
#include "plan_markers.h"
#include "plan_messages.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/Plan.h"
#include "shelf_rearrangement/motion/playback.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/planning.h"

namespace shelf_ros {

// The node's private parameters (the README's table lists them).
struct NodeParameters {
  std::string scene_file;
  int roadmap_nodes = 0;      // fewer than 10: the scene's roadmap.nodes
  std::string roadmap_cache;  // empty: the scene's default cache file
  std::string method;         // for requests that name none
  double time_limit = 0.0;    // for requests that give 0; 0: the scene's
  bool plan_on_start = false;
  bool loop_playback = false;
  double playback_rate = 1.0;  // trajectory seconds per wall second
  std::string instance_file;   // shown at start; empty: one drawn from (objects, seed)
  int objects = 8;
  int seed = 1;
};

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  ~PlannerNode();

  // Loads the scene and robot, starts the ROS interfaces and builds the planner in the
  // background; false (after logging why) when the scene or robot cannot be loaded, the one
  // thing the node cannot run without.
  bool init();

 private:
  using Clock = std::chrono::steady_clock;

  // ---- start-up ----
  bool loadSceneAndRobot();
  void readParameters();
  void advertise();
  void showStartupInstance();
  void buildPlanner(Clock::time_point t0);
  void planOnStart();
  // Plans the instance shown with ~method and ~time_limit; false (logged) when there is no
  // plan. `message` is ~plan's.
  bool planShownInstance(const char* when, std::string& message);

  // ---- the RViz editor's requests ----
  void startEditor();
  bool applyEdit(const shelf::Instance& edited, std::string& why);
  void planInBackground();
  void newRandomInstance();
  void showStatus(const std::string& status);

  // ---- instances ----
  bool load(const std::string& path, std::string& message);
  bool generate(int objects, int seed, std::string& message);
  bool objectCountFits(int objects, std::string& why) const;
  void setInstance(shelf::Instance instance);
  // Shows `instance` as it stands, the robot at home and no plan (mutex_ held).
  void showInstance(shelf::Instance instance, const std::string& status);
  int shownObjects();
  bool busy(std::string& why) const;

  // ---- services ----
  bool onLoadInstance(shelf_rearrangement::LoadInstance::Request& req,
                      shelf_rearrangement::LoadInstance::Response& res);
  bool onGenerateInstance(shelf_rearrangement::GenerateInstance::Request& req,
                          shelf_rearrangement::GenerateInstance::Response& res);
  bool onPlan(shelf_rearrangement::Plan::Request& req, shelf_rearrangement::Plan::Response& res);
  bool onExecute(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  // ---- the steps of ~plan ----
  bool checkRequest(const shelf_rearrangement::Plan::Request& req, std::string& method, std::string& why) const;
  std::shared_ptr<shelf::RearrangementPlanner> readyPlanner(std::string& why);
  bool requestedInstance(const shelf_rearrangement::Plan::Request& req, shelf::Instance& instance, std::string& why);
  shelf::PlanResult runPlanner(shelf::RearrangementPlanner& planner, const shelf::Instance& instance,
                               const shelf_rearrangement::Plan::Request& req, const std::string& method);
  std::shared_ptr<const shelf::Playback> timePlan(const shelf::RearrangementPlanner& planner,
                                                  const shelf::PlanResult& result, const shelf::Instance& instance,
                                                  std::string& why);
  void showPlanOutcome(const shelf::PlanResult& result, const std::string& method,
                       std::shared_ptr<const shelf::Playback> playback, const std::string& message);

  // ---- playback and publishing (mutex_ held) ----
  void startPlayback();
  void advancePlayback();
  void publishScene(bool delete_all);
  void onTimer(const ros::TimerEvent&);

  ros::NodeHandle nh_, pnh_;
  NodeParameters params_;
  shelf::Scene scene_;
  std::shared_ptr<const shelf::RobotModel> robot_;
  RobotNames names_;

  std::mutex mutex_;  // guards everything below, up to the planner's mutex
  std::unique_ptr<shelf::Kinematics> kin_;  // holds solver buffers: one caller at a time
  shelf::Instance instance_;
  bool has_instance_ = false;
  shelf::PlaybackState state_;  // the robot and objects as shown now
  std::vector<int> buffers_;
  std::vector<PlannedMove> plan_moves_;  // the last plan's actions, drawn numbered
  std::string status_;
  std::shared_ptr<const shelf::Playback> plan_;  // the last plan, for ~execute
  bool playing_ = false;
  ros::WallTime play_start_;
  sensor_msgs::JointState joint_state_;

  // Planning: the planner is built (or its roadmap loaded) in the background at start-up.
  std::mutex planner_mutex_;
  std::shared_ptr<shelf::RearrangementPlanner> planner_;
  std::string planner_error_;
  std::thread planner_thread_;
  std::atomic<bool> planning_{false};
  std::thread editor_plan_thread_;  // the editor's Plan runs here, not on the marker server's lock
  std::atomic<bool> editor_planning_{false};
  int editor_seed_ = 1;  // the next New random instance's seed: ~seed + 1, + 2, ...

  std::unique_ptr<InstanceEditor> editor_;

  ros::Publisher scene_pub_, joint_pub_, trajectory_pub_, ready_pub_;
  ros::ServiceServer load_srv_, generate_srv_, plan_srv_, execute_srv_;
  ros::Timer joint_timer_;
};

}  // namespace shelf_ros
