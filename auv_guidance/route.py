"""A route: waypoints in the horizontal plane, NED (north, east), metres.

Gao et al. 2012 §3.1: the route is the polyline through the waypoints; segment i runs from
waypoint i-1 to waypoint i, with length L_i (eq. (11)) and heading ψ_i (eq. (12)).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

Point = tuple[float, float]


@dataclass(frozen=True)
class Segment:
    """Segment i: from ``start`` (waypoint i-1) to ``end`` (waypoint i)."""

    start: Point
    end: Point
    length: float   # L_i, Gao eq. (11)
    heading: float  # ψ_i, Gao eq. (12), rad, NED (0 = north, π/2 = east)


@dataclass(frozen=True)
class Route:
    """Waypoints (N, E) with their segments; validated: ≥ 2 points, no zero-length segment."""

    waypoints: tuple[Point, ...]
    segments: tuple[Segment, ...]

    @classmethod
    def from_points(cls, points: Sequence[Sequence[float]]) -> Route:
        """Build a route; raises ValueError naming the offending waypoint."""
        pts = tuple((float(p[0]), float(p[1])) for p in points)
        if len(pts) < 2:
            msg = f'a route needs at least two waypoints, got {len(pts)}'
            raise ValueError(msg)
        for i, p in enumerate(pts):
            if not all(map(math.isfinite, p)):
                msg = f'waypoint {i} is not finite: {p}'
                raise ValueError(msg)
        segs = []
        for i in range(1, len(pts)):
            (n0, e0), (n1, e1) = pts[i - 1], pts[i]
            length = math.hypot(n1 - n0, e1 - e0)
            if length < 1e-6:
                msg = f'segment {i} (waypoint {i - 1} to {i}) has zero length'
                raise ValueError(msg)
            segs.append(Segment(pts[i - 1], pts[i], length, math.atan2(e1 - e0, n1 - n0)))
        return cls(pts, tuple(segs))

    @property
    def length(self) -> float:
        """Total route length, m."""
        return sum(s.length for s in self.segments)
