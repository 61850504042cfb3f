"""Extended Kalman filter navigator on synthetic readings with exactly the noise its parameters declare.

The truth is a level run at constant body velocity (1.5 m/s surge) on a constant heading or a
gentle constant turn; the readings are drawn from the filter's own models (white noise, the
random constants from their priors unless a test fixes them): IMU 20 Hz with f = ν̇ + ω×ν − Rᵀgⁿ,
DVL 5 Hz, depth 10 Hz, optional position fixes; T = 0.05 s. Consistency is judged by the
average NEES over Monte Carlo runs (seeds 0…M−1) against its two-sided 95 % χ² region for the
horizontal position, 99 % for the other states (Bar-Shalom, Li & Kirubarajan 2001 §5.4.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pytest
from scipy.stats import chi2

from auv_dynamics.sensors import ATMOSPHERE_PA
from auv_guidance.ekf import EkfParams, ExtendedKalmanFilter, State, wrap
from auv_msgs_py.state import HORIZONTAL, View
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, ImuReading

T = 0.05
SPEED = 1.5
DEPTH = 10.0
DVL_EVERY, DEPTH_EVERY = 4, 2
#: x̂'s body velocity ν, and the states of the motion's NEES: ν, ψ, b_g
VELOCITY = [State.U, State.V, State.W]
MOTION = [*VELOCITY, State.YAW, State.GYRO_BIAS]
#: exact models: no inflation, so the filter's Q is the truth's noise
EXACT = EkfParams(initial_position=(0.0, 0.0, DEPTH), velocity_process_sigma=0.0)


@dataclass(frozen=True)
class Run:
    """One simulated run: the truth, the estimates and the filter at the end."""

    ekf: ExtendedKalmanFilter
    t: np.ndarray              # s, per step
    truth: np.ndarray          # (K, 3) NED
    heading: np.ndarray        # (K,) true ψ, rad (unwrapped)
    estimate: np.ndarray       # (K, 12) x̂
    pcov: np.ndarray           # (K, 3) P_NN, P_NE, P_EE
    velocity_var: np.ndarray   # (K,) trace of P_νν
    jump: np.ndarray           # (K,) horizontal change of the estimate over the step, m
    error: np.ndarray          # (12,) x̂ − x at the end, ψ wrapped


def _track(t: np.ndarray, heading: float, turn_rate: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """N, E (from the origin) and ψ of the run at times ``t``."""
    psi = heading + turn_rate * t
    if turn_rate == 0.0:
        return SPEED * t * math.cos(heading), SPEED * t * math.sin(heading), psi
    rad = SPEED / turn_rate
    return rad * (np.sin(psi) - math.sin(heading)), -rad * (np.cos(psi) - math.cos(heading)), psi


def simulate(params: EkfParams, seed: int, duration: float, *, heading: float = math.radians(30.0),
             turn_rate: float = 0.0, heading_bias: float = 0.0, deviation: tuple[float, float] = (0.0, 0.0),
             fix_every: int = 0, fix_sigma: float = 0.5,
             fix_latency: float = 0.0, dvl_lost: tuple[float, float] = (math.inf, math.inf),
             outlier: tuple[int, float] = (-1, 0.0)) -> Run:
    """Run the filter on readings drawn from its models. ``fix_every`` > 0: a USBL fix every that many
    steps of the position ``fix_latency`` s earlier; ``dvl_lost``: the window (s) without bottom lock;
    ``outlier``: (step, metres) — the fix of that step displaced north."""
    rng = np.random.default_rng(seed)
    k_max = round(duration / T) + 1
    t = np.arange(k_max) * T
    north, east, psi = _track(t, heading, turn_rate)
    fix_n, fix_e, _ = _track(t - fix_latency, heading, turn_rate)
    start = rng.normal(0.0, params.initial_sigma, 3)
    gyro_bias = (rng.normal(0.0, params.gyro_bias_sigma) + np.concatenate(
        ([0.0], np.cumsum(rng.normal(0.0, params.gyro_bias_walk * math.sqrt(T), k_max - 1))))).tolist()
    scale = rng.normal(0.0, params.dvl_scale_sigma)
    att = (rng.normal(0.0, 1.0, (k_max, 3)) * (params.attitude_sigma, params.attitude_sigma, params.heading_sigma)
           ).tolist()
    gyro = rng.normal(0.0, params.gyro_sigma, (k_max, 3)).tolist()
    acc = rng.normal(0.0, params.accel_sigma, (k_max, 3)).tolist()
    dvl = rng.normal(0.0, params.dvl_sigma, (k_max, 3)).tolist()
    depth = rng.normal(0.0, params.depth_sigma, k_max).tolist()
    fix = rng.normal(0.0, fix_sigma, (k_max, 3)).tolist()
    ekf = ExtendedKalmanFilter(replace(params, initial_position=(start[0], start[1], DEPTH + start[2])), T)
    g = params.gravity
    estimate = np.empty((k_max, 12))
    pcov = np.empty((k_max, 3))
    velocity_var = np.empty(k_max)
    lost0, lost1 = dvl_lost
    for k in range(k_max):
        a, w, f = att[k], gyro[k], acc[k]
        readings: dict[str, object] = {
            'imu': ImuReading((a[0], a[1], wrap(psi[k] + heading_bias + deviation[0] * math.sin(psi[k])
                                                 + deviation[1] * math.cos(psi[k]) + a[2])),
                              (w[0], w[1], turn_rate + gyro_bias[k] + w[2]),
                              (f[0], turn_rate * SPEED + f[1], -g + f[2])),
            'dvl': None, 'depth': None, 'usbl': None}
        if k % DVL_EVERY == 0:
            n = dvl[k]
            readings['dvl'] = (DvlReading((0.0, 0.0, 0.0), valid=False) if lost0 <= t[k] < lost1 else
                               DvlReading(((1.0 + scale) * SPEED + n[0], n[1], n[2])))
        if k % DEPTH_EVERY == 0:
            readings['depth'] = DepthReading(ATMOSPHERE_PA + params.rho_g * (DEPTH + depth[k]))
        if fix_every and k % fix_every == 0:
            n = fix[k]
            readings['usbl'] = FixReading((fix_n[k] + n[0] + (outlier[1] if k == outlier[0] else 0.0),
                                           fix_e[k] + n[1], DEPTH + n[2]), fix_sigma)
        estimate[k] = ekf.update(readings)
        pcov[k] = ekf.position_covariance()
        velocity_var[k] = np.trace(ekf.state_covariance()[np.ix_(VELOCITY, VELOCITY)])
    truth = np.column_stack((north, east, np.full(k_max, DEPTH)))
    jump = np.hypot(*np.diff(estimate[:, HORIZONTAL], axis=0, prepend=estimate[:1, HORIZONTAL]).T)
    error = ekf.state() - (*truth[-1], SPEED, 0.0, 0.0, psi[-1], gyro_bias[-1], heading_bias, scale, *deviation)
    error[State.YAW] = wrap(error[State.YAW])
    return Run(ekf, t, truth, psi, estimate, pcov, velocity_var, jump, error)


def horizontal_nees(run: Run) -> np.ndarray:
    """eᵀ P⁻¹ e of the horizontal position error, per step."""
    en, ee = (run.estimate[:, HORIZONTAL] - run.truth[:, 0:2]).T
    pnn, pne, pee = run.pcov.T
    return (pee * en * en - 2.0 * pne * en * ee + pnn * ee * ee) / (pnn * pee - pne * pne)


def final_nees(run: Run, states: list[int]) -> float:
    """eᵀ P⁻¹ e at the end of the run, over the states ``states`` of x̂."""
    e = run.error[states]
    return float(e @ np.linalg.solve(run.ekf.state_covariance()[np.ix_(states, states)], e))


def sigma(run: Run) -> np.ndarray:
    """Horizontal σ = √(P_NN + P_EE), per step."""
    return np.sqrt(run.pcov[:, 0] + run.pcov[:, 2])


def horizontal_error(run: Run) -> np.ndarray:
    """|p̂ − p| horizontally, m, per step."""
    return np.hypot(*(run.estimate[:, 6:8] - run.truth[:, 0:2]).T)


@pytest.mark.slow
@pytest.mark.parametrize(('fix_every', 'turn_rate'), [(40, 0.0), (0, 0.0), (0, 0.03)],
                         ids=['usbl_every_2s', 'dvl_only', 'dvl_only_turning'])
def test_position_nees_is_consistent_over_monte_carlo_runs(fix_every: int, turn_rate: float) -> None:
    """Exact models, M = 40 seeds (0…39) of a straight line (or a 50 m radius turn): the average
    horizontal NEES at t = 25, 50, 75, 100 s lies in the two-sided 95 % region χ²₂ₘ(0.025, 0.975)/M,
    the final NEES of (ν, ψ, b_g) in its two-sided 99 % region (5M dof); the velocity converges. With
    USBL fixes (σ 0.5 m every 2 s) the σ settles well below the initial fix's; without, the
    covariance grows (DVL-aided dead reckoning; a 1 cm initial fix, so that the growth, not the
    initial draw, dominates the NEES)."""
    params = replace(EXACT, aids=('usbl',)) if fix_every else replace(EXACT, initial_sigma=0.01)
    m, checked = 40, [500, 1000, 1500, 2000]
    nees = np.zeros(len(checked))
    motion = 0.0
    fixes = rejected = 0
    for seed in range(m):
        run = simulate(params, seed, 100.0, fix_every=fix_every, turn_rate=turn_rate)
        nees += horizontal_nees(run)[checked]
        motion += final_nees(run, MOTION)
        assert np.abs(run.estimate[-200:, View.U] - SPEED).max() < 0.02
        assert np.abs(run.estimate[-200:, [View.V, View.W]]).max() < 0.02
        assert np.abs(run.estimate[-200:, View.R] - turn_rate).max() < 0.01   # r − b̂_g
        if fix_every:
            status = run.ekf.status()
            fixes += int(status['fixes_usbl'])
            rejected += int(status['rejected_usbl'])
    low, high = chi2.ppf([0.025, 0.975], 2 * m) / m
    assert np.all((low < nees / m) & (nees / m < high)), (nees / m, low, high)
    low, high = chi2.ppf([0.005, 0.995], 5 * m) / m
    assert low < motion / m < high, (motion / m, low, high)
    s = sigma(run)[checked]
    if fix_every:
        assert fixes + rejected == m * len(run.t[::fix_every])
        assert rejected <= 0.005 * fixes       # the gate at 0.999 rejects ~0.1 % of good fixes
        assert s[-1] < 0.3 * params.initial_sigma
    else:
        assert np.all(np.diff(s) > 0.0)
        assert s[-1] > 1.5 * s[0]


def test_dvl_dropout_is_bridged_by_the_imu() -> None:
    """No bottom lock for 30 s: σ grows step by step and by a visible factor, the error stays within
    3σ; once lock returns the velocity covariance shrinks back. (A 5 cm initial fix: the growth
    shows against it.)"""
    run = simulate(replace(EXACT, initial_sigma=0.05), 7, 100.0, dvl_lost=(40.0, 70.0))
    lost = (run.t >= 40.0) & (run.t < 70.0)
    s = sigma(run)
    assert np.all(np.diff(s[lost]) > 0.0)
    assert s[lost][-1] > 5.0 * s[lost][0]
    assert np.all(horizontal_error(run) < 3.0 * s)
    after = np.searchsorted(run.t, 70.0)
    assert run.velocity_var[after - 1] > 20.0 * run.velocity_var[-1]
    assert run.velocity_var[after - 1] > run.velocity_var[np.searchsorted(run.t, 40.0) - 1]
    assert run.ekf.status()['rejected_dvl'] == '0'


@pytest.mark.slow
def test_dvl_dropout_covariance_is_consistent() -> None:
    """M = 40 runs losing bottom lock at 20 s: at 50 s, 30 s into the dropout, the average NEES of
    the velocity (the IMU's accelerometer and tilt noise integrated) and of the horizontal position
    lie in their two-sided 99 % regions."""
    params = replace(EXACT, initial_sigma=0.05)
    m = 40
    velocity = position = 0.0
    for seed in range(m):
        run = simulate(params, seed, 50.0, dvl_lost=(20.0, math.inf))
        velocity += final_nees(run, VELOCITY)
        position += final_nees(run, [State.NORTH, State.EAST])
    for total, dof in ((velocity, 3), (position, 2)):
        low, high = chi2.ppf([0.005, 0.995], dof * m) / m
        assert low < total / m < high, (dof, total / m, low, high)


def test_usbl_outlier_is_rejected_at_the_gate() -> None:
    """One fix 50 m off among good ones: rejected and counted, the estimate does not jump."""
    bad = 40 * 30
    params = replace(EXACT, aids=('usbl',))
    run = simulate(params, 3, 100.0, fix_every=40, outlier=(bad, 50.0))
    status = run.ekf.status()
    assert status['rejected_usbl'] == '1'
    assert status['fixes_usbl'] == str(len(run.t[::40]) - 1)
    assert run.jump[bad] < 0.5
    assert horizontal_error(run)[-1] < 3.0 * sigma(run)[-1]
    clean = simulate(params, 3, 100.0, fix_every=40)
    assert clean.ekf.status()['rejected_usbl'] == '0'


def test_heading_through_180_degrees_stays_continuous() -> None:
    """A gentle turn through ψ = ±180° with noisy headings that wrap both ways: ψ̂ stays in (−π, π],
    its error (wrapped) stays small at every step and its step-to-step change never jumps by 2π;
    the position is unaffected."""
    params = replace(EXACT, aids=('usbl',))
    run = simulate(params, 11, 60.0, heading=math.pi - 0.05, turn_rate=0.002, fix_every=40)
    psi_hat = run.estimate[:, View.YAW]
    assert int(run.ekf.status()['rejected_heading']) <= 5     # ~0.1 % of 1201 at the gate, no more
    assert np.all((psi_hat > -math.pi) & (psi_hat <= math.pi))
    assert psi_hat.min() < -3.0 and psi_hat.max() > 3.0     # it did cross
    error = np.array([wrap(a - b) for a, b in zip(psi_hat, run.heading, strict=True)])
    assert np.abs(error).max() < 5.0 * params.heading_sigma
    steps = np.array([wrap(a - b) for a, b in zip(psi_hat[1:], psi_hat[:-1], strict=True)])
    assert np.abs(steps).max() < 0.02
    assert horizontal_error(run)[-1] < 3.0 * sigma(run)[-1]


def test_heading_bias_is_estimated_from_position_fixes() -> None:
    """A 1° AHRS bias with a 1° prior: USBL fixes make it observable (b̂_ψ within 0.5° of 1°);
    without them it is not, the cross-track error grows, but stays within the filter's 3σ."""
    params = replace(EXACT, heading_bias_sigma=math.radians(1.0), aids=('usbl',))
    bias = math.radians(1.0)
    aided = simulate(params, 5, 200.0, heading_bias=bias, fix_every=40)
    b = State.HEADING_BIAS
    assert abs(aided.ekf.state()[b] - bias) < math.radians(0.5)
    assert abs(aided.ekf.state()[b] - bias) < 3.0 * math.sqrt(aided.ekf.state_covariance()[b, b])
    assert float(aided.ekf.status()['heading_bias_deg']) == pytest.approx(1.0, abs=0.5)
    assert horizontal_error(aided)[-1] < 3.0 * sigma(aided)[-1]
    alone = simulate(replace(params, aids=()), 5, 200.0, heading_bias=bias)
    error = horizontal_error(alone)
    assert abs(alone.ekf.state()[b]) < math.radians(0.1)        # unobservable: stays at its prior
    assert error[-1] > 3.0 * error[len(error) // 10]               # grows with the distance
    assert np.all(error < 3.0 * sigma(alone))


def test_fix_latency_is_compensated() -> None:
    """Fixes 2 s old: modelled, they are accepted and the estimate stays within 3σ; taken as current
    (latency 0 in the filter), the estimate lags the 3 m the vehicle moved in those 2 s."""
    params = replace(EXACT, aids=('usbl',), usbl_latency=2.0)
    run = simulate(params, 13, 100.0, fix_every=40, fix_latency=2.0)
    assert run.ekf.status()['rejected_usbl'] == '0'
    assert np.all(horizontal_error(run)[200:] < 3.0 * sigma(run)[200:])
    naive = simulate(replace(params, usbl_latency=0.0), 13, 100.0, fix_every=40, fix_latency=2.0)
    lag = horizontal_error(naive)[-1]
    assert lag > 2.0
    assert lag > 10.0 * sigma(naive)[-1]


def test_interface() -> None:
    """reads, aids, the 12-state layout, the pose covariance layout, status keys."""
    with pytest.raises(ValueError, match='lbl'):
        ExtendedKalmanFilter(replace(EXACT, aids=('lbl',)), T)
    ekf = ExtendedKalmanFilter(replace(EXACT, initial_position=(1.0, 2.0, 3.0), aids=('usbl', 'gps')), T)
    assert ekf.reads == ('imu', 'dvl', 'depth', 'usbl', 'gps')
    # nothing before the first IMU reading
    assert ekf.update({'dvl': DvlReading((1.0, 0.0, 0.0))}) == [0.0] * 6 + [1.0, 2.0, 3.0] + [0.0] * 3
    x = ekf.update({'imu': ImuReading((0.1, -0.2, 4.0), (0.01, 0.02, 0.03), (0.0, 0.0, -9.81)),
                    'dvl': DvlReading((1.0, 0.0, 0.0)), 'gps': FixReading((1.0, 2.0, 3.0), 1.0, valid=False)})
    assert x[3:6] == [0.01, 0.02, 0.03]
    assert x[9:11] == [0.1, -0.2]
    assert x[11] == pytest.approx(4.0 - 2.0 * math.pi)
    assert x[0] == pytest.approx(1.0, abs=1e-3)
    cov = np.array(ekf.covariance()).reshape(6, 6)
    assert np.allclose(cov, cov.T)
    assert cov[0, 0] == pytest.approx(0.25) and cov[3, 3] == pytest.approx(EXACT.attitude_sigma**2)
    assert cov[5, 5] == pytest.approx(EXACT.heading_sigma**2)
    assert ekf.position_covariance() == (cov[0, 0], cov[0, 1], cov[1, 1])
    status, x_hat = ekf.status(), ekf.state()
    assert status['sigma'] == f'{math.sqrt(0.5):.3f}'
    assert status['dvl_scale'] == f'{x_hat[State.DVL_SCALE]:.5f}'
    assert status['gyro_bias'] == f'{x_hat[State.GYRO_BIAS]:.2e}'
    assert {'distance', 'heading_bias_deg', 'dvl_scale', 'gyro_bias', 'rejected_dvl', 'rejected_heading',
            'rejected_depth', 'rejected_usbl', 'fixes_usbl', 'rejected_gps', 'fixes_gps'} <= status.keys()
    assert status['fixes_gps'] == '0'


@pytest.mark.slow
def test_a_compass_deviation_is_learnt_on_a_turn_with_fixes_and_bounded_without() -> None:
    """A one-cycle deviation δψ = B sin ψ + C cos ψ (B, C = 1.5°, -1°; prior 1.5° each): circling
    at 3°/s with USBL fixes, the filter separates B and C (within 0.5°); without fixes they stay
    near the prior but the position error stays within the filter's 3σ."""
    params = replace(EXACT, heading_deviation_sigma=math.radians(1.5), aids=('usbl',))
    deviation = (math.radians(1.5), math.radians(-1.0))
    aided = simulate(params, 3, 400.0, turn_rate=math.radians(3.0), deviation=deviation, fix_every=40)
    assert np.allclose(aided.ekf.state()[[State.DEVIATION_B, State.DEVIATION_C]], deviation, atol=math.radians(0.5))
    alone = simulate(replace(params, aids=()), 3, 400.0, turn_rate=math.radians(3.0), deviation=deviation)
    assert np.all(horizontal_error(alone) < 3.0 * sigma(alone))
