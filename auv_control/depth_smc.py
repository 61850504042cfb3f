"""Vertical-plane sliding-mode depth control of Gao et al. 2012 §3.2 (after Healey &
Lienard 1993 §III, the single-input multi-state design), with a dynamic boundary layer. The
Lyapunov argument and the boundary layer's trade-off: docs/papers/gao2012.md.

Hydroplane, eq. (32): the stern plane follows its command through a first-order servo with
amplitude and rate limits, |δ_s| ≤ δ_max, |δ̇_s| ≤ δ̇_max (the plant's actuator model; the
limiter enforces the same limits on the command, per control period Δt).

Design model, eq. (34): ẋ = A x + b δ_s + Δf, x = [w, q, θ, D]ᵀ (``DivingModel``), Δf the
unmodelled nonlinearity and disturbance. Reference x_d = [0, 0, 0, D_d]ᵀ, so ẋ_d = [0, 0, 0,
Ḋ_d]ᵀ; x̃ = x - x_d. Optionally (not in the paper) x gains ξ = ∫(D - D_d) dt, which removes
the steady offset a constant disturbance leaves inside the boundary layer (σ_ss = φ d/η).

Sliding surface, eq. (33): σ = hᵀ x̃, scaled so that h_D = 1 (σ is in metres: the depth error
plus the heave, pitch-rate and pitch terms that anticipate it).

Control, eq. (35): δ_s = -kᵀ x̃ + û (x̃ rather than x: the same when k_D = 0). The linear
part places the closed-loop poles of A_c = A - b kᵀ (eq. (36)) at the requested locations,
one of them at zero, by Ackermann's formula kᵀ = e_nᵀ 𝒞⁻¹ p(A), 𝒞 = [b, Ab, A²b, A³b], p the
desired characteristic polynomial (single input: the gains are unique; Ogata, Modern Control
Engineering §10-2); with a pole at zero, k_D = 0.
h is the left eigenvector of A_c for that zero eigenvalue, A_cᵀ h = 0 (eq. (41)), so that

    σ̇ = hᵀ A_c x + hᵀ b û + hᵀ Δf - hᵀ ẋ_d = hᵀ b û + hᵀ Δf - Ḋ_d          (eqs. (37), (42)).

The nonlinear part, eq. (38), with the saturation in place of sgn (eq. (40)):

    û = (hᵀ b)⁻¹ [Ḋ_d - η sat(σ/φ)],   so   σ̇ = -η sat(σ/φ) + hᵀ Δf        (eq. (39)).

Eqs. (43)-(44): σ reaches the layer in finite time when η > |hᵀΔf|; on σ = 0 the remaining three
poles of A_c govern x̃. Far from the reference σ̇ = -η: η (m/s) is the vehicle's steady climb or
dive rate.

Dynamic boundary layer, eqs. (45)-(48). φ(t) is the smallest thickness that satisfies

* (45) the linear region of the saturation, |σ| ≤ φ (and φ ≥ φ₀, the nominal thickness);
* (46) the hydroplane amplitude, |δ_s| ≤ δ_max;
* (47) the hydroplane rate over the control period, |δ_s - δ_s⁻| ≤ δ̇_max Δt, δ_s⁻ the
  previous (limited) command;

With δ_eq = -kᵀx + Ḋ_d/(hᵀb) and the switching part s(φ) = -η σ / (hᵀb φ), (46)-(47) ask
s(φ) ∈ [lo - δ_eq, hi - δ_eq], lo/hi the intersection of the amplitude and rate windows;
since |s| falls as 1/φ, the smallest such φ is φ = φ_lin |s(φ_lin)| / |bound| (eq. (48)).
When δ_eq alone lies outside the window no φ can help: φ = φ_max (the switching part nearly
off) and the step is counted as infeasible; the limiter then clips the command.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from auv_control.control_output import ControlOutput
from auv_control.diving_model import DivingModel, DivingState
from auv_dynamics.vehicle import Limits
from auv_msgs_py.state import View
from auv_msgs_py.types import GuidanceOutput, SlidingState

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_W, _Q, _DOWN, _PITCH = map(int, (View.W, View.Q, View.DOWN, View.PITCH))

#: Gao et al. 2012 eq. (32): |δ_s| ≤ 60°, |δ̇_s| ≤ 20°/s
PLANE_LIMITS = Limits.symmetric(math.radians(60.0), math.radians(20.0))


@dataclass(frozen=True)
class DepthSmcParams:
    """Design model, closed-loop poles (1/s; one per design state: one 0, the others < 0),
    reaching gain η (m/s), nominal and largest boundary-layer thickness φ₀ ≤ φ_max (m), the
    stern plane's command limits (rad, rad/s), the control period Δt (s) and the plane's
    initial position (rad)."""

    model: DivingModel
    poles: tuple[float, ...] = (0.0, -0.3, -0.4, -0.5)
    eta: float = 0.5
    phi0: float = 1.0
    phi_max: float = 1.0e6
    limits: Limits = PLANE_LIMITS
    period: float = 0.05
    initial: float = 0.0


@dataclass(frozen=True)
class SurfaceDesign:
    """k (pole placement) and h (left zero-eigenvector, h_D = 1) for a design model."""

    k: np.ndarray
    h: np.ndarray
    hb: float  # hᵀ b

    @classmethod
    def place(cls, model: DivingModel, poles: Sequence[float]) -> SurfaceDesign:
        """Gains for ``poles`` (one must be 0); ValueError if that is not possible."""
        if len(poles) != len(model.b):
            msg = f'need {len(model.b)} poles (one at 0), got {len(poles)}'
            raise ValueError(msg)
        if sum(1 for p in poles if p == 0.0) != 1 or any(p > 0.0 for p in poles):
            msg = f'poles must be one at 0 and the others < 0 (stable), got {list(poles)}'
            raise ValueError(msg)
        if len(set(poles)) != len(poles):
            msg = f'poles must be distinct (single input), got {list(poles)}'
            raise ValueError(msg)
        a, b = model.a, model.b
        n = len(b)
        ctrb = np.column_stack([np.linalg.matrix_power(a, i) @ b for i in range(n)])
        if np.linalg.cond(ctrb) > 1e12:
            msg = 'the design model is not controllable from the stern plane'
            raise ValueError(msg)
        coeffs = np.poly(np.asarray(poles, dtype=float))           # p(s) = s^n + c1 s^(n-1) + … + cn
        p_of_a = sum(c * np.linalg.matrix_power(a, n - i) for i, c in enumerate(coeffs))
        k = np.linalg.solve(ctrb.T, np.eye(n)[-1]) @ p_of_a         # e_nᵀ 𝒞⁻¹ p(A)
        ac = a - np.outer(b, k)
        _, sv, vt = np.linalg.svd(ac.T)                               # left null vector of A_c
        h = vt[-1]
        if sv[-1] > 1e-9 * max(sv[0], 1.0) or abs(h[DivingState.DOWN]) < 1e-12:
            msg = 'the zero-eigenvalue eigenvector has no depth component; choose other poles'
            raise ValueError(msg)
        h = h / h[DivingState.DOWN]
        return cls(k, h, float(h @ b))


class DepthSmc:
    """Stern-plane law; keeps the previous limited command for the rate condition (47) and,
    with an integral design, the depth-error integral ξ — integrated only while |σ| < φ₀, so
    that it does not wind up during the large errors of a step (conditional integration)."""

    def __init__(self, params: DepthSmcParams, joint: str) -> None:
        self.params = params
        self.joint = joint
        self.design = SurfaceDesign.place(params.model, params.poles)
        k: list[float] = self.design.k.tolist()
        h: list[float] = self.design.h.tolist()
        xi = DivingState.INTEGRAL
        self._k, self._h = k[:xi], h[:xi]   # on [w, q, θ, D]
        self._k_xi, self._h_xi = (k[xi], h[xi]) if params.model.integral else (0.0, 0.0)
        self._xi = 0.0
        self._last = params.initial

    def __call__(self, x: Sequence[float], guidance: GuidanceOutput) -> ControlOutput:
        """Stern plane (rad) for the estimate x̂ (12-state) and the depth reference."""
        p, hb = self.params, self.design.hb
        (kw, kq, kt, kd), (hw, hq, ht, hd) = self._k, self._h
        w, q, theta, error = x[_W], x[_Q], x[_PITCH], x[_DOWN] - guidance.depth
        sigma = hw * w + hq * q + ht * theta + hd * error + self._h_xi * self._xi
        if self._h_xi and abs(sigma) < p.phi0:
            self._xi += error * p.period
        equivalent = -(kw * w + kq * q + kt * theta + kd * error + self._k_xi * self._xi) + guidance.depth_rate / hb
        reach = max(p.phi0, abs(sigma))                       # (45)
        switching = -p.eta * sigma / (hb * reach)
        lim = p.limits
        lo = max(lim.low, self._last + lim.rate_low * p.period)
        hi = min(lim.high, self._last + lim.rate_high * p.period)
        phi, feasible = _thickness(reach, switching, lo - equivalent, hi - equivalent, p.phi_max)
        command = equivalent - p.eta * sigma / (hb * phi)
        self._last = min(hi, max(lo, command))
        return ControlOutput({self.joint: command}, SlidingState(sigma, phi, equivalent, feasible))


def _thickness(phi_lin: float, s0: float, lo: float, hi: float, phi_max: float) -> tuple[float, bool]:
    """Smallest φ in [φ_lin, φ_max] with s0 φ_lin/φ in [lo, hi] (eqs. (46)-(48)), and whether
    one exists. A thicker layer only shrinks the switching part s towards 0; when the window
    lies beyond s0 or across 0 the closest φ is returned with False."""
    if lo <= s0 <= hi:
        return phi_lin, True
    bound = hi if s0 > hi else lo
    if s0 * bound > 0.0 and abs(bound) < abs(s0):
        phi = phi_lin * s0 / bound
        return (phi, True) if phi <= phi_max else (phi_max, False)
    return (phi_max if s0 * bound < 0.0 or bound == 0.0 else phi_lin), False
