#include "shelf_rearrangement/grasps/grasp_settings.h"

#include <cmath>

#include "shelf_rearrangement/util/yaml_reader.h"

namespace shelf {

double graspZ(const Scene& scene, const GraspSettings& grasp) {
  return scene.surface_z + scene.object_height - grasp.below_top;
}

Eigen::Isometry3d graspToolPose(const Scene& scene, const GraspSettings& grasp, const Eigen::Vector2d& xy, double yaw,
                                double back, double up) {
  const Eigen::Vector3d approach(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d up_tool = grasp.tool_up_axis;
  const Eigen::Vector3d z_tool = Eigen::Vector3d::UnitZ();
  // Tool basis (up, z x up, z) maps to world (+z, approach x +z, approach).
  Eigen::Matrix3d tool, world;
  tool << up_tool, z_tool.cross(up_tool), z_tool;
  world << Eigen::Vector3d::UnitZ(), approach.cross(Eigen::Vector3d::UnitZ()), approach;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = world * tool.transpose();
  t.translation() = Eigen::Vector3d(xy.x(), xy.y(), graspZ(scene, grasp) + up) - back * approach;
  return t;
}

HeldObject standardHeldObject(const Scene& scene, const GraspSettings& grasp) {
  // In the tool frame the cylinder's axis is the up axis; its centre lies below the tool point
  // by the grasp height above the centre.
  const Eigen::Vector3d up = grasp.tool_up_axis;
  HeldObject h;
  h.tool_T_object.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), up).toRotationMatrix();
  h.tool_T_object.translation() = -(graspZ(scene, grasp) - scene.objectCenterZ()) * up;
  return h;
}

GraspSettings readGraspSettings(const YamlReader& root, const Scene& scene) {
  const YamlReader g = root.child("grasp");
  GraspSettings s;
  s.approach_yaws.clear();
  for (double deg : g.numbers("approach_yaws_deg")) s.approach_yaws.push_back(deg * kDegToRad);
  if (s.approach_yaws.empty()) g.fail("approach_yaws_deg", "must not be empty");
  s.below_top = g.number("below_top");
  s.pregrasp_distance = g.number("pregrasp_distance");
  s.lift_height = g.number("lift_height");
  s.tool_up_axis = g.vector3("tool_up_axis");
  if (s.tool_up_axis.norm() < 1e-9) g.fail("tool_up_axis", "must not be zero");
  s.tool_up_axis.normalize();
  s.postures = g.integerOr("postures", s.postures);
  if (s.postures < 1) g.fail("postures", "must be at least 1");
  g.requirePositive("pregrasp_distance", s.pregrasp_distance);
  g.requirePositive("lift_height", s.lift_height);
  if (!(s.below_top >= 0.0 && s.below_top < scene.object_height))
    g.fail("below_top", "must lie within the object's height");
  return s;
}

}  // namespace shelf
