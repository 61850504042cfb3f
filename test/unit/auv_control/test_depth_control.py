"""Depth SMC of Gao et al. 2012 §3.2: pole placement, the zero-eigenvalue surface, the
saturated reaching law and the dynamic boundary layer (45)-(47) over a recorded run."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from auv_config.scenario import load_scenario
from auv_config.vehicles import load_vehicle
from auv_control.depth_smc import DepthSmc, DepthSmcParams, SurfaceDesign
from auv_control.diving_model import DivingModel
from auv_dynamics.nps_auv2 import diving_derivatives
from auv_dynamics.vehicle import Limits
from auv_msgs_py.types import GuidanceOutput, Mode
from auv_sim.headless import run_headless

DIVING = diving_derivatives(load_vehicle('nps_auv2'))
MODEL = DivingModel.from_derivatives(DIVING, 1.8)
POLES = (0.0, -0.3, -0.4, -0.5)


def _guidance(depth: float, rate: float = 0.0) -> GuidanceOutput:
    return GuidanceOutput(1, Mode.CTE, 0.0, 0.0, 0.0, 0.0, 100.0, (0.0, 0.0), 0.0, depth, rate)


def _x(depth: float, w: float = 0.0, q: float = 0.0, theta: float = 0.0) -> list[float]:
    return [1.8, 0.0, w, 0.0, q, 0.0, 0.0, 0.0, depth, 0.0, theta, 0.0]


def test_model_is_the_vertical_plane_of_the_plant() -> None:
    """Kinematics rows of eq. (34) and the stern plane's sign: δ_s > 0 pitches the nose down."""
    a, b = MODEL.a, MODEL.b
    assert a[2].tolist() == [0.0, 1.0, 0.0, 0.0]          # θ̇ = q
    assert a[3].tolist() == [1.0, 0.0, -1.8, 0.0]         # Ḋ = w - U θ
    assert b[1] < 0 and b[2] == b[3] == 0.0
    assert np.all(a[:, 3] == 0.0)                          # depth feeds nothing back: an integrator


def test_pole_placement_gives_the_requested_poles_and_h_is_the_zero_eigenvector() -> None:
    d = SurfaceDesign.place(MODEL, POLES)
    ac = MODEL.a - np.outer(MODEL.b, d.k)
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(ac).real), sorted(POLES), atol=1e-9)
    np.testing.assert_allclose(np.linalg.eigvals(ac).imag, 0.0, atol=1e-9)
    np.testing.assert_allclose(ac.T @ d.h, 0.0, atol=1e-9)   # eq. (41): hᵀ A_c = 0
    assert d.h[3] == 1.0 and d.k[3] == pytest.approx(0.0, abs=1e-12)
    assert d.hb == pytest.approx(d.h @ MODEL.b) and d.hb > 0


@pytest.mark.parametrize('poles', [(0.0, -0.3, 0.4, -0.5), (-0.1, -0.3, -0.4, -0.5), (0.0, -0.3, -0.3, -0.5),
                                   (0.0, -0.3, -0.4)])
def test_unusable_poles_are_refused(poles: tuple[float, ...]) -> None:
    with pytest.raises(ValueError, match='poles'):
        SurfaceDesign.place(MODEL, poles)


def test_reaching_law_inside_and_outside_the_layer() -> None:
    p = DepthSmcParams(MODEL, POLES, eta=0.8, phi0=3.0,                 # rate wide: amplitude alone binds
                       limits=Limits.symmetric(DepthSmcParams(MODEL).limits.high, 10.0))
    law = DepthSmc(p, 'stern_plane')
    hb = law.design.hb
    inside = law(_x(41.0), _guidance(40.0))                     # σ = 1 m < φ0: linear part of sat
    assert inside.diagnostics.sigma == pytest.approx(1.0)
    assert inside.diagnostics.phi == 3.0
    assert inside.commands['stern_plane'] == pytest.approx(-0.8 * 1.0 / (hb * 3.0))
    outside = DepthSmc(p, 'stern_plane')(_x(50.0), _guidance(40.0))           # σ = 10 m: sat = 1, φ follows |σ| (45)
    assert outside.diagnostics.phi == pytest.approx(10.0)
    plane = outside.commands['stern_plane']
    assert plane == pytest.approx(-0.8 / hb) and plane < 0  # too deep: nose up
    assert outside.diagnostics.feasible
    rate = DepthSmc(p, 'stern_plane')(_x(39.0, theta=0.2), _guidance(40.0, rate=0.3))   # Ḋ_d enters as Ḋ_d/(hᵀb)
    assert rate.diagnostics.equivalent == pytest.approx(-law.design.k[2] * 0.2 + 0.3 / hb)


def test_boundary_layer_widens_to_keep_the_command_within_amplitude_and_rate() -> None:
    p = DepthSmcParams(MODEL, POLES, eta=5.0, phi0=1.0)        # a reaching term far beyond the limits
    law = DepthSmc(p, 'stern_plane')
    window = p.limits.rate_high * p.period
    first = law(_x(80.0), _guidance(40.0))                      # a 40 m step from rest
    assert first.diagnostics.feasible and first.diagnostics.phi > 40.0
    assert first.commands['stern_plane'] == pytest.approx(-window)  # as far as the rate allows in one step
    out = first
    for _ in range(200):                                        # held state: walks to the amplitude limit
        prev, out = out, law(_x(80.0), _guidance(40.0))
        assert abs(out.commands['stern_plane'] - prev.commands['stern_plane']) <= window + 1e-12
    assert out.commands['stern_plane'] == pytest.approx(p.limits.low)


def test_boundary_layer_satisfies_45_to_47_over_a_recorded_z_run() -> None:
    """Every step of the Z profile in waves: φ ≥ max(φ0, |σ|); where feasible the command is
    within ±60° and within 20°/s of the previous one; infeasible steps are rare."""
    sc = load_scenario('gao2012_z_depth', sea='waves')
    res = run_headless(sc, duration=300.0)
    s = res.loop.diagnostics['depth']
    sigma, phi, equivalent, feasible = (s[k] for k in ('sigma', 'phi', 'equivalent', 'feasible'))
    tuned = sc.gnc.controllers['depth'].params
    p, joint = tuned.params, tuned.joint
    law = DepthSmc(p, joint)
    assert np.all(phi >= np.maximum(p.phi0, np.abs(sigma)))                          # (45)
    command = equivalent - p.eta * sigma / (law.design.hb * phi)
    stern = sc.vehicle.actuator_names.index(joint)
    previous = np.concatenate(([p.initial], res.commands[: len(command) - 1, stern]))
    ok = feasible == 1.0
    lim = p.limits
    assert np.all((command[ok] >= lim.low - 1e-12) & (command[ok] <= lim.high + 1e-12))          # (46)
    step = command[ok] - previous[ok]
    assert np.all((step >= lim.rate_low * p.period - 1e-12) & (step <= lim.rate_high * p.period + 1e-12))  # (47)
    assert np.mean(ok) > 0.999
    assert np.all(np.abs(res.actuators[:, stern]) <= math.radians(60.0) + 1e-12)


def test_the_integral_surface_places_five_poles_and_removes_the_current_offset() -> None:
    """Optional ξ = ∫(D - D_d) dt: five poles; in current (vertical component ≈ 0.07 m/s) the
    plain surface settles ~1 m off the 10 m level, the integral one within ~0.3 m RMS."""
    model = DivingModel.from_derivatives(DIVING, 1.5, integral=True)
    poles = (0.0, -0.2, -0.3, -0.4, -0.5)
    d = SurfaceDesign.place(model, poles)
    ac = model.a - np.outer(model.b, d.k)
    np.testing.assert_allclose(np.sort(np.linalg.eigvals(ac).real), sorted(poles), atol=1e-8)
    np.testing.assert_allclose(ac.T @ d.h, 0.0, atol=1e-8)
    rms = {}
    for integral in (False, True):
        sc = load_scenario('gao2012_3d', sea='current')
        component = sc.gnc.controllers['depth']
        depth = component.params
        if integral:
            depth = replace(depth, params=replace(depth.params, model=model, poles=poles))
        controllers = {**sc.gnc.controllers, 'depth': replace(component, params=depth)}
        sc = replace(sc, gnc=replace(sc.gnc, controllers=controllers))
        res = run_headless(sc, duration=170.0)            # the first level leg, before the step
        late = res.t > 100.0
        rms[integral] = float(np.sqrt(np.mean((res.x[late, 8] - 10.0) ** 2)))
    assert rms[False] > 0.8 and rms[True] < 0.3
