"""Waypoint switching, Gao et al. 2012 eq. (31): the two rules that activate the next point.

* ``radius``: the vehicle is inside the observed radius R_w(i) of waypoint i,
  √(ΔN² + ΔE²) ≤ R_w (Healey & Lienard 1993 §V, "waypoint acceptance circle");
* ``projection``: the along-track distance to go S_i(t) (eq. (15)) is below ρ, which also
  switches a vehicle that passes the waypoint wide of the circle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from auv_guidance.geometry import distance_to_go
from auv_guidance.route import Point, Segment


class SwitchRule(StrEnum):
    RADIUS = 'radius'
    PROJECTION = 'projection'


@dataclass(frozen=True)
class SwitchParams:
    """Rule and its threshold: R_w for ``radius``, ρ for ``projection`` (m, > 0)."""

    rule: SwitchRule
    threshold: float


def reached(params: SwitchParams, position: Point, segment: Segment) -> bool:
    """Whether waypoint i (the end of ``segment``) counts as reached, Gao eq. (31)."""
    if params.rule is SwitchRule.RADIUS:
        return math.hypot(segment.end[0] - position[0], segment.end[1] - position[1]) <= params.threshold
    return distance_to_go(position, segment) < params.threshold
