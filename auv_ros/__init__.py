"""The ROS shell: node runtime, start-up barrier (graph), stamp sync and the node registry."""
