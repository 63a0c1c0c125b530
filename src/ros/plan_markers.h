#pragma once
// A solved plan as the scene shows it beside its playback: one entry per action, numbered in
// the order the robot makes them, and the status line. No node state; scene_markers.h draws it.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/planning.h"

namespace shelf_ros {

// One pick-and-place of a plan, on the shelf floor.
struct PlannedMove {
  int object_id = -1;
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
  std::string from_name, to_name;  // "start", "buffer c<cell>" or "goal c<cell>"
  bool to_buffer = false;          // put down on a cell that is not the object's goal
};

// The moves of `solution`, a plan of `instance`, in order.
std::vector<PlannedMove> plannedMoves(const shelf::Solution& solution, const shelf::Instance& instance,
                                      const shelf::Scene& scene);

// The scene's status text for a solved plan: planSummary's counts (actions, buffers, planning
// seconds); on a second line the buffer cells used and the trajectory's duration.
std::string planStatusText(const shelf::PlanResult& result, const std::string& method, double execution_seconds);

}  // namespace shelf_ros
