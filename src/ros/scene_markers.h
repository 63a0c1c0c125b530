#pragma once
// Turns the library's scene, instance and object positions into RViz markers. No node state
// here: the node decides what to show, this file only draws it.
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <string>
#include <vector>

#include "plan_markers.h"
#include "shelf_rearrangement/motion/playback.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

struct SceneView {
  const shelf::Scene* scene = nullptr;
  const shelf::Instance* instance = nullptr;  // may be null: shelf and grid only
  shelf::ObjectPlacement objects;             // where the objects are now (none given: at their starts)
  std::vector<int> buffer_cells;              // cells the plan uses as buffers
  std::vector<PlannedMove> plan_moves;        // the plan's actions, drawn numbered; empty: no plan
  std::string status;
  std::string frame_id = "base_link";
};

// Namespaces and ids are stable: shelf (obstacle index), objects (object id), goals (object id),
// grid (0), buffers (cell index), plan_moves and plan_labels (action number, from 1), status (0). With `delete_all`, a
// DELETEALL marker comes first.
visualization_msgs::MarkerArray buildSceneMarkers(const SceneView& view, bool delete_all);

// Colour of the goal column `col` of `cols` (a hue wheel), as r, g, b in 0..1.
std::array<float, 3> columnColour(int col, int cols);

// Colours of the plan's actions (r, g, b): a move to the object's goal, a visit to a buffer.
constexpr std::array<float, 3> kGoalMoveColour = {0.35f, 0.85f, 1.0f};
constexpr std::array<float, 3> kBufferMoveColour = {1.0f, 0.55f, 0.0f};

}  // namespace shelf_ros
