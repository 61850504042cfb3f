"""The first-order yaw model the heading controllers are designed on.

Gao et al. 2012 eq. (23), ignoring sway coupling and higher-order damping (Healey &
Lienard 1993 §V, steering subsystem):

    (I_z - N_ṙ) ṙ = N_r U r + N_δ U² δ_r   ⇒   ṙ = a(U) r + b(U) δ_r,
    a(U) = a_1 U,  b(U) = b_2 U²,

from the vehicle model class's yaw derivatives (``auv_dynamics.design.YawDerivatives``; for
the NPS AUV II N_r = ½ρL⁴ N_r', N_ṙ = ½ρL⁵ N_ṙ', N_δ = ½ρL³ N_δ', the prime system of Fossen
2021 App. D.2). For NPS AUV II at 1.5 m/s: a ≈ -0.47 s⁻¹, b ≈ -0.107 s⁻² (a positive rudder
turns the vehicle to port).
"""

from __future__ import annotations

from dataclasses import dataclass

from auv_dynamics.design import YawDerivatives


@dataclass(frozen=True)
class YawModel:
    """ṙ = a_1 U r + b_2 U² δ_r."""

    a1: float  # 1/m
    b2: float  # 1/m²

    def a(self, speed: float) -> float:
        """a(U), 1/s."""
        return self.a1 * speed

    def b(self, speed: float) -> float:
        """b(U), 1/s²."""
        return self.b2 * speed * speed

    @classmethod
    def from_derivatives(cls, d: YawDerivatives) -> YawModel:
        """a_1 = n_r / (I_z - N_ṙ), b_2 = n_δ / (I_z - N_ṙ)."""
        return cls(a1=d.n_r / d.inertia, b2=d.n_delta / d.inertia)
