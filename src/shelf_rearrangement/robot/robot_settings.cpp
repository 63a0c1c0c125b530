#include "shelf_rearrangement/robot/robot_settings.h"

#include "shelf_rearrangement/util/file_paths.h"
#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

RobotSettings readRobotSettings(const YamlReader& root) {
  RobotSettings s;
  const YamlReader r = root.child("robot");
  s.source_file = r.file();
  s.urdf_path = resolveRelative(r.fileOf("urdf"), r.text("urdf"));
  s.base_link = r.text("base_link");
  s.tool_link = r.text("tool_link");
  s.planning_joints = r.texts("planning_joints");
  if (s.planning_joints.empty()) r.fail("planning_joints", "must not be empty");
  const std::size_t dof = s.planning_joints.size();
  s.home = r.numbers("home", dof);
  if (r.has("disabled_collision_pairs")) {
    const YamlReader pairs = r.child("disabled_collision_pairs");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const YamlReader p = pairs.at(i);
      if (p.size() != 2) p.fail("", "expected [link_a, link_b]");
      const std::vector<std::string> names = p.asTexts();
      s.disabled_collision_pairs.emplace_back(names[0], names[1]);
    }
  }
  // One value for every joint, or one per planning joint.
  const YamlReader m = root.child("motion");
  s.max_joint_acceleration = m.child("max_joint_acceleration").isSequence()
                                 ? m.numbers("max_joint_acceleration", dof)
                                 : std::vector<double>(dof, m.number("max_joint_acceleration"));
  for (double a : s.max_joint_acceleration)
    if (!(a > 0.0)) m.fail("max_joint_acceleration", "must be positive (rad/s^2)");
  return s;
}

IkSettings readIkSettings(const YamlReader& root) {
  const YamlReader ik = root.child("ik");
  IkSettings s;
  s.restarts = ik.integer("restarts");
  s.max_iterations = ik.integer("max_iterations");
  s.position_tolerance = ik.number("position_tolerance");
  s.orientation_tolerance = ik.number("orientation_tolerance");
  if (s.restarts < 0) ik.fail("restarts", "must not be negative");
  if (s.max_iterations <= 0) ik.fail("max_iterations", "must be positive");
  return s;
}

}  // namespace shelf
