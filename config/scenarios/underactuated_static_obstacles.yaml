name: underactuated_static_obstacles
description: >-
  The paper's §5 static obstacles at (5, 4) and (4, 0): Maritime I, started at (-1, 0.5), tracks a line
  north at 0.5 m/s over the edge of the second and steers round it by the virtual-force moment (23)-(26),
  a seeded random moment breaking the head-on symmetry.
vehicle: maritime_i
sea: calm
seed: 1
time_limit: 90.0
timing: {dt: 0.01, control_period: 0.05, step_timeout: 5.0}
# the paper simulates with the state known: a navigation-grade suite (the Maritime I's own is low_cost)
sensors: {preset: nav_grade}
initial:
  position: [-1.0, 0.5, 2.0]   # NED, m: x = north, y = east; 2 m deep (ours)
  attitude_deg: [0.0, 0.0, 0.0]
  velocity: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
# reference (ours: the paper's figure has none we can read): from the start due north at 0.5 m/s,
# over the edge of obs2 (4, 0) and past obs1 (5, 4) 3.5 m abeam; both radii 0.5 m (ours)
obstacles:
  sensor: {range: 10.0, position_sigma: 0.02, velocity_sigma: 0.01}   # a forward sonar's (ours)
  list:
    - {id: 1, radius: 0.5, north: {offset: 5.0}, east: {offset: 4.0}}
    - {id: 2, radius: 0.5, north: {offset: 4.0}, east: {offset: 0.0}}
command_source:
  type: gnc
  duration: 40.0
  navigation: {type: dead_reckoning, initial_sigma: 0.1, drift_fraction: 0.002, stale_timeout: 2.0}
  guidance:
    type: underactuated_trajectory
    reference: {north: {offset: -1.0, rate: 0.5}, east: {offset: 0.5}}
  controllers:
    # a = 40, b = 2, k4 = 1 (the paper); d_min = 3 m (ours: with the paper's 2 m this law's tracking
    # pulls the hull to 0.24 m of obs2's surface, inside the 0.3 m circle the avoidance keeps round
    # the vehicle; 3 m passes it 0.65 m off), k = 0.3 (the paper)
    heading: {type: underactuated_smc, k: 0.3, k1: 0.5, k2: 0.5, k3: 0.5, surge_lambda: 0.5, surge_gain: 50.0, yaw_gain: 30.0,
              surge_layer: 0.05, yaw_layer: 0.05, tau_x_max: 200.0, tau_n_max: 100.0, sideslip_tau: 1.0,
              model_error: {mass: 0.05, damping: -0.05},
              avoidance: {d_min: 3.0, a: 40.0, b: 2.0, k4: 1.0, vehicle_radius: 0.3}}
  safe: {thruster_port: 0.0, thruster_starboard: 0.0}
