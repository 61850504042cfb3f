name: turning_circle
description: >-
  NPS AUV II open-loop turning circle: 60 s straight run at constant propeller speed,
  then a constant 20° rudder at the same propeller speed until the circle is steady.
vehicle: nps_auv2
sensors: {preset: tactical}   # tactical-grade AHRS + 600 kHz DVL (config/sensors.yaml)
sea: calm
seed: 1
time_limit: 400.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
initial:
  position: [0.0, 0.0, 30.0]        # NED, m
  attitude_deg: [0.0, 0.0, 0.0]
  velocity: [1.5, 0.0, 0.0, 0.0, 0.0, 0.0]
  actuators: {propeller: 125.0}     # rad/s: steady u = 0.012 n = 1.5 m/s
command_source:
  type: open_loop
  duration: 360.0
  table:
    - {t: 0.0, rudder_deg: 0.0, propeller: 125.0}
    - {t: 60.0, rudder_deg: 20.0}
