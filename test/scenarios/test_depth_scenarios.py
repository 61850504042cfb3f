"""Gao et al. 2012 §4.2 and both planes together: the Z-shaped depth profile in calm water and
waves, and the S-route flown on a depth profile (headless)."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from auv_analysis.trace import RunMetrics
from auv_config.scenario import load_scenario
from auv_sim.headless import HeadlessResult, headless_metrics, run_headless

pytestmark = pytest.mark.slow
RATE = math.radians(20.0)
AMPLITUDE = math.radians(60.0)


@cache
def _run(name: str, sea: str) -> tuple[HeadlessResult, RunMetrics]:
    sc = load_scenario(name, sea=sea)
    res = run_headless(sc)
    return res, headless_metrics(res, sc)


def _plane_within_limits(res: HeadlessResult, joint: int) -> None:
    plane = res.actuators[:, joint]
    assert np.all(np.abs(plane) <= AMPLITUDE + 1e-12)
    assert np.all(np.abs(np.diff(plane)) <= RATE * np.diff(res.t) + 1e-9)


@pytest.mark.parametrize('sea', ['calm', 'waves'])
def test_z_profile_steps_settle_without_oscillation_and_levels_hold(sea: str) -> None:
    res, m = _run('gao2012_z_depth', sea)
    d = m.depth
    assert res.complete and [s.distance for s in d.steps] == [250.0, 500.0, 750.0]
    for step in d.steps:
        assert math.isfinite(step.settling_time) and step.settling_time < 90.0
        assert step.overshoot < 0.3                  # < 0.75 % of the 40 m step: no oscillation
    # the tactical suite's slow errors (AHRS pitch bias, the DVL's heave bias, the pressure offset)
    # hold a level a few centimetres off the reference
    for level in d.levels:
        if sea == 'calm' or level.depth > 60.0:      # at 80 m the waves' orbits are ~3 % of the surface's
            assert level.samples > 1000 and level.rms < 0.15 and level.max < 0.25
        else:   # 40 m (e^{-kd} ≈ 0.18 at the peak): the hull heaves with the orbits faster than the law
            # rejects, at the size of the 0.5 % band (0.2 m) the level is judged in: it may never settle in it
            assert level.samples == 0 or (level.rms < 0.25 and level.max < 0.45)
    lo, hi = d.pitch_range
    assert -0.6 < lo < -0.3 and 0.3 < hi < 0.6      # ±17°…34°: climbs and dives at η = 0.8 m/s
    assert d.shallowest > 39.5                       # never above the upper level, far from the surface
    _plane_within_limits(res, 1)


def test_waves_move_the_depth_more_than_calm_water() -> None:
    calm, waves = (_run('gao2012_z_depth', s)[1].depth for s in ('calm', 'waves'))
    assert np.nanmean([v.rms for v in waves.levels]) > np.nanmean([v.rms for v in calm.levels])


def test_boundary_layer_adapts_at_the_steps_and_rests_on_the_level_legs() -> None:
    res, _ = _run('gao2012_z_depth', 'calm')
    depth = res.loop.diagnostics['depth']
    phi, feasible = depth['phi'], depth['feasible']
    phi0 = 3.0
    assert phi.max() > 35.0                          # widened to |σ| at the 40 m steps (45)
    assert np.mean(phi == phi0) > 0.5                # the nominal layer most of the time
    assert np.mean(feasible) > 0.999


@pytest.mark.parametrize('sea', ['calm', 'current', 'waves'])
def test_3d_route_with_depth_profile_completes_with_both_planes(sea: str) -> None:
    res, m = _run('gao2012_3d', sea)
    assert res.complete and m.route.reached == (1, 2, 3, 4, 5, 6, 7)
    assert m.route.drift_percent < 0.6                # dead reckoning on the tactical suite: 0.25-0.5 %
    assert max(leg.max for leg in m.route.legs) < 6.0  # truth: the drift included
    assert m.depth.shallowest > 6.0                  # 10 m level: never near the surface, even in waves
    (step,) = m.depth.steps
    assert step.overshoot < 3.0
    if sea == 'calm':   # the turns kick the depth by up to ~1 m: RMS small, settling late
        assert step.overshoot < 0.3
        # the level legs that settle within their 0.5 % band (the 20 m one, 5 cm, may not: the
        # sensors' offsets are of that size) hold it
        settled = [v for v in m.depth.levels if v.samples]
        assert len(settled) >= 2 and all(v.rms < 0.15 for v in settled)
    _plane_within_limits(res, 0)
    _plane_within_limits(res, 1)
