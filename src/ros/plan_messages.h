#pragma once
// The node's messages made from the library's results: the ~plan response, the timed joint
// trajectory and joint states. Message types only: no node handle, topic or master here, so
// the unit tests build them without ROS running.
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <string>
#include <vector>

#include "shelf_rearrangement/Plan.h"
#include "shelf_rearrangement/RearrangeAction.h"
#include "shelf_rearrangement/motion/time_parameterization.h"
#include "shelf_rearrangement/task/planning.h"

namespace shelf_ros {

// How the messages name the robot: the frame of its trajectories and its joints in the order
// of a configuration's entries.
struct RobotNames {
  std::string base_link;
  std::vector<std::string> joints;
};

// The timed samples as a trajectory that starts when received (stamp 0), with positions,
// velocities and accelerations per point.
trajectory_msgs::JointTrajectory toJointTrajectory(const std::vector<shelf::TrajectorySample>& samples,
                                                   const RobotNames& names);

// Sets `js` to configuration q at `stamp`; a message filled before keeps its storage.
void fillJointState(const shelf::JointVector& q, const ros::Time& stamp, const RobotNames& names,
                    sensor_msgs::JointState& js);

// One line on a solved plan: "<method>: N objects, N actions, N buffers, S s", with the
// result's method (e.g. "PERTS(CIRS)") or, when it names none, `method`.
std::string planSummary(const shelf::PlanResult& result, const std::string& method);

// The ~plan response for `result`, planned with `method`: its counts and order always. For a
// solved, validated plan, `timed` is its timed trajectory, and the response carries it and its
// duration; when the plan could not be timed `timed` is empty and `timing_error` says why.
void fillPlanResponse(const shelf::PlanResult& result, const std::string& method,
                      const std::vector<shelf::TrajectorySample>& timed, const std::string& timing_error,
                      const RobotNames& names, shelf_rearrangement::Plan::Response& res);

// The ~rearrange result of a job that ~plan would have answered with `res`: every field of the
// response, the order and trajectory moved out of it.
shelf_rearrangement::RearrangeResult rearrangeResult(shelf_rearrangement::Plan::Response&& res);

}  // namespace shelf_ros
