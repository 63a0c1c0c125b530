<?xml version="1.0"?>
<!-- shelf_arm: right arm + torso (8 DOF) of the dual-arm robot used in the paper, with a
     two-finger parallel gripper. Written by hand from the design notes' robot facts.
     Base, torso and links 1-4: one box each, the link's axis-aligned envelope (no padding):
     box centre = (min+max)/2, size = max-min, in the link's own frame.
     Wrist (links 5-7) and gripper: stepped covers of the links' convex hulls, from the
     manufacturer meshes (gripper held fully open): each link cut into slabs along one axis,
     each slab covered by three nested boxes, every sampled hull point inside the union.
     The envelope boxes held 1.5-1.9x the hull's volume there, as the cross-sections are
     near-circular. The gripper's finger boxes leave the space between the pads free, where
     a grasped cylinder stands (z 0.105..0.165 around the tool point).
     Visuals are the collision boxes. Inertials are placeholders (mass 1, diagonal 0.01). -->
<robot name="shelf_arm">

  <material name="grey"><color rgba="0.6 0.6 0.6 1.0"/></material>
  <material name="orange"><color rgba="1.0 0.55 0.1 1.0"/></material>
  <material name="dark_grey"><color rgba="0.25 0.25 0.25 1.0"/></material>
  <material name="black"><color rgba="0.1 0.1 0.1 1.0"/></material>

  <!-- envelope min (-0.25 -0.25 0) max (0.25 0.25 0.894) -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.447" rpy="0 0 0"/>
      <geometry><box size="0.5 0.5 0.894"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.447" rpy="0 0 0"/>
      <geometry><box size="0.5 0.5 0.894"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.122 -0.129 0) max (0.222 0.129 0.459) -->
  <link name="torso_link_b1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0.2295" rpy="0 0 0"/>
      <geometry><box size="0.344 0.258 0.459"/></geometry>
      <material name="grey"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 0.2295" rpy="0 0 0"/>
      <geometry><box size="0.344 0.258 0.459"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.088 -0.105 -0.311) max (0.086 0.085 0.008) -->
  <link name="arm_right_link_1_s">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.001 -0.01 -0.1515" rpy="0 0 0"/>
      <geometry><box size="0.174 0.19 0.319"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.001 -0.01 -0.1515" rpy="0 0 0"/>
      <geometry><box size="0.174 0.19 0.319"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.092 -0.092 -0.111) max (0.092 0.216 0.055) -->
  <link name="arm_right_link_2_l">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0.062 -0.028" rpy="0 0 0"/>
      <geometry><box size="0.184 0.308 0.166"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.062 -0.028" rpy="0 0 0"/>
      <geometry><box size="0.184 0.308 0.166"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.069 -0.069 -0.247) max (0.068 0.085 0) -->
  <link name="arm_right_link_3_e">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.0005 0.008 -0.1235" rpy="0 0 0"/>
      <geometry><box size="0.137 0.154 0.247"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.0005 0.008 -0.1235" rpy="0 0 0"/>
      <geometry><box size="0.137 0.154 0.247"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.071 -0.07 -0.065) max (0.07 0.239 0.071) -->
  <link name="arm_right_link_4_u">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.0005 0.0845 0.003" rpy="0 0 0"/>
      <geometry><box size="0.141 0.309 0.136"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.0005 0.0845 0.003" rpy="0 0 0"/>
      <geometry><box size="0.141 0.309 0.136"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.059 -0.073 -0.21) max (0.058 0.057 0) -->
  <link name="arm_right_link_5_r">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="-0.00087 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.10803 0.04709 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00135 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.10759 0.08969 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00054 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.0916 0.11212 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00123 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.11332 0.04939 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.0016 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.11256 0.09407 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00056 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.09382 0.11759 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00095 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.11448 0.05121 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00139 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.11307 0.09754 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00048 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.08781 0.12193 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00067 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.11564 0.05272 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00072 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.1112 0.10043 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00038 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.07648 0.12553 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.0005 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.11633 0.05114 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00035 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.10823 0.0974 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00031 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.07417 0.12176 0.042"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.00087 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.10803 0.04709 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00135 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.10759 0.08969 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00054 -0.01594 -0.189" rpy="0 0 0"/>
      <geometry><box size="0.0916 0.11212 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00123 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.11332 0.04939 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0016 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.11256 0.09407 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00056 -0.01414 -0.147" rpy="0 0 0"/>
      <geometry><box size="0.09382 0.11759 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00095 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.11448 0.05121 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00139 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.11307 0.09754 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00048 -0.01177 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.08781 0.12193 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00067 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.11564 0.05272 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00072 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.1112 0.10043 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00038 -0.00904 -0.063" rpy="0 0 0"/>
      <geometry><box size="0.07648 0.12553 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.0005 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.11633 0.05114 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00035 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.10823 0.0974 0.042"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00031 -0.00344 -0.021" rpy="0 0 0"/>
      <geometry><box size="0.07417 0.12176 0.042"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.058 -0.058 -0.07) max (0.058 0.168 0.058) -->
  <link name="arm_right_link_6_b">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0.00002 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.10769 0.03758 0.03421"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00002 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.10781 0.03758 0.06516"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.07517 0.03758 0.08145"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.115 0.03758 0.04326"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00047 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.11034 0.03758 0.0824"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.07572 0.03758 0.10299"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00007 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.11434 0.03758 0.05108"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00038 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.10894 0.03758 0.0973"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.08177 0.03758 0.12163"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00004 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.11256 0.03758 0.05065"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00014 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.1075 0.03758 0.09647"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.08464 0.03758 0.12059"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="-0.00001 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.11077 0.03758 0.04774"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.10361 0.03758 0.09093"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.00001 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.07297 0.03758 0.11367"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.10042 0.03758 0.04218"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.09094 0.03758 0.08033"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.05986 0.03758 0.10042"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0.00002 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.10769 0.03758 0.03421"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00002 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.10781 0.03758 0.06516"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03867 0.01432" rpy="0 0 0"/>
      <geometry><box size="0.07517 0.03758 0.08145"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.115 0.03758 0.04326"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00047 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.11034 0.03758 0.0824"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.00109 0.00647" rpy="0 0 0"/>
      <geometry><box size="0.07572 0.03758 0.10299"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00007 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.11434 0.03758 0.05108"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00038 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.10894 0.03758 0.0973"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03648 -0.00283" rpy="0 0 0"/>
      <geometry><box size="0.08177 0.03758 0.12163"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00004 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.11256 0.03758 0.05065"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00014 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.1075 0.03758 0.09647"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.07406 -0.00894" rpy="0 0 0"/>
      <geometry><box size="0.08464 0.03758 0.12059"/></geometry>
    </collision>
    <collision>
      <origin xyz="-0.00001 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.11077 0.03758 0.04774"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.10361 0.03758 0.09093"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.00001 0.11164 -0.01317" rpy="0 0 0"/>
      <geometry><box size="0.07297 0.03758 0.11367"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.10042 0.03758 0.04218"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.09094 0.03758 0.08033"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.14921 -0.015" rpy="0 0 0"/>
      <geometry><box size="0.05986 0.03758 0.10042"/></geometry>
    </collision>
  </link>

  <!-- envelope min (-0.04 -0.04 -0.014) max (0.04 0.04 0) -->
  <link name="arm_right_link_7_t">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.08 0.03357 0.0137"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.07255 0.06395 0.0137"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.04796 0.07994 0.0137"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.08 0.03357 0.0137"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.07255 0.06395 0.0137"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 -0.00685" rpy="0 0 0"/>
      <geometry><box size="0.04796 0.07994 0.0137"/></geometry>
    </collision>
  </link>

  <!-- virtual frame: no geometry, no inertia -->
  <link name="arm_right_tool0"/>

  <!-- gripper (held open), z = approach direction: body, left finger (y < 0), right finger (y > 0) -->
  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03228 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.06762 0.06148 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.04302 0.07685 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03353 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.06705 0.06386 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.04012 0.07982 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03477 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.06641 0.06624 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.03718 0.08279 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.0635 0.03565 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.05566 0.06791 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.03461 0.08489 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.049 0.03508 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.0433 0.06682 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.02594 0.08352 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0262 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.03415 0.04991 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.02292 0.06239 0.01546"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.04624 0.05629" rpy="0 0 0"/>
      <geometry><box size="0.024 0.04627 0.02294"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.06516 0.07437" rpy="0 0 0"/>
      <geometry><box size="0.027 0.01811 0.05912"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.05925 0.11716" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0299 0.05051"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.04618 0.13032" rpy="0 0 0"/>
      <geometry><box size="0.022 0.00635 0.0375"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.01701 0.06236" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0206 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.02534 0.07622" rpy="0 0 0"/>
      <geometry><box size="0.039 0.02762 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.03718 0.09008" rpy="0 0 0"/>
      <geometry><box size="0.03607 0.02762 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 -0.04551 0.10394" rpy="0 0 0"/>
      <geometry><box size="0.03175 0.0206 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.04624 0.05629" rpy="0 0 0"/>
      <geometry><box size="0.024 0.04627 0.02294"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.06516 0.07437" rpy="0 0 0"/>
      <geometry><box size="0.027 0.01811 0.05912"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.05925 0.11716" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0299 0.05051"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.04618 0.13032" rpy="0 0 0"/>
      <geometry><box size="0.022 0.00635 0.0375"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.01701 0.06236" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0206 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.02534 0.07622" rpy="0 0 0"/>
      <geometry><box size="0.039 0.02762 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.03718 0.09008" rpy="0 0 0"/>
      <geometry><box size="0.03607 0.02762 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <visual>
      <origin xyz="0 0.04551 0.10394" rpy="0 0 0"/>
      <geometry><box size="0.03175 0.0206 0.01386"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03228 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.06762 0.06148 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.00499" rpy="0 0 0"/>
      <geometry><box size="0.04302 0.07685 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03353 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.06705 0.06386 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.02045" rpy="0 0 0"/>
      <geometry><box size="0.04012 0.07982 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.075 0.03477 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.06641 0.06624 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.0359" rpy="0 0 0"/>
      <geometry><box size="0.03718 0.08279 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.0635 0.03565 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.05566 0.06791 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.05136" rpy="0 0 0"/>
      <geometry><box size="0.03461 0.08489 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.049 0.03508 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.0433 0.06682 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.06682" rpy="0 0 0"/>
      <geometry><box size="0.02594 0.08352 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.0345 0.0262 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.03415 0.04991 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0 0.08227" rpy="0 0 0"/>
      <geometry><box size="0.02292 0.06239 0.01546"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04624 0.05629" rpy="0 0 0"/>
      <geometry><box size="0.024 0.04627 0.02294"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.06516 0.07437" rpy="0 0 0"/>
      <geometry><box size="0.027 0.01811 0.05912"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.05925 0.11716" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0299 0.05051"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04618 0.13032" rpy="0 0 0"/>
      <geometry><box size="0.022 0.00635 0.0375"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.01701 0.06236" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0206 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.02534 0.07622" rpy="0 0 0"/>
      <geometry><box size="0.039 0.02762 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.03718 0.09008" rpy="0 0 0"/>
      <geometry><box size="0.03607 0.02762 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.04551 0.10394" rpy="0 0 0"/>
      <geometry><box size="0.03175 0.0206 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04624 0.05629" rpy="0 0 0"/>
      <geometry><box size="0.024 0.04627 0.02294"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.06516 0.07437" rpy="0 0 0"/>
      <geometry><box size="0.027 0.01811 0.05912"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.05925 0.11716" rpy="0 0 0"/>
      <geometry><box size="0.015 0.0299 0.05051"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04618 0.13032" rpy="0 0 0"/>
      <geometry><box size="0.022 0.00635 0.0375"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.01701 0.06236" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0206 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.02534 0.07622" rpy="0 0 0"/>
      <geometry><box size="0.039 0.02762 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.03718 0.09008" rpy="0 0 0"/>
      <geometry><box size="0.03607 0.02762 0.01386"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.04551 0.10394" rpy="0 0 0"/>
      <geometry><box size="0.03175 0.0206 0.01386"/></geometry>
    </collision>
  </link>

  <!-- tool point: between the finger pads, on a grasped cylinder's axis -->
  <link name="ee"/>

  <joint name="torso_joint_b1" type="revolute">
    <parent link="base_link"/>
    <child link="torso_link_b1"/>
    <origin xyz="0.09257 0 0.877" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.58" upper="1.58" effort="100" velocity="2.26"/>
  </joint>

  <joint name="arm_right_joint_1_s" type="revolute">
    <parent link="torso_link_b1"/>
    <child link="arm_right_link_1_s"/>
    <origin xyz="0.09996 -0.0375 0.32214" rpy="1.57 0 -3.14"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.13" upper="3.13" effort="100" velocity="2.95"/>
  </joint>

  <joint name="arm_right_joint_2_l" type="revolute">
    <parent link="arm_right_link_1_s"/>
    <child link="arm_right_link_2_l"/>
    <origin xyz="0 0.0427 -0.2255" rpy="-1.57 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.9" upper="1.9" effort="100" velocity="2.95"/>
  </joint>

  <joint name="arm_right_joint_3_e" type="revolute">
    <parent link="arm_right_link_2_l"/>
    <child link="arm_right_link_3_e"/>
    <origin xyz="0 0.179 -0.0454" rpy="1.57 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.95" upper="2.95" effort="100" velocity="2.95"/>
  </joint>

  <joint name="arm_right_joint_4_u" type="revolute">
    <parent link="arm_right_link_3_e"/>
    <child link="arm_right_link_4_u"/>
    <origin xyz="0 -0.0175 -0.181" rpy="-1.57 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-2.36" upper="2.36" effort="100" velocity="2.95"/>
  </joint>

  <joint name="arm_right_joint_5_r" type="revolute">
    <parent link="arm_right_link_4_u"/>
    <child link="arm_right_link_5_r"/>
    <origin xyz="0 0.2036 0.0155" rpy="1.57 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.13" upper="3.13" effort="100" velocity="3.48"/>
  </joint>

  <joint name="arm_right_joint_6_b" type="revolute">
    <parent link="arm_right_link_5_r"/>
    <child link="arm_right_link_6_b"/>
    <origin xyz="0 0.013 -0.155" rpy="-1.57 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.9" upper="1.9" effort="100" velocity="3.48"/>
  </joint>

  <joint name="arm_right_joint_7_t" type="revolute">
    <parent link="arm_right_link_6_b"/>
    <child link="arm_right_link_7_t"/>
    <origin xyz="0 0.144 -0.015" rpy="1.57 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.13" upper="3.13" effort="100" velocity="6.97"/>
  </joint>

  <joint name="arm_right_joint_tool0" type="fixed">
    <parent link="arm_right_link_7_t"/>
    <child link="arm_right_tool0"/>
    <origin xyz="0 0 -0.025" rpy="0 0 -3.13"/>
  </joint>

  <joint name="gripper_mount" type="fixed">
    <parent link="arm_right_tool0"/>
    <child link="gripper_base"/>
    <origin xyz="0 0 0" rpy="3.1416 0 1.57"/>
  </joint>

  <joint name="ee_joint" type="fixed">
    <parent link="gripper_base"/>
    <child link="ee"/>
    <origin xyz="0 0 0.135" rpy="0 0 0"/>
  </joint>

</robot>
