"""Currents and waves against their definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_dynamics.current import Current, CurrentParams
from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.waves import WaveField, WaveParams, jonswap

SEA5 = WaveParams(hs=3.2, tp=9.7, gamma=3.3, direction=0.0, components=100)


def _field(seed: int = 1, params: WaveParams = SEA5) -> WaveField:
    return WaveField(params, np.random.default_rng(seed), 5.3, 5.31, 1025.0)


def test_jonswap_integrates_to_hs() -> None:
    omega = np.linspace(0.05, 10.0, 200_000)
    m0 = np.trapezoid(jonswap(omega, 3.2, 9.7, 3.3), omega)
    assert 4.0 * math.sqrt(m0) == pytest.approx(3.2, rel=0.02)
    assert omega[np.argmax(jonswap(omega, 3.2, 9.7, 3.3))] == pytest.approx(2 * math.pi / 9.7, rel=1e-3)


def test_sampled_components_reproduce_hs() -> None:
    assert 4.0 * math.sqrt(_field().m0) == pytest.approx(3.2, rel=0.03)


def test_elevation_statistics_match_spectrum() -> None:
    field = _field()
    t = np.arange(0.0, 3600.0, 0.5)
    zeta = np.array([field.elevation(0.0, 0.0, ti) for ti in t])
    assert abs(zeta.mean()) < 0.05
    assert 4.0 * zeta.std() == pytest.approx(3.2, rel=0.08)


def test_wave_loads_shrink_with_depth() -> None:
    field = _field()
    rot = rotation_matrix(0.0, 0.0, 0.0)
    rms = []
    for depth in (5.0, 20.0, 100.0):
        tau = np.array([field.loads((0.0, 0.0, depth), rot, t) for t in np.arange(0.0, 600.0, 1.0)])
        rms.append(np.sqrt((tau[:, 2] ** 2).mean()))
    assert rms[0] > rms[1] > rms[2]
    assert rms[2] < 0.05 * rms[0]


def test_same_seed_same_sea() -> None:
    assert _field(7).elevation(10.0, 5.0, 3.0) == _field(7).elevation(10.0, 5.0, 3.0)
    assert _field(7).elevation(10.0, 5.0, 3.0) != _field(8).elevation(10.0, 5.0, 3.0)


def test_constant_current_velocity() -> None:
    c = Current(CurrentParams(speed=0.5, alpha=math.radians(15), beta=math.radians(25)), 0.01, np.random.default_rng(0))
    n, e, d = c.velocity_ned
    assert math.hypot(math.hypot(n, e), d) == pytest.approx(
        0.5 * math.sqrt(math.cos(0.2618) ** 2 * math.cos(0.4363) ** 2 + math.sin(0.4363) ** 2
                        + math.sin(0.2618) ** 2 * math.cos(0.4363) ** 2), rel=1e-3)
    assert e == pytest.approx(0.5 * math.sin(math.radians(25)))


@pytest.mark.parametrize('dt', [0.01, 0.1])
def test_gauss_markov_stationary_sigma_independent_of_step(dt: float) -> None:
    params = CurrentParams(speed=0.5, alpha=0.0, beta=0.0, random=True, speed_sigma=0.05,
                           angle_sigma=0.02, time_constant=20.0, speed_max=5.0)
    c = Current(params, dt, np.random.default_rng(2))
    n = int(20000 / dt)
    samples = np.empty(n // 10)
    for i in range(n):
        c.step()
        if i % 10 == 0:
            samples[i // 10] = c.speed
    assert samples.mean() == pytest.approx(0.5, abs=0.01)
    assert samples.std() == pytest.approx(0.05, rel=0.1)
