// The main() of every rostest here: gtest, then ROS (the test node's name comes from CMake),
// with a spinner so that subscriptions receive while a test waits.
#include <gtest/gtest.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, ROSTEST_NODE_NAME);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int failed = RUN_ALL_TESTS();
  ros::shutdown();
  return failed;
}
