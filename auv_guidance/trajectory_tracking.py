"""Guidance for trajectory tracking: the reference is a point moving in time, p_d(t) = (x_d(t),
y_d(t)) in NED (x north, y east), with its velocity and acceleration, as the tracking laws of the
underactuated-vehicle paper take it (its §2: x_d, y_d and their derivatives; the paper's §5
references are a circle, a sinusoid and lines, all ``auv_msgs_py.trajectory.PlanarMotion``).

The output carries p_d, ṗ_d, p̈_d (``reference``, ``reference_velocity``,
``reference_acceleration``) for a law that tracks the point itself, and, for a law that steers a
heading and holds a speed, the velocity that closes on the moving point: constant-bearing guidance
(Fossen 2021 §12.3.3; Breivik & Fossen 2008),

    v_d = ṗ_d + U_a p̃ / √(p̃ᵀp̃ + Δ²),     p̃ = p_d - p,

the target's velocity plus an approach velocity towards it of at most U_a (``approach_speed``),
smoothed within Δ (``approach_distance``) of it; its course atan2(v_d,E, v_d,N) is the desired
heading (the vehicle's own where v_d vanishes) and its norm the desired speed. The heading error
is against that course, and the cross-track error is the distance from the reference point (there
is no path to be across). The mission is timed: it completes when the trajectory's duration is spent.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

from auv_guidance.los_cte import leg_output
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.state import View
from auv_msgs_py.trajectory import PlanarMotion
from auv_msgs_py.types import GuidanceOutput, Leg, Mode

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_NORTH, _EAST, _YAW = map(int, (View.NORTH, View.EAST, View.YAW))


@dataclass(frozen=True)
class TrajectoryParams:
    """The reference motion and the depth to hold along it."""

    reference: PlanarMotion
    depth_profile: DepthProfile
    approach_speed: float = 1.0
    approach_distance: float = 1.0


class TrajectoryGuidance:
    """Stateless: the reference at the step's time."""

    def __init__(self, params: TrajectoryParams) -> None:
        self.params = params

    def update(self, x: Sequence[float], leg: Leg, t: float) -> GuidanceOutput:
        """Guidance for the estimate x̂ = [u v w p q r N E D φ θ ψ] at time t (s)."""
        p = self.params
        ref = p.reference
        point, velocity = ref.position(t), ref.velocity(t)
        dn, de = point[0] - x[_NORTH], point[1] - x[_EAST]
        distance = math.hypot(dn, de)
        approach = p.approach_speed / math.sqrt(distance * distance + p.approach_distance**2)
        vn, ve = velocity[0] + approach * dn, velocity[1] + approach * de
        speed = math.hypot(vn, ve)
        course = math.atan2(ve, vn) if speed > 0.0 else x[_YAW]
        out = leg_output(x, leg, p.depth_profile, Mode.TRACK, course, point, wrap_angle(x[_YAW] - course))
        return replace(out, cross_track_error=distance, desired_speed=speed,
                       reference_velocity=velocity, reference_acceleration=ref.acceleration(t))


def sampled_path(reference: PlanarMotion, duration: float, step: float = 1.0) -> list[tuple[float, float]]:
    """The reference's positions every ``step`` s over [0, duration]: the route that draws it."""
    count = max(2, math.ceil(duration / step) + 1)
    return [reference.position(min(duration, k * step)) for k in range(count)]
