#pragma once
#include <map>
#include <string>

#include "shelf_rearrangement/roadmap/labeled_roadmap.h"
#include "shelf_rearrangement/task/config.h"

namespace shelf {

// Micro-benchmarks of the motion layer on random queries in `objects`-object arrangements (objects
// at their starts or goals at random): medians in microseconds (move in milliseconds), keyed
// astar_labeled_us_median, astar_nonlabeled_us_median, collision_check_us_median,
// ik_us_median, move_ms_median, buffer_bound_ms_median (PERTS's lower bound on buffers, built
// for the instance), straight_motion_check_us_median (one exact check of a straight motion
// across the shelf at the check step; _clear_: of those that pass with no object standing), plus
// counts and success fractions; roadmap_load_ms_median: loading the roadmap's cache file at
// `cache_path` (checked and indexed, as a planner does), over a few loads.
std::map<std::string, double> runMicroBenchmarks(const Config& setup, std::shared_ptr<const RobotModel> robot,
                                                 const LabeledRoadmap& roadmap, const std::string& cache_path,
                                                 int samples, unsigned seed, int objects);

}  // namespace shelf
