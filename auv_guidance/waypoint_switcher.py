"""The waypoint switcher: owns the route and decides, each step, which leg is active.

Rules (one per scenario), each against waypoint i, the end of the active segment:

* ``radius``: inside the observed radius R_w(i), √(ΔN² + ΔE²) ≤ R_w — Gao et al. 2012
  eq. (31), Healey & Lienard 1993 §V ("waypoint acceptance circle");
* ``projection``: the along-track distance to go S_i (Gao eq. (15)) below ρ, which also
  switches a vehicle that passes the waypoint wide of the circle (Gao eq. (31));
* ``circle``: inside the waypoint circle of radius x_o, (x - x_kd)² + (y - y_kd)² ≤ x_o²
  — Guo et al. 2003 eq. (25).

Several waypoints may be passed in one step. Every guidance law consumes the leg it hands
out (``auv_msgs_py.types.Leg``); after the last waypoint the route is complete.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from auv_msgs_py.mission import Point, Route, Segment, distance_to_go
from auv_msgs_py.types import Leg


class SwitchRule(StrEnum):
    RADIUS = 'radius'
    PROJECTION = 'projection'
    CIRCLE = 'circle'


@dataclass(frozen=True)
class SwitchParams:
    """Rule and its threshold: R_w for ``radius``, ρ for ``projection``, x_o for ``circle`` (m, > 0)."""

    rule: SwitchRule
    threshold: float


def reached(params: SwitchParams, position: Point, segment: Segment) -> bool:
    """Whether waypoint i (the end of ``segment``) counts as reached."""
    dn, de = segment.end[0] - position[0], segment.end[1] - position[1]
    if params.rule is SwitchRule.RADIUS:
        return math.hypot(dn, de) <= params.threshold
    if params.rule is SwitchRule.CIRCLE:
        return dn * dn + de * de <= params.threshold * params.threshold
    return distance_to_go(position, segment) < params.threshold


@dataclass(frozen=True)
class RouteParams:
    """The route and its switching rule."""

    route: Route
    switching: SwitchParams


class WaypointSwitcher:
    """Active leg of the route; ``reached_at`` holds the step index at which each waypoint was
    reached (the step of its update call, counted from 0)."""

    def __init__(self, params: RouteParams) -> None:
        self.params = params
        self.waypoint = 1
        self.complete = False
        self.reached_at: list[int] = []
        self._k = 0
        lengths = [seg.length for seg in params.route.segments]
        offsets = [sum(lengths[:i]) for i in range(len(lengths))]  # s at each segment's start
        #: the leg of each target waypoint (frozen: handed out again every step it is active)
        self._legs = tuple(Leg(i, seg, s) for i, (seg, s) in enumerate(zip(params.route.segments, offsets,
                                                                             strict=True), start=1))

    def update(self, position: Point) -> Leg | None:
        """The active leg for the vehicle at ``position`` (N, E), or None once the route is complete."""
        segments = self.params.route.segments
        while not self.complete and reached(self.params.switching, position, segments[self.waypoint - 1]):
            self.reached_at.append(self._k)
            if self.waypoint == len(segments):
                self.complete = True
            else:
                self.waypoint += 1
        self._k += 1
        if self.complete:
            return None
        return self._legs[self.waypoint - 1]
