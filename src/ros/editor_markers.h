#pragma once
// The RViz editor's interactive markers: one handle per object, dragged in the plane of the
// shelf floor, with the editor's context menu. Message types only, no server: the node's
// InstanceEditor (instance_editor.h) publishes them and the unit tests check them without ROS.
#include <visualization_msgs/InteractiveMarker.h>

#include <Eigen/Core>
#include <array>
#include <string>

#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

// The context menu of every handle; the values are the entries' ids in the feedback.
enum class EditorCommand : uint32_t { Plan = 1, Execute, AddObject, RemoveObject, NewRandomInstance };
constexpr int kEditorCommands = 5;
// Titles as the menu shows them, in id order: Plan, Execute, Add object, Remove object, New random instance.
const char* editorCommandTitle(EditorCommand command);

// Handle colours (r, g, b, a): where the object may stand, and where it may not (outside the
// shelf or overlapping another object).
constexpr std::array<float, 4> kHandleColour = {0.9f, 0.9f, 0.9f, 0.85f};
constexpr std::array<float, 4> kRefusedHandleColour = {1.0f, 0.0f, 0.0f, 0.9f};

// "object_<id>", and back: the object id of a handle's name, -1 for any other name.
std::string handleName(int object_id);
int handleObjectId(const std::string& name);

// The handle of `object` standing at `xy`: a light grey disc around its foot, moved in the
// horizontal plane, red when `refused`, labelled with the object's id.
visualization_msgs::InteractiveMarker objectHandle(const shelf::Scene& scene, const shelf::ObjectSpec& object,
                                                   const Eigen::Vector2d& xy, bool refused,
                                                   const std::string& frame_id);

}  // namespace shelf_ros
