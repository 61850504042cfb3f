"""The EKF's arithmetic as compiled kernels (``auv_dynamics.jit``: numba where it is installed, the
same source interpreted otherwise): the prediction (the strapdown step of x̂, F and Q at their
changing entries, P⁻ = F P Fᵀ + Q), the gated
measurement updates in Joseph's form P⁺ = (I − KH) P (I − KH)ᵀ + K R Kᵀ with R = r I (Bucy &
Joseph 1968; Bar-Shalom, Li & Kirubarajan 2001 §5.2.3), and the symmetrisation ½ (P + Pᵀ).

Small dense loops over the 12 × 12 covariance: numpy's matmul costs more in calling than in
arithmetic at this size (each of the filter's ~25 numpy calls a step took ~1 µs). The gates are
Bar-Shalom's normalised innovation squared against a χ² quantile (``ExtendedKalmanFilter``).
Every array is the filter's own, written in place: nothing is allocated per step.
"""

from __future__ import annotations

import math

import numpy as np

from auv_dynamics.jit import njit
from auv_dynamics.kinematics import compiled_rotation_matrix as rotation_matrix


@njit
def _product(A: np.ndarray, B: np.ndarray, out: np.ndarray, transposed: bool) -> None:
    """out ← A B, or A Bᵀ when ``transposed`` (square, of one size)."""
    n = A.shape[0]
    for i in range(n):
        for j in range(n):
            s = 0.0
            for k in range(n):
                s += A[i, k] * (B[j, k] if transposed else B[k, j])
            out[i, j] = s


@njit
def propagate(P: np.ndarray, F: np.ndarray, Q: np.ndarray, T: np.ndarray) -> None:
    """P ← F P Fᵀ + Q (T: scratch of P's shape)."""
    _product(F, P, T, False)
    _product(T, F, P, True)
    n = P.shape[0]
    for i in range(n):
        for j in range(n):
            P[i, j] += Q[i, j]


@njit
def _joseph(P: np.ndarray, K: np.ndarray, H: np.ndarray, r: float, A: np.ndarray, T: np.ndarray) -> None:
    """P ← (I − K H) P (I − K H)ᵀ + r K Kᵀ for K n × m, H m × n (A, T: scratch n × n)."""
    n, m = K.shape
    for i in range(n):
        for j in range(n):
            s = 0.0
            for row in range(m):
                s += K[i, row] * H[row, j]
            A[i, j] = (1.0 if i == j else 0.0) - s
    _product(A, P, T, False)
    _product(T, A, P, True)
    for i in range(n):
        for j in range(n):
            kk = 0.0
            for row in range(m):
                kk += K[i, row] * K[j, row]
            P[i, j] += r * kk


@njit
def scalar_update(P: np.ndarray, x: np.ndarray, h: np.ndarray, y: float, r: float, gate: float,
                  K: np.ndarray, H: np.ndarray, A: np.ndarray, T: np.ndarray) -> bool:
    """Gate and apply a one-row measurement of innovation ``y``, row ``h`` and variance ``r``:
    refused (False, nothing changed) when y² > ``gate`` · s, s = h P hᵀ + r (``gate`` = ∞: never).
    K (n × 1), H (1 × n): scratch."""
    n = P.shape[0]
    s = r
    for i in range(n):
        acc = 0.0
        for k in range(n):
            acc += P[i, k] * h[k]
        K[i, 0] = acc                      # P hᵀ, until divided by s
    hph = 0.0
    for i in range(n):
        hph += h[i] * K[i, 0]
    s += hph
    if y * y > gate * s:
        return False
    for i in range(n):
        K[i, 0] /= s
        H[0, i] = h[i]
    _joseph(P, K, H, r, A, T)
    for i in range(n):
        x[i] += K[i, 0] * y
    return True


@njit
def vector_update(P: np.ndarray, x: np.ndarray, H: np.ndarray, y: np.ndarray, r: float, gate: float,
                  PHt: np.ndarray, K: np.ndarray, A: np.ndarray, T: np.ndarray) -> bool:
    """Gate and apply a three-row measurement of innovation ``y``, rows ``H`` (3 × n) and R = r I₃:
    refused (False, nothing changed) when yᵀ S⁻¹ y > ``gate``, S = H P Hᵀ + R (inverted by its
    cofactors: S is symmetric). PHt, K (n × 3): scratch."""
    n = P.shape[0]
    for i in range(n):
        for c in range(3):
            acc = 0.0
            for k in range(n):
                acc += P[i, k] * H[c, k]
            PHt[i, c] = acc
    s00 = s01 = s02 = s11 = s12 = s22 = 0.0   # S = H P Hᵀ + R, its upper triangle
    for k in range(n):
        h0, h1, h2 = H[0, k], H[1, k], H[2, k]
        s00 += h0 * PHt[k, 0]
        s01 += h0 * PHt[k, 1]
        s02 += h0 * PHt[k, 2]
        s11 += h1 * PHt[k, 1]
        s12 += h1 * PHt[k, 2]
        s22 += h2 * PHt[k, 2]
    s00 += r
    s11 += r
    s22 += r
    c00, c01, c02 = s11 * s22 - s12 * s12, s02 * s12 - s01 * s22, s01 * s12 - s02 * s11
    det = s00 * c00 + s01 * c01 + s02 * c02
    c11, c12, c22 = s00 * s22 - s02 * s02, s01 * s02 - s00 * s12, s00 * s11 - s01 * s01
    y0, y1, y2 = y[0], y[1], y[2]
    z0 = (c00 * y0 + c01 * y1 + c02 * y2) / det
    z1 = (c01 * y0 + c11 * y1 + c12 * y2) / det
    z2 = (c02 * y0 + c12 * y1 + c22 * y2) / det
    if y0 * z0 + y1 * z1 + y2 * z2 > gate:
        return False
    for i in range(n):
        p0, p1, p2 = PHt[i, 0], PHt[i, 1], PHt[i, 2]
        K[i, 0] = (p0 * c00 + p1 * c01 + p2 * c02) / det
        K[i, 1] = (p0 * c01 + p1 * c11 + p2 * c12) / det
        K[i, 2] = (p0 * c02 + p1 * c12 + p2 * c22) / det
    _joseph(P, K, H, r, A, T)
    for i in range(n):
        x[i] += PHt[i, 0] * z0 + PHt[i, 1] * z1 + PHt[i, 2] * z2
    return True


@njit
def symmetrize(P: np.ndarray) -> None:
    """P ← ½ (P + Pᵀ)."""
    n = P.shape[0]
    for i in range(n):
        for j in range(i + 1, n):
            m = (P[i, j] + P[j, i]) * 0.5
            P[i, j] = m
            P[j, i] = m


@njit
def _wrap(angle: float) -> float:
    """``angle`` in (−π, π] (``ekf.wrap``)."""
    return math.pi - (math.pi - angle) % (2.0 * math.pi)


@njit
def predict(x: np.ndarray, P: np.ndarray, F: np.ndarray, Q: np.ndarray, T: np.ndarray,
            tilt0: tuple[float, float], attitude: tuple[float, float], rates: tuple[float, float, float],
            force: tuple[float, float, float], dt: float, g: float, q_nu: float, q_tilt: float,
            q_psi: float) -> float:
    """One IMU interval ``dt`` (``ekf`` module docstring): x ← f(x, IMU), F and Q at the changing
    entries, P ← F P Fᵀ + Q. ``tilt0``: the previous reading's (φ, θ); ``attitude`` (φ, θ),
    ``rates`` (p, q, r), ``force`` (f_x, f_y, f_z): this reading's. F's b_ψ decay (its diagonal
    entry) and Q's constant entries are set by the filter. Returns the horizontal distance of the
    step (m). The state's order is ``ekf.State``'s: [N E D u v w ψ b_g b_ψ s B C]."""
    n, e, d, u, v, w, psi, bg, bpsi = x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]
    a0, a1, a2 = rotation_matrix(tilt0[0], tilt0[1], psi)
    phi, theta = attitude
    p, q, r = rates
    fx, fy, fz = force
    cphi, sphi, cth, sth = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
    r -= bg
    # ν̇ = f + Rᵀgⁿ − ω×ν, ψ̇ = (q sφ + r cφ)/cθ
    u1 = u + dt * (fx - g * sth + r * v - q * w)
    v1 = v + dt * (fy + g * cth * sphi + p * w - r * u)
    w1 = w + dt * (fz + g * cth * cphi + q * u - p * v)
    psi1 = psi + dt * (q * sphi + r * cphi) / cth
    b0, b1, b2 = rotation_matrix(phi, theta, psi1)
    h = 0.5 * dt
    dn = h * (a0[0] * u + a0[1] * v + a0[2] * w + b0[0] * u1 + b0[1] * v1 + b0[2] * w1)
    de = h * (a1[0] * u + a1[1] * v + a1[2] * w + b1[0] * u1 + b1[1] * v1 + b1[2] * w1)
    dd = h * (a2[0] * u + a2[1] * v + a2[2] * w + b2[0] * u1 + b2[1] * v1 + b2[2] * w1)
    x[0], x[1], x[2], x[3], x[4], x[5], x[6] = n + dn, e + de, d + dd, u1, v1, w1, _wrap(psi1)
    x[8] = F[8, 8] * bpsi                  # b_g, s, B, C: constant
    # F = I + A T at the entries that change: ∂p/∂ν, ∂p/∂ψ, ∂ν/∂ν off the diagonal, ∂ν/∂b_g, ∂ψ/∂b_g
    for i in range(3):
        F[0, 3 + i] = h * (a0[i] + b0[i])
        F[1, 3 + i] = h * (a1[i] + b1[i])
        F[2, 3 + i] = h * (a2[i] + b2[i])
    F[0, 6], F[1, 6] = -de, dn
    F[3, 4], F[3, 5], F[4, 3], F[4, 5], F[5, 3], F[5, 4] = dt * r, -dt * q, -dt * r, dt * p, dt * q, -dt * p
    F[3, 7], F[4, 7], F[6, 7] = -dt * v, dt * u, -dt * cphi / cth
    # Q: accelerometer + inflation on ν, tilt noise through Rᵀgⁿ, gyro noise on ψ
    c2, s2 = cth * cth, sth * sth
    xy, xz = q_tilt * cth * sth * sphi, q_tilt * cth * sth * cphi
    yz = q_tilt * sphi * cphi * (s2 - c2)
    Q[3, 3], Q[3, 4], Q[3, 5] = q_nu + q_tilt * c2, xy, xz
    Q[4, 3], Q[4, 4], Q[4, 5] = xy, q_nu + q_tilt * (c2 * cphi * cphi + s2 * sphi * sphi), yz
    Q[5, 3], Q[5, 4], Q[5, 5] = xz, yz, q_nu + q_tilt * (c2 * sphi * sphi + s2 * cphi * cphi)
    Q[6, 6] = q_psi / c2
    propagate(P, F, Q, T)
    return math.hypot(dn, de)


@njit
def imu_update(x: np.ndarray, P: np.ndarray, F: np.ndarray, Q: np.ndarray, T: np.ndarray,
               tilt0: tuple[float, float], attitude: tuple[float, float], rates: tuple[float, float, float],
               force: tuple[float, float, float], dt: float, g: float, q_nu: float, q_tilt: float, q_psi: float,
               heading: float, h: np.ndarray, r: float, gate: float, K: np.ndarray, H: np.ndarray,
               A: np.ndarray) -> tuple[float, bool]:
    """One IMU reading: ``predict`` over ``dt``, then its AHRS ``heading`` folded in by
    ``scalar_update`` (variance ``r``, ``gate``) with h = ψ + b_ψ + B sin ψ + C cos ψ (the
    compass's one-cycle deviation; ``h`` the filter's row, its ψ, B and C entries set here), ψ
    wrapped after. Returns the step's horizontal distance (m) and whether the heading passed its
    gate. One call where there were two (each call from Python costs about a microsecond)."""
    distance = predict(x, P, F, Q, T, tilt0, attitude, rates, force, dt, g, q_nu, q_tilt, q_psi)
    psi, bias, b, c = x[6], x[8], x[10], x[11]   # ψ, b_ψ, B, C
    sp, cp = math.sin(psi), math.cos(psi)
    h[6], h[10], h[11] = 1.0 + b * cp - c * sp, sp, cp
    accepted = scalar_update(P, x, h, _wrap(heading - psi - bias - b * sp - c * cp), r, gate, K, H, A, T)
    x[6] = _wrap(x[6])
    return distance, accepted
