"""Irregular long-crested waves from a JONSWAP spectrum: the surface and the particle kinematics.

Spectrum (Fossen 2021 §10.2.1; DNV-RP-C205 (2010) eq. (3.5.5.1)):

    S(ω) = A_γ (5/16) H_s² ω_p⁴ ω⁻⁵ exp(-5/4 (ω_p/ω)⁴) γ^exp(-(ω-ω_p)²/(2σ²ω_p²)),
    A_γ = 1 - 0.287 ln γ,  σ = 0.07 (ω ≤ ω_p) or 0.09 (ω > ω_p),  ω_p = 2π/T_p.

It is sampled into N components on [0.5 ω_p, 4 ω_p] with one random frequency inside each
equal-width bin and a random phase (both seeded), amplitude A_i = √(2 S(ω_i) Δω), so that
m0 = Σ A_i²/2 and H_s = 4 √m0 (Fossen 2021 §10.2). Deep-water linear (Airy) theory
gives k_i = ω_i²/g and, at depth d below the still surface, the particle kinematics along
the propagation direction β_w (NED):

    ζ = Σ A_i cos θ_i,   θ_i = k_i s - ω_i t + φ_i,   s = N cos β_w + E sin β_w,
    u_h = Σ ω_i A_i e^{-k_i d} cos θ_i,   w_down = -Σ ω_i A_i e^{-k_i d} sin θ_i

(Airy theory, deep water, Faltinsen 1990 ch. 2; the vertical taken down). The mean Lagrangian drift
of these particles is the Stokes drift U_s = Σ ω_i k_i A_i² e^{-2 k_i d} (Stokes 1847; deep
water, summed over components as in van den Bremer & Breivik 2017): second order in the
amplitudes, it comes from following the linear kinematics along a particle's path.

The vertical is NED (down positive); the complex form below (z = -d + i s) gives every
component's kinematics from one exponential. The loads these kinematics put on a hull are
``auv_dynamics.wave_loads``, a compiled kernel (``auv_dynamics.jit``) that reads the components
from one array, ``WaveField.components``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from auv_dynamics.jit import njit

G = 9.81
#: rows of ``WaveField.components``: k_i, ω_i, φ_i, A_i, and A_i ω_i, A_i ω_i², A_i k_i ω_i (the
#: amplitudes of the particle velocity, of its time derivative and of its gradient)
K, OMEGA, PHASE, AMPLITUDE, A_OMEGA, A_OMEGA2, A_K_OMEGA = range(7)


@dataclass(frozen=True)
class WaveParams:
    """Sea state: H_s (m), T_p (s), peak enhancement γ, propagation direction β_w (rad, NED)."""

    hs: float
    tp: float
    gamma: float = 3.3
    direction: float = 0.0
    components: int = 100


def jonswap(omega: np.ndarray, hs: float, tp: float, gamma: float) -> np.ndarray:
    """JONSWAP spectral density S(ω), m²·s/rad (see module docstring)."""
    wp = 2.0 * math.pi / tp
    sigma = np.where(omega <= wp, 0.07, 0.09)
    a_gamma = 1.0 - 0.287 * math.log(gamma)
    pm = 5.0 / 16.0 * hs**2 * wp**4 * omega**-5.0 * np.exp(-1.25 * (wp / omega) ** 4)
    density: np.ndarray = a_gamma * pm * gamma ** np.exp(-((omega - wp) ** 2) / (2.0 * sigma**2 * wp**2))
    return density


class WaveField:
    """The sampled sea: its components, the elevation anywhere and the complex amplitudes that
    give the particle kinematics at any point (``auv_dynamics.wave_loads``)."""

    def __init__(self, params: WaveParams, rng: np.random.Generator) -> None:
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
        self.cos_dir, self.sin_dir = math.cos(params.direction), math.sin(params.direction)
        a = self.amplitude
        #: the components as the kernels read them, one row per quantity (``K``, ``OMEGA``, …)
        self.components = np.ascontiguousarray(np.vstack([self.k, omega, self.phase, a, a * omega,
                                                          a * omega**2, a * self.k * omega]))

    @property
    def m0(self) -> float:
        """Zeroth spectral moment of the sampled components, m²."""
        return float(np.sum(self.amplitude**2) / 2.0)

    def along(self, north: float, east: float) -> float:
        """Distance along the propagation direction β_w, m."""
        return north * self.cos_dir + east * self.sin_dir

    def elevation(self, north: float, east: float, t: float) -> float:
        """Sea-surface elevation ζ (m, up) at a point at time t."""
        return surface_elevation(self.components, self.along(north, east), t)

    def amplitudes(self, t: float) -> np.ndarray:
        """Complex amplitudes a_i = A_i e^{i(φ_i - ω_i t)} at time t: ζ = Re Σ a_i e^{i k_i s}, and
        at depth d the horizontal velocity along β_w and the downward velocity are
        u_h = Re V, w_d = -Im V with V = Σ ω_i a_i e^{k_i z}, z = -d + i s (Airy, deep water)."""
        a: np.ndarray = self.amplitude * np.exp(1j * (self.phase - self.omega * t))
        return a

    def stokes_drift(self, depth: float) -> float:
        """Mean Lagrangian (Stokes) drift at ``depth`` along β_w, m/s: U_s = Σ ω_i k_i A_i² e^{-2 k_i d}
        (deep water, summed over the sampled components)."""
        return float(np.sum(self.omega * self.k * self.amplitude**2 * np.exp(-2.0 * self.k * depth)))


@njit
def surface_elevation(components: np.ndarray, along: float, t: float) -> float:
    """ζ = Σ A_i cos(k_i s - ω_i t + φ_i) at the distance s along β_w, time t (``WaveField.components``)."""
    zeta = 0.0
    for i in range(components.shape[1]):
        zeta += components[AMPLITUDE, i] * math.cos(components[K, i] * along - components[OMEGA, i] * t
                                                     + components[PHASE, i])
    return zeta
