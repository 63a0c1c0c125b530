#pragma once
#include <Eigen/Geometry>

namespace shelf {

// A grasped object slides over the shelf surface it stood on; its collision shape leaves out
// the bottom kHeldClearance (more than any safety margin), so resting on the surface is no
// contact, while everything else about it (walls, ceiling, objects, the arm) is checked.
constexpr double kHeldClearance = 0.004;

// A grasped cylinder: the pose of its (shortened) collision shape in the tool frame. The grasp
// rule that puts it there is the grasps layer's (standardHeldObject).
struct HeldObject {
  Eigen::Isometry3d tool_T_object = Eigen::Isometry3d::Identity();
};

}  // namespace shelf
