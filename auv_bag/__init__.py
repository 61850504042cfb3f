"""Bag I/O: rosbag2 MCAP directories written as `ros2 bag record -s mcap` does and read back
with rosbags (no ROS needed); the recorder node is its ROS shell."""
