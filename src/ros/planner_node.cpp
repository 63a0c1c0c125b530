// planner_node: the ROS 1 shell around the shelf_rearrangement library. It shows the scene and
// the current instance as markers, answers instance services, and publishes joint_states (home
// when idle) for robot_state_publisher. Everything it knows about the world comes from the
// library's scene file; the node itself hard-codes no geometry.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "scene_markers.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/input_error.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

  // Loads the scene and robot and starts the ROS interfaces; false (after logging why) when the
  // scene or robot cannot be loaded, which is the one thing the node cannot run without.
  bool init() {
    const auto t0 = std::chrono::steady_clock::now();
    pnh_.param<std::string>("scene_file", scene_file_, shelf::defaultScenePath());
    try {
      scene_ = shelf::loadScene(scene_file_);
      robot_ = shelf::RobotModel::load(scene_);
      kin_ = std::make_unique<shelf::Kinematics>(robot_, scene_.ik);
    } catch (const std::exception& e) {
      ROS_FATAL("planner_node: cannot load the scene: %s", e.what());
      return false;
    }
    ROS_INFO("planner_node: scene %s: %zu obstacles, %d cells, robot %s with %d joints", scene_file_.c_str(),
             scene_.obstacles.size(), scene_.grid.size(), robot_->urdfPath().c_str(), robot_->dof());
    q_ = robot_->home();

    scene_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("scene", 1, true);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
    load_srv_ = pnh_.advertiseService("load_instance", &PlannerNode::onLoadInstance, this);
    generate_srv_ = pnh_.advertiseService("generate_instance", &PlannerNode::onGenerateInstance, this);
    joint_timer_ = nh_.createTimer(ros::Duration(1.0 / 30.0), &PlannerNode::onTimer, this);

    // The instance shown at start: a file when given, otherwise one drawn from (objects, seed).
    std::string instance_file;
    int objects = 8, seed = 1;
    pnh_.param<std::string>("instance", instance_file, "");
    pnh_.param("objects", objects, 8);
    pnh_.param("seed", seed, 1);
    std::string message;
    bool ok = instance_file.empty() ? generate(objects, seed, message) : load(instance_file, message);
    if (!ok) {
      ROS_ERROR("planner_node: start-up instance: %s", message.c_str());
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = "no instance: " + message;
      publishScene(true);
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ROS_INFO("planner_node: ready in %.3f s", secs);
    return true;
  }

 private:
  // ---- instances ----
  bool load(const std::string& path, std::string& message) {
    if (path.empty()) {
      message = "instance_file is empty";
      return false;
    }
    try {
      setInstance(shelf::loadInstance(path, scene_));
    } catch (const std::exception& e) {  // InputError names the file and the key at fault
      message = e.what();
      return false;
    }
    message = "loaded " + path + " (" + std::to_string(instance_.size()) + " objects)";
    return true;
  }

  bool generate(int objects, int seed, std::string& message) {
    const int most = int(scene_.goal_cells.size());
    if (objects < 1 || objects > most) {
      message = "objects must be 1.." + std::to_string(most) + " (the scene has that many goals), got " +
                std::to_string(objects);
      return false;
    }
    try {
      setInstance(shelf::generateInstance(scene_, objects, static_cast<unsigned>(seed)));
    } catch (const std::exception& e) {
      message = std::string("cannot draw an instance: ") + e.what();
      return false;
    }
    message = "generated " + std::to_string(objects) + " objects with seed " + std::to_string(seed);
    return true;
  }

  void setInstance(shelf::Instance inst) {
    std::lock_guard<std::mutex> lock(mutex_);
    instance_ = std::move(inst);
    has_instance_ = true;
    display_ = ObjectDisplay();
    for (const auto& o : instance_.objects) display_.positions.push_back(o.start);
    buffers_.clear();
    q_ = robot_->home();
    status_ = instance_.source + ": " + std::to_string(instance_.size()) + " objects";
    publishScene(true);
    ROS_INFO("planner_node: showing %s", status_.c_str());
  }

  bool busy(std::string& why) const {
    (void)why;
    return false;
  }

  bool onLoadInstance(shelf_rearrangement::LoadInstance::Request& req,
                      shelf_rearrangement::LoadInstance::Response& res) {
    if (busy(res.message)) return res.success = false, true;
    res.success = load(req.instance_file, res.message);
    res.objects = res.success ? instance_.size() : 0;
    if (!res.success) ROS_WARN("planner_node: load_instance: %s", res.message.c_str());
    return true;
  }

  bool onGenerateInstance(shelf_rearrangement::GenerateInstance::Request& req,
                          shelf_rearrangement::GenerateInstance::Response& res) {
    if (busy(res.message)) return res.success = false, true;
    res.success = generate(req.objects, req.seed, res.message);
    res.objects = res.success ? instance_.size() : 0;
    if (!res.success) ROS_WARN("planner_node: generate_instance: %s", res.message.c_str());
    return true;
  }

  // ---- publishing (mutex_ held) ----
  void publishScene(bool delete_all) {
    SceneView v;
    v.scene = &scene_;
    v.instance = has_instance_ ? &instance_ : nullptr;
    v.objects = display_;
    v.buffer_cells = buffers_;
    v.status = status_;
    scene_pub_.publish(buildSceneMarkers(v, delete_all));
  }

  void onTimer(const ros::TimerEvent&) {
    std::lock_guard<std::mutex> lock(mutex_);
    publishJoints(q_);
  }

  void publishJoints(const shelf::JointVector& q) {
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    js.name = robot_->jointNames();
    js.position.assign(q.data(), q.data() + q.size());
    joint_pub_.publish(js);
  }

  ros::NodeHandle nh_, pnh_;
  std::string scene_file_;
  shelf::Scene scene_;
  std::shared_ptr<const shelf::RobotModel> robot_;
  std::unique_ptr<shelf::Kinematics> kin_;

  std::mutex mutex_;  // guards everything below
  shelf::Instance instance_;
  bool has_instance_ = false;
  ObjectDisplay display_;
  std::vector<int> buffers_;
  std::string status_;
  shelf::JointVector q_;

  ros::Publisher scene_pub_, joint_pub_;
  ros::ServiceServer load_srv_, generate_srv_;
  ros::Timer joint_timer_;
};

}  // namespace shelf_ros

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  shelf_ros::PlannerNode node(nh, pnh);
  if (!node.init()) return 1;
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
