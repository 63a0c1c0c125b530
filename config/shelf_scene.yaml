# The paper's shelf scene. Every number of the setup lives here; the C++ code hard-codes none.
# Lengths in metres, angles in degrees where the key says _deg, frame = robot base frame
# (x towards the shelf, y left, z up). Relative paths are relative to this file's folder.

shelf:
  # Static boxes: the shelf body under the objects, its walls and ceiling, the robot pedestal.
  # The face x = 0.84 is open: the robot reaches in from there.
  obstacles:
    - {name: support,    size: [0.50, 1.50, 1.23],    center: [1.09, 0.0, 0.42]}
    - {name: wall_right, size: [0.50, 0.005, 0.50],   center: [1.09, -0.7475, 1.285]}
    - {name: wall_left,  size: [0.50, 0.005, 0.50],   center: [1.09, 0.7475, 1.285]}
    - {name: wall_back,  size: [0.005, 1.49, 0.50],   center: [1.3375, 0.0, 1.285]}
    - {name: ceiling,    size: [0.50, 1.50, 0.005],   center: [1.09, 0.0, 1.5375]}
    - {name: pedestal,   size: [0.915, 0.62, 0.19],   center: [0.0, 0.0, -0.10]}
  # Where objects may stand (x, y of their centres are further bounded by the radius).
  surface_z: 1.035
  interior_min: [0.84, -0.745, 1.035]
  interior_max: [1.335, 0.745, 1.535]

objects:
  radius: 0.03
  height: 0.25          # standing on the surface: centre at z = 1.16

grid:                    # candidate positions P_T: labels and goals live on these cells
  origin: [0.89, -0.605] # centre of cell (row 0, column 0)
  step: 0.06
  rows: 7                # along x
  cols: 21               # along y; cell index = row * cols + col

goals:                   # the paper's layout: object k goes to goal_cells[k] = [row, col]
  goal_cells:
    - [0, 0]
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

start_sampling:          # how instances are drawn from (object count, seed)
  x_range: [0.87, 1.255]
  y_range: [-0.605, 0.605]
  rounding: 0.001
  min_separation: 0.12   # centre to centre
  tries_per_object: 20
  max_redraws: 10000

robot:
  urdf: ../urdf/robot.urdf
  base_link: base_link
  tool_link: ee
  planning_joints: [torso_joint_b1, arm_right_joint_1_s, arm_right_joint_2_l, arm_right_joint_3_e,
                    arm_right_joint_4_u, arm_right_joint_5_r, arm_right_joint_6_b, arm_right_joint_7_t]
  home: [0.0, 0.0, 0.0, 0.0, -2.08, 0.0, 0.0, 0.0]
  # Link pairs never checked against each other. Links on the same rigid body or on bodies one
  # moving joint apart are always skipped (so link_6_b, whose envelope reaches 2 mm into the
  # palm along joint 7's axis, is never checked against the gripper).
  disabled_collision_pairs: []

ik:
  restarts: 30           # random seeds tried after the given one
  max_iterations: 200
  position_tolerance: 0.0005
  orientation_tolerance: 0.005

collision:
  # Planner-side clearance: the planner rejects anything closer than this, the validator only
  # real contact, so planner and validator never disagree at a contact boundary.
  safety_margin: 0.002

grasp:
  approach_yaws_deg: [0, 15, -15, 30, -30, 45, -45]   # K = 7 side grasps per position
  below_top: 0.03        # grasp point on the axis, this far below the object's top
  pregrasp_distance: 0.05
  # The object is lifted straight up this far after the grasp, before it is carried (and set
  # down straight at its place), so that it never drags on the surface: 10 mm is the safety
  # margin (2 mm) plus the sag of joint-space motions (an upright object's lowest point dips up
  # to 1.7 mm below its waypoints' height) with room to spare; a tilted object's rim is kept
  # off the surface by the collision check itself.
  lift_height: 0.01
  # Axis of the tool frame that points straight up while grasping (the fingers close along the
  # horizontal axis perpendicular to the approach, the tool's z).
  tool_up_axis: [1.0, 0.0, 0.0]
  # Valid arm postures compared per grasp (the full search's IK restarts): the one whose motions
  # touch the fewest cells is kept.
  postures: 1

roadmap:
  # The paper used 2000 samples. With fewer than 16000, moves PERTS needed failed for want of
  # a path the roadmap lacked: more buffers (README, Roadmap size). Built once (about 400 s
  # on 2 cores) and cached.
  nodes: 16000
  biased_fraction: 0.5   # share of nodes whose tool lies in the shelf above the objects
  biased_region_min: [0.84, -0.605, 1.285]
  biased_region_max: [1.255, 0.605, 1.525]
  include_pregrasps: true
  k_scale: 3.5           # k = floor(k_scale * e * (1 + 1/dof) * ln n)
  # Edges are checked against robot and shelf at this step, and labelled over the whole sweep
  # between consecutive waypoints (not only at them), so labels hold at any finer step.
  edge_step_deg: 2.0
  seed: 1
  cache_dir: ~/.ros/shelf_rearrangement

motion:
  check_step_deg: 0.5          # every exact check of a motion (and the validator) steps this finely
  # A held object stays upright within this tilt (planner and validator): roadmap edges that
  # tilt it further are not used with an object in hand. 30 keeps the planner's success and
  # buffers (15 does not: README, Known limits); without a bound, transfers carried objects
  # turned by up to 88 degrees. Set 5 for open containers, at the cost the README gives.
  max_held_tilt_deg: 30.0
  connect_neighbours: 20       # nearest nodes tried when joining a configuration to the roadmap
  max_lazy_repairs: 30         # A* reruns after an edge fails the exact check
  shortcut_iterations: 40
  velocity_scale: 0.5          # fraction of the URDF velocity limits used by trajectories
  # rad/s^2, one value or one per planning joint: each joint reaches its scaled velocity limit
  # in 0.5 s (not scaled by velocity_scale)
  max_joint_acceleration: [2.26, 2.95, 2.95, 2.95, 2.95, 3.48, 3.48, 6.97]
  trajectory_rate: 50          # Hz: the timed trajectory is sampled at least this often
  # Where a failed move is costly (the candidate plans PERTS takes from the grasp model), a
  # roadmap query that fails is asked again of a sampling planner (RRT-Connect, exact checks):
  sampling_samples: 20000      # samples per such query
  sampling_queries_per_move: 4 # such queries per move at most (0: never)

planner:
  method: CIRS
  time_limit: 180
  perts_max_perturbations: 0  # successful PERTS perturbations allowed; 0: no cap, the time limit ends the search
  perts_improve_effort: 3  # after the first plan, search on for fewer buffers, planning up to 3x the moves it took
  perts_model_move_budget: 3000  # not monotone: first plan the grasp model's candidates, up to this many moves (0: off)
  perts_prove_checks: 0  # plan above the relaxation's bound: up to this many grasp-model checks (about 0.1 us each) to prove it optimal (0: off)
  seed: 1

validator:
  step_deg: 0.5
  threads: 0  # motions replayed at once, each on a thread of its own; 0: one per core
