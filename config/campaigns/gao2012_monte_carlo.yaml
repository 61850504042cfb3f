name: gao2012_monte_carlo
description: >-
  Gao et al. 2012 §4 as a Monte Carlo campaign: the S-route (CTE/LOS sliding-mode steering, depth
  held by PD) and the 3-D route (the same steering with the depth SMC and its dynamic boundary
  layer) in calm water, the current and sea-state-5 waves, over 100 seeds (sensor noise, current
  walk, wave phases), each seed flying an NPS AUV II whose manoeuvring derivatives are off by up to
  ±10 % from the ones the controllers were designed on.
scenarios: [gao2012_s_route, gao2012_3d]
seas: [calm, current, waves]
seeds: {first: 1, count: 100}
model_error:
  percent: 10
  # the derivatives of the controllers' design models (Gao eqs. (23), (34)) and the sway, heave and
  # cross-flow terms that load them
  coefficients: [hydrodynamics.Yv, hydrodynamics.Yr, hydrodynamics.Ydr, hydrodynamics.Nv, hydrodynamics.Nr,
                 hydrodynamics.Ndr, hydrodynamics.Nrdot, hydrodynamics.Zw, hydrodynamics.Zq, hydrodynamics.Zds,
                 hydrodynamics.Muw, hydrodynamics.Muq, hydrodynamics.Mds, hydrodynamics.Mqdot, cross_flow.cdy,
                 cross_flow.cdz]
wall_budget: 300
headline: [cte_rms_long, cte_max_long, depth_error_rms, mission_time, saturation_rate]
thresholds: {cte_rms_long: 1.0, cte_max_long: 3.0, depth_error_max: 1.0}
