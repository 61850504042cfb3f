name: cross_table
description: >-
  Every controller on every vehicle it fits: each paper's scenario flown with its own controllers,
  then with each plane's controller swapped for every other one the registry accepts for that
  vehicle (its design model, joints and inputs), with that controller's default parameters — in
  calm water, the current and sea-state-5 waves, over 20 seeds.
scenarios: [gao2012_3d, guo2003_square, nguyen2020_dive_cruise_ascend, underactuated_circle]
cross: true
seas: [calm, current, waves]
seeds: {first: 1, count: 20}
wall_budget: 300
headline: [cte_rms_long, depth_error_rms, heading_error_rms_deg, mission_time, saturation_rate]
table: {heading: [cte_rms_long, tracking_error_rms], depth: depth_error_rms, speed: cruise_speed_rms}
