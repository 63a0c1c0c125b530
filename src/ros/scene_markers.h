#pragma once
// Turns the library's scene, instance and object positions into RViz markers. No node state
// here: the node decides what to show, this file only draws it.
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <string>
#include <vector>

#include "shelf_rearrangement/motion/playback.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

struct SceneView {
  const shelf::Scene* scene = nullptr;
  const shelf::Instance* instance = nullptr;  // may be null: shelf and grid only
  shelf::ObjectPlacement objects;             // where the objects are now (none given: at their starts)
  std::vector<int> buffer_cells;              // cells the plan uses as buffers
  std::string status;
  std::string frame_id = "base_link";
};

// Namespaces and ids are stable: shelf (obstacle index), objects (object id), goals (object id),
// grid (0), buffers (cell index), status (0). With `delete_all`, a DELETEALL marker comes first.
visualization_msgs::MarkerArray buildSceneMarkers(const SceneView& view, bool delete_all);

// Colour of the goal column `col` of `cols` (a hue wheel), as r, g, b in 0..1.
std::array<float, 3> columnColour(int col, int cols);

}  // namespace shelf_ros
