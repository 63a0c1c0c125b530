<?xml version="1.0"?>
<!-- shelf_arm: right arm + torso (8 DOF) of the dual-arm robot used in the paper, with a
     two-finger parallel gripper. Written by hand from /work/shared/design/FACTS.md ("Robot").
     Collision/visual boxes are the links' axis-aligned envelopes from FACTS (no padding):
     box centre = (min+max)/2, size = max-min, in each link's own frame.
     Inertials are placeholders (mass 1, diagonal 0.01), not real values. -->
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
      <origin xyz="-0.0005 -0.008 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.117 0.13 0.21"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="-0.0005 -0.008 -0.105" rpy="0 0 0"/>
      <geometry><box size="0.117 0.13 0.21"/></geometry>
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
      <origin xyz="0 0.055 -0.006" rpy="0 0 0"/>
      <geometry><box size="0.116 0.226 0.128"/></geometry>
      <material name="orange"/>
    </visual>
    <collision>
      <origin xyz="0 0.055 -0.006" rpy="0 0 0"/>
      <geometry><box size="0.116 0.226 0.128"/></geometry>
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
      <origin xyz="0 0 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.014"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.007" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.014"/></geometry>
    </collision>
  </link>

  <!-- virtual frame: no geometry, no inertia -->
  <link name="arm_right_tool0"/>

  <!-- gripper (held open), z = approach direction; parts: palm/body, left finger, right finger -->
  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
    <visual name="palm">
      <origin xyz="0 0 0.0435" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0848 0.093"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <!-- Each finger is two boxes: the outer finger with its pad (|y| 0.043..0.0742, the full
         length) and the knuckle towards the centre (|y| 0.0067..0.043), which ends at z 0.100,
         below the space a grasped cylinder fills around the tool point (z 0.105..0.165).
         One box per finger would fill the gap between the pads the object is held in. -->
    <visual name="left_finger">
      <origin xyz="0 -0.0586 0.097" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0312 0.104"/></geometry>
      <material name="black"/>
    </visual>
    <visual name="left_knuckle">
      <origin xyz="0 -0.02485 0.0725" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0363 0.055"/></geometry>
      <material name="black"/>
    </visual>
    <visual name="right_finger">
      <origin xyz="0 0.0586 0.097" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0312 0.104"/></geometry>
      <material name="black"/>
    </visual>
    <visual name="right_knuckle">
      <origin xyz="0 0.02485 0.0725" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0363 0.055"/></geometry>
      <material name="black"/>
    </visual>
    <collision name="palm">
      <origin xyz="0 0 0.0435" rpy="0 0 0"/>
      <geometry><box size="0.075 0.0848 0.093"/></geometry>
    </collision>
    <collision name="left_finger">
      <origin xyz="0 -0.0586 0.097" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0312 0.104"/></geometry>
    </collision>
    <collision name="left_knuckle">
      <origin xyz="0 -0.02485 0.0725" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0363 0.055"/></geometry>
    </collision>
    <collision name="right_finger">
      <origin xyz="0 0.0586 0.097" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0312 0.104"/></geometry>
    </collision>
    <collision name="right_knuckle">
      <origin xyz="0 0.02485 0.0725" rpy="0 0 0"/>
      <geometry><box size="0.039 0.0363 0.055"/></geometry>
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
