# The paper's shelf with room for 16 objects: a third row of goals at the back.
# Everything but the goals is config/shelf_scene.yaml's, so both scenes share one roadmap.
extends: shelf_scene.yaml

goals:
  # Rows 0 and 3 are the paper's (columns 0, 4, ..., 20). Row 6, the deepest the grasps reach
  # (its corners, columns 0 and 20, have no grasp), takes four goals in the gaps between those
  # columns, symmetric about the middle: each is reached from the front with row 0 or row 3
  # full (not both), so filling the shelf from the back needs no goal emptied.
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
    - [6, 2]
    - [6, 6]
    - [6, 14]
    - [6, 18]
