#pragma once
#include <Eigen/Core>
#include <vector>

#include "shelf_rearrangement/collision/held_object.h"
#include "shelf_rearrangement/scene/scene.h"
#include "shelf_rearrangement/util/units.h"

namespace shelf {

class YamlReader;

// The side-grasp rule (section grasp:): the tool approaches horizontally from each yaw, its up
// axis along the cylinder's axis, and closes on the axis `below_top` under the object's top. It
// then lifts the object straight up by `lift_height` before it carries it anywhere (and lowers it
// straight down at its place), so that a carried object never drags on the surface. The default
// clears the 2 mm safety margin plus what the carried object's lowest point sinks below its
// waypoints' height on joint-space motions (up to 1.7 mm measured, tilt included) with room to
// spare, and keeps the arm close to the grasp postures the roadmap was built around. Of the
// valid arm postures IK finds for a grasp, the first `postures` are compared and the one whose
// motions touch the fewest cells is kept (the others differ in the elbow and wrist, and a
// posture that reaches over fewer neighbours constrains the order less).
struct GraspSettings {
  std::vector<double> approach_yaws = {0 * kDegToRad,   15 * kDegToRad, -15 * kDegToRad, 30 * kDegToRad,
                                       -30 * kDegToRad, 45 * kDegToRad, -45 * kDegToRad};  // rad, from +x
  double below_top = 0.03;                                                                 // m
  double pregrasp_distance = 0.05;                                                         // m back along the approach
  double lift_height = 0.01;                                                               // m
  Eigen::Vector3d tool_up_axis = Eigen::Vector3d::UnitX();                                 // unit, in the tool frame
  int postures = 1;                                                                        // compared per yaw
};

// Height of the tool point when it grasps an object standing on the scene's surface.
double graspZ(const Scene& scene, const GraspSettings& grasp);
// The tool pose of the grasp of an object standing at xy from `yaw`, `back` along the approach
// (the pre-grasp distance, or 0) and `up` above the grasp height (the lift height, or 0).
Eigen::Isometry3d graspToolPose(const Scene& scene, const GraspSettings& grasp, const Eigen::Vector2d& xy, double yaw,
                                double back, double up);
// The object as this rule holds it: its axis along the tool's up axis, the tool point on the axis
// below_top under its top.
HeldObject standardHeldObject(const Scene& scene, const GraspSettings& grasp);

// Throws InputError naming the file and key (below_top is checked against the scene's objects).
GraspSettings readGraspSettings(const YamlReader& root, const Scene& scene);

}  // namespace shelf
