"""The mission's geometry: a route of waypoints in the horizontal plane, NED (north, east),
metres, and the two distances every route metric and guidance law measures against a leg.

Gao et al. 2012 §3.1: the route is the polyline through the waypoints; segment i runs from
waypoint i-1 to waypoint i, with length L_i (eq. (11)) and heading ψ_i (eq. (12)). Plain
data and math (no core, no ROS): the guidance, the waypoint switcher and the analysis of a
recorded run share it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.records import wire

Point = tuple[float, float]


@dataclass(frozen=True)
class Segment:
    """Segment i: from ``start`` (waypoint i-1) to ``end`` (waypoint i)."""

    start: Point = field(metadata=wire('start_north', 'start_east'))
    end: Point = field(metadata=wire('end_north', 'end_east'))
    length: float   # L_i, Gao eq. (11)
    heading: float = field(metadata=wire('heading_ned'))  # ψ_i, Gao eq. (12), rad, NED (0 = north, π/2 = east)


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


def distance_to_go(position: Point, segment: Segment) -> float:
    """S_i: projection of the vector to waypoint i on the segment, Gao eqs. (14)-(15).

    Positive while the vehicle has not passed waypoint i along the track.
    """
    dn, de = segment.end[0] - position[0], segment.end[1] - position[1]
    return dn * math.cos(segment.heading) + de * math.sin(segment.heading)


def cross_track_error(position: Point, segment: Segment) -> float:
    """e = D_i sin(δψ), δψ = ψ_i - atan2(ΔE, ΔN) wrapped, Gao eqs. (16)-(17).

    D_i is the distance to waypoint i and δψ the angle between the line to it and the
    segment; equal to -(N - N_{i-1}) sin ψ_i + (E - E_{i-1}) cos ψ_i. Positive when the
    vehicle is to starboard of the path (east of a northbound segment).
    """
    dn, de = segment.end[0] - position[0], segment.end[1] - position[1]
    delta = wrap_angle(segment.heading - math.atan2(de, dn))
    return math.hypot(dn, de) * math.sin(delta)
