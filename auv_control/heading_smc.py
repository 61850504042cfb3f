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
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_control.control_output import ControlOutput
from auv_control.yaw_model import YawModel
from auv_msgs_py.types import GuidanceOutput, Mode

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


def _sat(x: float) -> float:
    return max(-1.0, min(1.0, x))


class HeadingSmc:
    """Stateless rudder law; ``__call__`` per control step."""

    def __init__(self, params: HeadingSmcParams, joint: str) -> None:
        self.params = params
        self.joint = joint

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        """Rudder for navigation estimate x̂ (12-state) and the guidance output."""
        return ControlOutput({self.joint: self.rudder(x, guidance)})

    def rudder(self, x: Sequence[float], guidance: GuidanceOutput) -> float:
        """δ_r of eq. (26) (CTE mode) or eq. (30) (LOS mode), rad."""
        p = self.params
        u, v, r, psi = x[0], x[1], x[5], x[11]
        speed = max(math.hypot(u, v), _MIN_SPEED)
        a, b = p.model.a(p.design_speed), p.model.b(p.design_speed)
        if guidance.mode is Mode.LOS:
            err = math.remainder(psi - guidance.desired_heading, math.tau)
            sigma = r + p.lam2 * err
            return -((a + p.lam2) * r + p.eta2 * math.tanh(sigma / p.phi2)) / b
        pt = guidance.heading_error
        c, s = math.cos(pt), math.sin(pt)
        sigma = speed * c * r + 2.0 * p.lam * speed * s + p.lam**2 * guidance.cross_track_error
        if abs(c) < p.singular_cos:
            return 0.0
        drift = speed * c * (a + 2.0 * p.lam) * r - speed * s * r * r + p.lam**2 * speed * s
        return -(p.eta1 * _sat(sigma / p.phi1) + drift) / (speed * b * c)
