name: heading_hm1
description: >-
  A heading autopilot on the AUV-HM1 (differential thrust): Guo et al. 2003's square of waypoint
  circles at 2 m depth in calm water and a current (no waves: at 2 m the hull broaches in
  sea-state-5 troughs). The node under test commands both thrusters (thruster_port,
  thruster_starboard), the common thrust holding the cruise speed.
kind: heading_controller
scenarios: [guo2003_square]
seas: [calm, current]
seeds: {first: 1, count: 20}
wall_budget: 600
headline: [cte_rms, cte_max, heading_error_rms_deg, mission_time, saturation_rate]
