#pragma once
#include <Eigen/Geometry>

namespace shelf {

// A grasped cylinder: the pose of its collision shape (the whole cylinder) in the tool frame.
// The grasp rule that puts it there is the grasps layer's (standardHeldObject).
struct HeldObject {
  Eigen::Isometry3d tool_T_object = Eigen::Isometry3d::Identity();
};

}  // namespace shelf
