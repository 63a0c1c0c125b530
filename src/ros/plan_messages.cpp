#include "plan_messages.h"

#include <cstdio>
#include <utility>

namespace shelf_ros {

trajectory_msgs::JointTrajectory toJointTrajectory(const std::vector<shelf::TrajectorySample>& samples,
                                                   const RobotNames& names) {
  trajectory_msgs::JointTrajectory traj;
  traj.header.stamp = ros::Time(0);  // start when received
  traj.header.frame_id = names.base_link;
  traj.joint_names = names.joints;
  // Grown rather than reserved: reserved in one piece, the points are a block above malloc's mmap
  // threshold, and with that pattern the node's resident size after plan_load.test's second batch
  // of requests came out 3.5 MB higher in a third of the runs (none when grown).
  for (const shelf::TrajectorySample& s : samples) {
    trajectory_msgs::JointTrajectoryPoint p;
    p.positions.assign(s.q.data(), s.q.data() + s.q.size());
    p.velocities.assign(s.qd.data(), s.qd.data() + s.qd.size());
    p.accelerations.assign(s.qdd.data(), s.qdd.data() + s.qdd.size());
    p.time_from_start = ros::Duration(s.t);
    traj.points.push_back(std::move(p));
  }
  return traj;
}

void fillJointState(const shelf::JointVector& q, const ros::Time& stamp, const RobotNames& names,
                    sensor_msgs::JointState& js) {
  js.header.stamp = stamp;
  js.name = names.joints;
  js.position.assign(q.data(), q.data() + q.size());
}

std::string planSummary(const shelf::PlanResult& result, const std::string& method) {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %d objects, %d actions, %d buffers, %.2f s",
                (result.method.empty() ? method : result.method).c_str(), result.objects, result.stats.actions,
                result.stats.buffers, result.stats.planning_seconds);
  return text;
}

void fillPlanResponse(const shelf::PlanResult& result, const std::string& method,
                      const std::vector<shelf::TrajectorySample>& timed, const std::string& timing_error,
                      const RobotNames& names, shelf_rearrangement::Plan::Response& res) {
  res.success = false;
  res.objects = result.objects;
  res.actions = result.stats.actions;
  res.buffers = result.stats.buffers;
  res.planning_time = result.stats.planning_seconds;
  res.order.assign(result.order.begin(), result.order.end());
  if (!result.solved()) {
    res.message = result.message.empty() ? "no plan found" : result.message;
    return;
  }
  if (timed.empty()) {
    res.message = timing_error;
    return;
  }
  res.trajectory = toJointTrajectory(timed, names);
  res.execution_seconds = timed.back().t;
  res.success = true;
  res.message = "solved: " + planSummary(result, method);
}

shelf_rearrangement::RearrangeResult rearrangeResult(shelf_rearrangement::Plan::Response&& res) {
  shelf_rearrangement::RearrangeResult result;
  result.success = res.success;
  result.message = std::move(res.message);
  result.objects = res.objects;
  result.actions = res.actions;
  result.buffers = res.buffers;
  result.planning_time = res.planning_time;
  result.execution_seconds = res.execution_seconds;
  result.order = std::move(res.order);
  result.trajectory = std::move(res.trajectory);
  return result;
}

}  // namespace shelf_ros
