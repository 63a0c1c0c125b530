#pragma once
// What the rostests of ~plan share: waiting until planner_node can plan, and calling ~plan.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <atomic>

#include "shelf_rearrangement/Plan.h"

namespace shelf_test {

// True once planner_node's latched ~ready says it can plan (its roadmap built or loaded), false
// when `seconds` pass first. The deadline only bounds how long a broken node can hang a test:
// the roadmap takes about 20 s to build on an idle machine, several times that on a busy one.
inline bool waitForPlannerReady(double seconds) {
  std::atomic<bool> ready{false};
  ros::NodeHandle nh;
  const ros::Subscriber sub =
      nh.subscribe<std_msgs::Bool>("/planner_node/ready", 1, [&ready](const std_msgs::Bool::ConstPtr& msg) {
        if (msg->data) ready = true;
      });
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (!ready && ros::WallTime::now() < until) ros::WallDuration(0.05).sleep();
  return ready;
}

// A request for an instance drawn from (objects, seed), planned with CIRS within `limit` seconds.
inline shelf_rearrangement::Plan::Request drawnRequest(int objects, int seed, double limit) {
  shelf_rearrangement::Plan::Request r;
  r.objects = objects;
  r.seed = seed;
  r.method = "CIRS";
  r.time_limit = limit;
  return r;
}

// Calls ~plan once (the service call itself must go through).
inline shelf_rearrangement::Plan callPlan(const shelf_rearrangement::Plan::Request& req) {
  shelf_rearrangement::Plan srv;
  srv.request = req;
  EXPECT_TRUE(ros::service::call("/planner_node/plan", srv));
  return srv;
}

}  // namespace shelf_test
