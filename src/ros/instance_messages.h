#pragma once
// Instances to and from messages: ShelfObjects (from a perception node, a goal, ~set_instance)
// as a checked instance in the planning frame, and the object frames (object_<id>) of the
// objects as they stand or are carried. Message types only: no master, no TF listener here;
// the node looks the transform up and passes it in.
#include <geometry_msgs/Pose.h>
#include <geometry_msgs/TransformStamped.h>

#include <string>
#include <vector>

#include "shelf_rearrangement/ShelfObjects.h"
#include "shelf_rearrangement/motion/playback.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf_ros {

// The pose message of an Eigen pose (markers and TF frames both use it).
geometry_msgs::Pose poseMessage(const Eigen::Isometry3d& p);

// The objects of `msg` as an instance named `source`: positions (and goal positions) through
// `to_planning`, the transform from the message's frame into the planning frame (only x and y
// count there); a goal from its cell index or its position. Then the checks of an instance
// file (shelf::validateInstance), with its messages. Throws shelf::InputError naming `source`
// and the object at fault.
shelf::Instance toInstance(const shelf_rearrangement::ShelfObjects& msg, const geometry_msgs::Transform& to_planning,
                           const shelf::Scene& scene, const std::string& source);

// Where a measured shelf stands: the offset by which the scene file's positions move, from the
// shelf frame's pose in the base link (`shelf_in_base`, from TF). The planner's shelf is
// axis-aligned with the base, so a pose turned by more than kMaxShelfTurnDegrees about any axis
// is refused: false with why.
constexpr double kMaxShelfTurnDegrees = 0.5;
bool shelfOffset(const geometry_msgs::Transform& shelf_in_base, Eigen::Vector3d& offset, std::string& why);

// The frame object_<id> of each object of `instance` in `parent` (the planning frame) at
// `stamp`: a standing one at its cylinder's centre, the carried one where the gripper holds it.
// Fills `frames` (resized to one per object; its storage is kept from call to call).
void fillObjectFrames(const shelf::Scene& scene, const shelf::Instance& instance,
                      const shelf::ObjectPlacement& placement, const std::string& parent, const ros::Time& stamp,
                      std::vector<geometry_msgs::TransformStamped>& frames);

}  // namespace shelf_ros
