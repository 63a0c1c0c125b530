#pragma once
#include <string>
#include <utility>
#include <vector>

namespace shelf {

class YamlReader;

// The robot (section robot:, and motion.max_joint_acceleration): its URDF, the planning chain and
// the per-joint values the URDF does not give. No defaults: every value belongs to one robot.
struct RobotSettings {
  std::string source_file;  // the config file these were read from, named by errors
  std::string urdf_path;    // resolved (absolute or relative to the working folder)
  std::string base_link;
  std::string tool_link;
  std::vector<std::string> planning_joints;
  std::vector<double> home;
  std::vector<std::pair<std::string, std::string>> disabled_collision_pairs;
  // rad/s² per planning joint, for trajectory timing (a URDF has no acceleration limits).
  std::vector<double> max_joint_acceleration;
};

// Inverse kinematics (section ik:): orocos-kdl's LMA solver from a seed, then random restarts.
struct IkSettings {
  int restarts = 30;  // random seeds tried after the given one
  int max_iterations = 200;
  double position_tolerance = 5e-4;     // m
  double orientation_tolerance = 5e-3;  // rad
};

// The readers of these sections; they throw InputError naming the file and key.
RobotSettings readRobotSettings(const YamlReader& root);
IkSettings readIkSettings(const YamlReader& root);

}  // namespace shelf
