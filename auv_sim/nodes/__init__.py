"""The ROS shell: thin rclpy nodes wiring topics and parameters to the cores."""
