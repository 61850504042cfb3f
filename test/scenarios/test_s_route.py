"""Gao et al. 2012 §4.1: the S-route with CTE/LOS sliding-mode steering, headless, in three seas."""

from __future__ import annotations

import math
from functools import cache

import numpy as np
import pytest

from auv_analysis.route_metrics import RouteMetrics
from auv_config.scenario import load_scenario
from auv_sim.headless import HeadlessResult, headless_metrics, run_headless

pytestmark = pytest.mark.slow
SEAS = ('calm', 'current', 'waves')
LONG_LEGS = (1, 3, 5, 7)


@cache
def _run(sea: str) -> tuple[HeadlessResult, RouteMetrics]:
    sc = load_scenario('gao2012_s_route', sea=sea)
    res = run_headless(sc)
    return res, headless_metrics(res, sc).route


@pytest.mark.parametrize('sea', SEAS)
def test_all_seven_legs_in_order_with_a_bounded_cross_track_error(sea: str) -> None:
    res, m = _run(sea)
    assert res.complete and m.reached == (1, 2, 3, 4, 5, 6, 7)
    # In waves at 6 m the orbital velocity swings the speed through the water by ±0.3 m/s (5th to
    # 95th percentile 0.78-1.40 m/s) and the rudder's authority with it (∝ u_r²): the errors grow.
    # The rate-bounded layers, wide in waves, let the 60 m turn legs overshoot by up to ~4 m.
    short_max, long_rms = (4.5, 1.2) if sea == 'waves' else (3.0, 1.0)
    for leg in m.legs:
        assert leg.samples > 50 and leg.max < short_max, leg  # bounded on every leg once the turn is over
    for leg in (m.legs[i - 1] for i in LONG_LEGS):
        assert leg.rms < long_rms and leg.max < 2.5, leg
    assert m.drift_percent < 0.1  # the EKF on the USBL fixes
    rudder = res.limiter.stats[0]
    assert rudder.rate_fraction < 0.05   # the rate-bounded boundary layers: no chatter at the rate limit


def test_calm_water_cross_track_error_is_well_under_a_metre() -> None:
    _, m = _run('calm')
    for leg in (m.legs[i - 1] for i in LONG_LEGS):
        assert leg.rms < 0.7 and leg.max < 1.2, leg   # truth, navigation error included
        # what the controller regulates: the rate-bounded layers leave a band of 0.1-0.2 m round the path
        assert leg.nav_rms < 0.25, leg


def test_current_and_waves_make_the_tracking_a_little_worse() -> None:
    """As the paper's Figs 5, 8 and 11: the regulated (estimated) error grows in current and waves."""
    calm, current, waves = (np.mean([_run(s)[1].legs[i - 1].nav_rms for i in LONG_LEGS]) for s in SEAS)
    assert calm < current < 0.5 and calm < waves < 0.5


@pytest.mark.parametrize('sea', SEAS)
def test_los_mode_engages_at_every_turn(sea: str) -> None:
    res, m = _run(sea)
    assert res.loop is not None and m.mode_time['los'] > 0
    g = res.loop.guidance
    for k in np.flatnonzero(np.diff(g['waypoint'])) + 1:  # every waypoint but the last is a 90° turn
        assert np.any(g['mode'][k:k + 200] == 1), f'no LOS mode within 10 s of the switch at step {k}'


@pytest.mark.parametrize('sea', SEAS)
def test_rudder_within_amplitude_and_rate_limits(sea: str) -> None:
    res, _ = _run(sea)
    rudder = res.actuators[:, 0]
    assert np.max(np.abs(rudder)) <= math.radians(60.0) + 1e-12
    assert np.max(np.abs(np.diff(rudder))) <= math.radians(20.0) * 0.05 + 1e-12
    assert np.nanmax(np.abs(res.commands[:, 0])) <= math.radians(60.0) + 1e-12
