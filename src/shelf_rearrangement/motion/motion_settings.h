#pragma once
#include "shelf_rearrangement/collision/collision_settings.h"
#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/roadmap/roadmap_settings.h"

namespace shelf {

class YamlReader;

// One pick-and-place and its trajectory (the motion layer's keys of section motion:).
struct MotionSettings {
  int shortcut_iterations = 40;  // shortcut attempts per path of a finished plan
  // Trajectory timing (motion/time_parameterization): the fraction of the URDF's velocity limits
  // used, and the rate at which the timed trajectory is sampled at least.
  double velocity_scale = 0.5;
  double trajectory_rate = 50.0;  // Hz
  // Thorough moves (ManipulationPlanner::setThorough): a roadmap query that fails is asked
  // again of the sampling planner, with this many samples, at most this many times a move.
  long sampling_samples = 20000;
  int sampling_queries_per_move = 4;
};

// What a ManipulationPlanner is told: its own settings and those of the parts it drives (the
// grasps of off-grid starts, the roadmap queries and their exact checks).
struct ManipulationSettings {
  const CollisionSettings& collision;
  const GraspSettings& grasp;
  const RoadmapQuerySettings& roadmap_query;
  const MotionSettings& motion;
};

// Throws InputError naming the file and key.
MotionSettings readMotionSettings(const YamlReader& root);

}  // namespace shelf
