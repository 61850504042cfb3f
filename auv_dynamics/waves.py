"""Irregular long-crested waves from a JONSWAP spectrum, and their loads on a submerged hull.

Spectrum (Fossen 2021 §10.2.1; DNV-RP-C205 (2010) eq. (3.5.5.1)):

    S(ω) = A_γ (5/16) H_s² ω_p⁴ ω⁻⁵ exp(-5/4 (ω_p/ω)⁴) γ^exp(-(ω-ω_p)²/(2σ²ω_p²)),
    A_γ = 1 - 0.287 ln γ,  σ = 0.07 (ω ≤ ω_p) or 0.09 (ω > ω_p),  ω_p = 2π/T_p.

It is sampled into N components on [0.5 ω_p, 4 ω_p] with one random frequency inside each
equal-width bin and a random phase (both seeded), amplitude A_i = √(2 S(ω_i) Δω), so that
m0 = Σ A_i²/2 and H_s = 4 √m0 (Fossen 2021 §10.2). Deep-water linear (Airy) theory
gives k_i = ω_i²/g and, at depth d below the still surface, the particle kinematics along
the propagation direction β_w (NED):

    ζ = Σ A_i cos θ_i,   θ_i = k_i (N cos β_w + E sin β_w) - ω_i t + φ_i,
    a_h = Σ ω_i² A_i e^{-k_i d} sin θ_i,   a_down = Σ ω_i² A_i e^{-k_i d} cos θ_i .

Loads: Morison-type strip theory for a slender body (Fossen 2021 §10.3; DNV-RP-C205 §6.2),
inertia part only — Froude-Krylov plus diffraction through the added-mass coefficient C_a:
per unit length dF = ρ A (1 + C_a) a_⊥ normal to the hull and ρ A (1 + C_a,x) a_x along it,
with A = ∇/L, integrated by 5-point Gauss-Legendre quadrature over the hull to give
(X, Y, Z, 0, M, N) about the body origin (M = -∫x dZ, N = ∫x dY). Loads and kinematics
decay as e^{-kd}: deep enough, the waves vanish.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

G = 9.81


@dataclass(frozen=True)
class WaveParams:
    """Sea state: H_s (m), T_p (s), peak enhancement γ, propagation direction β_w (rad, NED)."""

    hs: float
    tp: float
    gamma: float = 3.3
    direction: float = 0.0
    components: int = 100
    ca_transverse: float = 1.0
    ca_axial: float = 0.1


def jonswap(omega: np.ndarray, hs: float, tp: float, gamma: float) -> np.ndarray:
    """JONSWAP spectral density S(ω), m²·s/rad (see module docstring)."""
    wp = 2.0 * math.pi / tp
    sigma = np.where(omega <= wp, 0.07, 0.09)
    a_gamma = 1.0 - 0.287 * math.log(gamma)
    pm = 5.0 / 16.0 * hs**2 * wp**4 * omega**-5.0 * np.exp(-1.25 * (wp / omega) ** 4)
    return a_gamma * pm * gamma ** np.exp(-((omega - wp) ** 2) / (2.0 * sigma**2 * wp**2))


class WaveField:
    """The sampled sea: elevation anywhere and loads on a hull of given length and volume."""

    def __init__(
        self,
        params: WaveParams,
        rng: np.random.Generator,
        hull_length: float,
        displaced_volume: float,
        rho: float,
    ) -> None:
        self.params = params
        n = params.components
        wp = 2.0 * math.pi / params.tp
        lo, hi = 0.5 * wp, 4.0 * wp
        d_omega = (hi - lo) / n
        omega = lo + d_omega * (np.arange(n) + rng.uniform(0.0, 1.0, n))
        self.omega = omega
        self.amplitude = np.sqrt(2.0 * jonswap(omega, params.hs, params.tp, params.gamma) * d_omega)
        self.k = omega**2 / G
        self.phase = rng.uniform(0.0, 2.0 * math.pi, n)
        self._cb, self._sb = math.cos(params.direction), math.sin(params.direction)
        self._w2a = omega**2 * self.amplitude
        nodes, weights = np.polynomial.legendre.leggauss(5)
        area = displaced_volume / hull_length
        w = weights * hull_length / 2.0
        self._xs_list = (nodes * hull_length / 2.0).tolist()
        self._perp_list = (rho * area * (1.0 + params.ca_transverse) * w).tolist()
        self._axial_list = (rho * area * (1.0 + params.ca_axial) * w).tolist()

    @property
    def m0(self) -> float:
        """Zeroth spectral moment of the sampled components, m²."""
        return float(np.sum(self.amplitude**2) / 2.0)

    def elevation(self, north: float, east: float, t: float) -> float:
        """Sea-surface elevation ζ (m, up) at a point at time t."""
        theta = self.k * (north * self._cb + east * self._sb) - self.omega * t + self.phase
        return float(np.dot(self.amplitude, np.cos(theta)))

    def loads(self, pos_ned: Sequence[float], rot: Sequence[Sequence[float]], t: float) -> list[float]:
        """Generalised wave force τ_w (body, about the origin) on the hull at pose (pos, R_b^n).

        The kinematics at all stations come from one complex matrix-vector product: with
        z_s = -d_s + i s_s (depth and distance along β_w of station s),
        Σ_i ω_i² A_i e^{-k_i d_s} e^{iθ_i} = Σ_i e^{k_i z_s} c_i,  c_i = ω_i² A_i e^{i(φ_i - ω_i t)},
        whose real part is a_down and imaginary part a_h.
        """
        north, east, down = pos_ned
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
        cb, sb = self._cb, self._sb
        along, slope = north * cb + east * sb, r00 * cb + r10 * sb
        z = np.array([complex(-max(down + r20 * x, 0.0), along + slope * x) for x in self._xs_list])
        c = self._w2a * np.exp(1j * (self.phase - self.omega * t))
        acc = (np.exp(np.multiply.outer(z, self.k)) @ c).tolist()
        fx = fy = fz = mm = nn = 0.0
        for x, a, axial, perp in zip(self._xs_list, acc, self._axial_list, self._perp_list, strict=True):
            an, ae, ad = a.imag * cb, a.imag * sb, a.real
            fx += axial * (r00 * an + r10 * ae + r20 * ad)
            dy = perp * (r01 * an + r11 * ae + r21 * ad)
            dz = perp * (r02 * an + r12 * ae + r22 * ad)
            fy += dy
            fz += dz
            mm -= x * dz
            nn += x * dy
        return [fx, fy, fz, 0.0, mm, nn]
