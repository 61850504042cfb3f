"""What the waves do to a slender submerged hull: the water's motion the manoeuvring model
sees, and the wave loads that agree with it. Why these loads, and what they do to a drifting
and a moving hull: docs/models/water-and-waves.md.

Relative velocity. Every quasi-steady hydrodynamic term (damping, lift, cross-flow drag, the
propeller's inflow) acts on ν_r = ν - ν_w (Fossen 2012, "How to incorporate wind, waves and ocean
currents in the marine craft equations of motion", IFAC MCMC, eq. (26)), where the water velocity
ν_w is the current plus the particle velocity of ``auv_dynamics.waves`` at the hull's centre.

Loads, body FRD, SI: M ν̇ = f(ν_r) + τ_w - M [ω × v_w; 0] (Fossen 2012 eqs. (32), (34), for a
water velocity v_w that changes along the hull's path), with

    τ_w = τ_FK + M_A [a_w; 0; 0; 0]

* τ_FK, the Froude-Krylov load of the undisturbed pressure field (Faltinsen 1990 ch. 3): the force
  ρ∇ Du/Dt with the material acceleration Du/Dt = ∂u/∂t + (u·∇)u at the centre; the moments from
  strips of area A = ∇/L at 5 Gauss-Legendre stations (M = -Σ x dZ, N = Σ x dY);
* M_A [...], the vehicle's own added-mass matrix times the water's acceleration along the hull's
  path, a_w = ∂u/∂t + (ṗ·∇)u in body axes (G. I. Taylor 1928's (ρ∇ + m_a) U̇).

Invariant: a neutrally buoyant hull moving with the water is an exact solution of the
translational equations; its mean motion is the particles' own, the Stokes drift.

Free surface. The elevation ζ is evaluated at every station. A station's wetted fraction is that
of a circular section of the hull's area centred δ = d + ζ below the local surface,
f = (π/2 + asin(x) + x√(1 - x²))/π, x = δ/R clipped to [-1, 1]. Every load is scaled by the wetted
length, and the buoyancy of a strip's dry part, ρ g A (1 - f) per unit length, is lost. Above
z = 0, inside a crest, the kinematics are held at their z = 0 values (constant extrapolation;
DNV-RP-C205). The hull's wetted fraction is reported: the plant stops a run when more than 5 % of
the hull is out of the water (``auv_dynamics.plant``).

Evaluation. The loads are a compiled kernel (``auv_dynamics.jit``), evaluated once per
integration step: the phases and decays of every component at every station (the middle one is
the centre) in two vectorised passes (``auv_dynamics.vecmath``), then the sums per station.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from auv_dynamics.jit import njit
from auv_dynamics.kinematics import Matrix3, matrix3
from auv_dynamics.vecmath import exp, sincos
from auv_dynamics.waves import A_K_OMEGA, A_OMEGA, A_OMEGA2, AMPLITUDE, OMEGA, PHASE, K, WaveField

#: Gauss-Legendre stations along the hull (odd: the middle one, x = 0, is the centre)
STATIONS = 5
#: the hull's wetted fraction below which it has broached: it broke the sea surface
BROACH_WETTED = 0.95
#: layout of ``HullInWaves.params``: the waves' direction cos β_w, sin β_w, the section radius R,
#: ρA and ρgA (A = ∇/L), the length L, then M_A's first three columns (row-major, 6 × 3), then
#: the stations' positions x (m) and their weights (m)
COS_DIR, SIN_DIR, RADIUS, RHO_A, RHO_G_A, LENGTH, ADDED_MASS = range(7)
NODES = ADDED_MASS + 18
#: the wave forcing's values: the water's velocity (NED), τ_w (body) and the wetted fraction
Forcing10 = tuple[float, float, float, float, float, float, float, float, float, float]


class WaveForcing(NamedTuple):
    """The waves at the hull: the water's mean velocity (NED, m/s), the load τ_w (body, about
    the origin) and the hull's wetted fraction."""

    velocity_ned: tuple[float, float, float]
    tau: list[float]
    wetted: float


@njit
def wetted_fraction(submergence: float, radius: float) -> float:
    """Wetted fraction of a circular section of ``radius`` whose centre is ``submergence`` m
    below the surface (negative: above it)."""
    x = min(1.0, max(-1.0, submergence / radius))
    return (0.5 * math.pi + math.asin(x) + x * math.sqrt(1.0 - x * x)) / math.pi


@njit
def hull_forcing(north: float, east: float, down: float, rot: Matrix3, vel_n: float, vel_e: float, vel_d: float,
                 t: float, components: np.ndarray, hull: np.ndarray) -> Forcing10:
    """The waves at a hull (``HullInWaves.params``) at position (N, E, D), attitude R_b^n, moving
    at (vel_n, vel_e, vel_d) m/s, at time t, in the sea of ``WaveField.components``: the water's
    velocity (NED), τ_w (body, about the origin) and the wetted fraction (module docstring)."""
    cb, sb, radius = hull[COS_DIR], hull[SIN_DIR], hull[RADIUS]
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
    n_st = (hull.size - NODES) // 2
    xs, ws = hull[NODES:NODES + n_st], hull[NODES + n_st:]
    along, slope = north * cb + east * sb, r00 * cb + r10 * sb
    n = components.shape[1]
    k = components[K]
    # per station and component: the phase θ = k s - ω t + φ and the decay exponent -k max(d, 0)
    angles, exponents = np.empty(n_st * n), np.empty(n_st * n)
    for j in range(n_st):
        s_j, d_j = along + slope * xs[j], max(down + r20 * xs[j], 0.0)
        for i in range(n):
            angles[j * n + i] = k[i] * s_j - components[OMEGA, i] * t + components[PHASE, i]
            exponents[j * n + i] = -k[i] * d_j
    sin, cos, decay = np.empty(angles.size), np.empty(angles.size), np.empty(angles.size)
    sincos(angles, sin, cos)
    exp(exponents, decay)
    # per station: ζ = Σ A cos θ, P = Σ A ω² e^{-kd} e^{iθ}, Q = Σ A k ω e^{-kd} e^{iθ}; at the centre
    # (the middle station) also the water's velocity V = Σ A ω e^{-kd} e^{iθ}
    mid = n_st // 2
    u_h = w_d = 0.0
    for i in range(n):
        a_v = components[A_OMEGA, i] * decay[mid * n + i]
        u_h += a_v * cos[mid * n + i]
        w_d -= a_v * sin[mid * n + i]
    # the accelerations -i P + (i u_h - w_d) Q: the material one at the centre, along the hull's
    # path, and at each station for its Froude-Krylov moment, with its wetted fraction and lost buoyancy
    rho_a, rho_g_a = hull[RHO_A], hull[RHO_G_A]
    fx = fy = fz = mm = nn = wet = 0.0
    material_re = material_im = path_re = path_im = 0.0
    s_dot = vel_n * cb + vel_e * sb
    for j in range(n_st):
        zeta = p_re = p_im = q_re = q_im = 0.0
        for i in range(n):
            c, s, e = cos[j * n + i], sin[j * n + i], decay[j * n + i]
            a_p, a_q = components[A_OMEGA2, i] * e, components[A_K_OMEGA, i] * e
            zeta += components[AMPLITUDE, i] * c
            p_re += a_p * c
            p_im += a_p * s
            q_re += a_q * c
            q_im += a_q * s
        local_re = p_im - w_d * q_re - u_h * q_im
        local_im = -p_re - w_d * q_im + u_h * q_re
        if j == mid:
            material_re, material_im = local_re, local_im
            path_re, path_im = p_im - vel_d * q_re - s_dot * q_im, -p_re - vel_d * q_im + s_dot * q_re
        x, w = xs[j], ws[j]
        f = wetted_fraction(down + r20 * x + zeta, radius)
        wet += f * w
        an, ae, ad = local_re * cb, local_re * sb, -local_im
        fk, dry = rho_a * f * w, rho_g_a * (1.0 - f) * w
        dy = fk * (r01 * an + r11 * ae + r21 * ad) + dry * r21
        dz = fk * (r02 * an + r12 * ae + r22 * ad) + dry * r22
        fx += dry * r20
        fy += dry * r21
        fz += dry * r22
        mm -= x * dz
        nn += x * dy
    if wet <= 0.0:
        return 0.0, 0.0, 0.0, fx, fy, fz, 0.0, mm, nn, 0.0
    wetted = wet / hull[LENGTH]
    fk = rho_a * wet
    an, ae, ad = material_re * cb, material_re * sb, -material_im
    fx += fk * (r00 * an + r10 * ae + r20 * ad)
    fy += fk * (r01 * an + r11 * ae + r21 * ad)
    fz += fk * (r02 * an + r12 * ae + r22 * ad)
    pn, pe, pd = wetted * path_re * cb, wetted * path_re * sb, -wetted * path_im
    a0, a1, a2 = r00 * pn + r10 * pe + r20 * pd, r01 * pn + r11 * pe + r21 * pd, r02 * pn + r12 * pe + r22 * pd
    m = hull[ADDED_MASS:NODES]
    return (u_h * cb, u_h * sb, w_d,
            fx + (m[0] * a0 + m[1] * a1 + m[2] * a2),
            fy + (m[3] * a0 + m[4] * a1 + m[5] * a2),
            fz + (m[6] * a0 + m[7] * a1 + m[8] * a2),
            0.0 + (m[9] * a0 + m[10] * a1 + m[11] * a2),
            mm + (m[12] * a0 + m[13] * a1 + m[14] * a2),
            nn + (m[15] * a0 + m[16] * a1 + m[17] * a2),
            wetted)


class HullInWaves:
    """A slender hull of length L and displaced volume ∇ (a cylinder of equal length and volume)
    with added-mass matrix M_A, in a sampled sea."""

    def __init__(self, field: WaveField, length: float, volume: float, rho: float, g: float,
                 added_mass: np.ndarray) -> None:
        self.field = field
        area = volume / length
        nodes, weights = np.polynomial.legendre.leggauss(STATIONS)
        xs, ws = nodes * length / 2.0, weights * length / 2.0
        assert xs[STATIONS // 2] == 0.0   # the kernel takes the middle station for the centre
        #: the hull as the kernel reads it (layout: ``COS_DIR`` …, ``NODES``)
        self.params = np.concatenate([
            [field.cos_dir, field.sin_dir, math.sqrt(area / math.pi), rho * area, rho * g * area, length],
            np.asarray(added_mass, dtype=float)[:, :3].ravel(), xs, ws])

    def forcing(self, pos_ned: Sequence[float], rot: Matrix3, vel_ned: Sequence[float], t: float) -> WaveForcing:
        """The waves at the hull at pose (pos, R_b^n), moving at ``vel_ned`` (m/s), at time t."""
        r = hull_forcing(float(pos_ned[0]), float(pos_ned[1]), float(pos_ned[2]), matrix3(rot), float(vel_ned[0]),
                         float(vel_ned[1]), float(vel_ned[2]), float(t), self.field.components, self.params)
        return WaveForcing((r[0], r[1], r[2]), list(r[3:9]), r[9])
