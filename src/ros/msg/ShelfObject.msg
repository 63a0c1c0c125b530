# One cylinder of an instance: its id, where it stands and where it is to go (a goal cell, or a
# goal position on a cell centre). Positions are in the frame of the ShelfObjects header; only
# x and y count once they are in the planning frame.
int32 id
geometry_msgs/Point position
bool has_goal_cell               # true: goal_cell gives the goal; false: goal_position does
int32 goal_cell                  # index of a grid cell (row-major, as in the scene file)
geometry_msgs/Point goal_position
