"""Horizontal-plane sliding-mode steering of Gao et al. 2012 §3.1: a cross-track-error SMC
and a line-of-sight heading SMC, selected by the guidance mode.

Model: ṙ = a r + b δ_r (``YawModel``, Gao eq. (23)); ψ̃ = ψ + β - ψ_i with β̇ ≈ 0, so
ė = U sin ψ̃, ë = U cos ψ̃ r, e⃛ = U cos ψ̃ ṙ - U sin ψ̃ r² (eqs. (18)-(20)).

CTE mode. Sliding surface, eq. (21), a second-order polynomial (d/dt + λ)² e:

    σ₁ = ë + 2λ ė + λ² e = U cos ψ̃ r + 2λ U sin ψ̃ + λ² e          (eq. (24))
    σ̇₁ = U cos ψ̃ (a r + b δ) - U sin ψ̃ r² + 2λ U cos ψ̃ r + λ² U sin ψ̃  (eq. (25))

Reaching law σ̇₁ = -η₁ sat(σ₁/φ₁) (eq. (22), with Slotine & Li 1991 §7.2's boundary layer
φ₁ in place of sgn), solved for the rudder (eq. (26)):

    δ_r = -[η₁ sat(σ₁/φ₁) + U cos ψ̃ (a + 2λ) r - U sin ψ̃ r² + λ² U sin ψ̃] / (U b cos ψ̃).

When |cos ψ̃| < ``singular_cos`` (heading across the path) the command is zero, as the
paper prescribes for that transient case.

LOS mode. With ψ̃_LOS = ψ - ψ_LOS (eq. (28)) and ψ̇_LOS ≈ 0, the surface σ₂ = r + λ₂ ψ̃_LOS
(eq. (29)) and σ̇₂ = -η₂ tanh(σ₂/φ₂) give (eq. (30))

    δ_r = -[(a + λ₂) r + η₂ tanh(σ₂/φ₂)] / b .

Signs: with b < 0 (NPS AUV II) a positive σ (turning to starboard of where it should)
produces a positive rudder, which turns to port.

Rate-bounded boundary layer (an extension; off with ``rate_share`` = 0, the paper's fixed φ).
Inside its layer the switching term is linear in σ with gain G = η/(φ U |b cos ψ̃|) (CTE) or
η₂/(φ₂ |b|) (LOS), so a surface that fluctuates at σ̇ — measurement noise, or first-order wave
motion the steering cannot and need not follow — moves the rudder at G σ̇. Like Gao's depth
law, which widens its layer until the command fits the fin's amplitude limits (eqs. (45)-(48)),
and after Slotine & Li 1991 §7.2's time-varying layer sized to what the actuator can follow,
the layer here is the smallest that keeps that part of the rudder rate within a share κ of the
rate limit δ̇_max:

    φ_k = max(φ, η σ̇_rms,k / (U |b cos ψ̃| κ δ̇_max)),   σ̇_rms,k² = σ̇_rms,k-1² + g (σ̇_k² - σ̇_rms,k-1²)

with σ̇_k the surface's backward difference per control period T and g = 1 - e^{-T/τ} a
first-order mean-square filter of time constant τ (``rate_tau``), fed only while σ is inside
the layer (outside it the switching term is saturated and σ̇ does not reach the rudder). A
transient far outside the layer still gets the full reaching gain η, so the approach to the path
is unchanged; near the path the rudder stops chattering at its rate limit (the cost is a wider
band around σ = 0, σ_ss = φ d/η for a disturbance d).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_control.control_output import ControlOutput
from auv_control.yaw_model import YawModel
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, Mode

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_U, _V, _R, _YAW = map(int, (View.U, View.V, View.R, View.YAW))

_MIN_SPEED = 0.3  # m/s: floor on the measured speed over ground in the CTE law's divisor


@dataclass(frozen=True)
class HeadingSmcParams:
    """Gains of both surfaces (all > 0) and the design model.

    design_speed (m/s): the speed through the water at which a(U), b(U) are evaluated. The
    navigator knows only the speed over ground (DVL bottom lock), which in a current is not
    what the rudder's lift depends on; the kinematic terms (ė = U sin ψ̃) use the measured U.

    lam (1/s): λ of the CTE surface, the closed-loop rate at which e decays on σ₁ = 0.
    eta1 (m/s³), phi1 (m/s²): reaching gain and boundary-layer width of σ₁.
    lam2 (1/s): λ₂ of the LOS surface, the heading-error decay rate on σ₂ = 0.
    eta2 (rad/s²), phi2 (rad/s): reaching gain and tanh width of σ₂.
    rate_share κ (in [0, 1]; 0: fixed layers), rate_tau τ (s): the rate-bounded boundary layer,
    which needs the rudder's rate limit δ̇_max (rad/s, the vehicle's) and the control period T (s).
    """

    model: YawModel
    design_speed: float = 1.5
    lam: float = 0.1
    eta1: float = 0.05
    phi1: float = 0.05
    lam2: float = 0.4
    eta2: float = 0.1
    phi2: float = 0.05
    singular_cos: float = 0.1
    rate_share: float = 0.0
    rate_tau: float = 5.0
    rate_limit: float = math.inf
    period: float = 0.05


def _sat(x: float) -> float:
    return max(-1.0, min(1.0, x))


class _RmsRate:
    """σ̇_rms of one surface: the mean-square filtered backward difference of σ."""

    __slots__ = ('_gain', '_last', '_ms', '_period')

    def __init__(self, period: float, tau: float) -> None:
        self._period, self._gain = period, 1.0 - math.exp(-period / tau)
        self._last: float | None = None
        self._ms = 0.0

    def update(self, sigma: float, inside: bool) -> float:
        """σ̇_rms after the surface value ``sigma`` of this step, which counts only ``inside`` the
        layer (outside it the switching term is saturated: σ̇ does not reach the rudder)."""
        if self._last is not None and inside:
            rate = (sigma - self._last) / self._period
            self._ms += self._gain * (rate * rate - self._ms)
        self._last = sigma
        return math.sqrt(self._ms)

    def reset(self) -> None:
        """Forget the surface (its definition changed: a new mode or leg)."""
        self._last = None


class HeadingSmc:
    """The rudder law; ``__call__`` per control step (stateful only with the rate-bounded layer)."""

    def __init__(self, params: HeadingSmcParams, joint: str) -> None:
        self.params = params
        self.joint = joint
        self._rms = _RmsRate(params.period, params.rate_tau)
        self._surface: tuple[Mode, int] | None = None
        #: the design model's a(U), b(U) at the design speed, and λ² (constants of every step)
        self._a, self._b = params.model.a(params.design_speed), params.model.b(params.design_speed)
        self._lam_sq = params.lam**2
        #: the boundary layer of the last step (φ₁ or φ₂, widened or not)
        self.phi = params.phi1

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        """Rudder for navigation estimate x̂ (12-state) and the guidance output."""
        return ControlOutput({self.joint: self.rudder(x, guidance)})

    def _layer(self, phi: float, sigma: float, gain: float, guidance: GuidanceOutput) -> float:
        """The boundary layer for surface value ``sigma`` whose switching term has rudder gain
        ``gain``·η/φ (rad per unit σ, before the layer)."""
        p = self.params
        if p.rate_share <= 0.0:
            return phi
        surface = (guidance.mode, guidance.waypoint)
        if surface != self._surface:
            self._rms.reset()
            self._surface = surface
            self.phi = phi
        rms = self._rms.update(sigma, abs(sigma) <= self.phi)
        return max(phi, gain * rms / (p.rate_share * p.rate_limit))

    def rudder(self, x: Sequence[float], guidance: GuidanceOutput) -> float:
        """δ_r of eq. (26) (CTE mode) or eq. (30) (LOS mode), rad."""
        p = self.params
        u, v, r, psi = x[_U], x[_V], x[_R], x[_YAW]
        speed = max(math.hypot(u, v), _MIN_SPEED)
        a, b, lam_sq = self._a, self._b, self._lam_sq
        if guidance.mode is Mode.LOS:
            err = math.remainder(psi - guidance.desired_heading, math.tau)
            sigma = r + p.lam2 * err
            self.phi = phi = self._layer(p.phi2, sigma, p.eta2 / abs(b), guidance)
            return -((a + p.lam2) * r + p.eta2 * math.tanh(sigma / phi)) / b
        pt = guidance.heading_error
        c, s = math.cos(pt), math.sin(pt)
        sigma = speed * c * r + 2.0 * p.lam * speed * s + lam_sq * guidance.cross_track_error
        if abs(c) < p.singular_cos:
            return 0.0
        self.phi = phi = self._layer(p.phi1, sigma, p.eta1 / abs(speed * b * c), guidance)
        drift = speed * c * (a + 2.0 * p.lam) * r - speed * s * r * r + lam_sq * speed * s
        return -(p.eta1 * _sat(sigma / phi) + drift) / (speed * b * c)
