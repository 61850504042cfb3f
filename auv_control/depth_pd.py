"""Baseline depth keeping: pitch-command PD on the stern plane (successive loop closure).

Fossen 2021 §15.2.4 (depth autopilot by successive loop closure): an outer loop turns the
depth error into a pitch command, an inner PD loop tracks it with the stern plane,

    θ_d = sat_{θ_max}(k_z (D - D_d)),    δ_s = k_θ (θ - θ_d) + k_q q ,

with D_d the guidance's depth reference.

Signs (NED/FRD, Healey & Lienard's M_δs < 0): too shallow (D < D_d) asks for nose down
(θ_d < 0); θ above θ_d gives δ_s > 0, a nose-down moment. This is the baseline the depth
SMC of Gao et al. 2012 §3.2 (``auv_control.depth_smc``) is compared with.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from auv_control.control_output import ControlOutput
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_Q, _DOWN, _PITCH = map(int, (View.Q, View.DOWN, View.PITCH))


@dataclass(frozen=True)
class DepthPdParams:
    """Gains: k_z (rad/m), θ_max (rad), k_θ (-), k_q (s)."""

    k_z: float = 0.15
    max_pitch: float = 0.35
    k_theta: float = 2.0
    k_q: float = 2.0


class DepthPd:
    """Stateless stern-plane law."""

    def __init__(self, params: DepthPdParams, joint: str) -> None:
        self.params = params
        self.joint = joint

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        """Stern plane (rad) for the navigation estimate x̂ (12-state) and the depth reference."""
        p = self.params
        theta_d = max(-p.max_pitch, min(p.max_pitch, p.k_z * (x[_DOWN] - guidance.depth)))
        return ControlOutput({self.joint: p.k_theta * (x[_PITCH] - theta_d) + p.k_q * x[_Q]})
