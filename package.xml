<?xml version="1.0"?>
<package format="3">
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

  <!-- The core library's dependencies: its public headers include them, so packages that use
       the library need them to build too. -->
  <depend>eigen</depend>
  <depend>bullet</depend>
  <depend>ompl</depend>
  <depend>urdfdom</depend>
  <depend>orocos_kdl</depend>
  <depend>yaml-cpp</depend>

  <!-- The service definitions: their generated headers are exported. -->
  <build_depend>message_generation</build_depend>
  <build_export_depend>message_runtime</build_export_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>actionlib_msgs</depend>

  <!-- The node (not exported). -->
  <build_depend>roscpp</build_depend>
  <exec_depend>roscpp</exec_depend>
  <build_depend>visualization_msgs</build_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <build_depend>sensor_msgs</build_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <build_depend>actionlib</build_depend>
  <exec_depend>actionlib</exec_depend>
  <build_depend>tf2_ros</build_depend>
  <exec_depend>tf2_ros</exec_depend>
  <build_depend>tf2_geometry_msgs</build_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <build_depend>std_srvs</build_depend>
  <exec_depend>std_srvs</exec_depend>
  <build_depend>interactive_markers</build_depend>
  <exec_depend>interactive_markers</exec_depend>

  <!-- The launch files. -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>gtest</test_depend>
</package>
