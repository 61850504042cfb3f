"""Path geometry of the guidance laws, Gao et al. 2012 §3.1, eqs. (13), (18)-(20) and (27), in NED
(the distances of eqs. (14)-(17) are the mission's: ``auv_msgs_py.mission``).

Conventions (Fossen 2021 §12.4, path-tangential frame): ψ is the heading, β = atan2(v, u)
the sideslip (crab) angle, so ψ + β is the course; the cross-track error e is positive
when the vehicle is to starboard of the path (east of a northbound segment). With these
signs ė = U sin(ψ̃) for ψ̃ = ψ + β - ψ_i (Gao eq. (18)).
"""

from __future__ import annotations

import math

from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.mission import Point, Segment, distance_to_go


def heading_error(psi: float, beta: float, segment: Segment) -> float:
    """ψ̃ = ψ + β - ψ_i wrapped to (-π, π], Gao eq. (13)."""
    return wrap_angle(psi + beta - segment.heading)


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
