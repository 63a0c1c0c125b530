// Plans one small instance through shelf_rearrangement's public headers and exported library.
// Usage: plan_one ROADMAP_CACHE_FILE
#include <iostream>

#include "shelf_rearrangement/robot/robot_model.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/task/config.h"
#include "shelf_rearrangement/task/planning.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_one ROADMAP_CACHE_FILE\n";
    return 2;
  }
  shelf::Config config = shelf::loadConfig(shelf::defaultScenePath());
  config.roadmap.nodes = 300;  // builds in seconds
  const auto robot = shelf::RobotModel::load(config.robot);
  shelf::RearrangementPlanner planner(config, robot, {}, argv[1]);
  shelf::PlanRequest request;
  request.time_limit = 60;
  const shelf::PlanResult result = planner.plan(shelf::generateInstance(config.scene, 3, 1), request);
  std::cout << "scene " << config.scene.source_file << ": " << (result.solved() ? "solved" : "not solved") << ", "
            << result.stats.actions << " actions, validated " << (result.solved() ? "yes" : "no") << "\n";
  return result.solved() ? 0 : 1;
}
