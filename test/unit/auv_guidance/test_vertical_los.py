"""Vertical-plane LOS guidance and the glider phases (Nguyen et al. 2020 §3.3, eqs. (37)-(39)),
and the adaptive laws' diagnostics on the wire."""

from __future__ import annotations

import math

import pytest

from auv_guidance.vertical_los import VerticalLosGuidance, VerticalLosParams, desired_pitch, los_point
from auv_msgs_py import parse as mp
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Route
from auv_msgs_py.records import codec
from auv_msgs_py.types import AdaptiveState, GuidanceOutput, Leg, Mode
from auv_ros import messages as mm

#: dive at 30° to 200 m, 300 m level, climb at 30° to 5 m (the scenario's shape)
RUN = 200.0 / math.tan(math.radians(30.0))
PROFILE = DepthProfile.from_points([(0.0, 0.0), (RUN, 200.0), (RUN + 300.0, 200.0), (2 * RUN + 300.0, 5.0)])
ROUTE = Route.from_points([(0.0, 0.0), (2 * RUN + 400.0, 0.0)])


def _state(north: float, depth: float, pitch: float = 0.0, u: float = 1.0) -> list[float]:
    return [u, 0.0, 0.0, 0.0, 0.0, 0.0, north, 0.0, depth, 0.0, pitch, 0.0]


def test_the_los_point_is_on_the_line_at_the_radius_ahead() -> None:
    x, z = 10.0, 3.0
    xl, zl = los_point(x, z, (0.0, 0.0), (100.0, 100.0), 8.0)
    assert math.hypot(xl - x, zl - z) == pytest.approx(8.0)          # (37)
    assert zl == pytest.approx(xl)                                    # (38): on the 45° line
    assert xl > x
    far = los_point(0.0, 50.0, (0.0, 0.0), (100.0, 0.0), 8.0)         # the circle misses the line
    assert far == pytest.approx((0.0, 0.0))
    assert math.degrees(desired_pitch(0.0, 50.0, (1e-9, 0.0))) == pytest.approx(90.0)   # straight up to it


def test_on_the_glide_line_the_pitch_is_the_line_s_angle() -> None:
    g = VerticalLosGuidance(VerticalLosParams(PROFILE, 6.0, 5.0, 1.0))
    leg = Leg(1, ROUTE.segments[0], 0.0)
    out = g.update(_state(100.0, 100.0 * math.tan(math.radians(30.0))), leg)
    assert out.mode is Mode.GLIDE and math.degrees(out.desired_pitch) == pytest.approx(-30.0)
    assert math.isnan(out.desired_speed)
    above = g.update(_state(100.0, 50.0), leg)                        # above the line: pitch down harder
    assert math.degrees(above.desired_pitch) < -30.0


def test_the_phases_switch_on_depth_and_on_distance() -> None:
    g = VerticalLosGuidance(VerticalLosParams(PROFILE, 6.0, 5.0, 1.0))
    leg = Leg(1, ROUTE.segments[0], 0.0)
    assert g.update(_state(300.0, 190.0), leg).mode is Mode.GLIDE     # 10 m short of the level, before its distance
    cruise = g.update(_state(300.0, 196.0), leg)                      # within the 5 m capture: the level
    assert cruise.mode is Mode.CRUISE and cruise.desired_speed == 1.0
    assert math.degrees(cruise.desired_pitch) == pytest.approx(math.degrees(math.atan2(-4.0, math.sqrt(36 - 16))))
    assert g.update(_state(RUN + 299.0, 200.0), leg).mode is Mode.CRUISE
    ascend = g.update(_state(RUN + 301.0, 200.0), leg)                # past the level's end: climb
    assert ascend.mode is Mode.ASCEND and ascend.desired_pitch > 0.0
    assert g.update(_state(RUN + 250.0, 200.0), leg).mode is Mode.ASCEND   # phases never go back


def test_an_adaptive_state_crosses_the_wire_exactly() -> None:
    s = AdaptiveState((0.1, -0.2), (1.0 / 3.0, -2.5e-7, 3.0), True)
    msg = mm.controller_state(12_000_000_000, 'depth', s)
    kv = mp.first_status_values(msg)
    assert mp.adaptive_from_values(kv) == s
    assert mp.sliding_from_values(kv) is None


def test_a_guidance_state_without_the_vertical_references_reads_as_nan() -> None:
    g = VerticalLosGuidance(VerticalLosParams(PROFILE, 6.0, 5.0, 1.0)).update(_state(300.0, 196.0),
                                                                               Leg(1, ROUTE.segments[0], 0.0))
    kv = mp.first_status_values(mm.guidance_state(1, g))
    assert repr(mp.guidance_from_values(kv)) == repr(g)   # every field, NaN included, bit for bit
    optional = {k for c in codec(GuidanceOutput).columns if c.optional for k in c.keys}
    old = {k: v for k, v in kv.items() if k not in optional}
    back = mp.guidance_from_values(old)
    assert back is not None and math.isnan(back.desired_pitch) and math.isnan(back.desired_speed)
