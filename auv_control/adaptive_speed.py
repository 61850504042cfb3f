"""Adaptive sliding-mode surge-speed control of a hybrid underwater glider's propeller (Nguyen et
al. 2020 §3.2, eqs. (23)-(36)), active in the cruise phase only.

Surge dynamics (23)-(25), the surge row of (2) in the vertical plane (NED/FRD):

    m11 u̇ = τ_u + τ_eu + f₃   (system 3),      m11 = m - X_u̇   (24),

and with Fossen's (2011, §7.5) rigid-body, added-mass, damping and restoring terms

    f₃ = -m z_g q̇ + (m x_g + Z_q̇) q² - (m - Z_ẇ) w q + X_|u|u |u| u - (W - B) sin θ      (25).

Error (26)-(27): e₃ = u - u_d, m11 ė₃ = τ_u + τ_eu + f₃ - m11 u̇_d. With the regressor
Y₃ = [q̇, q², w q, |u| u, sin θ, u̇_d] and the six parameters a₃ defined by Y₃ a₃ = m11 u̇_d - f₃
(a₃,ᵢ = -(the coefficient of Y₃,ᵢ in f₃) for i = 1…5, a₃,₆ = m11),

    a₃ = [m z_g, -(m x_g + Z_q̇), m - Z_ẇ, -X_|u|u, W - B, m11]                  (29),

V₃ = ½ m11 e₃² + ½ ã₃ᵀ P₃⁻¹ ã₃ (28), ã₃ = â₃ - a₃ (30), V̇₃ = e₃(τ_u + τ_eu - Y₃ a₃) + ã₃ᵀP₃⁻¹â̇₃
(31), and

    τ_u = Y₃ â₃ - τ̂_eu - k₃ e₃ - k_Δ3 sat(e₃/Δ₃)                                (32)

with â̇₃ = -P₃ Y₃ᵀ e₃ leave V̇₃ = -k₃e₃² - k_Δ3 e₃ sat(e₃/Δ₃) + e₃(τ_eu - τ̂_eu) (34), negative
outside the layer when k_Δ3 > F_eu ≥ |τ_eu - τ̂_eu| (35)-(36) (checked when the parameters are
made; inside the layer the bound of ``auv_control.adaptive`` applies).

Phases (§3.3, §4): the law acts only while the guidance gives a finite desired speed (cruise);
otherwise it commands 0 N, holds its estimates and reports the error as NaN. On each
activation the command filter (Farrell et al. 2009) restarts at the measured u, so u_d moves
smoothly from the present speed to the desired one and u̇_d is exact. q̇ is a filtered
difference of the estimate (kept running in every phase, so it is settled at activation).

Thrust (not in the paper): the propeller force is τ_u held at ≥ ``min_thrust`` (0 N by default:
a glider's propeller does not reverse; -inf lets it). While it is held the effort applied is
not the law's, so the adaptation is frozen that step (reported as not active) rather than
learning from a force that was never applied.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from auv_control.adaptive import (
    CommandFilter,
    CommandFilterParams,
    FilteredCommand,
    FilteredDerivative,
    ParameterBox,
    ProjectedEstimator,
    check_adaptive,
    robust_effort,
)
from auv_control.control_output import ControlOutput
from auv_msgs_py.state import View
from auv_msgs_py.types import AdaptiveState, GuidanceOutput

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_U, _W, _Q, _PITCH = map(int, (View.U, View.W, View.Q, View.PITCH))

#: the parameters of a₃ (29)
SPEED_PARAMETERS = 6
#: the default command filter of u_d
SPEED_FILTER = CommandFilterParams(frequency=0.5, damping=1.0)


@dataclass(frozen=True)
class NguyenSpeedParams:
    """The speed law (26)-(36).

    propeller: joint name (commanded in force, N). a3: nominal (initial) â₃, the six of (29) in
    the order above (kg·m, kg·m, kg, kg/m, N, kg). k3 (N·s/m), k_delta (N), delta (m/s): gain,
    switching gain and layer of (32). disturbance_bound F_eu (N, ≥ |τ_eu - τ̂_eu|; the paper's
    2 N) and disturbance_estimate τ̂_eu (N). adaptation: P₃'s diagonal. box_relative,
    box_absolute: the projection box's half-width relative |â₃(0)| + absolute. filter: the
    command filter of u_d (ω_n rad/s, ζ, u̇_d limit m/s²). derivative_time_constant: τ of the
    filtered difference giving q̇ (s). min_thrust: the least propeller force (N, ≤ 0).
    """

    propeller: str
    a3: tuple[float, ...]
    k3: float = 20.0
    k_delta: float = 3.0
    delta: float = 0.05
    disturbance_bound: float = 2.0
    disturbance_estimate: float = 0.0
    adaptation: tuple[float, ...] = (1.0,) * SPEED_PARAMETERS
    box_relative: float = 0.5
    box_absolute: float = 1.0
    command_filter: CommandFilterParams = SPEED_FILTER
    derivative_time_constant: float = 0.5
    min_thrust: float = 0.0

    def __post_init__(self) -> None:
        check_adaptive('nguyen2020 speed', '(35)', SPEED_PARAMETERS, gain=self.k3, switching_gain=self.k_delta,
                       layer=self.delta, disturbance_bound=self.disturbance_bound, rates=self.adaptation,
                       nominal=self.a3, box_relative=self.box_relative, box_absolute=self.box_absolute)
        if not self.min_thrust <= 0.0:
            raise ValueError(f'nguyen2020 speed: min_thrust must be ≤ 0 N, got {self.min_thrust}')

    @property
    def m11(self) -> float:
        """m11 = m - X_u̇ (24), the nominal a₃,₆ (kg)."""
        return self.a3[-1]


@dataclass(frozen=True, eq=False)
class SpeedTerms:
    """One step of (26)-(32): e₃, Y₃ and τ_u (32, N)."""

    e3: float
    regressor: np.ndarray
    effort: float


def speed_terms(p: NguyenSpeedParams, estimates: np.ndarray, reference: FilteredCommand, theta: float, q: float,
                u: float, w: float, q_dot: float) -> SpeedTerms:
    """e₃ (26), Y₃ and τ_u (32)."""
    e3 = u - reference.value
    regressor = np.array([q_dot, q * q, w * q, abs(u) * u, math.sin(theta), reference.rate])
    return SpeedTerms(e3, regressor,
                      robust_effort(regressor, estimates, e3, p.k3, p.k_delta, p.delta, p.disturbance_estimate))


class NguyenSpeed:
    """The speed law as a controller: ``law(x, guidance) -> ControlOutput`` once per ``period`` (s),
    commanding the propeller's force (N). ``estimates`` is â₃ (numpy); ``projected`` and
    ``saturated`` tell whether the last step's adaptation was clipped to the box and whether
    the thrust was held at ``min_thrust``."""

    def __init__(self, params: NguyenSpeedParams, period: float) -> None:
        self.params = params
        self.period = period
        self._filter = CommandFilter(params.command_filter, period)
        self._rate = FilteredDerivative(params.derivative_time_constant, period, 1)
        self._estimator = ProjectedEstimator(params.a3, params.adaptation,
                                             ParameterBox.around(params.a3, params.box_relative, params.box_absolute),
                                             period)
        self.projected = False
        self.saturated = False

    @property
    def estimates(self) -> np.ndarray:
        return self._estimator.estimates

    @property
    def box(self) -> ParameterBox:
        return self._estimator.box

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        """Propeller force for the estimate x (12-state) and the desired speed (NaN: off)."""
        p = self.params
        u, w, q, theta = x[_U], x[_W], x[_Q], x[_PITCH]
        q_dot = float(self._rate(np.array((q,)))[0])
        used = tuple(self.estimates.tolist())
        if not math.isfinite(guidance.desired_speed):
            self._filter.stop()
            self.projected = self.saturated = False
            return ControlOutput({p.propeller: 0.0}, AdaptiveState(errors=(math.nan,), estimates=used, active=False))
        if not self._filter.started:
            self._filter.start(u)
        terms = speed_terms(p, self.estimates, self._filter(guidance.desired_speed), theta, q, u, w, q_dot)
        thrust = max(p.min_thrust, terms.effort)
        self.saturated = thrust != terms.effort
        self.projected = not self.saturated and self._estimator.update(terms.regressor, terms.e3)
        return ControlOutput({p.propeller: thrust},
                             AdaptiveState(errors=(terms.e3,), estimates=used, active=not self.saturated))
