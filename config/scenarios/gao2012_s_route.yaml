name: gao2012_s_route
description: >-
  Gao et al. 2012 §4.1: NPS AUV II follows the S-shaped route with the combined cross-track-error /
  line-of-sight sliding-mode steering and waypoint switching, at constant propeller speed and 6 m
  depth (shallow enough for sea-state-5 waves to act on the hull). Navigation: the EKF fusing the
  tactical-grade IMU, DVL and depth with USBL fixes from a ship on the first waypoint, and the
  steering's boundary layers widened to spare the rudder's rate (the paper: dead reckoning and
  fixed layers; --set 'command_source.navigation={type: dead_reckoning}'
  --set command_source.controllers.heading.rate_share=0 flies it so).
vehicle: nps_auv2
# tactical-grade AHRS + 600 kHz DVL (config/sensors.yaml), and USBL fixes of the suite's class
sensors: {preset: tactical, usbl: {}}
sea: calm
seed: 1
time_limit: 1500.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
initial:
  position: [0.0, 0.0, 6.0]          # NED, m: on the first waypoint
  attitude_deg: [0.0, 0.0, 12.3]     # heading along the first leg
  velocity: [1.5, 0.0, 0.0, 0.0, 0.0, 0.0]
  actuators: {propeller: 125.0}
command_source:
  type: gnc
  duration: 1400.0
  navigation: {type: ekf, initial_sigma: 0.5, stale_timeout: 1.0}
  route:
    waypoints: [[0, 0], [275, 60], [275, 120], [25, 120], [25, 180], [275, 180], [275, 240], [25, 240]]
    switching: {rule: radius, threshold: 10.0}
  guidance:
    type: gao2012_los_cte
    los_enter_deg: 40.0
    los_exit_deg: 30.0
    lookahead: 15.0
  controllers:
    # rate_share: the layers widen so that the surfaces' fluctuation (sensor noise, wave motion)
    # moves the rudder at most at 30 % of its 20°/s (auv_control/cte_los_smc.py)
    heading: {type: gao2012_heading_smc, lam: 0.1, eta1: 0.05, phi1: 0.05, lam2: 0.4, eta2: 0.1, phi2: 0.05,
              rate_share: 0.3}
    depth: {type: depth_pd}               # holds the initial depth (no depth_profile)
  # The paper's n = 5 r/s would give only 0.38 m/s with the Healey & Lienard propeller
  # (u = 0.012 n, n in rad/s); 125 rad/s (≈ 20 r/s) gives the model's design speed, 1.5 m/s.
  fixed: {propeller: 125.0, bow_plane_deg: 0.0}
  safe: {propeller: 30.0}
