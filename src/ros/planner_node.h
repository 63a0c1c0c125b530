#pragma once
// planner_node: the ROS 1 shell around the shelf_rearrangement library. It shows the scene and
// the current instance as markers, answers the instance and planning services and the
// ~rearrange action, plays a plan back, and publishes joint_states (home when idle) for
// robot_state_publisher. The node only wires parameters, services, the action, topics and a
// timer to the library (planning, playback) and to the message building (plan_messages.h,
// scene_markers.h); it hard-codes no geometry.
#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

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
#include "shelf_rearrangement/RearrangeAction.h"
#include "shelf_rearrangement/SetInstance.h"
#include "shelf_rearrangement/ShelfObjects.h"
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
  double objects_rate = 2.0;       // ~objects messages processed per second at most
  double transform_timeout = 0.2;  // seconds to wait for a message's transform
  // A measured shelf: the scene file's positions (and an instance file's) are in this frame, which
  // the node looks up in TF at start-up and moves the scene to. Empty: the scene file as it is.
  std::string shelf_frame;
};

inline double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One plan to make, from ~plan or ~rearrange: the instance (given, or as in ~plan: a file, a
// drawn one, or the one shown), the solver settings and the optional progress and cancel hooks.
struct PlanJob {
  bool has_instance = false;
  shelf::Instance instance;   // when has_instance
  std::string instance_file;  // else this file when not empty
  int objects = 0;            // else drawn from (objects, seed) when not 0
  int seed = 0;
  std::string method;  // empty: ~method
  bool local_only = false;
  double time_limit = 0.0;  // 0: ~time_limit, then the scene's
  shelf::ProgressReporter::Callback on_progress;
  const std::atomic<bool>* cancel = nullptr;
};

// How long the node waits at start-up for ~shelf_frame's transform.
constexpr double kShelfLookupSeconds = 10.0;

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
  // Moves the scene to where TF puts ~shelf_frame (no-op without it); false, logged, when TF has
  // no transform within kShelfLookupSeconds or the shelf is turned.
  bool placeShelf();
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
  // An instance file (positions as the scene file's) in the scene as placed; throws InputError.
  shelf::Instance instanceFromFile(const std::string& path) const;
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

  // ---- the steps of ~plan and ~rearrange ----
  // Checks the job's method and time limit, and sets job.method to the solver's name.
  bool checkJob(PlanJob& job, std::string& why) const;
  std::shared_ptr<shelf::RearrangementPlanner> readyPlanner(std::string& why);
  // Plans the job and shows the outcome; res says how it went.
  void runPlanJob(const PlanJob& job, shelf::RearrangementPlanner& planner, shelf_rearrangement::Plan::Response& res);
  bool requestedInstance(const PlanJob& job, shelf::Instance& instance, std::string& why);
  shelf::PlanResult runPlanner(shelf::RearrangementPlanner& planner, const shelf::Instance& instance,
                               const PlanJob& job);
  std::shared_ptr<const shelf::Playback> timePlan(const shelf::RearrangementPlanner& planner,
                                                  const shelf::PlanResult& result, const shelf::Instance& instance,
                                                  std::string& why);
  void showPlanOutcome(const shelf::PlanResult& result, const std::string& method,
                       std::shared_ptr<const shelf::Playback> playback, const shelf_rearrangement::Plan::Response& res);

  // ---- the ~rearrange action (planner_node_action.cpp) ----
  void onRearrangeGoal(const shelf_rearrangement::RearrangeGoalConstPtr& goal);
  bool jobFromGoal(const shelf_rearrangement::RearrangeGoal& goal, PlanJob& job, std::string& why);
  // The planner once its roadmap is ready, sending "roadmap loading" feedback meanwhile; null
  // (with why) when it cannot be built or the goal is cancelled first.
  std::shared_ptr<shelf::RearrangementPlanner> waitForPlanner(Clock::time_point t0, std::string& why);
  // Runs the job on a thread of its own while this one sends feedback and turns a cancel
  // request into the job's cancel flag; true when the goal was cancelled.
  bool planWithFeedback(PlanJob& job, shelf::RearrangementPlanner& planner, Clock::time_point t0,
                        shelf_rearrangement::Plan::Response& res);
  void publishFeedback(const shelf::PlanProgress& progress, Clock::time_point t0);
  bool cancelRequested();

  // ---- instances from messages: ~set_instance, ~objects (planner_node_objects.cpp) ----
  void advertiseObjectInterfaces();
  // msg's objects as a checked instance in the planning frame (the base link), through TF; false with why (a
  // missing or too old transform, or what an instance file would be rejected for).
  bool messageInstance(const shelf_rearrangement::ShelfObjects& msg, const std::string& source,
                       shelf::Instance& instance, std::string& why);
  bool onSetInstance(shelf_rearrangement::SetInstance::Request& req, shelf_rearrangement::SetInstance::Response& res);
  void onObjects(const shelf_rearrangement::ShelfObjects::ConstPtr& msg);
  void onObjectsTimer(const ros::WallTimerEvent&);
  bool playingBack();
  void publishObjectFrames();  // mutex_ held

  // ---- playback and publishing (mutex_ held) ----
  void startPlayback();
  void advancePlayback();
  void publishScene(bool delete_all);
  void onTimer(const ros::TimerEvent&);

  ros::NodeHandle nh_, pnh_;
  NodeParameters params_;
  shelf::Config config_;                                    // the whole config file
  const shelf::Scene& scene_ = config_.scene;               // what the node shows and draws instances in
  Eigen::Vector3d shelf_offset_ = Eigen::Vector3d::Zero();  // scene_ from the scene file's positions
  std::shared_ptr<const shelf::RobotModel> robot_;
  RobotNames names_;

  std::mutex mutex_;                        // guards everything below, up to the planner's mutex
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

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_broadcaster_;
  std::vector<geometry_msgs::TransformStamped> object_frames_;  // guarded by mutex_
  ros::ServiceServer set_instance_srv_;
  ros::Subscriber objects_sub_;
  ros::WallTimer objects_timer_;
  std::mutex objects_mutex_;
  shelf_rearrangement::ShelfObjects::ConstPtr pending_objects_;  // the latest ~objects not yet shown

  // The action server last: destroyed first, it joins a running goal while the node is whole.
  std::mutex progress_mutex_;
  shelf::PlanProgress progress_;  // the running goal's latest report
  std::unique_ptr<actionlib::SimpleActionServer<shelf_rearrangement::RearrangeAction>> rearrange_server_;
};

}  // namespace shelf_ros
