#pragma once
// Turns the library's scene, instance and object positions into RViz markers. No node state
// here: the node decides what to show, this file only draws it.
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

// What the objects look like right now: each object stands at an (x, y) on the shelf surface,
// or is held (then `held_pose` is the full cylinder's centre pose in the base frame).
struct ObjectDisplay {
  std::vector<Eigen::Vector2d> positions;  // per object (instance order)
  int held = -1;                           // index of the carried object, -1: none
  Eigen::Isometry3d held_pose = Eigen::Isometry3d::Identity();
};

struct SceneView {
  const shelf::Scene* scene = nullptr;
  const shelf::Instance* instance = nullptr;  // may be null: shelf and grid only
  ObjectDisplay objects;
  std::vector<int> buffer_cells;  // cells the plan uses as buffers
  std::string status;
  std::string frame_id = "base_link";
};

// Namespaces and ids are stable: shelf (obstacle index), objects (object id), goals (object id),
// grid (0), buffers (cell index), status (0). With `delete_all`, a DELETEALL marker comes first.
visualization_msgs::MarkerArray buildSceneMarkers(const SceneView& view, bool delete_all);

// Pose of a carried object's cylinder centre given the tool pose, by the grasp rule (the tool's
// up axis along the cylinder axis, the tool point `below_top` under its top).
Eigen::Isometry3d heldObjectPose(const shelf::Scene& scene, const shelf::GraspSettings& grasp,
                                 const Eigen::Isometry3d& tool_pose);

// Colour of the goal column `col` of `cols` (a hue wheel), as r, g, b in 0..1.
std::array<float, 3> columnColour(int col, int cols);

}  // namespace shelf_ros
