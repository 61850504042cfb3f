"""Baseline depth keeping: pitch-command PD on the stern plane (successive loop closure).

Fossen 2021 §15.2.4 (depth autopilot by successive loop closure): an outer loop turns the
depth error into a pitch command, an inner PD loop tracks it with the stern plane,

    θ_d = sat_{θ_max}(k_z (D - D_d)),    δ_s = k_θ (θ - θ_d) + k_q q .

Signs (NED/FRD, Healey & Lienard's M_δs < 0): too shallow (D < D_d) asks for nose down
(θ_d < 0); θ above θ_d gives δ_s > 0, a nose-down moment. This is the baseline the depth
SMC of Gao et al. 2012 §3.2 is compared with; the horizontal-plane scenarios use it to hold
their depth.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class DepthPdParams:
    """Depth set-point D_d (m) and gains: k_z (rad/m), θ_max (rad), k_θ (-), k_q (s)."""

    depth: float
    k_z: float = 0.15
    max_pitch: float = 0.35
    k_theta: float = 2.0
    k_q: float = 2.0


class DepthPd:
    """Stateless stern-plane law."""

    def __init__(self, params: DepthPdParams) -> None:
        self.params = params

    def __call__(self, x: list[float]) -> float:
        """Stern-plane angle (rad) for the navigation estimate x̂ (12-state)."""
        p = self.params
        theta_d = max(-p.max_pitch, min(p.max_pitch, p.k_z * (x[8] - p.depth)))
        return p.k_theta * (x[10] - theta_d) + p.k_q * x[4]
