# Named sea states. Combine them with '+': --sea current+waves.
# Angles in degrees at this edge. Sources: Gao et al. 2012 §4 (α_c = 15°, β_c = 25°;
# sea state 5 with Hs = 3.2 m, encounter angle 0°). The current's speed statistics and
# the peak period are not given in the paper: V_c = 0.3 m/s mean (σ 0.05 m/s, 300 s
# correlation time) and Tp = 9.7 s (the modal period of sea state 5, Fossen 2021
# Table 10.2, ITTC) with the JONSWAP γ = 3.3 are our choices.
calm: {}
current:
  current:
    speed: 0.3
    alpha_deg: 15.0
    beta_deg: 25.0
    random: true
    speed_sigma: 0.05
    angle_sigma_deg: 3.0
    time_constant: 300.0
    speed_min: 0.0
    speed_max: 1.0
waves:
  waves:
    hs: 3.2
    tp: 9.7
    gamma: 3.3
    direction_deg: 0.0      # waves travel towards north: encounter angle 0° for heading 0°
    components: 100
