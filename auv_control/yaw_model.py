"""The first-order yaw model the heading controllers are designed on.

Gao et al. 2012 eq. (23), ignoring sway coupling and higher-order damping (Healey &
Lienard 1993 §V, steering subsystem):

    (I_z - N_ṙ) ṙ = N_r U r + N_δ U² δ_r   ⇒   ṙ = a(U) r + b(U) δ_r,
    a(U) = a_1 U,  b(U) = b_2 U²,

with N_r = ½ρL⁴ N_r', N_ṙ = ½ρL⁵ N_ṙ', N_δ = ½ρL³ N_δ' (prime system, Fossen 2021
App. D.2). For NPS AUV II at 1.5 m/s: a ≈ -0.47 s⁻¹, b ≈ -0.107 s⁻² (a positive rudder
turns the vehicle to port).
"""

from __future__ import annotations

from dataclasses import dataclass

from auv_dynamics.vehicle import VehicleParams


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
    def from_vehicle(cls, vehicle: VehicleParams) -> YawModel:
        """From the vehicle's linear yaw derivatives N_r', N_ṙ', N_δr' (Healey & Lienard table)."""
        h = vehicle.data['hydrodynamics']
        rb = vehicle.rigid_body
        half_rho = 0.5 * rb.rho
        inertia = rb.inertia[2] - half_rho * rb.length**5 * h['Nrdot']
        return cls(
            a1=half_rho * rb.length**4 * h['Nr'] / inertia,
            b2=half_rho * rb.length**3 * h['Ndr'] / inertia,
        )
