<?xml version="1.0"?>
<package format="2">
  <name>shelf_rearrangement</name>
  <version>0.1.0</version>
  <description>
    Prehensile rearrangement of identical cylinders in a shelf reachable from one side:
    constraint-informed monotone search (CIRS, with DFS_DP and mRS baselines), the PERTS global
    planner with buffers, and a labeled roadmap for cheap motion queries. A ROS-free C++17 core
    with a command-line tool, a roscpp node with RViz markers, and rostest integration tests.
  </description>
  <maintainer email="dev@shelf-rearrangement.invalid">shelf_rearrangement developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>roscpp</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>ompl</depend>
  <depend>urdfdom</depend>
  <depend>orocos_kdl</depend>
  <depend>yaml-cpp</depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>gtest</test_depend>
</package>
