shelf:
  obstacles:
    - {name: support,    size: [0.50, 1.50, 1.23],    center: [1.09, 0.0, 0.42]}
    - {name: wall_right, size: [0.50, 0.005, 0.50],   center: [1.09, -0.7475, 1.285]}
    - {name: wall_left,  size: [0.50, 0.005, 0.50],   center: [1.09, 0.7475, 1.285]}
    - {name: wall_back,  size: [0.005, 1.49, 0.50],   center: [1.3375, 0.0, 1.285]}
    - {name: ceiling,    size: [0.50, 1.50, 0.005],   center: [1.09, 0.0, 1.5375]}
    - {name: pedestal,   size: [0.915, 0.62, 0.19],   center: [0.0, 0.0, -0.10]}
  surface_z: 1.035
  interior_min: [0.84, -0.745, 1.035]
  interior_max: [1.335, 0.745, 1.535]
objects:
  radius: 0.03
  height: 0.25
grid:
  origin: [0.89, -0.605]
  step: 0.06
  rows: 7
  cols: 21
goals:
  goal_cells:
    - [0, 1e10]
    - [0, 4]
    - [0, 8]
    - [0, 12]
    - [0, 16]
    - [0, 20]
    - [3, 0]
    - [3, 4]
    - [3, 8]
    - [3, 12]
    - [3, 16]
    - [3, 20]
start_sampling:
  x_range: [0.87, 1.255]
  y_range: [-0.605, 0.605]
  rounding: 0.001
  min_separation: 0.12
  tries_per_object: 20
  max_redraws: 10000
robot:
  urdf: ../urdf/robot.urdf
  base_link: base_link
  tool_link: ee
  planning_joints: [torso_joint_b1, arm_right_joint_1_s, arm_right_joint_2_l, arm_right_joint_3_e,
                    arm_right_joint_4_u, arm_right_joint_5_r, arm_right_joint_6_b, arm_right_joint_7_t]
  home: [0.0, 0.0, 0.0, 0.0, -2.08, 0.0, 0.0, 0.0]
  disabled_collision_pairs: []
ik:
  restarts: 30
  max_iterations: 200
  position_tolerance: 0.0005
  orientation_tolerance: 0.005
collision:
  safety_margin: 0.002
grasp:
  approach_yaws_deg: [0, 15, -15, 30, -30, 45, -45]
  below_top: 0.03
  pregrasp_distance: 0.05
  lift_height: 0.01
  tool_up_axis: [1.0, 0.0, 0.0]
roadmap:
  nodes: 16000
  biased_fraction: 0.5
  biased_region_min: [0.84, -0.605, 1.285]
  biased_region_max: [1.255, 0.605, 1.525]
  include_pregrasps: true
  k_scale: 3.5
  edge_step_deg: 2.0
  seed: 1
  cache_dir: ~/.ros/shelf_rearrangement
motion:
  check_step_deg: 0.5
  max_held_tilt_deg: 30.0
  connect_neighbours: 20
  max_lazy_repairs: 30
  shortcut_iterations: 40
  velocity_scale: 0.5
  sampling_samples: 20000
  sampling_queries_per_move: 4
planner:
  method: CIRS
  time_limit: 180
  perts_max_perturbations: 0
  perts_improve_effort: 3
  perts_model_move_budget: 3000
  perts_prove_checks: 0
  seed: 1
validator:
  step_deg: 0.5
