#include "editor_markers.h"

#include <cmath>
#include <cstdlib>

#include "marker_parts.h"

namespace shelf_ros {
namespace {

const char kHandlePrefix[] = "object_";

void addMenu(visualization_msgs::InteractiveMarker& handle) {
  for (uint32_t id = 1; id <= kEditorCommands; ++id) {
    visualization_msgs::MenuEntry entry;
    entry.id = id;
    entry.parent_id = 0;  // top level
    entry.title = editorCommandTitle(static_cast<EditorCommand>(id));
    entry.command_type = visualization_msgs::MenuEntry::FEEDBACK;
    handle.menu_entries.push_back(entry);
  }
}

}  // namespace

const char* editorCommandTitle(EditorCommand command) {
  switch (command) {
    case EditorCommand::Plan: return "Plan";
    case EditorCommand::Execute: return "Execute";
    case EditorCommand::AddObject: return "Add object";
    case EditorCommand::RemoveObject: return "Remove object";
    case EditorCommand::NewRandomInstance: return "New random instance";
  }
  return "";
}

std::string handleName(int object_id) { return kHandlePrefix + std::to_string(object_id); }

int handleObjectId(const std::string& name) {
  const std::size_t prefix = sizeof kHandlePrefix - 1;
  if (name.compare(0, prefix, kHandlePrefix) != 0 || name.size() == prefix) return -1;
  char* end = nullptr;
  const long id = std::strtol(name.c_str() + prefix, &end, 10);
  return *end == '\0' && id >= 0 && id < 1000000 ? static_cast<int>(id) : -1;
}

visualization_msgs::InteractiveMarker objectHandle(const shelf::Scene& scene, const shelf::ObjectSpec& object,
                                                   const Eigen::Vector2d& xy, bool refused,
                                                   const std::string& frame_id) {
  visualization_msgs::InteractiveMarker handle;
  handle.header.frame_id = frame_id;
  handle.name = handleName(object.id);
  handle.description = "#" + std::to_string(object.id);
  handle.pose.position = point(xy.x(), xy.y(), scene.objectCenterZ());
  handle.pose.orientation.w = 1.0;
  handle.scale = static_cast<float>(2.0 * scene.object_radius + 0.06);

  visualization_msgs::InteractiveMarkerControl drag;
  drag.name = "move_on_floor";
  // The plane a MOVE_PLANE control moves in is normal to the control's x axis: turned onto z.
  drag.orientation.w = drag.orientation.y = std::sqrt(0.5);
  drag.interaction_mode = visualization_msgs::InteractiveMarkerControl::MOVE_PLANE;
  drag.always_visible = true;
  // A disc on the floor around the object's foot: what one grabs, clear of the object itself.
  auto disc = makeMarker("", "", 0, visualization_msgs::Marker::CYLINDER);  // no frame: relative to the handle
  disc.pose.position.z = 0.004 - 0.5 * scene.object_height;
  disc.scale.x = disc.scale.y = 2.0 * scene.object_radius + 0.03;
  disc.scale.z = 0.008;
  const auto& rgba = refused ? kRefusedHandleColour : kHandleColour;
  setColour(disc, rgba[0], rgba[1], rgba[2], rgba[3]);
  drag.markers.push_back(disc);
  handle.controls.push_back(drag);
  addMenu(handle);
  return handle;
}

}  // namespace shelf_ros
