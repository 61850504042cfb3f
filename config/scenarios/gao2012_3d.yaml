name: gao2012_3d
description: >-
  Gao et al. 2012, both planes together: the S-route of §4.1 flown while following a depth
  profile — 10 m, a 10 m step down to 20 m after 300 m along track, a ramp back up to 10 m
  between 700 and 800 m — with the cross-track-error / line-of-sight rudder SMC and the
  single-input multi-state stern-plane SMC, dead reckoning, at 1.5 m/s (n = 125 rad/s).
vehicle: nps_auv2
# tactical-grade AHRS + 600 kHz DVL (config/sensors.yaml); dead reckoning as the paper
sensors: {preset: tactical}
sea: calm
seed: 1
time_limit: 1500.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
initial:
  position: [0.0, 0.0, 10.0]         # NED, m: on the first waypoint, at the first level
  attitude_deg: [0.0, 0.0, 12.3]     # heading along the first leg
  velocity: [1.5, 0.0, 0.0, 0.0, 0.0, 0.0]
  actuators: {propeller: 125.0}
command_source:
  type: gnc
  duration: 1400.0
  navigation: {type: dead_reckoning, initial_sigma: 0.5, drift_fraction: 0.005, velocity_tau: 1.0,
               stale_timeout: 1.0}
  route:
    waypoints: [[0, 0], [275, 60], [275, 120], [25, 120], [25, 180], [275, 180], [275, 240], [25, 240]]
    switching: {rule: radius, threshold: 10.0}
  guidance:
    type: gao2012_los_cte
    los_enter_deg: 40.0
    los_exit_deg: 30.0
    lookahead: 15.0
    depth_profile: [[0, 10], [300, 10], [300, 20], [700, 20], [800, 10]]
  controllers:
    heading: {type: gao2012_heading_smc, lam: 0.1, eta1: 0.05, phi1: 0.05, lam2: 0.4, eta2: 0.1, phi2: 0.05}
    depth: {type: gao2012_depth_smc, design_speed: 1.5, poles: [0, -0.3, -0.4, -0.5], eta: 0.6, phi0: 2.0}
  fixed: {propeller: 125.0, bow_plane_deg: 0.0}
  safe: {propeller: 125.0, stern_plane_deg: -15.0}   # failsafe: planes to rise, keep way on
