<?xml version="1.0"?>
<!-- The planner node beside robot_state_publisher. The node reads the scene from scene_file
     itself; its private parameters are those of the README's table. -->
<launch>
  <arg name="scene_file" default="$(find shelf_rearrangement)/config/shelf_scene.yaml"/>
  <arg name="instance" default=""/>          <!-- instance file shown at start; empty: draw one -->
  <arg name="objects" default="8"/>          <!-- drawn instance: object count and seed -->
  <arg name="seed" default="1"/>
  <arg name="method" default="CIRS"/>
  <arg name="time_limit" default="0"/>       <!-- seconds; 0 takes the scene's default -->
  <arg name="plan_on_start" default="false"/><!-- plan the start-up instance and play it back -->
  <arg name="loop_playback" default="false"/>
  <arg name="playback_rate" default="1.0"/>  <!-- trajectory seconds per wall second -->
  <arg name="roadmap_nodes" default="0"/>    <!-- 0 takes the scene's roadmap.nodes -->
  <arg name="roadmap_cache" default=""/>     <!-- empty: the scene's cache folder -->
  <arg name="shelf_frame" default=""/>       <!-- a measured shelf's TF frame; empty: the scene file as it is -->

  <param name="robot_description" textfile="$(find shelf_rearrangement)/urdf/robot.urdf"/>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>

  <node pkg="shelf_rearrangement" type="planner_node" name="planner_node" output="screen">
    <param name="scene_file" value="$(arg scene_file)"/>
    <param name="instance" value="$(arg instance)"/>
    <param name="objects" value="$(arg objects)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="method" value="$(arg method)"/>
    <param name="time_limit" value="$(arg time_limit)"/>
    <param name="plan_on_start" value="$(arg plan_on_start)"/>
    <param name="loop_playback" value="$(arg loop_playback)"/>
    <param name="playback_rate" value="$(arg playback_rate)"/>
    <param name="roadmap_nodes" value="$(arg roadmap_nodes)"/>
    <param name="roadmap_cache" value="$(arg roadmap_cache)"/>
    <param name="shelf_frame" value="$(arg shelf_frame)"/>
  </node>
</launch>
