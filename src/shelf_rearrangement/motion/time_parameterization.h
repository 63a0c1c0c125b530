#pragma once
#include <vector>

#include "shelf_rearrangement/motion/motion_settings.h"
#include "shelf_rearrangement/motion/motion_types.h"
#include "shelf_rearrangement/robot/robot_model.h"

namespace shelf {

// What a timed trajectory must keep to: per joint, the largest speed (rad/s) and acceleration
// (rad/s²), and the longest time between two samples.
struct TimingLimits {
  JointVector velocity;
  JointVector acceleration;
  double sample_period = 0.02;  // s
};
// The URDF's velocity limits scaled by motion.velocity_scale, the robot's acceleration limits
// (RobotSettings::max_joint_acceleration), and one sample at least every 1 / motion.trajectory_rate
// seconds.
TimingLimits timingLimits(const MotionSettings& motion, const RobotModel& robot);

// One sample of a timed trajectory. `holding`, `motion` and `segment` describe the path from
// this sample to the next (indices into Solution::motions and Motion::segments).
struct TrajectorySample {
  JointVector q, qd, qdd;
  double t = 0.0;
  bool holding = false;
  int motion = -1;
  int segment = -1;
};

// Unit directions of consecutive pieces closer than this (Euclidean) are one straight motion:
// a densely interpolated straight path is timed as one segment.
constexpr double kCollinearTolerance = 1e-6;

// Times a plan along its exact path (the collision-checked pieces, unchanged). The path is split
// at its corners (where the joint-space direction turns by more than kCollinearTolerance) and
// where the gripper takes or releases the object; the robot stops there. Along each straight
// stretch between stops the path parameter follows the time-optimal trapezoidal (or triangular)
// profile from rest to rest within every joint's velocity and acceleration limit, so the
// velocity is continuous and the trajectory time-optimal for a path with those stops.
// Samples: every waypoint, every stop and profile breakpoint, and evenly between them no more
// than limits.sample_period apart; times strictly increase, the first at 0 and the last at the
// duration. qdd is the acceleration of the phase beginning at the sample (0 at the last one).
// A plan without motion gives one sample (or none for an empty plan).
std::vector<TrajectorySample> timeParameterize(const Solution& solution, const TimingLimits& limits);
// The same for one piecewise-linear path (motion 0, segment 0, not holding).
std::vector<TrajectorySample> timeParameterize(const std::vector<JointVector>& path, const TimingLimits& limits);

}  // namespace shelf
