"""ROS shell of the bag writer: the recorder node."""
