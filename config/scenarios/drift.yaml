name: drift
description: >-
  NPS AUV II with no thrust and neutral fins for 600 s: the hull settles and drifts with
  whatever current the sea has (try --sea current).
vehicle: nps_auv2
sensors: {preset: tactical}   # tactical-grade AHRS + 600 kHz DVL (config/sensors.yaml)
sea: current
seed: 1
time_limit: 700.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
initial:
  position: [0.0, 0.0, 30.0]
  attitude_deg: [0.0, 0.0, 0.0]
  velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
command_source:
  type: open_loop
  duration: 600.0
  table:
    - {t: 0.0, rudder_deg: 0.0, stern_plane_deg: 0.0, propeller: 0.0}
