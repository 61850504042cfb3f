"""Control cores (no ROS): command sources, controllers and the saturation-rate limiter."""
