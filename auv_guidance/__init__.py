"""Guidance cores (no ROS): route geometry, LOS/CTE laws and waypoint switching."""
