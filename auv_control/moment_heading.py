"""Heading laws of Guo, Chiu & Huang 2003 that command a yaw moment: the sliding-mode fuzzy
controller (``auv_control.smflc``, eqs. (4)-(14)) and the crisp boundary-layer sliding-mode law
(20) it approximates. Both steer to the guidance's desired heading ψ_d with its rate ψ̇_d where
the guidance gives one, else ψ̇_d = 0 (as the paper: the LOS heading of its eq. (3) changes only at
a waypoint switch), and hand the moment to an allocation
(``auv_control.yaw_allocation``: a rudder, or two thrusters).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from auv_control.control_output import ControlOutput
from auv_control.smflc import FuzzyMap, boundary_layer_law, sliding_error
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, SlidingState

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_R, _YAW = map(int, (View.R, View.YAW))

#: yaw moment (N·m), the estimate and the desired speed (m/s, NaN: none) → joint commands
Allocation = Callable[[float, Sequence[float], float], dict[str, float]]


@dataclass(frozen=True)
class SmflcParams:
    """The SMFLC: its normalised map SE* → u*, λ of eq. (4), G_ψ (rad) and G_u (N·m) of (5)."""

    fuzzy: FuzzyMap
    lam: float
    g_psi: float
    g_u: float


@dataclass(frozen=True)
class BoundaryLayerParams:
    """Eq. (20): u = -K sat(SE/Φ), K (N·m), Φ (rad), with λ of eq. (4)."""

    lam: float
    gain: float
    layer: float


class _MomentHeading:
    """The surface SE of eq. (4) to ψ_d, a law SE → u (N·m) and the allocation of u; SE and the
    boundary layer (rad) as diagnostics."""

    def __init__(self, lam: float, layer: float, allocation: Allocation) -> None:
        self.lam = lam
        self.layer = layer
        self.allocation = allocation

    def moment(self, se: float) -> float:
        raise NotImplementedError

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        rate = guidance.desired_heading_rate
        se = sliding_error(x[_YAW], guidance.desired_heading, x[_R], 0.0 if math.isnan(rate) else rate, self.lam)
        return ControlOutput(self.allocation(self.moment(se), x, guidance.desired_speed),
                             SlidingState(se, self.layer, 0.0, True))


class SmflcHeading(_MomentHeading):
    """u = G_u u*(SE/G_ψ), eqs. (4)-(14); its layer ε = ε* G_ψ."""

    def __init__(self, params: SmflcParams, allocation: Allocation) -> None:
        super().__init__(params.lam, params.fuzzy.epsilon * params.g_psi, allocation)
        self.params = params

    def moment(self, se: float) -> float:
        p = self.params
        return p.g_u * p.fuzzy(se / p.g_psi)


class BoundaryLayerHeading(_MomentHeading):
    """The crisp law (20) on the same surface."""

    def __init__(self, params: BoundaryLayerParams, allocation: Allocation) -> None:
        super().__init__(params.lam, params.layer, allocation)
        self.params = params

    def moment(self, se: float) -> float:
        return boundary_layer_law(se, self.params.gain, self.params.layer)
