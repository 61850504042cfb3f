"""Plant cores (no ROS): vehicle models, actuators, currents, waves, sensors, integration."""
