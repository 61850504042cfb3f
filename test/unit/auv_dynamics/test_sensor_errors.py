"""Sensor error models: each datasheet term has the statistics it claims, measured on long
samples; the suites of config/sensors.yaml load and are ordered by grade; the DVL loses bottom
lock where it should; the position aids have their range-dependent noise, latency, losses and
outliers; the same seed gives the same errors."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pytest

from auv_config.errors import ConfigError
from auv_config.fields import Fields
from auv_config.scenario import load_scenario
from auv_config.sensors import list_presets, preset_spec, tune_sensors
from auv_dynamics.kinematics import Matrix3, rotation_matrix
from auv_dynamics.noise import GaussianStream
from auv_dynamics.sensor_errors import ErrorModel, ErrorProcess
from auv_dynamics.sensors import NO_FIX, NO_LOCK, Dvl, DvlSpec, Environment, Gps, GpsSpec, Imu, ImuSpec, Usbl, UsblSpec

ENV = Environment(rho=1025.0, g=9.81)


class Body:
    """A rigid body at a fixed state: 12-state view [u v w p q r N E D φ θ ψ], zero acceleration."""

    def __init__(self, x: Sequence[float]) -> None:
        self.x = list(x)

    def view(self) -> list[float]:
        return self.x

    def view_derivatives(self) -> list[float]:
        return [0.0] * 12

    def rotation(self) -> Matrix3:
        return rotation_matrix(self.x[9], self.x[10], self.x[11])


def _samples(model: ErrorModel, n: int, period: float = 0.05, seed: int = 1, truth: float = 0.0) -> np.ndarray:
    proc = ErrorProcess(model, 1, period, GaussianStream(np.random.default_rng(seed)))
    return np.array([proc.apply((truth,))[0] for _ in range(n)])


def test_white_noise_has_its_sigma_and_no_mean() -> None:
    y = _samples(ErrorModel(sigma=0.01), 40_000)
    assert abs(y.std() / 0.01 - 1.0) < 0.02
    assert abs(y.mean()) < 4 * 0.01 / math.sqrt(len(y))


def test_a_fixed_bias_is_the_mean_and_a_turn_on_bias_is_drawn_once_per_run() -> None:
    y = _samples(ErrorModel(sigma=0.01, bias=0.003), 40_000)
    assert abs(y.mean() - 0.003) < 4 * 0.01 / math.sqrt(len(y))
    runs = np.array([_samples(ErrorModel(bias_sigma=0.02), 5, seed=s) for s in range(2000)])
    assert np.all(runs == runs[:, :1])                        # constant within a run
    assert abs(runs[:, 0].std() / 0.02 - 1.0) < 0.06          # N(0, σ_b²) across runs


def test_a_gauss_markov_bias_has_its_steady_sigma_and_correlation_time() -> None:
    period, tau = 0.05, 5.0
    y = _samples(ErrorModel(gm_sigma=0.1, gm_tau=tau), 400_000, period)
    assert abs(y.std() / 0.1 - 1.0) < 0.05
    lag = round(tau / period)
    rho = np.corrcoef(y[:-lag], y[lag:])[0, 1]
    assert abs(rho - math.exp(-1.0)) < 0.05


@pytest.mark.slow
def test_a_random_walk_grows_with_the_square_root_of_time() -> None:
    period, q, n = 0.1, 0.01, 1000
    walks = np.array([_samples(ErrorModel(walk=q), n, period, seed=s) for s in range(600)])
    # y_k holds k steps of walk: Var = q² k T
    for k in (100, 400, 999):
        assert abs(walks[:, k].var() / (q * q * k * period) - 1.0) < 0.15


def test_the_scale_factor_is_the_slope() -> None:
    truth = np.linspace(-2.0, 2.0, 2001)
    proc = ErrorProcess(ErrorModel(sigma=1e-3, scale=0.004), 1, 0.2, GaussianStream(np.random.default_rng(3)))
    y = np.array([proc.apply((t,))[0] for t in truth])
    slope = np.polyfit(truth, y, 1)[0]
    assert abs(slope - 1.004) < 2e-4


def test_quantisation_rounds_to_the_lsb() -> None:
    proc = ErrorProcess(ErrorModel(quantum=0.001), 1, 0.2, GaussianStream(np.random.default_rng(3)))
    truth = np.random.default_rng(4).uniform(-1.0, 1.0, 1000)
    y = np.array([proc.apply((t,))[0] for t in truth])
    assert np.allclose(y / 0.001, np.round(y / 0.001), atol=1e-9)
    assert np.max(np.abs(y - truth)) <= 0.0005 + 1e-12


def test_the_compass_deviation_is_one_cycle_in_heading() -> None:
    imu = Imu(ImuSpec(heading_deviation=0.02), np.random.default_rng(7), ENV)
    b, c = imu.deviation
    for psi in np.linspace(-3.0, 3.0, 13):
        body = Body([0.0] * 11 + [psi])
        err = imu.read(body).attitude[2] - psi
        assert math.isclose(err, b * math.sin(psi) + c * math.cos(psi), abs_tol=1e-12)


def test_a_dvl_misalignment_rotates_the_velocity_it_sees() -> None:
    angles = []
    for seed in range(400):
        dvl = Dvl(DvlSpec(misalignment=0.01), np.random.default_rng(seed), ENV)
        u, v, w = dvl.read(Body([1.0] + [0.0] * 11)).velocity
        assert math.isclose(math.hypot(u, v, w), 1.0, rel_tol=1e-12)  # a rotation: the speed is kept
        angles.append(math.atan2(v, u))
        assert math.isclose(angles[-1], -dvl.misalignment[2], abs_tol=1e-3)
    assert abs(np.std(angles) / 0.01 - 1.0) < 0.1


@pytest.mark.slow
def test_random_dropouts_take_the_fraction_of_time_their_rate_and_duration_give() -> None:
    rate, duration = 0.01, 5.0
    dvl = Dvl(DvlSpec(rate=5.0, dropout_rate=rate, dropout_duration=duration), np.random.default_rng(2), ENV)
    body = Body([1.5] + [0.0] * 7 + [10.0, 0.0, 0.0, 0.0])
    lost = np.array([dvl.read(body) == NO_LOCK for _ in range(5 * 200_000)])
    expected = rate * duration / (1.0 + rate * duration)      # renewal: mean off / (mean on + mean off)
    assert abs(lost.mean() / expected - 1.0) < 0.15
    onsets = np.count_nonzero(np.diff(lost.astype(int)) == 1)
    assert abs(onsets / (200_000 / (1.0 / rate + duration)) - 1.0) < 0.15


def test_bottom_lock_is_lost_above_the_maximum_altitude_and_out_of_the_water() -> None:
    dvl = Dvl(DvlSpec(max_altitude=30.0), np.random.default_rng(2), Environment(1025.0, 9.81, seabed=50.0))

    def at(depth: float) -> bool:
        return dvl.read(Body([1.5] + [0.0] * 7 + [depth, 0.0, 0.0, 0.0])).valid

    assert [at(d) for d in (25.0, 19.0, -0.1, 20.0, 49.0)] == [True, False, False, True, True]


def _fixes(sensor: Usbl | Gps, body: Body, n: int) -> list:
    return [sensor.read(body) for _ in range(n)]


def test_usbl_noise_grows_with_slant_range_and_the_fix_reports_its_sigma() -> None:
    spec = UsblSpec(sigma=0.1, range_fraction=0.01, latency=0.0, loss_probability=0.0)
    for north in (100.0, 1000.0):
        usbl = Usbl(spec, np.random.default_rng(5), ENV)
        fixes = _fixes(usbl, Body([0.0] * 6 + [north, 0.0, 0.0] + [0.0] * 3), 4000)
        sigma = math.hypot(0.1, 0.01 * north)
        assert all(math.isclose(f.sigma, sigma) for f in fixes)
        err = np.array([f.position for f in fixes]) - (north, 0.0, 0.0)
        assert np.allclose(err.std(axis=0) / sigma, 1.0, atol=0.05)


def test_a_usbl_fix_is_of_the_position_latency_seconds_ago() -> None:
    spec = UsblSpec(sigma=0.0, range_fraction=0.0, latency=2.0, loss_probability=0.0)
    fix = Usbl(spec, np.random.default_rng(5), ENV).read(Body([1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 100.0, 50.0, 10.0,
                                                                0.0, 0.0, math.pi / 2]))
    assert np.allclose(fix.position, (100.0, 47.0, 10.0), atol=1e-12)   # heading east at 1.5 m/s


def test_usbl_losses_outliers_and_range() -> None:
    spec = UsblSpec(sigma=0.1, range_fraction=0.0, loss_probability=0.1, outlier_probability=0.05,
                    outlier_sigma=20.0, max_range=500.0)
    usbl = Usbl(spec, np.random.default_rng(9), ENV)
    fixes = _fixes(usbl, Body([0.0] * 6 + [100.0, 0.0, 0.0] + [0.0] * 3), 20_000)
    got = [f for f in fixes if f.valid]
    assert abs(1.0 - len(got) / len(fixes) - 0.1) < 0.01
    far = np.array([abs(f.position[0] - 100.0) > 1.0 for f in got])    # 10 σ of a good fix
    assert abs(far.mean() / (0.05 * 0.9601) - 1.0) < 0.15               # P(|N(0, 20²)| > 1) = 0.9601
    assert usbl.read(Body([0.0] * 6 + [600.0, 0.0, 0.0] + [0.0] * 3)) == NO_FIX


def test_gps_fixes_only_at_the_surface() -> None:
    gps = Gps(GpsSpec(sigma=2.0, max_depth=0.3), np.random.default_rng(1), ENV)
    assert gps.read(Body([0.0] * 8 + [5.0, 0.0, 0.0, 0.0])) == NO_FIX
    fix = gps.read(Body([0.0] * 6 + [10.0, 20.0, 0.1, 0.0, 0.0, 0.0]))
    assert fix.valid and fix.sigma == 2.0 and math.dist(fix.position, (10.0, 20.0, 0.1)) < 10.0


def test_the_same_seed_gives_the_same_errors() -> None:
    spec = preset_spec('low_cost', 'imu')
    body = Body([1.5, 0.0, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 5.0, 0.0, 0.0, 0.3])

    def run(seed: int) -> list:
        imu = Imu(spec, np.random.default_rng(seed), ENV)
        return [imu.read(body) for _ in range(50)]

    assert run(4) == run(4) and run(4) != run(5)


def test_the_suites_load_and_are_ordered_by_grade() -> None:
    assert list_presets() == ['low_cost', 'nav_grade', 'tactical']
    grades = ('nav_grade', 'tactical', 'low_cost')
    for kind, quantity in (('imu', 'heading'), ('imu', 'gyro'), ('dvl', 'velocity'), ('depth', 'pressure')):
        errors = [getattr(preset_spec(p, kind), quantity).variance() for p in grades]
        assert errors == sorted(errors), (kind, quantity, errors)
    scales = [preset_spec(p, 'dvl').velocity.scale_sigma for p in grades]
    assert scales == sorted(scales)


def test_a_scenario_switches_the_suite_keeping_the_rates_and_adds_an_aid() -> None:
    sc = load_scenario('gao2012_s_route', sets=('sensors={preset: low_cost, usbl: {latency: 2.0}}',))
    assert sc.sensor_preset == 'low_cost'
    assert [s.kind for s in sc.sensors] == ['imu', 'dvl', 'depth', 'usbl']
    assert [s.rate for s in sc.sensors] == [20.0, 5.0, 10.0, 0.5]
    assert sc.sensors[1] == preset_spec('low_cost', 'dvl')
    assert sc.sensors[3] == UsblSpec(**{**vars(preset_spec('low_cost', 'usbl')), 'latency': 2.0})


@pytest.mark.parametrize(('sensors', 'message'), [
    ({'preset': 'cheap'}, 'scenario.sensors.preset: must be one of low_cost, nav_grade, tactical'),
    ({'dvl': {'velocity': {'gm_tau': 0.0}}}, 'scenario.sensors.dvl.velocity.gm_tau: must be a finite number in '
                                             '[0.001, 86400]'),
    ({'dvl': {'dropout_rate': -1}}, 'scenario.sensors.dvl.dropout_rate: must be a finite number in [0, 10]'),
    ({'usbl': {'latency': 100}}, 'scenario.sensors.usbl.latency: must be a finite number in [0, 60]'),
    ({'sonar': {}}, 'scenario.sensors.sonar: unknown field'),
])
def test_bad_sensor_fields_name_the_field_and_range(sensors: dict, message: str) -> None:
    sc = load_scenario('gao2012_s_route')
    with pytest.raises(ConfigError, match='^' + message.replace('[', r'\[').replace(']', r'\]')):
        tune_sensors(Fields(sensors, 'scenario.sensors'), sc.vehicle.sensor_preset, sc.vehicle.sensors, 0.05)
    assert tune_sensors(Fields({'preset': 'low_cost'}, 'scenario.sensors'), sc.vehicle.sensor_preset,
                        sc.vehicle.sensors, 0.05)[0] == 'low_cost'
