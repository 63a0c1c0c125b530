#include "shelf_rearrangement/task/config.h"

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

Config loadConfig(const std::string& path) {
  const YamlReader root = YamlReader::parseFile(path);
  Config c;
  c.scene = readScene(root);
  c.robot = readRobotSettings(root);
  c.ik = readIkSettings(root);
  c.grasp = readGraspSettings(root, c.scene);
  c.roadmap = readRoadmapSettings(root);
  c.collision = readCollisionSettings(root);
  c.roadmap_query = readRoadmapQuerySettings(root);
  c.motion = readMotionSettings(root);
  c.planner = readPlannerSettings(root);
  c.validator = readValidatorSettings(root);
  c.validator.max_held_tilt = c.collision.max_held_tilt;  // one bound, checked by both
  root.rejectUnknownKeys();
  return c;
}

}  // namespace shelf
