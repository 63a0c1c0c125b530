#include "shelf_rearrangement/task/planning.h"

#include <chrono>
#include <cmath>

#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/perts.h"
#include "shelf_rearrangement/util/input_error.h"
#include "shelf_rearrangement/validation/solution_validator.h"

namespace shelf {

RearrangementPlanner::RearrangementPlanner(const Config& config, std::shared_ptr<const RobotModel> robot, Log log,
                                           const std::string& cache_path)
    : config_(config), robot_(std::move(robot)) {
  roadmap_ = loadOrBuildRoadmap(config_.roadmapInputs(), robot_,
                                cache_path.empty() ? defaultCachePath(config_.roadmapInputs(), *robot_) : cache_path,
                                false, 0, log, roadmap_info_);
  world_ = std::make_unique<CollisionWorld>(config_.scene, robot_, config_.ik);
  statics_ = std::make_shared<StaticEdgeVerdicts>(roadmap_.edgeCount());
}

RearrangementPlanner::RearrangementPlanner(const Config& config, std::shared_ptr<const RobotModel> robot,
                                           LabeledRoadmap roadmap)
    : config_(config), robot_(std::move(robot)), roadmap_(std::move(roadmap)) {
  world_ = std::make_unique<CollisionWorld>(config_.scene, robot_, config_.ik);
  statics_ = std::make_shared<StaticEdgeVerdicts>(roadmap_.edgeCount());
}

RearrangementPlanner::~RearrangementPlanner() = default;

namespace {

constexpr const char* kTimeLimitReached = "time limit reached";
constexpr const char* kCancelled = "cancelled";

// An object that no grasp reaches where it stands or at its goal can never be moved: says so at
// once rather than search until the time limit. False with r's status and message set when an
// object has no grasp, or when the deadline cut the grasps short (they then prove nothing).
bool everyObjectGraspable(const Instance& instance, const Arrangement& start, const Arrangement& goal,
                          ManipulationPlanner& oracle, const Deadline& deadline, PlanResult& r) {
  for (int k = 0; k < instance.size(); ++k) {
    if (start.where[k] == goal.where[k]) continue;
    const ObjectSpec& o = instance.objects[k];
    const bool at_start = oracle.graspsAt(k, start.where[k], deadline).grasps.empty();
    if (deadline.expired()) {
      r.status = PlanStatus::TimeLimit;
      r.message = kTimeLimitReached;
      return false;
    }
    if (at_start || oracle.graspsAt(k, goal.where[k]).grasps.empty()) {
      const Eigen::Vector2d p = at_start ? o.start : o.goal;
      r.status = at_start ? PlanStatus::NoGraspAtStart : PlanStatus::NoGraspAtGoal;
      r.message = "object " + std::to_string(o.id) + " has no grasp " + (at_start ? "where it stands" : "at its goal") +
                  " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + "): no plan exists";
      return false;
    }
  }
  return true;
}

// The monotone solver alone. Solved here means found; the validator has the last word.
void planMonotone(MonotoneSolver& solver, const JointVector& home, const Arrangement& start, const Arrangement& goal,
                  const Deadline& deadline, PlanResult& r) {
  SearchTree tree;
  const int root = tree.addRoot(start, home);
  const SolveResult s = solver.solve(tree, root, goal, deadline);
  if (s.solved) r.solution = tree.traceBack(s.goal_node);
  r.stats.moves_tried = s.moves_tried;
  r.stats.pruned_moves = s.pruned_moves;
  r.status = s.solved ? PlanStatus::Solved : s.timed_out ? PlanStatus::TimeLimit : PlanStatus::NoMonotonePlan;
  r.message = s.solved ? "solved monotonically" : s.timed_out ? kTimeLimitReached : "no monotone solution";
}

// PERTS over the monotone solver. Solved here means found; the validator has the last word.
void planWithPerts(const Config& config, const Instance& instance, const PlanRequest& request, MonotoneSolver& solver,
                   ManipulationPlanner& oracle, const Deadline& deadline, ProgressReporter& progress, PlanResult& r) {
  Perts perts(config.scene, instance, oracle, solver, config.planner, request.seed);
  perts.setProgress(&progress);
  PertsResult p = perts.solve(Arrangement::start(instance), Arrangement::goal(instance), oracle.home(), deadline);
  r.solution = std::move(p.solution);
  r.stats = p.stats;
  r.status = p.status;
  r.message = p.status == PlanStatus::Solved ? "solved"
              : p.status == PlanStatus::BlockedInEveryOrder
                  ? "no plan exists: in every order of moves some grasp stays blocked (PERTS's buffer bound)"
              : p.status == PlanStatus::TimeLimit ? kTimeLimitReached
                                                  : "search exhausted without a solution";
}

}  // namespace

PlanResult RearrangementPlanner::plan(const Instance& instance, const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const Deadline deadline = Deadline::in(request.time_limit).cancelledBy(request.cancel);
  ProgressReporter progress(request.on_progress);
  ManipulationPlanner oracle(roadmap_, *world_, config_.manipulation(), instance, request.seed, statics_);
  oracle.setLabeled(request.labeled);
  std::unique_ptr<MonotoneSolver> solver = makeMonotoneSolver(request.method, oracle);
  if (!solver) throw InputError("request", "method", "unknown method '" + request.method + "' (CIRS, DFSDP or mRS)");
  solver->setProgress(&progress);
  progress.stage(PlanStage::MonotoneSearch);

  PlanResult r;
  r.objects = instance.size();
  r.method = request.local_only ? std::string(solver->name()) : "PERTS(" + std::string(solver->name()) + ")";
  const Arrangement start = Arrangement::start(instance), goal = Arrangement::goal(instance);
  if (!everyObjectGraspable(instance, start, goal, oracle, deadline, r)) {
    if (deadline.cancelled()) r.message = kCancelled;
    r.stats.planning_seconds = seconds();
    return r;
  }
  if (request.local_only)
    planMonotone(*solver, oracle.home(), start, goal, deadline, r);
  else
    planWithPerts(config_, instance, request, *solver, oracle, deadline, progress, r);
  if (r.status == PlanStatus::TimeLimit && deadline.cancelled()) r.message = kCancelled;
  const bool found = r.status == PlanStatus::Solved;
  if (found) {
    progress.stage(PlanStage::Improving);
    oracle.smooth(r.solution, start, deadline);
  }
  r.stats.motion = oracle.stats();
  r.stats.planning_seconds = seconds();
  if (found) {
    progress.stage(PlanStage::Validating);
    const double validation_from = seconds();
    validateAndDescribe(instance, Deadline::never().cancelledBy(request.cancel), r);
    r.stats.validation_seconds = seconds() - validation_from;
  }
  return r;
}

void RearrangementPlanner::validateAndDescribe(const Instance& instance, const Deadline& cancel, PlanResult& r) const {
  const ValidationReport v =
      validateSolution(config_.scene, config_.grasp, config_.validator, robot_, instance, r.solution, cancel);
  if (cancel.cancelled()) {
    r.status = PlanStatus::TimeLimit;
    r.message = kCancelled;
  } else if (!v.valid) {
    r.status = PlanStatus::Invalid;
    r.message = "planner's solution rejected by the validator: " + v.message;
  }
  r.stats.actions = static_cast<int>(r.solution.motions.size());
  r.stats.buffers = r.solution.buffers(instance.size());
  if (r.solved()) {
    const std::vector<TimedPoint> timed = timeParameterize(r.solution);
    r.stats.execution_seconds = timed.empty() ? 0.0 : timed.back().t;
    r.stats.max_held_tilt_deg = v.max_held_tilt / kDegToRad;
    if (std::isfinite(v.min_held_clearance)) r.stats.min_held_clearance_mm = v.min_held_clearance * 1000.0;
  }
  for (const Motion& m : r.solution.motions) {
    r.order.push_back(instance.objects[m.object].id);
    if (m.to != instance.objects[m.object].goal_cell) r.buffer_cells.push_back(m.to);
  }
}

std::vector<RearrangementPlanner::TimedPoint> RearrangementPlanner::timeParameterize(const Solution& s) const {
  return shelf::timeParameterize(s, timingLimits(config_.motion, *robot_));
}

}  // namespace shelf
