"""Path geometry of Gao et al. 2012 §3.1, eqs. (13)-(20) and (27), in NED.

Conventions (Fossen 2021 §12.4, path-tangential frame): ψ is the heading, β = atan2(v, u)
the sideslip (crab) angle, so ψ + β is the course; the cross-track error e is positive
when the vehicle is to starboard of the path (east of a northbound segment). With these
signs ė = U sin(ψ̃) for ψ̃ = ψ + β - ψ_i (Gao eq. (18)).
"""

from __future__ import annotations

import math

from auv_dynamics.kinematics import wrap_angle
from auv_guidance.route import Point, Segment


def heading_error(psi: float, beta: float, segment: Segment) -> float:
    """ψ̃ = ψ + β - ψ_i wrapped to (-π, π], Gao eq. (13)."""
    return wrap_angle(psi + beta - segment.heading)


def distance_to_go(position: Point, segment: Segment) -> float:
    """S_i: projection of the vector to waypoint i on the segment, Gao eqs. (14)-(15).

    Positive while the vehicle has not passed waypoint i along the track.
    """
    dn, de = segment.end[0] - position[0], segment.end[1] - position[1]
    return dn * math.cos(segment.heading) + de * math.sin(segment.heading)


def cross_track_error(position: Point, segment: Segment) -> float:
    """e = D_i sin(δψ), δψ = ψ_i - atan2(ΔE, ΔN) wrapped, Gao eqs. (16)-(17).

    D_i is the distance to waypoint i and δψ the angle between the line to it and the
    segment; equal to -(N - N_{i-1}) sin ψ_i + (E - E_{i-1}) cos ψ_i.
    """
    dn, de = segment.end[0] - position[0], segment.end[1] - position[1]
    delta = wrap_angle(segment.heading - math.atan2(de, dn))
    return math.hypot(dn, de) * math.sin(delta)


def cross_track_rates(speed: float, psi_tilde: float, r: float) -> tuple[float, float]:
    """(ė, ë) with slowly varying sideslip and speed, Gao eqs. (18)-(19):
    ė = U sin ψ̃, ë = U cos ψ̃ · r."""
    return speed * math.sin(psi_tilde), speed * math.cos(psi_tilde) * r


def los_point(position: Point, segment: Segment, lookahead: float) -> Point:
    """The reference point ``lookahead`` metres ahead of the vehicle's projection on the
    segment line (the look-ahead point of Gao eq. (27); Fossen 2021 §12.4.2)."""
    along = segment.length - distance_to_go(position, segment)
    s = along + lookahead
    c, d = math.cos(segment.heading), math.sin(segment.heading)
    return segment.start[0] + s * c, segment.start[1] + s * d


def los_heading(position: Point, target: Point) -> float:
    """ψ_LOS = atan2(E_los - E, N_los - N), Gao eq. (27)."""
    return math.atan2(target[1] - position[1], target[0] - position[0])
