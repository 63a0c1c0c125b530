#include <ros/ros.h>

#include <cstdio>

#include "planner_node.h"

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // log lines reach launch logs as they happen
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  shelf_ros::PlannerNode node(nh, pnh);
  if (!node.init()) return 1;
  ros::AsyncSpinner spinner(3);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
