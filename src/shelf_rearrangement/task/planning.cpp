#include "shelf_rearrangement/task/planning.h"

#include <chrono>

#include "shelf_rearrangement/motion/manipulation_planner.h"
#include "shelf_rearrangement/task/monotone_solver.h"
#include "shelf_rearrangement/task/perts.h"
#include "shelf_rearrangement/task/solution_validator.h"
#include "shelf_rearrangement/util/input_error.h"

namespace shelf {

RearrangementPlanner::RearrangementPlanner(const Config& config, std::shared_ptr<const RobotModel> robot, Log log,
                                           const std::string& cache_path)
    : config_(config), robot_(std::move(robot)) {
  roadmap_ = loadOrBuildRoadmap(config_.roadmapInputs(), robot_,
                                cache_path.empty() ? defaultCachePath(config_.roadmap) : cache_path, false, 0, log,
                                roadmap_info_);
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

PlanResult RearrangementPlanner::plan(const Instance& instance, const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  const Deadline deadline = Deadline::in(request.time_limit);
  ManipulationPlanner oracle(roadmap_, *world_, config_.manipulation(), instance, request.seed, statics_);
  oracle.setLabeled(request.labeled);
  std::unique_ptr<MonotoneSolver> solver = makeMonotoneSolver(request.method, oracle);
  if (!solver) throw InputError("request", "method", "unknown method '" + request.method + "' (CIRS, DFSDP or mRS)");

  PlanResult r;
  r.objects = instance.size();
  r.method = request.local_only ? std::string(solver->name()) : "PERTS(" + std::string(solver->name()) + ")";
  const Arrangement start = Arrangement::start(instance), goal = Arrangement::goal(instance);
  // An object that no grasp reaches where it stands or at its goal can never be moved: say so
  // at once rather than search until the time limit.
  for (int k = 0; k < instance.size(); ++k) {
    if (start.where[k] == goal.where[k]) continue;
    const ObjectSpec& o = instance.objects[k];
    const bool at_start = oracle.graspsAt(k, start.where[k], deadline).grasps.empty();
    if (deadline.expired()) {  // grasps cut short prove nothing
      r.message = "time limit reached";
      r.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    }
    if (at_start || oracle.graspsAt(k, goal.where[k]).grasps.empty()) {
      const Eigen::Vector2d p = at_start ? o.start : o.goal;
      r.unsolvable = true;
      r.message = "object " + std::to_string(o.id) + " has no grasp " + (at_start ? "where it stands" : "at its goal") +
                  " (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + "): no plan exists";
      r.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    }
  }
  bool found = false;
  if (request.local_only) {
    SearchTree tree;
    const int root = tree.addRoot(start, oracle.home());
    const SolveResult s = solver->solve(tree, root, goal, deadline);
    found = s.solved;
    if (found) r.solution = tree.traceBack(s.goal_node);
    r.moves_tried = s.moves_tried;
    r.pruned_moves = s.pruned_moves;
    r.message = found ? "solved monotonically" : (s.timed_out ? "time limit reached" : "no monotone solution");
  } else {
    Perts perts(config_.scene, instance, oracle, *solver, config_.planner, request.seed);
    const PertsResult p = perts.solve(start, goal, oracle.home(), deadline);
    found = p.solved;
    if (found) r.solution = p.solution;
    r.moves_tried = p.moves_tried;
    r.pruned_moves = p.pruned_moves;
    r.buffers_dropped = p.buffers_dropped;
    r.buffer_lower_bound = p.buffer_lower_bound;
    if (p.solved) r.first_plan_buffers = p.first_plan_buffers;
    r.model_plan_buffers = p.model_plan_buffers;
    r.model_conflicts = p.model_conflicts;
    r.model_buffer_bound = p.model_buffer_bound;
    r.unsolvable = p.buffer_lower_bound == BufferBound::kUnreachable;
    r.message = found          ? "solved"
                : r.unsolvable ? "no plan exists: in every order of moves some grasp stays blocked (PERTS's buffer bound)"
                : p.timed_out  ? "time limit reached"
                               : "search exhausted without a solution";
  }
  if (found) oracle.smooth(r.solution, start, deadline);
  r.stats = oracle.stats();
  r.planning_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.found = found;
  if (found) {
    const ValidationReport v = validateSolution(config_.scene, config_.grasp, config_.validator, robot_, instance,
                                                r.solution);
    r.validated = v.valid;
    r.solved = v.valid;
    if (!v.valid) r.message = "planner's solution rejected by the validator: " + v.message;
    r.actions = static_cast<int>(r.solution.motions.size());
    r.buffers = r.solution.buffers(instance.size());
    if (r.solved) {
      const std::vector<TimedPoint> timed = timeParameterize(r.solution);
      r.execution_seconds = timed.empty() ? 0.0 : timed.back().t;
    }
    for (const Motion& m : r.solution.motions) {
      r.order.push_back(instance.objects[m.object].id);
      if (m.to != instance.objects[m.object].goal_cell) r.buffer_cells.push_back(m.to);
    }
  }
  return r;
}

std::vector<RearrangementPlanner::TimedPoint> RearrangementPlanner::timeParameterize(const Solution& s) const {
  return shelf::timeParameterize(s, timingLimits(config_.motion, *robot_));
}

}  // namespace shelf
