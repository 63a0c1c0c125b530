#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/motion/time_parameterization.h"
#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf {

struct PlanRequest {
  std::string method = "CIRS";  // local solver: CIRS, DFSDP, mRS
  bool local_only = false;      // the monotone solver alone (no buffers)
  bool labeled = true;          // false: the paper's non-labeled baseline on the same roadmap
  double time_limit = 180.0;    // seconds
  unsigned seed = 1;
};

struct PlanResult {
  bool solved = false;     // a plan was found AND it passed the independent validator
  bool found = false;      // the planner returned a plan, valid or not
  bool validated = false;
  bool unsolvable = false;  // proved: an object no grasp reaches (message says which), or by PERTS's buffer bound
  std::string message;
  std::string method;      // e.g. "PERTS(CIRS)" or "CIRS"
  int objects = 0;
  int actions = 0;
  int buffers = 0;
  int buffers_dropped = 0;  // buffer visits PERTS removed from its first plan
  int buffer_lower_bound = -1;  // fewest buffers any plan needs (BufferBound; -1: not computed)
  // How PERTS got there: the buffers of its first plan and of the grasp model's plan (-1: none),
  // the failed moves the model learnt from, and the fewest buffers the model left possible (no
  // plan with fewer in it once those moves are left out; -1: the model was not searched).
  int first_plan_buffers = -1;
  int model_plan_buffers = -1;
  long model_conflicts = 0;
  int model_buffer_bound = -1;
  double planning_seconds = 0.0;
  double execution_seconds = 0.0;  // duration of the timed trajectory of a solved plan
  std::vector<int> order;  // object ids, one per action
  std::vector<int> buffer_cells;  // cells used as buffers
  Solution solution;
  MotionStats stats;
  long moves_tried = 0;
  long pruned_moves = 0;
};

// The whole pipeline behind every front end (CLI, ROS node, benchmarks): the roadmap (loaded
// from its cache or built), the motion layer, the chosen solver, PERTS, and the validator.
class RearrangementPlanner {
 public:
  using Log = std::function<void(const std::string&)>;
  // Loads or builds the roadmap at `cache_path` (empty: the config's default cache file). The
  // config must outlive the planner.
  RearrangementPlanner(const Config& config, std::shared_ptr<const RobotModel> robot, Log log = {},
                       const std::string& cache_path = "");
  RearrangementPlanner(const Config& config, std::shared_ptr<const RobotModel> robot, LabeledRoadmap roadmap);
  ~RearrangementPlanner();

  // Throws InputError for an unknown method; otherwise always returns (solved or not).
  PlanResult plan(const Instance& instance, const PlanRequest& request);

  // The solution timed within the robot's joint velocity and acceleration limits
  // (timingLimits), stopping at its corners; see motion/time_parameterization.h.
  using TimedPoint = TrajectorySample;
  std::vector<TimedPoint> timeParameterize(const Solution& solution) const;

  const Config& config() const { return config_; }
  const RobotModel& robot() const { return *robot_; }
  const LabeledRoadmap& roadmap() const { return roadmap_; }
  const RoadmapBuildInfo& roadmapInfo() const { return roadmap_info_; }

 private:
  const Config& config_;
  std::shared_ptr<const RobotModel> robot_;
  LabeledRoadmap roadmap_;
  RoadmapBuildInfo roadmap_info_;
  std::unique_ptr<CollisionWorld> world_;
  std::shared_ptr<StaticEdgeVerdicts> statics_;  // kept across plans: they hold for every instance
};

}  // namespace shelf
