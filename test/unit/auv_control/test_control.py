"""The heading SMC laws (Gao et al. 2012 eqs. (21)-(30)), the yaw design model and the depth PD."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_config.vehicles import load_vehicle
from auv_control.cte_los_smc import HeadingSmc, HeadingSmcParams
from auv_control.depth_pd import DepthPd, DepthPdParams
from auv_control.yaw_model import YawModel
from auv_dynamics.nps_auv2 import yaw_derivatives
from auv_msgs_py.types import GuidanceOutput, Mode

MODEL = YawModel.from_derivatives(yaw_derivatives(load_vehicle('nps_auv2')))
LAW = HeadingSmc(HeadingSmcParams(MODEL), 'rudder')


def _guidance(mode: Mode = Mode.CTE, e: float = 0.0, psi_tilde: float = 0.0, desired: float = 0.0,
              depth: float = 10.0, depth_rate: float = 0.0) -> GuidanceOutput:
    return GuidanceOutput(1, mode, e, 0.0, psi_tilde, desired, 50.0, (0.0, 0.0), 0.0, depth, depth_rate)


def _x(r: float = 0.0, psi: float = 0.0) -> list[float]:
    return [1.5, 0.0, 0.0, 0.0, 0.0, r, 0.0, 0.0, 5.0, 0.0, 0.0, psi]


def _cte_sigma(x: list[float], g: GuidanceOutput) -> float:
    """σ₁ = U cos ψ̃ r + 2λ U sin ψ̃ + λ² e (eq. (24)) at the law's state (U = 1.5)."""
    lam, speed, pt = LAW.params.lam, 1.5, g.heading_error
    return speed * math.cos(pt) * x[5] + 2 * lam * speed * math.sin(pt) + lam**2 * g.cross_track_error


def _los_sigma(x: list[float], g: GuidanceOutput) -> float:
    """σ₂ = r + λ₂ ψ̃_LOS recovered from the LOS rudder δ = -[(a + λ₂) r + η₂ tanh(σ₂/φ₂)] / b."""
    p, a, b = LAW.params, MODEL.a(1.5), MODEL.b(1.5)
    rudder = LAW.rudder(x, g)
    return p.phi2 * math.atanh(-(b * rudder + (a + p.lam2) * x[5]) / p.eta2)


def test_yaw_model_of_nps_auv2() -> None:
    """a = ½ρL⁴N_r U/(I_z - ½ρL⁵N_ṙ), b = ½ρL³N_δ U²/(...) from Healey & Lienard's table."""
    inertia = 13587.0 + 0.5 * 1025 * 5.3**5 * 3.4e-3
    assert MODEL.a(1.5) == pytest.approx(-0.5 * 1025 * 5.3**4 * 1.6e-2 * 1.5 / inertia)
    assert MODEL.b(1.5) == pytest.approx(-0.5 * 1025 * 5.3**3 * 1.3e-2 * 2.25 / inertia)
    assert MODEL.a(1.5) == pytest.approx(-0.465, abs=0.005)
    assert MODEL.b(1.5) == pytest.approx(-0.107, abs=0.002)


def test_cte_law_steers_back_towards_the_path() -> None:
    """Starboard of the path (e > 0): the rudder turns the vehicle to port (δ > 0, since b < 0)."""
    assert LAW.rudder(_x(), _guidance(Mode.CTE, e=2.0)) > 0
    assert LAW.rudder(_x(), _guidance(Mode.CTE, e=-2.0)) < 0


def test_cte_law_reaches_the_surface_at_the_designed_rate() -> None:
    """With the design model as the plant, σ̇₁ = -η₁ sat(σ₁/φ₁): check by a finite difference."""
    p = LAW.params
    x, g = _x(r=0.01), _guidance(Mode.CTE, e=1.0, psi_tilde=0.05)
    rudder, sigma = LAW.rudder(x, g), _cte_sigma(x, g)
    speed, a, b, h = 1.5, MODEL.a(1.5), MODEL.b(1.5), 1e-6
    r1 = x[5] + h * (a * x[5] + b * rudder)
    pt1 = g.heading_error + h * x[5]
    e1 = g.cross_track_error + h * speed * math.sin(g.heading_error)
    sigma1 = speed * math.cos(pt1) * r1 + 2 * p.lam * speed * math.sin(pt1) + p.lam**2 * e1
    expected = -p.eta1 * max(-1.0, min(1.0, sigma / p.phi1))
    assert (sigma1 - sigma) / h == pytest.approx(expected, rel=1e-4)


def test_cte_boundary_layer_makes_the_law_continuous() -> None:
    small = LAW.rudder(_x(), _guidance(Mode.CTE, e=1e-4))
    assert small == pytest.approx(-LAW.rudder(_x(), _guidance(Mode.CTE, e=-1e-4)))
    assert abs(small) < 1e-3


def test_singular_heading_gives_zero_rudder() -> None:
    g = _guidance(Mode.CTE, e=5.0, psi_tilde=math.radians(89.0))
    assert abs(math.cos(g.heading_error)) < LAW.params.singular_cos and LAW(_x(), g).commands['rudder'] == 0.0


def test_los_law_turns_towards_the_line_of_sight_and_saturates_smoothly() -> None:
    """ψ above ψ_LOS → port rudder; the reaching term is bounded by η₂ (tanh)."""
    assert LAW.rudder(_x(psi=0.5), _guidance(Mode.LOS, desired=0.0)) > 0
    far = LAW.rudder(_x(psi=3.0), _guidance(Mode.LOS, desired=0.0))
    assert far == pytest.approx(-LAW.params.eta2 / MODEL.b(1.5), rel=1e-3)
    wrapped = _los_sigma(_x(psi=math.radians(179.0)), _guidance(Mode.LOS, desired=math.radians(-179.0)))
    assert wrapped == pytest.approx(LAW.params.lam2 * math.radians(-2.0))  # error through ±180°


def test_depth_pd_signs() -> None:
    """δ_s > 0 pitches the nose down (M_δs < 0): wanted when too shallow or pitched up."""
    law = DepthPd(DepthPdParams(), 'stern_plane')
    g = _guidance(depth=10.0)

    def stern(x: list[float]) -> float:
        return law(x, g).commands['stern_plane']

    assert stern([1.5, 0, 0, 0, 0, 0, 0, 0, 5.0, 0, 0, 0]) == pytest.approx(2.0 * 0.35)  # θ_d at -20°
    assert stern([1.5, 0, 0, 0, 0, 0, 0, 0, 15.0, 0, 0, 0]) < 0
    assert stern([1.5, 0, 0, 0, 0, 0, 0, 0, 10.0, 0, 0.1, 0]) > 0
    assert stern([1.5, 0, 0, 0, 0.05, 0, 0, 0, 10.0, 0, 0, 0]) > 0  # pitching up: damped


def test_the_rate_bounded_layer_keeps_noise_off_the_rudder_rate_and_leaves_a_transient_alone() -> None:
    """A surface that jitters by white noise: with the fixed layer the switching term moves the
    rudder by more than its 20°/s rate limit allows; with κ = 0.3 the layer widens until the
    jitter moves it at about 30 % of that limit, and far outside the layer the command is the
    fixed law's (the full reaching gain)."""
    rate_limit, period = math.radians(20.0), 0.05
    fixed = HeadingSmc(HeadingSmcParams(MODEL, rate_limit=rate_limit, period=period), 'rudder')
    bounded = HeadingSmc(HeadingSmcParams(MODEL, rate_share=0.3, rate_limit=rate_limit, period=period), 'rudder')
    rng = np.random.default_rng(1)
    noise = rng.normal(0.0, 0.3, 2000)                          # e jitter, m: σ₁ jitters by λ² e
    rates = {}
    for name, law in (('fixed', fixed), ('bounded', bounded)):
        rudder = np.array([law.rudder(_x(), _guidance(Mode.CTE, e=float(e))) for e in noise])
        rates[name] = np.sqrt(np.mean(np.diff(rudder[200:]) ** 2)) / period
    assert rates['fixed'] > rate_limit
    assert rates['bounded'] == pytest.approx(0.3 * rate_limit, rel=0.25)
    assert bounded.phi > fixed.params.phi1
    far = _guidance(Mode.CTE, e=40.0)
    assert bounded.rudder(_x(), far) == pytest.approx(fixed.rudder(_x(), far))
