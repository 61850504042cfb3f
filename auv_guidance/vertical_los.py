"""Vertical-plane line-of-sight guidance of Nguyen et al. 2020 §3.3 with the glide / cruise /
ascend phases of their mission (§4).

The path is the scenario's depth profile read as a polyline in the vertical plane, points
(x_k, z_k) = (along-track distance s, depth D). On the active vertical segment k-1 → k the LOS
point (x_los, z_los) is where the circle of radius n·L_pp about the vehicle (x, z) cuts the
segment's line, ahead of the vehicle (eqs. (37)-(38), Fossen 2021 §12.4.2 "enclosure-based"
steering):

    (x_los - x)² + (z_los - z)² = (n L_pp)² ,                           (37)
    (z_los - z_k-1)/(x_los - x_k-1) = (z_k - z_k-1)/(x_k - x_k-1) ,      (38)

and the desired pitch points at it (39), with depth positive down and pitch positive nose up:

    θ_d = atan(-(z_los - z) / (x_los - x)) .                             (39)

When the vehicle is farther than n·L_pp from the line the circle misses it; the LOS point is
then the foot of the perpendicular (the steepest approach, ±90° at most). The segment advances
when s passes its end (distance), and a descending or ascending segment also when the depth
comes within ``capture`` of its end depth (depth): the phase switches "when it reaches the
desired depth" (§3.3).

Phases (``Mode``): a descending segment is GLIDE (buoyancy engine heavy, propeller off), a
level one CRUISE (neutral, the propeller holds ``cruise_speed``: the only phase with a speed
reference), a rising one ASCEND (light, propeller off). The horizontal parts of the output
(cross-track error, distance to go, along-track s) are the leg's, as for every guidance law; the
desired heading is the leg's (a vertical-plane vehicle does not steer).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from auv_guidance.los_cte import leg_output
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, Leg, Mode

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_DOWN = int(View.DOWN)


@dataclass(frozen=True)
class VerticalLosParams:
    """The path (a depth profile with distinct distances), the LOS radius n·L_pp (m), the depth
    band (m) that ends a descending or ascending segment, and the cruise speed (m/s)."""

    profile: DepthProfile
    radius: float
    capture: float
    cruise_speed: float


def phase(z_start: float, z_end: float) -> Mode:
    """The phase a vertical segment from depth ``z_start`` to ``z_end`` flies."""
    if z_end > z_start:
        return Mode.GLIDE
    return Mode.ASCEND if z_end < z_start else Mode.CRUISE


def los_point(x: float, z: float, start: tuple[float, float], end: tuple[float, float],
              radius: float) -> tuple[float, float]:
    """The LOS point of eqs. (37)-(38) on the line start → end, ahead of (x, z) (the foot of the
    perpendicular when the circle misses the line)."""
    dx, dz = end[0] - start[0], end[1] - start[1]
    length = math.hypot(dx, dz)
    tx, tz = dx / length, dz / length
    along = (x - start[0]) * tx + (z - start[1]) * tz            # projection of the vehicle on the line
    foot = (start[0] + along * tx, start[1] + along * tz)
    off = math.hypot(x - foot[0], z - foot[1])
    ahead = math.sqrt(radius * radius - off * off) if off < radius else 0.0
    return foot[0] + ahead * tx, foot[1] + ahead * tz


def desired_pitch(x: float, z: float, target: tuple[float, float]) -> float:
    """θ_d = atan(-(z_los - z)/(x_los - x)), eq. (39) (atan2: the LOS point is ahead, x_los > x)."""
    return math.atan2(-(target[1] - z), target[0] - x)


class VerticalLosGuidance:
    """The active vertical segment (state) and θ_d, the phase and u_d on it."""

    def __init__(self, params: VerticalLosParams) -> None:
        p = params.profile
        if len(p.distances) < 2 or any(b <= a for a, b in itertools.pairwise(p.distances)):
            raise ValueError('a vertical LOS path needs two or more points at increasing distances (no steps)')
        self.params = params
        self.points = tuple(zip(p.distances, p.depths, strict=True))
        self.segment = 1        # the active vertical segment: points[segment - 1] → points[segment]

    def _advance(self, s: float, depth: float) -> None:
        cap = self.params.capture
        while self.segment < len(self.points) - 1:
            (_, z0), (x1, z1) = self.points[self.segment - 1], self.points[self.segment]
            reached = s >= x1 or (z1 > z0 and depth >= z1 - cap) or (z1 < z0 and depth <= z1 + cap)
            if not reached:
                return
            self.segment += 1

    def update(self, x: Sequence[float], leg: Leg) -> GuidanceOutput:
        """Guidance for the estimate x̂ = [u v w p q r N E D φ θ ψ] on ``leg``."""
        p = self.params
        out = leg_output(x, leg, p.profile, Mode.CRUISE, leg.segment.heading, leg.segment.end, 0.0)
        s, depth = out.along_track, x[_DOWN]
        self._advance(s, depth)
        start, end = self.points[self.segment - 1], self.points[self.segment]
        mode = phase(start[1], end[1])
        pitch = desired_pitch(s, depth, los_point(s, depth, start, end, p.radius))
        return replace(out, mode=mode, desired_pitch=pitch,
                       desired_speed=p.cruise_speed if mode is Mode.CRUISE else math.nan)
