#pragma once
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/motion/time_parameterization.h"
#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/roadmap/roadmap_planner.h"
#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/task/plan_progress.h"
#include "shelf_rearrangement/task/plan_statistics.h"
#include "shelf_rearrangement/task/plan_status.h"

namespace shelf {

struct PlanRequest {
  std::string method = "CIRS";  // local solver: CIRS, DFSDP, mRS
  bool local_only = false;      // the monotone solver alone (no buffers)
  bool labeled = true;          // false: the paper's non-labeled baseline on the same roadmap
  double time_limit = 180.0;    // seconds
  unsigned seed = 1;
  // Optional hooks for a front end that runs plan() on a thread of its own: the stages and
  // counters as they change (on the planning thread), and a flag that, once true, stops the
  // search where it polls its deadline (the result then says "cancelled").
  ProgressReporter::Callback on_progress;
  const std::atomic<bool>* cancel = nullptr;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Error;  // set on every path of plan()
  std::string message;  // the status for people, naming what it found (the object, the validator's finding)
  std::string method;   // e.g. "PERTS(CIRS)" or "CIRS"
  int objects = 0;
  PlanStatistics stats;
  std::vector<int> order;         // object ids, one per action
  std::vector<int> buffer_cells;  // cells used as buffers
  Solution solution;
  bool solved() const { return status == PlanStatus::Solved; }  // a plan the validator passed
  bool found() const { return planFound(status); }              // a plan, valid or not
  bool unsolvable() const { return provedUnsolvable(status); }
};

// One plan as the JSON line of `rearrange plan --json` gives it: f(key, value) per field, in
// order: the outcome, the request, the figures (PlanStatistics::forEachField), the order of moves,
// how the roadmap was had (its seconds: loading or building it, before the request).
template <class F>
void forEachPlanField(const PlanResult& r, const PlanRequest& request, const RoadmapBuildInfo& roadmap, F&& f) {
  f("solved", r.solved());
  f("validated", r.solved());
  f("unsolvable", r.unsolvable());
  f("message", r.message);
  f("method", r.method);
  f("labeled", request.labeled);
  f("objects", r.objects);
  r.stats.forEachField([&](const char* key, const char* /*column*/, const auto& value) { f(key, value); });
  f("ordering", r.order);
  f("roadmap_loaded_from_cache", roadmap.loaded_from_cache);
  f("roadmap_seconds", roadmap.seconds);
}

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
  // Validates the plan found (Invalid when the validator rejects it, TimeLimit when `cancel`
  // stops it) and fills the figures of the plan: actions, buffers, order, buffer cells and,
  // when solved, its execution time.
  void validateAndDescribe(const Instance& instance, const Deadline& cancel, PlanResult& r) const;

  const Config& config_;
  std::shared_ptr<const RobotModel> robot_;
  LabeledRoadmap roadmap_;
  RoadmapBuildInfo roadmap_info_;
  std::unique_ptr<CollisionWorld> world_;
  std::shared_ptr<StaticEdgeVerdicts> statics_;  // kept across plans: they hold for every instance
};

}  // namespace shelf
