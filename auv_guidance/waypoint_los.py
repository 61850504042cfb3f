"""Line-of-sight guidance of Guo, Chiu & Huang 2003 §3: steer straight at the active waypoint.

    ψ_d = atan2(E_k - E, N_k - N) ∈ [0, 2π)          (Guo eq. (3), in NED)

and the heading error ψ_e = ψ - ψ_d (2) is the heading controller's. The next waypoint is
chosen by the waypoint switcher's circle rule (N - N_k)² + (E - E_k)² ≤ x_o² (Guo eq. (25):
``switching: {rule: circle, threshold: x_o}``). The mode is always LOS; the leg's cross-track
error, distance to go and along-track distance are reported for the analysis, and the depth
reference comes from the scenario's profile as for every guidance law.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_guidance.geometry import los_heading
from auv_guidance.los_cte import leg_output
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, Leg, Mode

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_NORTH, _EAST, _YAW = map(int, (View.NORTH, View.EAST, View.YAW))


@dataclass(frozen=True)
class GuoLosParams:
    """The depth profile along the route (Guo flies at constant depth)."""

    depth_profile: DepthProfile


class GuoLosGuidance:
    """Stateless: ψ_d at the active waypoint."""

    def __init__(self, params: GuoLosParams) -> None:
        self.params = params

    def update(self, x: Sequence[float], leg: Leg) -> GuidanceOutput:
        """Guidance for the estimate x̂ = [u v w p q r N E D φ θ ψ] on ``leg``."""
        target = leg.segment.end
        desired = los_heading((x[_NORTH], x[_EAST]), target) % math.tau
        return leg_output(x, leg, self.params.depth_profile, Mode.LOS, desired, target,
                          wrap_angle(x[_YAW] - desired))
