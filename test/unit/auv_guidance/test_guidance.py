"""Route geometry, waypoint switching and mode selection (Gao et al. 2012 eqs. (11)-(17), (27), (31))."""

from __future__ import annotations

import math

import pytest

from auv_guidance.geometry import heading_error, los_heading, los_point
from auv_guidance.los_cte import GuidanceParams, LosCteGuidance
from auv_guidance.waypoint_switcher import RouteParams, SwitchParams, SwitchRule, WaypointSwitcher, reached
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Route, cross_track_error, distance_to_go
from auv_msgs_py.types import GuidanceOutput, Leg, Mode

NORTH = Route.from_points([(0.0, 0.0), (100.0, 0.0)]).segments[0]
EAST = Route.from_points([(0.0, 0.0), (0.0, 100.0)]).segments[0]


def test_segment_length_and_heading() -> None:
    seg = Route.from_points([(0.0, 0.0), (275.0, 60.0)]).segments[0]
    assert seg.length == pytest.approx(math.hypot(275.0, 60.0))
    assert math.degrees(seg.heading) == pytest.approx(12.308, abs=1e-3)
    assert math.degrees(EAST.heading) == pytest.approx(90.0)


@pytest.mark.parametrize(('pos', 'e'), [((50.0, 3.0), 3.0), ((50.0, -2.0), -2.0), ((120.0, 1.5), 1.5)])
def test_cross_track_error_is_positive_to_starboard(pos: tuple[float, float], e: float) -> None:
    assert cross_track_error(pos, NORTH) == pytest.approx(e, abs=1e-12)


def test_cross_track_error_matches_the_path_frame_formula() -> None:
    seg = Route.from_points([(10.0, -5.0), (-40.0, 70.0)]).segments[0]
    for pos in [(0.0, 0.0), (-30.0, 20.0), (25.0, 90.0)]:
        expected = -(pos[0] - 10.0) * math.sin(seg.heading) + (pos[1] + 5.0) * math.cos(seg.heading)
        assert cross_track_error(pos, seg) == pytest.approx(expected, abs=1e-9)


def test_distance_to_go_is_the_projection() -> None:
    assert distance_to_go((30.0, 7.0), NORTH) == pytest.approx(70.0)
    assert distance_to_go((130.0, -7.0), NORTH) == pytest.approx(-30.0)  # past the waypoint


def test_heading_error_wraps_at_180_degrees() -> None:
    south = Route.from_points([(0.0, 0.0), (-10.0, 0.0)]).segments[0]  # ψ_i = 180°
    assert math.degrees(heading_error(math.radians(-170.0), 0.0, south)) == pytest.approx(10.0)
    assert math.degrees(heading_error(math.radians(170.0), 0.0, south)) == pytest.approx(-10.0)
    assert math.degrees(heading_error(math.radians(80.0), math.radians(15.0), EAST)) == pytest.approx(5.0)
    assert heading_error(0.0, 0.0, south) == pytest.approx(math.pi)  # (-180°, 180°]


def test_los_point_is_ahead_on_the_line() -> None:
    assert los_point((40.0, 5.0), NORTH, 15.0) == pytest.approx((55.0, 0.0))
    assert math.degrees(los_heading((40.0, 5.0), (55.0, 0.0))) == pytest.approx(-math.degrees(math.atan2(5, 15)))


def test_both_switching_rules() -> None:
    radius = SwitchParams(SwitchRule.RADIUS, 10.0)
    projection = SwitchParams(SwitchRule.PROJECTION, 10.0)
    assert reached(radius, (92.0, 5.0), NORTH)            # 9.4 m from the point
    assert not reached(radius, (95.0, 12.0), NORTH)       # wide of the circle...
    assert reached(projection, (95.0, 12.0), NORTH)       # ...but within ρ along the track
    assert not reached(projection, (89.0, 0.0), NORTH)


@pytest.mark.parametrize('bad', [[(0.0, 0.0)], [(0.0, 0.0), (0.0, 0.0)], [(0.0, 0.0), (math.nan, 1.0)]])
def test_bad_routes_are_refused(bad: list[tuple[float, float]]) -> None:
    with pytest.raises(ValueError, match=r'waypoint|segment'):
        Route.from_points(bad)


def _state(n: float, e: float, psi_deg: float) -> list[float]:
    return [1.5, 0.0, 0.0, 0.0, 0.0, 0.0, n, e, 5.0, 0.0, 0.0, math.radians(psi_deg)]


def test_mode_hysteresis_and_waypoint_sequence() -> None:
    route = Route.from_points([(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)])
    switcher = WaypointSwitcher(RouteParams(route, SwitchParams(SwitchRule.RADIUS, 5.0)))
    guidance = LosCteGuidance(GuidanceParams(DepthProfile.constant(5.0)))

    def update(x: list[float]) -> GuidanceOutput | None:
        """One step: the switcher picks the leg, the guidance follows it (None: route complete)."""
        leg = switcher.update((x[6], x[7]))
        return None if leg is None else guidance.update(x, leg)

    def step(x: list[float]) -> GuidanceOutput:
        out = update(x)
        assert out is not None
        return out

    assert step(_state(10.0, 0.0, 39.0)).mode is Mode.CTE
    out = step(_state(10.0, 0.0, 41.0))
    assert out.mode is Mode.LOS and out.desired_heading == pytest.approx(math.atan2(0.0, 15.0))
    assert step(_state(10.0, 0.0, 35.0)).mode is Mode.LOS   # inside the band: stays
    assert step(_state(10.0, 0.0, 29.0)).mode is Mode.CTE
    out = step(_state(97.0, 1.0, 0.0))                        # inside R_w of waypoint 1
    assert out.waypoint == 2 and out.mode is Mode.LOS              # 90° turn ahead: LOS
    assert out.heading_error == pytest.approx(-math.pi / 2)
    assert update(_state(100.0, 97.0, 90.0)) is None          # complete
    assert switcher.reached_at == [4, 5]


def _leg(route: Route, index: int = 1) -> Leg:
    return Leg(index, route.segments[index - 1], sum(s.length for s in route.segments[:index - 1]))


def test_the_cte_mode_sends_a_line_of_sight_that_steers_back_to_the_path() -> None:
    """ψ_d = ψ_i - atan(e/Δ) (Fossen 2021 eq. (12.79)): 3 m to starboard of a northbound leg
    with Δ = 12 m, the desired heading is 14.04° to port, and its rate is that of the LOS angle
    as e changes, -Δ ė/(Δ² + e²) (checked against a finite difference of the law itself)."""
    guidance = LosCteGuidance(GuidanceParams(DepthProfile.constant(5.0), lookahead=15.0, cte_lookahead=12.0))
    leg = _leg(Route.from_points([(0.0, 0.0), (100.0, 0.0)]))
    x = [1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 40.0, 3.0, 5.0, 0.0, 0.0, math.radians(-10.0)]
    out = guidance.update(x, leg)
    assert out.mode is Mode.CTE and out.path_heading == 0.0 and out.cross_track_error == pytest.approx(3.0)
    assert math.degrees(out.desired_heading) == pytest.approx(-math.degrees(math.atan2(3.0, 12.0)))
    e_rate = 1.5 * math.sin(math.radians(-10.0))          # the velocity across the path, to starboard
    assert out.desired_heading_rate == pytest.approx(-12.0 * e_rate / (144.0 + 9.0))
    dt = 1e-4
    later = guidance.update([*x[:6], 40.0 + 1.5 * math.cos(x[11]) * dt, 3.0 + e_rate * dt, *x[8:]], leg)
    assert (later.desired_heading - out.desired_heading) / dt == pytest.approx(out.desired_heading_rate, rel=1e-3)


def test_the_integral_line_of_sight_builds_up_in_a_steady_offset_and_restarts_on_each_leg() -> None:
    """ẏ_int = Δ e / (Δ² + (e + κ y_int)²) (Fossen 2021 eq. (12.109)): held 2 m to starboard, the
    integral grows and turns the desired heading further to port than the plain LOS; a new leg
    starts it from zero."""
    params = GuidanceParams(DepthProfile.constant(5.0), cte_lookahead=10.0, integral_gain=0.5, period=0.05)
    guidance, plain = LosCteGuidance(params), LosCteGuidance(GuidanceParams(DepthProfile.constant(5.0),
                                                                             cte_lookahead=10.0))
    route = Route.from_points([(0.0, 0.0), (100.0, 0.0), (100.0, 100.0)])
    x = [1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 40.0, 2.0, 5.0, 0.0, 0.0, 0.0]
    for _ in range(200):
        out = guidance.update(x, _leg(route))
    assert guidance.integral > 0.0
    assert out.desired_heading < plain.update(x, _leg(route)).desired_heading < 0.0
    first = guidance.update([*x[:6], 98.0, 40.0, *x[8:11], math.pi / 2.0], _leg(route, 2))
    assert guidance.integral == pytest.approx(10.0 * 2.0 / (100.0 + 4.0) * 0.05)   # one step on the new leg
    assert first.desired_heading == pytest.approx(math.pi / 2.0 - math.atan2(2.0, 10.0))   # no integral yet
