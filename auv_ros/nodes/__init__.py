"""ROS shell of the plant core."""
