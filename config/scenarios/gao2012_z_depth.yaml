name: gao2012_z_depth
description: >-
  Gao et al. 2012 §4.2: NPS AUV II tracks the Z-shaped depth profile (80 m → 40 m → 80 m → 40 m
  every 250 m along track) on a straight northbound track with the single-input multi-state
  sliding-mode depth controller and its dynamic boundary layer, under hydroplane limits of ±60°
  and ±20°/s. The paper runs at 5 m/s; the NPS AUV II model tops out at 1.88 m/s (propeller limit
  157 rad/s, u = 0.012 n), so this runs at 150 rad/s → 1.8 m/s.
vehicle: nps_auv2
sensors: {preset: tactical}   # tactical-grade AHRS + 600 kHz DVL (config/sensors.yaml)
sea: calm
seed: 1
time_limit: 700.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
initial:
  position: [0.0, 0.0, 80.0]         # NED, m: on the first waypoint, at the first level
  attitude_deg: [0.0, 0.0, 0.0]
  velocity: [1.8, 0.0, 0.0, 0.0, 0.0, 0.0]
  actuators: {propeller: 150.0}
command_source:
  type: gnc
  duration: 650.0
  # DVL smoothed over 1 s: the SMC's k_w w and h_w w terms would pass its 0.01 m/s noise to the
  # 20 deg/s rate limit (8 % of steps infeasible without, 0.01 % with)
  navigation: {type: dead_reckoning, initial_sigma: 0.5, drift_fraction: 0.005, velocity_tau: 1.0,
               stale_timeout: 1.0}
  route:
    waypoints: [[0, 0], [1000, 0]]
    switching: {rule: projection, threshold: 1.0}
  guidance:
    type: gao2012_los_cte
    depth_profile: [[0, 80], [250, 80], [250, 40], [500, 40], [500, 80], [750, 80], [750, 40], [1000, 40]]
  controllers:
    heading: {type: gao2012_heading_smc}
    # closed-loop poles (1/s), one at zero (eq. (41)); eta: climb/dive rate far from the reference
    # (m/s); phi0: nominal boundary layer (m of sigma), widened on line by eqs. (45)-(48)
    depth: {type: gao2012_depth_smc, design_speed: 1.8, poles: [0, -0.3, -0.4, -0.5], eta: 0.8, phi0: 3.0}
  fixed: {propeller: 150.0, bow_plane_deg: 0.0}
  safe: {propeller: 150.0, stern_plane_deg: -15.0}   # failsafe: planes to rise, keep way on
