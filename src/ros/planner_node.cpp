// planner_node: the ROS 1 shell around the shelf_rearrangement library. It shows the scene and
// the current instance as markers, answers instance services, and publishes joint_states (home
// when idle) for robot_state_publisher. Everything it knows about the world comes from the
// library's scene file; the node itself hard-codes no geometry.
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/Trigger.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scene_markers.h"
#include "shelf_rearrangement/GenerateInstance.h"
#include "shelf_rearrangement/LoadInstance.h"
#include "shelf_rearrangement/Plan.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/planning.h"
#include "shelf_rearrangement/util/input_error.h"

namespace shelf_ros {

using TimedPoint = shelf::RearrangementPlanner::TimedPoint;

// A plan ready for playback: the timed joint path and, per move, when the object leaves the
// surface and when it is put down.
struct PlaybackPlan {
  struct Carry {
    int object = -1;
    double t_pick = 0, t_place = 0;
    int to_cell = -1;
  };
  std::vector<TimedPoint> points;
  std::vector<Carry> carries;
  std::vector<Eigen::Vector2d> start_positions;
  double duration() const { return points.empty() ? 0.0 : points.back().t; }
};

// Joint configuration at time t (linear between the timed points; clamped at the ends).
shelf::JointVector sample(const std::vector<TimedPoint>& pts, double t) {
  if (t <= pts.front().t) return pts.front().q;
  if (t >= pts.back().t) return pts.back().q;
  auto it = std::upper_bound(pts.begin(), pts.end(), t, [](double v, const TimedPoint& p) { return v < p.t; });
  const TimedPoint& b = *it;
  const TimedPoint& a = *(it - 1);
  const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 1.0;
  return a.q + u * (b.q - a.q);
}

// When each move picks its object up and puts it down, from the timed points' holding flags
// (a point's flag covers the piece up to the next point). False when a move has no holding piece.
bool findCarries(const shelf::Solution& sol, const std::vector<TimedPoint>& pts, const shelf::Instance& inst,
                 std::vector<PlaybackPlan::Carry>& out) {
  out.assign(sol.motions.size(), PlaybackPlan::Carry());
  std::vector<bool> seen(sol.motions.size(), false);
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const int m = pts[i].motion;
    if (!pts[i].holding || m < 0 || m >= int(sol.motions.size())) continue;
    PlaybackPlan::Carry& c = out[m];
    if (!seen[m]) c.t_pick = pts[i].t;
    c.t_place = pts[i + 1].t;
    seen[m] = true;
  }
  for (std::size_t m = 0; m < sol.motions.size(); ++m) {
    out[m].object = sol.motions[m].object;
    out[m].to_cell = sol.motions[m].to;
    if (!seen[m] || out[m].object < 0 || out[m].object >= inst.size()) return false;
  }
  return true;
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}
  ~PlannerNode() {
    if (planner_thread_.joinable()) planner_thread_.join();
  }

  // Loads the scene and robot and starts the ROS interfaces; false (after logging why) when the
  // scene or robot cannot be loaded, which is the one thing the node cannot run without.
  bool init() {
    const auto t0 = std::chrono::steady_clock::now();
    pnh_.param<std::string>("scene_file", scene_file_, shelf::defaultScenePath());
    try {
      config_ = shelf::loadConfig(scene_file_);
      // Optional overrides for a smaller roadmap (tests) and where it is cached.
      int nodes = config_.roadmap.nodes;
      pnh_.param("roadmap_nodes", nodes, nodes);
      if (nodes >= 10) config_.roadmap.nodes = nodes;
      pnh_.param<std::string>("roadmap_cache", roadmap_cache_, "");
      robot_ = shelf::RobotModel::load(config_.robot);
      kin_ = std::make_unique<shelf::Kinematics>(robot_, config_.ik);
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
    trajectory_pub_ = pnh_.advertise<trajectory_msgs::JointTrajectory>("trajectory", 1, true);
    plan_srv_ = pnh_.advertiseService("plan", &PlannerNode::onPlan, this);
    execute_srv_ = pnh_.advertiseService("execute", &PlannerNode::onExecute, this);
    pnh_.param<std::string>("method", default_method_, config_.planner.method);
    pnh_.param("time_limit", default_time_limit_, 0.0);
    pnh_.param("loop_playback", loop_playback_, false);
    pnh_.param("playback_rate", playback_rate_, 1.0);
    if (!(playback_rate_ > 0)) playback_rate_ = 1.0;
    bool plan_on_start = false;
    pnh_.param("plan_on_start", plan_on_start, false);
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
    ROS_INFO("planner_node: scene services ready in %.3f s; loading the planner", secs);
    planner_thread_ = std::thread([this, t0, plan_on_start] { buildPlanner(t0, plan_on_start); });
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
    message = "loaded " + path + " (" + std::to_string(shownObjects()) + " objects)";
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
    playing_ = false;
    plan_.reset();
    q_ = robot_->home();
    status_ = instance_.source + ": " + std::to_string(instance_.size()) + " objects";
    publishScene(true);
    ROS_INFO("planner_node: showing %s", status_.c_str());
  }

  int shownObjects() {
    std::lock_guard<std::mutex> lock(mutex_);
    return instance_.size();
  }

  bool busy(std::string& why) const {
    if (planning_) {
      why = "a plan is running; try again when it has finished";
      return true;
    }
    return false;
  }

  // ---- planning ----
  void buildPlanner(std::chrono::steady_clock::time_point t0, bool plan_on_start) {
    try {
      auto p = std::make_shared<shelf::RearrangementPlanner>(
          config_, robot_, [](const std::string& line) { ROS_INFO("planner: %s", line.c_str()); }, roadmap_cache_);
      std::lock_guard<std::mutex> lock(planner_mutex_);
      planner_ = p;
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(planner_mutex_);
      planner_error_ = std::string("the planner could not be built: ") + e.what();
      ROS_ERROR("planner_node: %s", planner_error_.c_str());
      return;
    }
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ROS_INFO("planner_node: start-up complete (roadmap ready) in %.3f s", secs);
    if (!plan_on_start || !ros::ok()) return;
    shelf_rearrangement::Plan plan;
    plan.request.method = default_method_;
    plan.request.time_limit = default_time_limit_;
    onPlan(plan.request, plan.response);
    if (!plan.response.success) {
      ROS_ERROR("planner_node: plan failed at start: %s", plan.response.message.c_str());
      return;
    }
    std_srvs::Trigger trigger;
    onExecute(trigger.request, trigger.response);
  }

  static bool normalMethod(const std::string& in, std::string& out) {
    std::string u;
    for (char c : in)
      if (c != '_' && c != '-') u += char(std::toupper(static_cast<unsigned char>(c)));
    if (u == "CIRS") out = "CIRS";
    else if (u == "DFSDP") out = "DFSDP";
    else if (u == "MRS") out = "mRS";
    else return false;
    return true;
  }

  bool onPlan(shelf_rearrangement::Plan::Request& req, shelf_rearrangement::Plan::Response& res) {
    const auto t_call = std::chrono::steady_clock::now();
    res.success = false;
    std::string method;
    const std::string asked = req.method.empty() ? default_method_ : req.method;
    if (!normalMethod(asked, method)) {
      res.message = "unknown method '" + asked + "' (CIRS, DFSDP or mRS)";
      return true;
    }
    if (req.time_limit < 0) {
      res.message = "time_limit must be >= 0 (0 takes the scene's default)";
      return true;
    }
    std::shared_ptr<shelf::RearrangementPlanner> planner;
    {
      std::lock_guard<std::mutex> lock(planner_mutex_);
      planner = planner_;
      if (!planner) {
        res.message = planner_error_.empty() ? "the planner is still loading its roadmap; try again shortly"
                                             : planner_error_;
        return true;
      }
    }
    if (planning_.exchange(true)) {
      res.message = "a plan is already running; one at a time";
      return true;
    }
    struct Release {
      std::atomic<bool>& f;
      ~Release() { f = false; }
    } release{planning_};

    // The instance: a file, a drawn one, or the one shown now.
    shelf::Instance inst;
    try {
      if (!req.instance_file.empty()) {
        inst = shelf::loadInstance(req.instance_file, scene_);
      } else if (req.objects != 0) {
        const int most = int(scene_.goal_cells.size());
        if (req.objects < 1 || req.objects > most) {
          res.message = "objects must be 1.." + std::to_string(most) + ", got " + std::to_string(req.objects);
          return true;
        }
        inst = shelf::generateInstance(scene_, req.objects, static_cast<unsigned>(req.seed));
      } else {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!has_instance_) {
          res.message = "no instance: give instance_file or objects";
          return true;
        }
        inst = instance_;
      }
    } catch (const std::exception& e) {
      res.message = e.what();
      return true;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      playing_ = false;
      instance_ = inst;
      has_instance_ = true;
      display_ = ObjectDisplay();
      for (const auto& o : instance_.objects) display_.positions.push_back(o.start);
      buffers_.clear();
      plan_.reset();
      q_ = robot_->home();
      status_ = method + ": planning " + std::to_string(inst.size()) + " objects...";
      publishScene(true);
    }

    shelf::PlanRequest preq;
    preq.method = method;
    preq.local_only = req.local_only;
    preq.time_limit = req.time_limit > 0 ? req.time_limit : config_.planner.time_limit;
    preq.seed = config_.planner.seed;
    ROS_INFO("planner_node: planning %s with %s (limit %.0f s%s)", inst.source.c_str(), method.c_str(),
             preq.time_limit, preq.local_only ? ", local only" : "");
    shelf::PlanResult result;
    const auto t_lib = std::chrono::steady_clock::now();
    try {
      result = planner->plan(inst, preq);
    } catch (const std::exception& e) {
      result = shelf::PlanResult();
      result.message = std::string("planner error: ") + e.what();
    }
    const double lib_secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_lib).count();

    res.objects = result.objects;
    res.actions = result.actions;
    res.buffers = result.buffers;
    res.planning_time = result.planning_seconds;
    res.order.assign(result.order.begin(), result.order.end());
    if (!result.solved || !result.validated) {
      res.message = result.message.empty() ? std::string(result.solved ? "the plan failed validation" : "no plan found")
                                           : result.message;
      if (result.solved && !result.validated) res.message = "the plan failed validation: " + res.message;
      std::lock_guard<std::mutex> lock(mutex_);
      status_ = method + ": no plan (" + res.message + ")";
      publishScene(false);
      ROS_WARN("planner_node: plan failed: %s", res.message.c_str());
      return true;
    }

    auto pb = std::make_shared<PlaybackPlan>();
    try {
      pb->points = planner->timeParameterize(result.solution);
    } catch (const std::exception& e) {
      res.message = std::string("the plan could not be timed: ") + e.what();
      return true;
    }
    if (!validTiming(pb->points) || !findCarries(result.solution, pb->points, inst, pb->carries)) {
      res.message = "the plan's timed trajectory is empty, not strictly increasing, or has a move without a carry";
      ROS_ERROR("planner_node: %s", res.message.c_str());
      return true;
    }
    for (const auto& o : inst.objects) pb->start_positions.push_back(o.start);
    checkCarries(*pb);

    res.trajectory = toMessage(pb->points);
    res.execution_seconds = pb->duration();
    trajectory_pub_.publish(res.trajectory);
    std::vector<int> buffers = result.buffer_cells;
    std::sort(buffers.begin(), buffers.end());
    buffers.erase(std::unique(buffers.begin(), buffers.end()), buffers.end());

    char text[256];
    std::snprintf(text, sizeof text, "%s: %d objects, %d actions, %d buffers, %.2f s",
                  (result.method.empty() ? method : result.method).c_str(), result.objects,
                  result.actions, result.buffers, result.planning_seconds);
    res.success = true;
    res.message = std::string("solved: ") + text;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      plan_ = pb;
      buffers_ = buffers;
      status_ = text;
      publishScene(false);
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_call).count();
    ROS_INFO("planner_node: %s; library %.3f s, service overhead %.1f ms, trajectory %zu points over %.2f s", text,
             lib_secs, 1000.0 * (total - lib_secs), pb->points.size(), pb->duration());
    return true;
  }

  // The carried marker must leave from where the object stood and arrive over its target cell;
  // a jump means the timing's holding flags and the motions disagree.
  void checkCarries(const PlaybackPlan& p) {
    std::vector<Eigen::Vector2d> at = p.start_positions;
    for (const auto& c : p.carries) {
      const Eigen::Vector3d pick =
          heldObjectPose(scene_, config_.grasp, kin_->toolPose(sample(p.points, c.t_pick))).translation();
      const Eigen::Vector3d place =
          heldObjectPose(scene_, config_.grasp, kin_->toolPose(sample(p.points, c.t_place))).translation();
      const Eigen::Vector3d before(at[c.object].x(), at[c.object].y(), scene_.objectCenterZ());
      const Eigen::Vector2d cell = scene_.grid.center(c.to_cell);
      const Eigen::Vector3d after(cell.x(), cell.y(), scene_.objectCenterZ());
      if ((pick - before).norm() > 0.01 || (place - after).norm() > 0.01)
        ROS_WARN("planner_node: carried object %d is shown %.3f m off at the pick and %.3f m at the place", c.object,
                 (pick - before).norm(), (place - after).norm());
      at[c.object] = cell;
    }
  }

  static bool validTiming(const std::vector<TimedPoint>& pts) {
    if (pts.size() < 2) return false;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (!(pts[i].t > pts[i - 1].t)) return false;
    return true;
  }

  trajectory_msgs::JointTrajectory toMessage(const std::vector<TimedPoint>& pts) const {
    trajectory_msgs::JointTrajectory traj;
    traj.header.stamp = ros::Time(0);  // start when received
    traj.header.frame_id = config_.robot.base_link;
    traj.joint_names = robot_->jointNames();
    for (const auto& p : pts) {
      trajectory_msgs::JointTrajectoryPoint pt;
      pt.positions.assign(p.q.data(), p.q.data() + p.q.size());
      pt.velocities.assign(p.qd.data(), p.qd.data() + p.qd.size());
      pt.accelerations.assign(p.qdd.data(), p.qdd.data() + p.qdd.size());
      pt.time_from_start = ros::Duration(p.t);
      traj.points.push_back(pt);
    }
    return traj;
  }

  bool onExecute(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
    if (busy(res.message)) return res.success = false, true;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!plan_) {
      res.success = false;
      res.message = "no plan to execute; call ~plan first";
      return true;
    }
    startPlayback();
    res.success = true;
    char text[128];
    std::snprintf(text, sizeof text, "playing back %zu points over %.2f s", plan_->points.size(), plan_->duration());
    res.message = text;
    ROS_INFO("planner_node: %s", text);
    return true;
  }

  void startPlayback() {  // mutex_ held
    playing_ = true;
    play_start_ = ros::WallTime::now();
    q_ = plan_->points.front().q;
    display_ = ObjectDisplay();
    display_.positions = plan_->start_positions;
  }

  // Playback state at time t: robot configuration and where each object is (mutex_ held).
  void showAt(double t) {
    const PlaybackPlan& p = *plan_;
    q_ = sample(p.points, t);
    display_.positions = p.start_positions;
    display_.held = -1;
    for (const auto& c : p.carries) {
      if (t >= c.t_place) {
        display_.positions[c.object] = scene_.grid.center(c.to_cell);
      } else if (t >= c.t_pick) {
        display_.held = c.object;
        display_.held_pose = heldObjectPose(scene_, config_.grasp, kin_->toolPose(q_));
        break;
      } else {
        break;
      }
    }
  }

  bool onLoadInstance(shelf_rearrangement::LoadInstance::Request& req,
                      shelf_rearrangement::LoadInstance::Response& res) {
    if (busy(res.message)) return res.success = false, true;
    res.success = load(req.instance_file, res.message);
    res.objects = res.success ? shownObjects() : 0;
    if (!res.success) ROS_WARN("planner_node: load_instance: %s", res.message.c_str());
    return true;
  }

  bool onGenerateInstance(shelf_rearrangement::GenerateInstance::Request& req,
                          shelf_rearrangement::GenerateInstance::Response& res) {
    if (busy(res.message)) return res.success = false, true;
    res.success = generate(req.objects, req.seed, res.message);
    res.objects = res.success ? shownObjects() : 0;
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
    if (playing_ && plan_) {
      const double t = playback_rate_ * (ros::WallTime::now() - play_start_).toSec();
      const int was_held = display_.held;
      showAt(t);
      if (display_.held >= 0 && display_.held != was_held)
        ROS_INFO("planner_node: playback %.1f s: carrying object %d", t, instance_.objects[display_.held].id);
      if (t >= plan_->duration()) {
        if (!loop_playback_) {
          playing_ = false;
          ROS_INFO("planner_node: playback finished");
        } else if (t >= plan_->duration() + 2.0 * playback_rate_) {  // hold the end a moment, then again
          startPlayback();
        }
      }
      publishScene(false);
    }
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
  shelf::Config config_;
  const shelf::Scene& scene_ = config_.scene;  // what the node shows and draws instances in
  std::shared_ptr<const shelf::RobotModel> robot_;
  std::unique_ptr<shelf::Kinematics> kin_;

  std::mutex mutex_;  // guards everything below
  shelf::Instance instance_;
  bool has_instance_ = false;
  ObjectDisplay display_;
  std::vector<int> buffers_;
  std::string status_;
  shelf::JointVector q_;

  std::shared_ptr<PlaybackPlan> plan_;  // the last plan, for ~execute
  bool playing_ = false;
  ros::WallTime play_start_;
  std::size_t shown_moves_ = 0;

  // Planning: the planner is built (or its roadmap loaded) in the background at start-up.
  std::mutex planner_mutex_;
  std::shared_ptr<shelf::RearrangementPlanner> planner_;
  std::string roadmap_cache_;  // empty: the scene's default cache file
  std::string planner_error_;
  std::thread planner_thread_;
  std::atomic<bool> planning_{false};
  std::string default_method_ = "CIRS";
  double default_time_limit_ = 0;
  bool loop_playback_ = false;
  double playback_rate_ = 1.0;  // trajectory seconds per wall second

  ros::Publisher scene_pub_, joint_pub_, trajectory_pub_;
  ros::ServiceServer load_srv_, generate_srv_, plan_srv_, execute_srv_;
  ros::Timer joint_timer_;
};

}  // namespace shelf_ros

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // log lines reach launch logs as they happen
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  shelf_ros::PlannerNode node(nh, pnh);
  if (!node.init()) return 1;
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
