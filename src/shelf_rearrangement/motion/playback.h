#pragma once
// A timed plan played back: at any moment, the robot's configuration and where every object is,
// standing on the shelf or carried in the gripper. What a front end shows while it replays a
// plan; the ROS node draws it, the tests check it without one.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "shelf_rearrangement/grasps/grasp_settings.h"
#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/motion/time_parameterization.h"
#include "shelf_rearrangement/robot/kinematics.h"
#include "shelf_rearrangement/scene/instance.h"
#include "shelf_rearrangement/scene/scene.h"

namespace shelf {

// Where the objects are at one moment: each stands at an (x, y) on the shelf surface, except
// the held one, whose cylinder centre is at `held_pose` (base frame).
struct ObjectPlacement {
  std::vector<Eigen::Vector2d> positions;  // per object (instance order)
  int held = -1;                           // index of the carried object, -1: none
  Eigen::Isometry3d held_pose = Eigen::Isometry3d::Identity();
};

struct PlaybackState {
  JointVector q;
  ObjectPlacement objects;
};

// Pose of a carried object's cylinder centre given the tool pose, by the grasp rule
// (the tool's up axis along the cylinder axis, the tool point `below_top` under its top).
Eigen::Isometry3d heldObjectPose(const Scene& scene, const GraspSettings& grasp, const Eigen::Isometry3d& tool_pose);

// The configuration at time t of a timed trajectory (not empty): linear between its samples,
// the first and last sample before and after it. Written into `q`, which keeps its storage.
void configurationAt(const std::vector<TrajectorySample>& samples, double t, JointVector& q);

class Playback {
 public:
  // One move's carry: the object leaves the surface at t_pick and is put down on cell to_cell
  // at t_place.
  struct Carry {
    int object = -1;
    double t_pick = 0.0, t_place = 0.0;
    int to_cell = -1;
  };
  // How far the carried object, drawn in the gripper, is from where it stood when picked up and
  // from its target cell when put down (metres).
  struct CarryOffset {
    int object = -1;
    double at_pick = 0.0, at_place = 0.0;
  };

  // The playback of `solution` of `instance`, timed as `samples`. False, with the reason in
  // `why`, when there are fewer than two samples, their times do not strictly increase, or a
  // move has no piece where the object is held (or names no object of the instance).
  static bool build(const Solution& solution, std::vector<TrajectorySample> samples, const Instance& instance,
                    Playback& out, std::string& why);

  const std::vector<TrajectorySample>& samples() const { return samples_; }
  const std::vector<Carry>& carries() const { return carries_; }
  double duration() const { return samples_.empty() ? 0.0 : samples_.back().t; }

  // The state at time t (before 0: the start, after duration(): the end). Fills `out`; once it
  // has held a state of this playback, nothing is allocated.
  void stateAt(double t, const Scene& scene, const GraspSettings& grasp, Kinematics& kinematics,
               PlaybackState& out) const;

  // Per carry, how far the drawn object jumps at its pick and its place: more than a few
  // millimetres means the timing's holding flags and the motions disagree.
  std::vector<CarryOffset> carryOffsets(const Scene& scene, const GraspSettings& grasp, Kinematics& kinematics) const;

 private:
  std::vector<TrajectorySample> samples_;
  std::vector<Carry> carries_;  // one per move, in order
  std::vector<Eigen::Vector2d> start_positions_;
};

}  // namespace shelf
