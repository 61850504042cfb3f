"""Currents and waves against their definitions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_dynamics.current import Current, CurrentParams
from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.wave_loads import HullInWaves
from auv_dynamics.waves import WaveField, WaveParams, jonswap

SEA5 = WaveParams(hs=3.2, tp=9.7, gamma=3.3, direction=0.0, components=100)


def _field(seed: int = 1, params: WaveParams = SEA5) -> WaveField:
    return WaveField(params, np.random.default_rng(seed))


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
    hull = HullInWaves(_field(), 5.3, 5.31, 1025.0, 9.81, np.zeros((6, 6)))
    rot = rotation_matrix(0.0, 0.0, 0.0)
    rms = []
    for depth in (5.0, 20.0, 100.0):
        tau = np.array([hull.forcing((0.0, 0.0, depth), rot, (0.0, 0.0, 0.0), t).tau
                        for t in np.arange(0.0, 600.0, 1.0)])
        rms.append(np.sqrt((tau[:, 2] ** 2).mean()))
    assert rms[0] > rms[1] > rms[2]
    assert rms[2] < 0.05 * rms[0]


def test_particles_drift_with_the_stokes_drift() -> None:
    """A water particle followed through the sampled kinematics (RK4) for 30 min from 6 m: its mean
    velocity along β_w is the Stokes drift Σ ω k A² e^{-2kd} of the components, within 20 % (the
    wave groups make the drift itself fluctuate), and it stays at its depth."""
    field = _field(1)
    omega = field.omega

    def velocity(s: float, d: float, t: float) -> tuple[float, float]:
        v = np.sum(omega * field.amplitudes(t) * np.exp(field.k * complex(-d, s)))
        return v.real, -v.imag

    s, d, h = 0.0, 6.0, 0.2
    for i in range(9000):
        t = i * h
        k1 = velocity(s, d, t)
        k2 = velocity(s + h / 2 * k1[0], d + h / 2 * k1[1], t + h / 2)
        k3 = velocity(s + h / 2 * k2[0], d + h / 2 * k2[1], t + h / 2)
        k4 = velocity(s + h * k3[0], d + h * k3[1], t + h)
        s += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        d += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
    assert s / 1800.0 == pytest.approx(field.stokes_drift(6.0), rel=0.2)
    assert abs(d - 6.0) < 2.5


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


@pytest.mark.slow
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
