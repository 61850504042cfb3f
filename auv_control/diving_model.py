"""The linearised vertical-plane model the depth controller is designed on.

Gao et al. 2012 eq. (34), after Healey & Lienard 1993 §V (diving subsystem) and Fossen
2021 §7.5.3 (longitudinal subsystem): heave, pitch and depth about straight, level flight
at the cruise speed U (u = U, w = q = θ = 0, propeller at its self-propulsion point, so
the thrust-loading ε terms vanish), with the stern plane δ_s as the single input:

    ⎡m - Z_ẇ    -Z_q̇  ⎤ ⎡ẇ⎤   ⎡Z_w U   (m + Z_q) U⎤ ⎡w⎤   ⎡ 0 ⎤     ⎡Z_δ U²⎤
    ⎣ -M_ẇ    I_y - M_q̇⎦ ⎣q̇⎦ = ⎣M_w U      M_q U   ⎦ ⎣q⎦ + ⎣M_θ⎦ θ + ⎣M_δ U²⎦ δ_s,
    θ̇ = q,   Ḋ = w - U θ,

x = [w, q, θ, D]ᵀ, ẋ = A x + b δ_s. With ``integral`` the state gains ξ, the integral of the
depth error (ξ̇ = D - D_d; Slotine & Li 1991 §7.1.3's integral sliding variable), so that a
constant disturbance — a current's vertical component — leaves no steady depth offset.
M_θ = -(z_G W - z_B B) is the metacentric restoring moment; the coefficients come from the
vehicle model class (``auv_dynamics.design.DivingDerivatives``; for the NPS AUV II Healey &
Lienard's prime derivatives scaled by ½ρL^k, Fossen 2021 App. D.2), and the inertia block is
the plant's own M_RB + M_A. Depth D is positive down (NED), so a nose-up pitch (θ > 0) at
speed makes D decrease.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from auv_dynamics.design import DivingDerivatives


class DivingState(IntEnum):
    """Index of each entry of the design state x = [w, q, θ, D] (and ξ with ``integral``), of A's
    rows and columns and of b."""

    W = 0          # heave velocity, m/s
    Q = 1          # pitch rate, rad/s
    PITCH = 2      # θ, rad
    DOWN = 3       # depth D, m (NED, positive down)
    INTEGRAL = 4   # ξ = ∫(D - D_d) dt, m·s


#: the body-velocity block [w, q] of the state (the rows of the inertia matrix)
_BODY = slice(DivingState.W, DivingState.Q + 1)


@dataclass(frozen=True)
class DivingModel:
    """ẋ = A x + b δ_s at ``speed``; ``a`` is 4×4, ``b`` has 4 entries (5 with ``integral``), in
    ``DivingState``'s order."""

    speed: float
    a: np.ndarray
    b: np.ndarray
    integral: bool = False

    @classmethod
    def from_derivatives(cls, d: DivingDerivatives, speed: float, integral: bool = False) -> DivingModel:
        """Linearise the vertical plane at surge speed ``speed`` (m/s)."""
        u = speed
        damping = np.array([[d.z_w * u, d.z_q * u], [d.m_w * u, d.m_q * u]])
        restoring = np.array([0.0, d.m_theta])
        plane = np.array([d.z_delta * u * u, d.m_delta * u * u])
        inv = np.linalg.inv(d.inertia)
        s = DivingState
        n = s.DOWN + 1
        a = np.zeros((n, n))
        a[_BODY, _BODY] = inv @ damping
        a[_BODY, s.PITCH] = inv @ restoring
        a[s.PITCH, s.Q] = 1.0                # θ̇ = q
        a[s.DOWN, s.W], a[s.DOWN, s.PITCH] = 1.0, -u   # Ḋ = w - U θ
        b = np.zeros(n)
        b[_BODY] = inv @ plane
        if integral:
            a = np.pad(a, ((0, 1), (0, 1)))
            a[s.INTEGRAL, s.DOWN] = 1.0      # ξ̇ = D - D_d
            b = np.append(b, 0.0)
        return cls(speed, a, b, integral)
