# Named sensor suites: the error terms of each sensor kind, from datasheet figures. A vehicle
# names its suite and the rates it samples at (sensors: {preset: NAME, imu: {rate: 20}, ...});
# a scenario may switch the suite (sensors: {preset: NAME}), tune any term
# (sensors: {dvl: {dropout_rate: 0.01}}) and add the position aids of the suite (sensors: {usbl: {}}).
# Every quantity takes {sigma, bias, bias_sigma, gm_sigma, gm_tau, walk, scale, scale_sigma,
# quantum} in its SI unit (rad, rad/s, m/s^2, m/s, Pa; auv_dynamics/sensor_errors.py):
# white noise per sample, fixed bias, turn-on bias (drawn per run), Gauss-Markov bias (steady
# sigma, correlation time s), random walk (unit/sqrt(s)), scale factor (fixed, drawn per run),
# quantisation step. A datasheet's "per sqrt(Hz)" density D becomes the per-sample sigma D sqrt(rate);
# a datasheet's "+-" accuracy is taken as 1 sigma.

nav_grade:
  description: >-
    Navigation grade, the AUV-HM1's class (Guo et al. 2003 §6: a fibre-optic gyro and a 300 kHz
    DVL): north-seeking FOG AHRS (iXblue PHINS / Kearfott SeaNav class), 300 kHz DVL
    (Teledyne RDI Workhorse Navigator 300), quartz pressure sensor (Paroscientific 8000 series).
  imu:
    # roll/pitch 0.01 deg dynamic; heading 0.1 deg sec(latitude) at 45 deg N as a slow error
    # (Gauss-Markov, 0.14 deg, 30 min: the Schuler-damped gyrocompass error wanders slowly)
    attitude: {sigma: 1.7e-4, bias_sigma: 1.0e-4}
    heading: {sigma: 3.0e-4, gm_sigma: 2.5e-3, gm_tau: 1800.0}
    # FOG: angle random walk 0.0015 deg/sqrt(h) is far below; 0.005 deg/s per sample covers the
    # output filter; bias stability 0.01 deg/h
    gyro: {sigma: 8.7e-5, bias_sigma: 5.0e-8, walk: 1.0e-9}
    # servo accelerometers: 50 ug bias, 20 ug/sqrt(Hz) -> 9e-4 m/s^2 per sample at 20 Hz
    accel: {sigma: 9.0e-4, bias_sigma: 5.0e-4}
  dvl:
    # long-term accuracy +-0.4 % +-0.2 cm/s (each datasheet "+-" taken as 1 sigma): the 0.4 % as the
    # run's scale factor, the 0.2 cm/s as a wandering bias (bottom type, sound speed) over a turn-on
    # offset of 0.1 cm/s; single-ping noise 0.3 cm/s at 5 Hz, 1 mm/s LSB
    velocity: {sigma: 0.003, bias_sigma: 0.001, gm_sigma: 0.002, gm_tau: 120.0, scale_sigma: 0.004, quantum: 0.001}
    misalignment: 1.0e-3          # rad, residual after a calibration run (0.06 deg)
    max_altitude: 200.0           # m, bottom-track range of 300 kHz
    dropout_rate: 0.0005          # per s: a lost lock every ~30 min (fish, steep slope)
    dropout_duration: 3.0         # s
  depth:
    # zeroed at the surface before the dive: the residual offset (barometric change, drift) 50 Pa;
    # 10 Pa noise, 1 Pa resolution
    pressure: {sigma: 10.0, bias_sigma: 50.0, quantum: 1.0}
  usbl:
    # Sonardyne Ranger 2 class: 0.1 % of slant range (1 sigma ~0.2 %), 1 s latency
    sigma: 0.1
    range_fraction: 0.002
    latency: 1.0
    loss_probability: 0.02
    outlier_probability: 0.01
    outlier_sigma: 10.0
  gps: {sigma: 1.5}

tactical:
  description: >-
    Tactical grade, the hybrid glider's (Nguyen et al. 2020 ref. [13]): ring-laser-gyro AHRS with a
    geomagnetic heading (Honeywell HG1700 class), compact 600 kHz DVL (Teledyne Pathfinder 600),
    piezo-resistive pressure sensor rated 300 m.
  imu:
    # attitude 0.1 deg; heading 0.3 deg as a 15 min Gauss-Markov (magnetic reference filtered by
    # the gyros); ARW 0.125 deg/sqrt(h) -> 1.6e-4 rad/s per sample at 20 Hz; bias stability 1 deg/h
    attitude: {sigma: 1.0e-3, bias_sigma: 1.0e-3}
    heading: {sigma: 1.0e-3, gm_sigma: 5.0e-3, gm_tau: 900.0}
    heading_deviation: 2.0e-3     # rad, residual one-cycle deviation after calibration
    gyro: {sigma: 1.6e-4, bias_sigma: 4.8e-6, walk: 1.0e-8}
    accel: {sigma: 4.0e-3, bias_sigma: 1.0e-3}
  dvl:
    # long-term +-0.4 % +-0.2 cm/s (as the nav-grade DVL's); 0.7 cm/s single-ping noise
    velocity: {sigma: 0.007, bias_sigma: 0.001, gm_sigma: 0.002, gm_tau: 120.0, scale_sigma: 0.004, quantum: 0.001}
    misalignment: 2.0e-3
    max_altitude: 90.0            # m, 600 kHz bottom-track range
    dropout_rate: 0.001
    dropout_duration: 5.0
  depth:
    # zeroed at the surface: a residual offset of 100 Pa (1 cm); 0.002 % FS resolution = 60 Pa noise
    pressure: {sigma: 60.0, bias_sigma: 100.0, quantum: 6.0}
  usbl:
    sigma: 0.2
    range_fraction: 0.005
    latency: 1.0
    loss_probability: 0.05
    outlier_probability: 0.02
    outlier_sigma: 15.0
  gps: {sigma: 2.0}

low_cost:
  description: >-
    Low cost, the Maritime I's class: MEMS AHRS with a magnetic compass (Xsens MTi-300 class),
    compact DVL (Water Linked A50 / Nortek DVL500 class), piezo-resistive pressure sensor.
  imu:
    # roll/pitch 0.3 deg dynamic with a 0.2 deg mounting offset; heading 1 deg in a clean field:
    # 0.3 deg white, 0.5 deg wandering (10 min), and the hull's residual hard iron as a one-cycle
    # deviation of 1 deg 1-sigma amplitude per axis (Bowditch §6)
    attitude: {sigma: 5.0e-3, bias_sigma: 3.5e-3}
    heading: {sigma: 5.0e-3, gm_sigma: 8.7e-3, gm_tau: 600.0}
    heading_deviation: 1.75e-2
    # 0.007 deg/s/sqrt(Hz) -> 3.9e-4 rad/s per sample; in-run bias instability 10 deg/h; turn-on 0.2 deg/s
    gyro: {sigma: 3.9e-4, bias_sigma: 3.5e-3, gm_sigma: 4.8e-5, gm_tau: 100.0}
    # 120 ug/sqrt(Hz) -> 5e-3 m/s^2 per sample; 1 mg turn-on bias
    accel: {sigma: 5.0e-3, bias_sigma: 1.0e-2}
  dvl:
    # long-term +-1 % +-0.5 cm/s (the 1 % as the run's scale factor, the 0.5 cm/s as turn-on and
    # wandering biases), 1 cm/s noise
    velocity: {sigma: 0.01, bias_sigma: 0.002, gm_sigma: 0.003, gm_tau: 60.0, scale_sigma: 0.01, quantum: 0.001}
    misalignment: 8.7e-3          # rad, 0.5 deg: mounted by drawing, not calibrated
    max_altitude: 50.0            # m
    dropout_rate: 0.003           # per s: lost lock every ~5 min (aeration, weed, a steep bottom)
    dropout_duration: 5.0
  depth:
    # zeroed at the surface: a residual offset of 300 Pa (3 cm); 0.01 % of 2 MPa resolution
    pressure: {sigma: 50.0, bias_sigma: 300.0, quantum: 200.0}
  usbl:
    # entry-level USBL: 1 % of slant range, 1.5 s latency, frequent multipath outliers
    sigma: 0.5
    range_fraction: 0.01
    latency: 1.5
    loss_probability: 0.1
    outlier_probability: 0.05
    outlier_sigma: 20.0
  gps: {sigma: 2.5}
