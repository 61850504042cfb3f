"""From a yaw-moment command to the joints that make it: the allocation behind a heading law
whose output is a moment (Guo et al. 2003's u of eq. (1)).

* ``RudderAllocation``: a fin, on the vehicle's linear yaw model at its design speed,
  N = n_δ U² δ (Gao eq. (23); Fossen 2021 §7.1) → δ = N / (n_δ U²);
* ``DifferentialThrust``: two thrusters at ±l from the centre line, τ_X = T_p + T_s and
  τ_N = l (T_p - T_s) → T_p,s = τ_X/2 ± τ_N/(2l) (Guo's AUV-HM1), with the common thrust τ_X
  from a speed law: the drag of the cruise speed U_c plus a proportional term on the measured
  surge speed, τ_X = d_u U_c|U_c| + k_u (U_c - u) (Guo holds 0.8 m/s and does not say how; a
  guidance that gives a desired speed, as the trajectory's, sets U_c).
  Given the thrusters' limits it gives the yaw moment priority (Fossen 2021 §11.2.3, allocation
  with saturation): the difference T_p - T_s is kept up to what the limits allow and the common
  thrust gives way, instead of one thruster clipping and the moment with it — on a finless,
  directionally unstable hull steered into a current the clipped moment loses the heading.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_dynamics.design import ThrustYawModel, YawDerivatives
from auv_msgs_py.state import View

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_U = int(View.U)


@dataclass(frozen=True)
class RudderAllocation:
    """δ = N / (n_δ U²) on ``joint`` at ``design_speed`` (m/s)."""

    derivatives: YawDerivatives
    design_speed: float

    @property
    def joints(self) -> tuple[str, ...]:
        return (self.derivatives.joint,)

    def __call__(self, moment: float, x: Sequence[float], speed: float = math.nan) -> dict[str, float]:
        """The rudder angle (rad) that makes the yaw moment ``moment`` (N·m) (the estimate x and
        the desired speed unused: the propeller is another plane's)."""
        return {self.derivatives.joint: moment / (self.derivatives.n_delta * self.design_speed**2)}


@dataclass(frozen=True)
class DifferentialThrust:
    """Two thrusters of ``model`` (``ThrustYawModel``), their common thrust holding ``cruise_speed``
    (m/s) with gain ``k_speed`` (N per m/s); ``limits`` ((low, high) N of port and starboard)
    for the yaw-priority allocation (None: no priority, the limiter clips each thruster)."""

    model: ThrustYawModel
    cruise_speed: float
    k_speed: float
    limits: tuple[tuple[float, float], tuple[float, float]] | None = None

    @property
    def joints(self) -> tuple[str, ...]:
        return self.model.joints

    def surge_force(self, u: float, speed: float = math.nan) -> float:
        """τ_X = d_u U_c|U_c| + k_u (U_c - u), N, U_c the desired ``speed`` (m/s) where the
        guidance gives one, else ``cruise_speed``."""
        uc = self.cruise_speed if math.isnan(speed) else speed
        return self.model.surge_drag * uc * abs(uc) + self.k_speed * (uc - u)

    def thrusts(self, moment: float, surge_force: float) -> dict[str, float]:
        """T_port, T_stbd (N) of yaw moment ``moment`` (N·m, + to starboard) and surge force (N)."""
        port, starboard = self.model.joints
        half, common = moment / (2.0 * self.model.arm), surge_force / 2.0
        if self.limits is not None:
            # T_p = c + h ∈ [lp, hp] and T_s = c - h ∈ [ls, hs] have a c iff (lp - hs)/2 ≤ h ≤ (hp - ls)/2
            (lp, hp), (ls, hs) = self.limits
            half = min(max(half, (lp - hs) / 2.0), (hp - ls) / 2.0)
            common = min(max(common, lp - half, ls + half), hp - half, hs + half)
        return {port: common + half, starboard: common - half}

    def forces(self, port: float, starboard: float) -> tuple[float, float]:
        """(τ_X, τ_N) of the two thrusts: the inverse of ``thrusts``."""
        return port + starboard, self.model.arm * (port - starboard)

    def __call__(self, moment: float, x: Sequence[float], speed: float = math.nan) -> dict[str, float]:
        """The thrusts for ``moment`` at the estimate x (12-state; its surge speed u) holding the
        desired ``speed`` (NaN: the cruise speed)."""
        return self.thrusts(moment, self.surge_force(x[_U], speed))
