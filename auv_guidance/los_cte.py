"""Combined cross-track-error / line-of-sight guidance, Gao et al. 2012 §3.1.

Each control step, from the navigation estimate and the active leg the waypoint switcher
hands out (eq. (31), ``auv_guidance.waypoint_switcher``):

1. heading error with sideslip ψ̃ = ψ + β - ψ_i, eq. (13), cross-track error e, eqs.
   (16)-(17), distance to go S_i, eqs. (14)-(15);
2. mode: cross-track-error (CTE) mode normally; line-of-sight (LOS) mode once |ψ̃| exceeds
   ``los_enter`` (40° in the paper), back to CTE once it falls below ``los_exit`` — a
   hysteresis band the paper leaves implicit, so that the mode does not chatter at the
   threshold;
3. in LOS mode the desired heading points at the look-ahead point, eq. (27). In CTE mode the
   Gao law steers on e and ψ̃ directly (its surface, eq. (22)); the desired heading it also sends
   is the look-ahead line of sight to the path, so that any heading law flies the same guidance
   (Fossen 2021 §12.4.2, eqs. (12.77)-(12.79) and the integral form (12.108)-(12.109)):

       ψ_d = ψ_i - atan((e + κ y_int)/Δ_cte),   ẏ_int = Δ_cte e / (Δ_cte² + (e + κ y_int)²)

   with κ = 0 (``integral_gain``) the plain LOS law; κ > 0 the integral LOS, designed to take out
   a current's steady cross-track offset on a straight path (y_int restarts at each leg; on the
   S-route's legs it did not: docs/papers/guo2003.md). Its rate, from
   ė = the NED velocity across the path, is ψ̇_d = -Δ (ė + κ ẏ_int) / (Δ² + (e + κ y_int)²);
   in LOS mode the same with Δ, κ = 0 (the look-ahead point is Δ ahead of the projection);
4. vertical guidance (§3.2, §4.2): the along-track distance s (the leg's start plus the
   projection on it) and its rate ṡ (the NED velocity on the segment direction)
   give the depth reference D_d(s) and Ḋ_d = D_d'(s) ṡ (``auv_msgs_py.depth_profile``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_dynamics.kinematics import rotation_matrix
from auv_guidance.geometry import heading_error, los_heading, los_point
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Point, cross_track_error, distance_to_go
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, Leg, Mode

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_U, _V, _W, _NORTH, _EAST, _ROLL, _PITCH, _YAW = map(int, (View.U, View.V, View.W, View.NORTH, View.EAST, View.ROLL,
                                                            View.PITCH, View.YAW))


@dataclass(frozen=True)
class GuidanceParams:
    """LOS hysteresis thresholds (rad), the LOS mode's look-ahead distance Δ (m), the depth profile
    along the route, and the line of sight of the CTE mode's desired heading: its look-ahead
    Δ_cte (m), integral gain κ (0: none) and the control period (s) the integral steps by."""

    depth_profile: DepthProfile
    los_enter: float = math.radians(40.0)
    los_exit: float = math.radians(30.0)
    lookahead: float = 15.0
    cte_lookahead: float = 15.0
    integral_gain: float = 0.0
    period: float = 0.05


class LosCteGuidance:
    """Stateful guidance: the mode, and the integral LOS state y_int (m) of the active leg."""

    def __init__(self, params: GuidanceParams) -> None:
        self.params = params
        self.mode = Mode.CTE
        self.integral = 0.0
        self._leg = -1

    def update(self, x: Sequence[float], leg: Leg) -> GuidanceOutput:
        """Guidance for the navigation estimate x̂ = [u v w p q r N E D φ θ ψ] on ``leg``."""
        p = self.params
        pos: Point = (x[_NORTH], x[_EAST])
        seg = leg.segment
        beta = math.atan2(x[_V], x[_U]) if abs(x[_U]) + abs(x[_V]) > 1e-6 else 0.0
        psi_tilde = heading_error(x[_YAW], beta, seg)
        if self.mode is Mode.CTE and abs(psi_tilde) > p.los_enter:
            self.mode = Mode.LOS
        elif self.mode is Mode.LOS and abs(psi_tilde) < p.los_exit:
            self.mode = Mode.CTE
        if leg.index != self._leg:
            self._leg, self.integral = leg.index, 0.0
        e = cross_track_error(pos, seg)
        e_rate = along_track_speed(x, seg.heading + math.pi / 2.0)
        if self.mode is Mode.LOS:
            ref = los_point(pos, seg, p.lookahead)
            desired = los_heading(pos, ref)
            rate = -p.lookahead * e_rate / (p.lookahead**2 + e * e)
        else:
            ref = los_point(pos, seg, 0.0)
            offset = e + p.integral_gain * self.integral
            integral_rate = p.cte_lookahead * e / (p.cte_lookahead**2 + offset * offset)
            desired = seg.heading - math.atan(offset / p.cte_lookahead)
            rate = -p.cte_lookahead * (e_rate + p.integral_gain * integral_rate) / (p.cte_lookahead**2 + offset**2)
            self.integral += integral_rate * p.period
        return leg_output(x, leg, p.depth_profile, self.mode, desired, ref, psi_tilde, rate, e)


def leg_output(x: Sequence[float], leg: Leg, profile: DepthProfile, mode: Mode, desired: float, ref: Point,
               psi_tilde: float, desired_rate: float = math.nan, cte: float | None = None) -> GuidanceOutput:
    """The guidance output on ``leg`` for the estimate x̂ with the desired heading (and its rate,
    if the law gives one) and reference point a law chose: the leg's geometry (cross-track error,
    distance to go, along-track s) and the depth reference D_d(s), Ḋ_d = D_d'(s) ṡ. ``cte``: the
    cross-track error of x̂ on the leg where the law has it already."""
    pos: Point = (x[_NORTH], x[_EAST])
    seg = leg.segment
    to_go = distance_to_go(pos, seg)
    along = leg.along_start + seg.length - to_go
    depth, slope = profile.reference(along)
    return GuidanceOutput(
        waypoint=leg.index,
        mode=mode,
        cross_track_error=cross_track_error(pos, seg) if cte is None else cte,
        path_heading=seg.heading,
        heading_error=psi_tilde,
        desired_heading=desired,
        distance_to_go=to_go,
        reference=ref,
        along_track=along,
        depth=depth,
        depth_rate=slope * along_track_speed(x, seg.heading) if slope else 0.0,
        desired_heading_rate=desired_rate,
    )


def along_track_speed(x: Sequence[float], heading: float) -> float:
    """ṡ: the NED horizontal velocity R(Θ)ν (Fossen 2021 eq. (2.40)) on the direction ``heading``."""
    (r00, r01, r02), (r10, r11, r12), _ = rotation_matrix(x[_ROLL], x[_PITCH], x[_YAW])
    u, v, w = x[_U], x[_V], x[_W]
    return (r00 * u + r01 * v + r02 * w) * math.cos(heading) + (r10 * u + r11 * v + r12 * w) * math.sin(heading)
