# The objects of an instance (a perception node may stream them on ~objects). header.frame_id is
# the frame of every position (empty: the planning frame); header.stamp is the time they were
# seen (0: the latest transform).
std_msgs/Header header
ShelfObject[] objects
