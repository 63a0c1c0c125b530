<?xml version="1.0"?>
<!-- The planner with RViz: plans the start-up instance and plays it back. rviz:=false runs
     headless. -->
<launch>
  <arg name="rviz" default="true"/>
  <arg name="scene_file" default="$(find shelf_rearrangement)/config/shelf_scene.yaml"/>
  <arg name="instance" default=""/>
  <arg name="objects" default="8"/>
  <arg name="seed" default="1"/>
  <arg name="method" default="CIRS"/>
  <arg name="time_limit" default="0"/>
  <arg name="loop_playback" default="true"/>
  <arg name="playback_rate" default="1.0"/>
  <arg name="roadmap_nodes" default="0"/>
  <arg name="roadmap_cache" default=""/>
  <arg name="shelf_frame" default=""/>

  <include file="$(find shelf_rearrangement)/launch_files/planner.launch">
    <arg name="scene_file" value="$(arg scene_file)"/>
    <arg name="instance" value="$(arg instance)"/>
    <arg name="objects" value="$(arg objects)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="method" value="$(arg method)"/>
    <arg name="time_limit" value="$(arg time_limit)"/>
    <arg name="plan_on_start" value="true"/>
    <arg name="loop_playback" value="$(arg loop_playback)"/>
    <arg name="playback_rate" value="$(arg playback_rate)"/>
    <arg name="roadmap_nodes" value="$(arg roadmap_nodes)"/>
    <arg name="roadmap_cache" value="$(arg roadmap_cache)"/>
    <arg name="shelf_frame" value="$(arg shelf_frame)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz"
        args="-d $(find shelf_rearrangement)/config/rviz/shelf.rviz"/>
</launch>
