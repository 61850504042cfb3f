"""The navigators in the closed loop: the EKF's noise model comes from the scenario's sensor
suite, its aids from the scenario's sensors; dead reckoning bridges a DVL dropout on the last
good velocity; a slow fix source is not taken for a silent one; with USBL fixes the EKF's error
stays bounded where dead reckoning and the unaided EKF drift; the launcher summary reports
the filter's consistency."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_config.errors import ConfigError
from auv_config.gnc import build_navigation
from auv_config.navigators.ekf import noise_model
from auv_config.scenario import load_scenario
from auv_config.sensors import preset_spec
from auv_dynamics.sensors import ATMOSPHERE_PA, NO_LOCK
from auv_guidance.dead_reckoning import DeadReckoning, DeadReckoningParams
from auv_guidance.ekf import ExtendedKalmanFilter
from auv_guidance.sensor_watch import SensorWatch
from auv_msgs_py.state import HORIZONTAL, POSITION
from auv_msgs_py.types import DepthReading, DvlReading, ImuReading
from auv_sim.headless import headless_metrics, run_headless

pytestmark = pytest.mark.slow

S = 1_000_000_000


def test_the_ekf_takes_its_noise_model_from_the_suite_and_its_aids_from_the_scenario() -> None:
    sc = load_scenario('gao2012_s_route', sets=('sensors.preset=low_cost',))
    params = sc.gnc.navigation.params
    imu, dvl = preset_spec('low_cost', 'imu'), preset_spec('low_cost', 'dvl')
    assert params.aids == ('usbl',) and params.usbl_latency == preset_spec('low_cost', 'usbl').latency
    assert params.heading_sigma == imu.heading.sigma and params.attitude_sigma == imu.attitude.sigma
    # the DVL's yaw misalignment is a heading bias to the filter; the compass deviation its own states
    assert params.heading_bias_sigma == pytest.approx(math.hypot(imu.heading.gm_sigma, dvl.misalignment))
    assert params.heading_deviation_sigma == imu.heading_deviation
    assert params.dvl_scale_sigma == dvl.velocity.scale_sigma
    body = sc.vehicle.rigid_body
    assert all(getattr(params, k) == v for k, v in noise_model(sc.sensors, body.g, body.rho * body.g).items())
    unaided = load_scenario('gao2012_s_route', sets=('command_source.navigation.aids=[]',))
    assert unaided.gnc.navigation.params.aids == () and 'usbl' not in unaided.gnc.nav_inputs


@pytest.mark.parametrize(('sets', 'message'), [
    (('sensors={preset: tactical}', 'command_source.navigation.aids=[usbl]'),
     r'^scenario\.command_source\.navigation\.aids: must be a list of the aids the scenario adds to its sensors '
     r'\(\[\]\); got \[\'usbl\'\]$'),
    (('command_source.navigation.gate_probability=0.1',),
     r'^scenario\.command_source\.navigation\.gate_probability: must be a finite number in \[0\.5, 1\]'),
])
def test_bad_ekf_fields_name_the_field(sets: tuple[str, ...], message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        load_scenario('gao2012_s_route', sets=sets)


def test_dead_reckoning_bridges_a_dropout_on_the_last_good_velocity() -> None:
    dr = DeadReckoning(DeadReckoningParams((0.0, 0.0, 0.0)), 0.05)
    imu = ImuReading((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, -9.81))
    depth = DepthReading(ATMOSPHERE_PA + 1025.0 * 9.81 * 5.0)
    dr.update({'imu': imu, 'dvl': DvlReading((1.0, 0.0, 0.0)), 'depth': depth})
    for _ in range(200):                               # 10 s without bottom lock
        x = dr.update({'imu': imu, 'dvl': NO_LOCK, 'depth': depth})
    assert x[0] == 1.0 and x[6] == pytest.approx(10.0)


def test_a_slow_fix_source_is_stale_after_two_of_its_periods_not_the_timeout() -> None:
    watch = SensorWatch(('imu', 'usbl'), S, periods_ns={'imu': S // 20, 'usbl': 2 * S})
    watch.seen('imu', 3 * S)
    watch.seen('usbl', 0)
    assert watch.stale(3 * S) is None
    watch.seen('imu', 5 * S)
    assert watch.stale(5 * S) == 'usbl sensor stale: none for 5.00 s at t = 5.00 s'
    assert watch.stale(5 * S + S // 20) is not None


def _horizontal_error(sets: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Time, horizontal error of the estimate and slant range to the USBL transceiver, per step."""
    sc = load_scenario('gao2012_s_route', sets=('sensors={preset: low_cost, usbl: {}}', *sets))
    res = run_headless(sc, duration=600.0)
    nav = res.loop.nav.values
    x = res.x[:len(nav)]
    return res.t[:len(nav)], np.hypot(*(nav[:, HORIZONTAL] - x[:, HORIZONTAL]).T), np.hypot(*x[:, POSITION].T)


def test_usbl_fixes_bound_the_ekf_error_where_the_unaided_filters_drift() -> None:
    """Low-cost suite on the S-route for 600 s (one leg and a half): dead reckoning and the
    unaided EKF drift by metres (the compass deviation, the DVL's scale); with the USBL the EKF's
    error stays below the fixes' own σ(r) = √(σ₀² + (k r)²) at every range, however far it has
    travelled."""
    t, aided, slant = _horizontal_error(())
    usbl = preset_spec('low_cost', 'usbl')
    fix_sigma = np.hypot(usbl.sigma, usbl.range_fraction * slant)
    _, unaided, _ = _horizontal_error(('command_source.navigation.aids=[]',))
    _, dead, _ = _horizontal_error(('command_source.navigation={type: dead_reckoning}',))
    settled = t > 100.0
    assert np.all(aided[settled] < fix_sigma[settled])
    for drifting in (unaided, dead):
        assert drifting[-1] > 3.0 * aided[-1] and drifting[-1] > 2.0 * fix_sigma[-1]


def test_the_summary_reports_the_filters_consistency() -> None:
    sc = load_scenario('gao2012_s_route')
    res = run_headless(sc, duration=300.0)
    nav = headless_metrics(res, sc).navigation
    assert isinstance(build_navigation(sc.gnc, sc.context, sc.sensors).navigator, ExtendedKalmanFilter)
    assert nav is not None
    assert 0.5 < nav.nees_mean < 8.0 and 0.5 < nav.nees_within_95 <= 1.0
    assert nav.lines()[0].startswith('navigation: horizontal error RMS ')
    truth = load_scenario('gao2012_s_route', sets=('command_source.navigation={type: truth}',))
    none = headless_metrics(run_headless(truth, duration=20.0), truth).navigation
    assert none is not None and none.error_rms == 0.0 and math.isnan(none.nees_mean)
