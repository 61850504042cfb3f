name: depth
description: >-
  A depth autopilot on the NPS AUV II: Gao et al. 2012's Z profile (80 m → 40 m → 80 m → 40 m
  every 250 m along a straight track, hydroplanes within ±60° and ±20°/s) in calm water, the
  current and sea-state-5 waves. The heading stays with the scenario's own SMC; the node under
  test drives the stern plane.
kind: depth_controller
scenarios: [gao2012_z_depth]
seas: [calm, current, waves]
seeds: {first: 1, count: 20}
wall_budget: 600
headline: [depth_error_rms, depth_error_max, depth_overshoot_max, mission_time, saturation_rate]
