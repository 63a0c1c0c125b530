#include "planner_node.h"

#include <malloc.h>
#include <std_msgs/Bool.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <utility>

#include "scene_markers.h"
#include "shelf_rearrangement/task/monotone_solver.h"

namespace shelf_ros {
namespace {

void publishReady(const ros::Publisher& pub, bool ready) {
  std_msgs::Bool msg;
  msg.data = ready;
  pub.publish(msg);
}

}  // namespace

PlannerNode::PlannerNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {}

PlannerNode::~PlannerNode() {
  if (planner_thread_.joinable()) planner_thread_.join();
  if (editor_plan_thread_.joinable()) editor_plan_thread_.join();
}

bool PlannerNode::init() {
  const auto t0 = Clock::now();
  if (!loadSceneAndRobot()) return false;
  readParameters();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    state_.q = robot_->home();
  }
  advertise();
  if (!placeShelf()) return false;
  startEditor();
  showStartupInstance();
  ROS_INFO("planner_node: scene services ready in %.3f s; loading the planner", secondsSince(t0));
  planner_thread_ = std::thread([this, t0] { buildPlanner(t0); });
  return true;
}

// ---- start-up ----

bool PlannerNode::loadSceneAndRobot() {
  pnh_.param<std::string>("scene_file", params_.scene_file, shelf::defaultScenePath());
  try {
    config_ = shelf::loadConfig(params_.scene_file);
    robot_ = shelf::RobotModel::load(config_.robot);
    kin_ = std::make_unique<shelf::Kinematics>(robot_, config_.ik);
  } catch (const std::exception& e) {
    ROS_FATAL("planner_node: cannot load the scene: %s", e.what());
    return false;
  }
  names_.base_link = config_.robot.base_link;
  names_.joints = robot_->jointNames();
  ROS_INFO("planner_node: scene %s: %zu obstacles, %d cells, robot %s with %d joints", params_.scene_file.c_str(),
           scene_.obstacles.size(), scene_.grid.size(), robot_->urdfPath().c_str(), robot_->dof());
  return true;
}

void PlannerNode::readParameters() {
  // Optional overrides for a smaller roadmap (tests) and where it is cached.
  pnh_.param("roadmap_nodes", params_.roadmap_nodes, config_.roadmap.nodes);
  if (params_.roadmap_nodes >= 10) config_.roadmap.nodes = params_.roadmap_nodes;
  pnh_.param<std::string>("roadmap_cache", params_.roadmap_cache, "");
  pnh_.param<std::string>("method", params_.method, config_.planner.method);
  pnh_.param("time_limit", params_.time_limit, 0.0);
  pnh_.param("plan_on_start", params_.plan_on_start, false);
  pnh_.param("loop_playback", params_.loop_playback, false);
  pnh_.param("playback_rate", params_.playback_rate, 1.0);
  if (!(params_.playback_rate > 0)) params_.playback_rate = 1.0;
  pnh_.param<std::string>("instance", params_.instance_file, "");
  pnh_.param("objects", params_.objects, 8);
  pnh_.param("seed", params_.seed, 1);
  pnh_.param("objects_rate", params_.objects_rate, 2.0);
  if (!(params_.objects_rate > 0)) params_.objects_rate = 2.0;
  pnh_.param("transform_timeout", params_.transform_timeout, 0.2);
  pnh_.param<std::string>("shelf_frame", params_.shelf_frame, "");
}

void PlannerNode::advertise() {
  scene_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>("scene", 1, true);
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
  trajectory_pub_ = pnh_.advertise<trajectory_msgs::JointTrajectory>("trajectory", 1, true);
  // Latched, so a client that connects at any time learns whether ~plan can plan yet.
  ready_pub_ = pnh_.advertise<std_msgs::Bool>("ready", 1, true);
  publishReady(ready_pub_, false);
  load_srv_ = pnh_.advertiseService("load_instance", &PlannerNode::onLoadInstance, this);
  generate_srv_ = pnh_.advertiseService("generate_instance", &PlannerNode::onGenerateInstance, this);
  plan_srv_ = pnh_.advertiseService("plan", &PlannerNode::onPlan, this);
  execute_srv_ = pnh_.advertiseService("execute", &PlannerNode::onExecute, this);
  rearrange_server_ = std::make_unique<actionlib::SimpleActionServer<shelf_rearrangement::RearrangeAction>>(
      pnh_, "rearrange", [this](const shelf_rearrangement::RearrangeGoalConstPtr& goal) { onRearrangeGoal(goal); },
      false);
  rearrange_server_->start();
  advertiseObjectInterfaces();
  joint_timer_ = nh_.createTimer(ros::Duration(1.0 / 30.0), &PlannerNode::onTimer, this);
}

// The instance shown at start: a file when given, otherwise one drawn from (objects, seed).
void PlannerNode::showStartupInstance() {
  std::string message;
  const bool ok = params_.instance_file.empty() ? generate(params_.objects, params_.seed, message)
                                                : load(params_.instance_file, message);
  if (ok) return;
  ROS_ERROR("planner_node: start-up instance: %s", message.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = "no instance: " + message;
  publishScene(true);
}

void PlannerNode::buildPlanner(Clock::time_point t0) {
  try {
    auto planner = std::make_shared<shelf::RearrangementPlanner>(
        config_, robot_, [](const std::string& line) { ROS_INFO("planner: %s", line.c_str()); }, params_.roadmap_cache);
    std::lock_guard<std::mutex> lock(planner_mutex_);
    planner_ = planner;
  } catch (const std::exception& e) {
    std::lock_guard<std::mutex> lock(planner_mutex_);
    planner_error_ = std::string("the planner could not be built: ") + e.what();
    ROS_ERROR("planner_node: %s", planner_error_.c_str());
    return;
  }
  ROS_INFO("planner_node: start-up complete (roadmap ready) in %.3f s", secondsSince(t0));
  publishReady(ready_pub_, true);
  if (params_.plan_on_start && ros::ok()) planOnStart();
}

void PlannerNode::planOnStart() {
  std::string message;
  if (!planShownInstance("at start", message)) return;
  std_srvs::Trigger trigger;
  onExecute(trigger.request, trigger.response);
}

bool PlannerNode::planShownInstance(const char* when, std::string& message) {
  shelf_rearrangement::Plan plan;
  plan.request.method = params_.method;
  plan.request.time_limit = params_.time_limit;
  onPlan(plan.request, plan.response);
  message = plan.response.message;
  if (plan.response.success) return true;
  ROS_ERROR("planner_node: plan failed %s: %s", when, message.c_str());
  return false;
}

// ---- the RViz editor's requests ----

void PlannerNode::startEditor() {
  InstanceEditor::Callbacks callbacks;
  callbacks.edit = [this](const shelf::Instance& edited, std::string& why) { return applyEdit(edited, why); };
  callbacks.refused = [this](const std::string& why) { showStatus("refused: " + why); };
  callbacks.plan = [this] { planInBackground(); };
  callbacks.execute = [this] {
    std_srvs::Trigger trigger;
    onExecute(trigger.request, trigger.response);
    if (!trigger.response.success) showStatus(trigger.response.message);
  };
  callbacks.new_random_instance = [this] { newRandomInstance(); };
  editor_seed_ = params_.seed + 1;
  editor_ = std::make_unique<InstanceEditor>(nh_, pnh_.resolveName("editor"), scene_, config_.robot.base_link,
                                             std::move(callbacks));
}

bool PlannerNode::applyEdit(const shelf::Instance& edited, std::string& why) {
  if (busy(why)) return false;
  setInstance(edited);
  return true;
}

// A plan takes seconds: it must not hold the marker server (and a spinner thread) meanwhile.
void PlannerNode::planInBackground() {
  std::string why;
  if (busy(why) || editor_planning_.exchange(true)) return showStatus("Plan: a plan is running");
  if (editor_plan_thread_.joinable()) editor_plan_thread_.join();  // finished: the flag was clear
  editor_plan_thread_ = std::thread([this] {
    std::string message;
    if (!planShownInstance("from the editor", message)) showStatus("Plan: " + message);
    editor_planning_ = false;
  });
}

void PlannerNode::newRandomInstance() {
  std::string why;
  const int objects = std::max(1, shownObjects());
  if (busy(why) || !generate(objects, editor_seed_, why)) return showStatus("New random instance: " + why);
  ++editor_seed_;
}

void PlannerNode::showStatus(const std::string& status) {
  std::lock_guard<std::mutex> lock(mutex_);
  status_ = status;
  publishScene(false);
}

// ---- instances ----

bool PlannerNode::load(const std::string& path, std::string& message) {
  if (path.empty()) {
    message = "instance_file is empty";
    return false;
  }
  try {
    setInstance(instanceFromFile(path));
  } catch (const std::exception& e) {  // InputError names the file and the key at fault
    message = e.what();
    return false;
  }
  message = "loaded " + path + " (" + std::to_string(shownObjects()) + " objects)";
  return true;
}

bool PlannerNode::generate(int objects, int seed, std::string& message) {
  if (!objectCountFits(objects, message)) return false;
  try {
    setInstance(shelf::generateInstance(scene_, objects, static_cast<unsigned>(seed)));
  } catch (const std::exception& e) {
    message = std::string("cannot draw an instance: ") + e.what();
    return false;
  }
  message = "generated " + std::to_string(objects) + " objects with seed " + std::to_string(seed);
  return true;
}

bool PlannerNode::objectCountFits(int objects, std::string& why) const {
  const int most = static_cast<int>(scene_.goal_cells.size());
  if (objects >= 1 && objects <= most) return true;
  why =
      "objects must be 1.." + std::to_string(most) + " (the scene has that many goals), got " + std::to_string(objects);
  return false;
}

void PlannerNode::setInstance(shelf::Instance instance) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string status = instance.source + ": " + std::to_string(instance.size()) + " objects";
  showInstance(std::move(instance), status);
  ROS_INFO("planner_node: showing %s", status.c_str());
}

void PlannerNode::showInstance(shelf::Instance instance, const std::string& status) {
  instance_ = std::move(instance);
  has_instance_ = true;
  playing_ = false;
  plan_.reset();
  buffers_.clear();
  plan_moves_.clear();
  if (editor_) editor_->show(instance_);
  state_.q = robot_->home();
  state_.objects = shelf::ObjectPlacement();
  for (const shelf::ObjectSpec& o : instance_.objects) state_.objects.positions.push_back(o.start);
  status_ = status;
  publishScene(true);
}

int PlannerNode::shownObjects() {
  std::lock_guard<std::mutex> lock(mutex_);
  return instance_.size();
}

bool PlannerNode::busy(std::string& why) const {
  if (!planning_) return false;
  why = "a plan is running; try again when it has finished";
  return true;
}

// ---- services ----

bool PlannerNode::onLoadInstance(shelf_rearrangement::LoadInstance::Request& req,
                                 shelf_rearrangement::LoadInstance::Response& res) {
  if (busy(res.message)) return res.success = false, true;
  res.success = load(req.instance_file, res.message);
  res.objects = res.success ? shownObjects() : 0;
  if (!res.success) ROS_WARN("planner_node: load_instance: %s", res.message.c_str());
  return true;
}

bool PlannerNode::onGenerateInstance(shelf_rearrangement::GenerateInstance::Request& req,
                                     shelf_rearrangement::GenerateInstance::Response& res) {
  if (busy(res.message)) return res.success = false, true;
  res.success = generate(req.objects, req.seed, res.message);
  res.objects = res.success ? shownObjects() : 0;
  if (!res.success) ROS_WARN("planner_node: generate_instance: %s", res.message.c_str());
  return true;
}

bool PlannerNode::onPlan(shelf_rearrangement::Plan::Request& req, shelf_rearrangement::Plan::Response& res) {
  res.success = false;
  PlanJob job;
  job.instance_file = req.instance_file;
  job.objects = req.objects;
  job.seed = req.seed;
  job.method = req.method;
  job.local_only = req.local_only;
  job.time_limit = req.time_limit;
  if (!checkJob(job, res.message)) return true;
  const std::shared_ptr<shelf::RearrangementPlanner> planner = readyPlanner(res.message);
  if (planner) runPlanJob(job, *planner, res);
  return true;
}

bool PlannerNode::onExecute(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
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
  std::snprintf(text, sizeof text, "playing back %zu points over %.2f s", plan_->samples().size(), plan_->duration());
  res.message = text;
  ROS_INFO("planner_node: %s", text);
  return true;
}

// ---- the steps of ~plan ----

bool PlannerNode::checkJob(PlanJob& job, std::string& why) const {
  const std::string asked = job.method.empty() ? params_.method : job.method;
  job.method = shelf::monotoneSolverName(asked);
  if (job.method.empty()) {
    why = "unknown method '" + asked + "' (CIRS, DFSDP or mRS)";
    return false;
  }
  if (job.time_limit < 0) {
    why = "time_limit must be >= 0 (0 takes the scene's default)";
    return false;
  }
  return true;
}

std::shared_ptr<shelf::RearrangementPlanner> PlannerNode::readyPlanner(std::string& why) {
  std::lock_guard<std::mutex> lock(planner_mutex_);
  if (!planner_)
    why = planner_error_.empty() ? "the planner is still loading its roadmap; try again shortly" : planner_error_;
  return planner_;
}

void PlannerNode::runPlanJob(const PlanJob& job, shelf::RearrangementPlanner& planner,
                             shelf_rearrangement::Plan::Response& res) {
  const auto t_call = Clock::now();
  res.success = false;
  if (planning_.exchange(true)) {
    res.message = "a plan is already running; one at a time";
    return;
  }
  // Runs after the plan's locals are freed: their pages (several MB for a plan) go back to the
  // system, so an idle node holds what it keeps rather than its largest plan so far.
  struct EndOfPlan {
    std::atomic<bool>& flag;
    ~EndOfPlan() {
      malloc_trim(0);
      flag = false;
    }
  } end_of_plan{planning_};

  shelf::Instance instance;
  if (!requestedInstance(job, instance, res.message)) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    showInstance(instance, job.method + ": planning " + std::to_string(instance.size()) + " objects...");
  }
  const auto t_lib = Clock::now();
  const shelf::PlanResult result = runPlanner(planner, instance, job);
  const double lib_secs = secondsSince(t_lib);

  static const std::vector<shelf::TrajectorySample> kUntimed;
  std::string timing_error;
  std::shared_ptr<const shelf::Playback> playback;
  if (result.solved() && job.cancel && *job.cancel)
    timing_error = "cancelled";  // no playback wanted
  else if (result.solved())
    playback = timePlan(planner, result, instance, timing_error);
  fillPlanResponse(result, job.method, playback ? playback->samples() : kUntimed, timing_error, names_, res);
  showPlanOutcome(result, job.method, playback, res);
  if (res.success) {
    const double total = secondsSince(t_call);
    ROS_INFO("planner_node: %s; library %.3f s, service overhead %.1f ms, trajectory %zu points over %.2f s",
             planSummary(result, job.method).c_str(), lib_secs, 1000.0 * (total - lib_secs), playback->samples().size(),
             playback->duration());
  }
}

// The instance to plan: the one given, a file, a drawn one, or the one shown now.
bool PlannerNode::requestedInstance(const PlanJob& job, shelf::Instance& instance, std::string& why) {
  if (job.has_instance) {
    instance = job.instance;
    return true;
  }
  try {
    if (!job.instance_file.empty()) {
      instance = instanceFromFile(job.instance_file);
      return true;
    }
    if (job.objects != 0) {
      if (!objectCountFits(job.objects, why)) return false;
      instance = shelf::generateInstance(scene_, job.objects, static_cast<unsigned>(job.seed));
      return true;
    }
  } catch (const std::exception& e) {
    why = e.what();
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_instance_) {
    why = "no instance: give instance_file or objects";
    return false;
  }
  instance = instance_;
  return true;
}

shelf::PlanResult PlannerNode::runPlanner(shelf::RearrangementPlanner& planner, const shelf::Instance& instance,
                                          const PlanJob& job) {
  shelf::PlanRequest request;
  request.method = job.method;
  request.local_only = job.local_only;
  // A request's 0 takes ~time_limit, and that parameter's 0 the scene's.
  request.time_limit = job.time_limit > 0       ? job.time_limit
                       : params_.time_limit > 0 ? params_.time_limit
                                                : config_.planner.time_limit;
  request.seed = config_.planner.seed;
  request.on_progress = job.on_progress;
  request.cancel = job.cancel;
  ROS_INFO("planner_node: planning %s with %s (limit %.0f s%s)", instance.source.c_str(), job.method.c_str(),
           request.time_limit, request.local_only ? ", local only" : "");
  try {
    return planner.plan(instance, request);
  } catch (const std::exception& e) {
    shelf::PlanResult failed;
    failed.message = std::string("planner error: ") + e.what();
    return failed;
  }
}

std::shared_ptr<const shelf::Playback> PlannerNode::timePlan(const shelf::RearrangementPlanner& planner,
                                                             const shelf::PlanResult& result,
                                                             const shelf::Instance& instance, std::string& why) {
  std::vector<shelf::TrajectorySample> samples;
  try {
    samples = planner.timeParameterize(result.solution);
  } catch (const std::exception& e) {
    why = std::string("the plan could not be timed: ") + e.what();
    return nullptr;
  }
  auto playback = std::make_shared<shelf::Playback>();
  if (!shelf::Playback::build(result.solution, std::move(samples), instance, *playback, why)) {
    ROS_ERROR("planner_node: %s", why.c_str());
    return nullptr;
  }
  return playback;
}

// What the node shows after a plan: why there is none, or the plan on ~trajectory and ready for
// ~execute, with its buffer cells in the scene. A plan that could not be timed leaves all as it was.
void PlannerNode::showPlanOutcome(const shelf::PlanResult& result, const std::string& method,
                                  std::shared_ptr<const shelf::Playback> playback,
                                  const shelf_rearrangement::Plan::Response& res) {
  if (!result.solved()) {
    std::lock_guard<std::mutex> lock(mutex_);
    status_ = method + ": no plan (" + res.message + ")";
    publishScene(false);
    ROS_WARN("planner_node: plan failed: %s", res.message.c_str());
    return;
  }
  if (!playback) return;
  trajectory_pub_.publish(res.trajectory);
  std::vector<int> buffers = result.buffer_cells;
  std::sort(buffers.begin(), buffers.end());
  buffers.erase(std::unique(buffers.begin(), buffers.end()), buffers.end());
  std::lock_guard<std::mutex> lock(mutex_);
  // The carried marker must leave from where the object stood and arrive over its target cell.
  for (const shelf::Playback::CarryOffset& c : playback->carryOffsets(scene_, config_.grasp, *kin_))
    if (c.at_pick > 0.01 || c.at_place > 0.01)
      ROS_WARN("planner_node: carried object %d is shown %.3f m off at the pick and %.3f m at the place", c.object,
               c.at_pick, c.at_place);
  plan_moves_ = plannedMoves(result.solution, instance_, scene_);  // instance_ is the one planned
  status_ = planStatusText(result, method, playback->duration());
  plan_ = std::move(playback);
  buffers_ = std::move(buffers);
  publishScene(false);
}

// ---- playback and publishing (mutex_ held) ----

void PlannerNode::startPlayback() {
  playing_ = true;
  play_start_ = ros::WallTime::now();
  plan_->stateAt(0.0, scene_, config_.grasp, *kin_, state_);
}

void PlannerNode::advancePlayback() {
  const double t = params_.playback_rate * (ros::WallTime::now() - play_start_).toSec();
  const int was_held = state_.objects.held;
  plan_->stateAt(t, scene_, config_.grasp, *kin_, state_);
  const int held = state_.objects.held;
  if (held >= 0 && held != was_held)
    ROS_INFO("planner_node: playback %.1f s: carrying object %d", t, instance_.objects[held].id);
  if (t >= plan_->duration()) {
    if (!params_.loop_playback) {
      playing_ = false;
      ROS_INFO("planner_node: playback finished");
    } else if (t >= plan_->duration() + 2.0 * params_.playback_rate) {  // hold the end a moment, then again
      startPlayback();
    }
  }
  publishScene(false);
}

void PlannerNode::publishScene(bool delete_all) {
  SceneView v;
  v.scene = &scene_;
  v.instance = has_instance_ ? &instance_ : nullptr;
  v.objects = state_.objects;
  v.buffer_cells = buffers_;
  v.plan_moves = plan_moves_;
  v.status = status_;
  v.frame_id = config_.robot.base_link;
  scene_pub_.publish(buildSceneMarkers(v, delete_all));
}

void PlannerNode::onTimer(const ros::TimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (playing_ && plan_) advancePlayback();
  fillJointState(state_.q, ros::Time::now(), names_, joint_state_);
  joint_pub_.publish(joint_state_);
  publishObjectFrames();
}

}  // namespace shelf_ros
