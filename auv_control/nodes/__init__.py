"""ROS shells of the control cores."""
