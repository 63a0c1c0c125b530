# A second shelf: 0.95 m wide instead of 1.49, and 6 cm deeper (0.555 m). Its grid is 8 x 13,
# its goals three rows of four, and its roadmap and grasps are its own (built from this file the
# first time it is used). The rest (objects, robot, planner) is config/shelf_scene.yaml's.
extends: shelf_scene.yaml

shelf:
  obstacles:
    - {name: support,    size: [0.56, 0.96, 1.23],    center: [1.12, 0.0, 0.42]}
    - {name: wall_right, size: [0.56, 0.005, 0.50],   center: [1.12, -0.4775, 1.285]}
    - {name: wall_left,  size: [0.56, 0.005, 0.50],   center: [1.12, 0.4775, 1.285]}
    - {name: wall_back,  size: [0.005, 0.95, 0.50],   center: [1.3975, 0.0, 1.285]}
    - {name: ceiling,    size: [0.56, 0.96, 0.005],   center: [1.12, 0.0, 1.5375]}
    - {name: pedestal,   size: [0.915, 0.62, 0.19],   center: [0.0, 0.0, -0.10]}
  surface_z: 1.035
  interior_min: [0.84, -0.475, 1.035]
  interior_max: [1.395, 0.475, 1.535]

grid:
  origin: [0.89, -0.36]
  step: 0.06
  rows: 8
  cols: 13

goals:
  goal_cells:
    - [0, 0]
    - [0, 4]
    - [0, 8]
    - [0, 12]
    - [3, 0]
    - [3, 4]
    - [3, 8]
    - [3, 12]
    - [6, 0]
    - [6, 4]
    - [6, 8]
    - [6, 12]

start_sampling:
  x_range: [0.87, 1.31]
  y_range: [-0.36, 0.36]
  rounding: 0.001
  min_separation: 0.12
  tries_per_object: 20
  max_redraws: 10000

roadmap:
  biased_region_min: [0.84, -0.36, 1.285]
  biased_region_max: [1.31, 0.36, 1.525]
