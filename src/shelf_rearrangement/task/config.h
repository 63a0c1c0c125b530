#pragma once
#include <string>

#include "shelf_rearrangement/collision/collision_settings.h"
#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/motion/motion_settings.h"
#include "shelf_rearrangement/roadmap/roadmap_settings.h"
#include "shelf_rearrangement/robot/robot_settings.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/task/planner_settings.h"
#include "shelf_rearrangement/validation/validator_settings.h"

namespace shelf {

// Everything one config file (config/shelf_scene.yaml) holds: the scene and, per layer, the plain
// settings struct that layer's components take. Each part has its reader in its own layer;
// sections split between layers where the file groups keys by topic rather than by user:
//   shelf, objects, grid, goals, start_sampling        Scene (scene/)
//   robot, motion.max_joint_acceleration              RobotSettings (robot/)
//   ik                                                IkSettings (robot/)
//   collision, motion.check_step_deg                  CollisionSettings (collision/)
//   grasp                                             GraspSettings (grasps/)
//   roadmap                                           RoadmapSettings (roadmap/)
//   motion.connect_neighbours, .max_lazy_repairs      RoadmapQuerySettings (roadmap/)
//   motion, the other keys                            MotionSettings (motion/)
//   planner                                           PlannerSettings (task/)
//   validator                                         ValidatorSettings (task/)
// The C++ defaults of the settings structs are the shipped file's values (RobotSettings, tied to
// one robot, has none).
struct Config {
  Scene scene;
  RobotSettings robot;
  IkSettings ik;
  CollisionSettings collision;
  GraspSettings grasp;
  RoadmapSettings roadmap;
  RoadmapQuerySettings roadmap_query;
  MotionSettings motion;
  PlannerSettings planner;
  ValidatorSettings validator;

  // Views for the components that take several layers' settings; they refer into this config.
  RoadmapInputs roadmapInputs() const { return {scene, ik, collision, grasp, roadmap}; }
  ManipulationSettings manipulation() const { return {collision, grasp, roadmap_query, motion}; }
};

// Reads and checks a config file. Throws InputError naming the file and key on bad input, a key
// no reader asked for included.
Config loadConfig(const std::string& path);

}  // namespace shelf
