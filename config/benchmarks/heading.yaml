name: heading
description: >-
  A heading autopilot on the NPS AUV II: Gao et al. 2012's S-route (seven waypoints, 6 m depth,
  the EKF with USBL fixes) in calm water, the current and sea-state-5 waves. The depth stays with
  the scenario's own PD; the node under test steers the rudder.
kind: heading_controller
scenarios: [gao2012_s_route]
seas: [calm, current, waves]
seeds: {first: 1, count: 20}
wall_budget: 600
headline: [cte_rms_long, cte_max_long, heading_error_rms_deg, mission_time, saturation_rate]
