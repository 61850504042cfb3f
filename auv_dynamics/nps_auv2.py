"""NPS AUV II 6-DOF nonlinear model (Healey & Lienard 1993), the plant of Gao et al. 2012 §2.

Equations of motion in Fossen's form (Fossen 2021, eq. (8.3) with currents, eq. (10.1)):

    η̇ = J(η) ν                                   (Gao eq. (1); Fossen eq. (2.53))
    M ν̇_r = f(ν_r, η, δ) ,   ν̇ = ν̇_r - S(ω) ν_c  (Gao eq. (2); Fossen eq. (10.28))

where ν_r = ν - ν_c is the velocity relative to a current that is constant and
irrotational in NED (so its body-frame derivative is ν̇_c = -ω × ν_c), M = M_RB + M_A is
constant, and f gathers:

* the rigid-body Coriolis/centripetal terms of Fossen eq. (3.59) moved to the right-hand
  side (written out per axis below; Healey & Lienard eqs. (1a)-(1f));
* the hydrodynamic derivatives of Healey & Lienard's Table (prime-scaled by ½ρL^k);
* cross-flow drag by strip theory over the hull, Healey & Lienard eq. (2), with
  block-shaped sections and 5-point Gauss-Legendre quadrature along the body;
* restoring forces g(η), Fossen eq. (4.6);
* control surfaces and the Healey & Lienard propeller model: η_p = k_η n / u,
  X_prop = ½ρL² C_d0 ((k_η n)|k_η n| - u|u|) (so the steady surge speed is u = k_η n),
  and the thrust-loading factor ε(n, u) that scales the propeller-wash terms;
* external generalised forces τ_ext (waves), passed in by the caller.

Deviations, all documented: the propeller drag uses u|u| instead of u² so that a drifting
hull is damped in both directions, and ε is evaluated with |u| ≥ 0.1 m/s to keep it
finite at rest. The bow-plane pair is one joint (δ_bp = δ_bs = δ_b).

The right-hand side is plain scalar Python with every constant folded at construction:
for a 12-state system this is several times faster than numpy on 6-vectors.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np

from auv_dynamics.vehicle import VehicleParams

#: Non-dimensional derivatives the model needs from the vehicle data's ``hydrodynamics``.
HYDRO_KEYS: tuple[str, ...] = (
    'Xpp Xqq Xrr Xpr Xudot Xwq Xvp Xvr Xqds Xqdb2 Xrdr Xvv Xww Xvdr Xwds Xwdb2 Xdsds Xdrdr '
    'Xqdsn Xwdsn Xdsdsn '
    'Ypdot Yrdot Ypq Yqr Yvdot Yp Yr Yvq Ywp Ywr Yv Yvw Ydr '
    'Zqdot Zpp Zpr Zrr Zwdot Zq Zvp Zvr Zw Zvv Zds Zdb2 Zqn Zwn Zdsn '
    'Kpdot Krdot Kpq Kqr Kvdot Kp Kr Kvq Kwp Kwr Kv Kvw Kdb2 Kpn Kprop '
    'Mqdot Mpp Mpr Mrr Mwdot Muq Mvp Mvr Muw Mvv Mds Mdb2 Mqn Mwn Mdsn '
    'Npdot Nrdot Npq Nqr Nvdot Np Nr Nvq Nwp Nwr Nv Nvw Ndr Nprop'
).split()
CROSS_FLOW_KEYS: tuple[str, ...] = ('cdy', 'cdz', 'section_height', 'section_width')
PROPULSION_KEYS: tuple[str, ...] = ('k_eta', 'cd0', 'ct_scale')
#: Joints in the order ``derivatives`` takes them.
ACTUATORS: tuple[str, ...] = ('rudder', 'stern_plane', 'bow_plane', 'propeller')
REQUIRED_DATA: dict[str, tuple[str, ...]] = {
    'hydrodynamics': HYDRO_KEYS,
    'cross_flow': CROSS_FLOW_KEYS,
    'propulsion': PROPULSION_KEYS,
}

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(5)
_EPS_U_MIN = 0.1  # m/s, floor on |u| inside the thrust-loading factor ε

Derivatives = Callable[
    [Sequence[float], Sequence[float], Sequence[float], Sequence[float]], list[float]
]


def mass_matrix(params: VehicleParams) -> np.ndarray:
    """M = M_RB + M_A about the body origin, Fossen (2021) eqs. (3.44), (6.77).

    M_A is Healey & Lienard's added-mass derivatives scaled by ½ρL³·T⁻¹(·)T⁻¹ with
    T = diag(1, 1, 1, 1/L, 1/L, 1/L) (Fossen 2021, App. D.2 prime system).
    """
    rb = params.rigid_body
    h = params.data['hydrodynamics']
    m = rb.mass
    xg, yg, zg = rb.r_g
    ixx, iyy, izz, ixy, iyz, ixz = rb.inertia
    s_rg = np.array([[0.0, -zg, yg], [zg, 0.0, -xg], [-yg, xg, 0.0]])
    i_g = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
    m_rb = np.block([[m * np.eye(3), -m * s_rg], [m * s_rg, i_g]])
    a = np.zeros((6, 6))
    a[0, 0] = h['Xudot']
    a[1, 1], a[1, 3], a[1, 5] = h['Yvdot'], h['Ypdot'], h['Yrdot']
    a[2, 2], a[2, 4] = h['Zwdot'], h['Zqdot']
    a[3, 1], a[3, 3], a[3, 5] = h['Kvdot'], h['Kpdot'], h['Krdot']
    a[4, 2], a[4, 4] = h['Mwdot'], h['Mqdot']
    a[5, 1], a[5, 3], a[5, 5] = h['Nvdot'], h['Npdot'], h['Nrdot']
    L = rb.length
    t_inv = np.diag([1.0, 1.0, 1.0, L, L, L])
    m_a = -0.5 * rb.rho * L**3 * (t_inv @ a @ t_inv)
    return m_rb + m_a


def make_derivatives(params: VehicleParams) -> Derivatives:
    """Build the state-derivative function for ``params``.

    The returned ``f(x, delta, current_ned, tau_ext)`` takes the 12-state
    x = [u v w p q r  N E D φ θ ψ] (ν absolute, FRD; η in NED), the actuator positions
    delta = [δ_r δ_s δ_b n] (rad, rad, rad, rad/s), the water velocity in NED (m/s) and
    an external generalised force τ_ext (N, N·m, body), and returns ẋ.
    """
    rb = params.rigid_body
    h = params.data['hydrodynamics']
    cf = params.data['cross_flow']
    pr = params.data['propulsion']
    L, rho, m = rb.length, rb.rho, rb.mass
    xg, yg, zg = rb.r_g
    xb, yb, zb = rb.r_b
    ixx, iyy, izz, ixy, iyz, ixz = rb.inertia
    W, B = rb.weight, rb.buoyancy
    r2, r3, r4, r5 = (0.5 * rho * L**k for k in (2, 3, 4, 5))
    minv = np.linalg.inv(mass_matrix(params))
    mi = [[float(v) for v in row] for row in minv]
    (m00, m01, m02, m03, m04, m05), (m10, m11, m12, m13, m14, m15), \
        (m20, m21, m22, m23, m24, m25), (m30, m31, m32, m33, m34, m35), \
        (m40, m41, m42, m43, m44, m45), (m50, m51, m52, m53, m54, m55) = mi

    # Dimensional coefficients: X-equation
    x_vv, x_ww = r2 * h['Xvv'], r2 * h['Xww']
    x_vr, x_wq, x_vp = r3 * h['Xvr'], r3 * h['Xwq'], r3 * h['Xvp']
    x_qq, x_rr, x_pr, x_pp = r4 * h['Xqq'], r4 * h['Xrr'], r4 * h['Xpr'], r4 * h['Xpp']
    x_rdr, x_qds, x_qdb = r3 * h['Xrdr'], r3 * h['Xqds'], 2.0 * r3 * h['Xqdb2']
    x_vdr, x_wds, x_wdb = r2 * h['Xvdr'], r2 * h['Xwds'], 2.0 * r2 * h['Xwdb2']
    x_dsds, x_drdr = r2 * h['Xdsds'], r2 * h['Xdrdr']
    x_qdsn, x_wdsn, x_dsdsn = r3 * h['Xqdsn'], r2 * h['Xwdsn'], r2 * h['Xdsdsn']
    # Y
    y_v, y_vw = r2 * h['Yv'], r2 * h['Yvw']
    y_p, y_r, y_vq, y_wp, y_wr = (r3 * h[k] for k in ('Yp', 'Yr', 'Yvq', 'Ywp', 'Ywr'))
    y_pq, y_qr = r4 * h['Ypq'], r4 * h['Yqr']
    y_dr = r2 * h['Ydr']
    # Z
    z_w, z_vv = r2 * h['Zw'], r2 * h['Zvv']
    z_q, z_vp, z_vr = r3 * h['Zq'], r3 * h['Zvp'], r3 * h['Zvr']
    z_pp, z_pr, z_rr = r4 * h['Zpp'], r4 * h['Zpr'], r4 * h['Zrr']
    z_ds, z_db = r2 * h['Zds'], 2.0 * r2 * h['Zdb2']
    z_qn, z_wn, z_dsn = r3 * h['Zqn'], r2 * h['Zwn'], r2 * h['Zdsn']
    # K
    k_v, k_vw = r3 * h['Kv'], r3 * h['Kvw']
    k_p, k_r, k_vq, k_wp, k_wr = (r4 * h[k] for k in ('Kp', 'Kr', 'Kvq', 'Kwp', 'Kwr'))
    k_pq, k_qr = r5 * h['Kpq'], r5 * h['Kqr']
    k_pn, k_prop, k_db = r4 * h['Kpn'], r3 * h['Kprop'], 2.0 * r3 * h['Kdb2']
    # M
    mm_uw, mm_vv = r3 * h['Muw'], r3 * h['Mvv']
    mm_uq, mm_vp, mm_vr = r4 * h['Muq'], r4 * h['Mvp'], r4 * h['Mvr']
    mm_pp, mm_pr, mm_rr = r5 * h['Mpp'], r5 * h['Mpr'], r5 * h['Mrr']
    mm_ds, mm_db = r3 * h['Mds'], 2.0 * r3 * h['Mdb2']
    mm_qn, mm_wn, mm_dsn = r4 * h['Mqn'], r3 * h['Mwn'], r3 * h['Mdsn']
    # N
    n_v, n_vw = r3 * h['Nv'], r3 * h['Nvw']
    n_p, n_r, n_vq, n_wp, n_wr = (r4 * h[k] for k in ('Np', 'Nr', 'Nvq', 'Nwp', 'Nwr'))
    n_pq, n_qr = r5 * h['Npq'], r5 * h['Nqr']
    n_dr, n_prop = r3 * h['Ndr'], r3 * h['Nprop']
    # Propulsion (Healey & Lienard 1993, eq. (3))
    k_eta, x_prop = pr['k_eta'], r2 * pr['cd0']
    ct_k = pr['ct_scale'] * L * L / 2.0
    eps_den = math.sqrt(ct_k + 1.0) - 1.0
    # Cross-flow drag stations and weights (Healey & Lienard eq. (2))
    stations = [float(s) * L / 2.0 for s in _GAUSS_NODES]
    weights = [float(w) * L / 2.0 for w in _GAUSS_WEIGHTS]
    cf_y = 0.5 * rho * cf['cdy'] * cf['section_height']
    cf_z = 0.5 * rho * cf['cdz'] * cf['section_width']
    cf_nodes = tuple(zip(stations, weights, strict=True))
    # Restoring (Fossen eq. (4.6))
    wb = W - B
    xgw_xbb, ygw_ybb, zgw_zbb = xg * W - xb * B, yg * W - yb * B, zg * W - zb * B
    cos, sin, tan, sqrt, copysign = math.cos, math.sin, math.tan, math.sqrt, math.copysign

    def derivatives(
        x: Sequence[float],
        delta: Sequence[float],
        current_ned: Sequence[float],
        tau_ext: Sequence[float],
    ) -> list[float]:
        u, v, w, p, q, r, _, _, _, phi, theta, psi = x
        dr, ds, db, n = delta
        cphi, sphi = cos(phi), sin(phi)
        cth, sth = cos(theta), sin(theta)
        cpsi, spsi = cos(psi), sin(psi)
        # R_b^n (Fossen eq. (2.18)); body current ν_c = Rᵀ v_c^n
        r00, r01, r02 = cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth
        r10, r11, r12 = spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi
        r20, r21, r22 = -sth, cth * sphi, cth * cphi
        cn, ce, cd = current_ned
        uc = r00 * cn + r10 * ce + r20 * cd
        vc = r01 * cn + r11 * ce + r21 * cd
        wc = r02 * cn + r12 * ce + r22 * cd
        ur, vr, wr = u - uc, v - vc, w - wc

        # Thrust-loading factor ε (Healey & Lienard eq. (3))
        u_eps = ur if abs(ur) > _EPS_U_MIN else copysign(_EPS_U_MIN, ur)
        eta = k_eta * n / u_eps
        ct = ct_k * abs(eta) * eta
        eps = -1.0 + copysign(1.0, n) * copysign(1.0, u_eps) * (sqrt(abs(ct) + 1.0) - 1.0) / eps_den
        kn = k_eta * n

        # Cross-flow drag integrals
        cy = cz = cm = cnn = 0.0
        for xs, ws in cf_nodes:
            vl = vr + xs * r
            wl = wr - xs * q
            ucf = sqrt(vl * vl + wl * wl)
            if ucf > 1e-9:
                drag = (cf_y * vl * vl + cf_z * wl * wl) * ws / ucf
                cy -= drag * vl
                cz -= drag * wl
                cm += drag * wl * xs
                cnn -= drag * vl * xs

        urur, urq, urw, urr, urp = ur * ur, ur * q, ur * wr, ur * r, ur * p
        fx = (
            m * (vr * r - wr * q + xg * (q * q + r * r) - yg * p * q - zg * p * r)
            + x_vv * vr * vr + x_ww * wr * wr
            + x_vr * vr * r + x_wq * wr * q + x_vp * vr * p
            + x_qq * q * q + x_rr * r * r + x_pr * p * r + x_pp * p * p
            + x_rdr * urr * dr + (x_qds * ds + x_qdb * db) * urq
            + x_vdr * ur * vr * dr + (x_wds * ds + x_wdb * db) * urw
            + (x_dsds * ds * ds + x_drdr * dr * dr) * urur
            + (x_qdsn * urq * ds + x_wdsn * urw * ds + x_dsdsn * urur * ds * ds) * eps
            + x_prop * (kn * abs(kn) - ur * abs(ur))
            - wb * sth
        )
        fy = (
            -m * (urr - wr * p + xg * p * q - yg * (p * p + r * r) + zg * q * r)
            + y_v * ur * vr + y_vw * vr * wr
            + y_p * urp + y_r * urr + y_vq * vr * q + y_wp * wr * p + y_wr * wr * r
            + y_pq * p * q + y_qr * q * r
            + y_dr * urur * dr
            + cy
            + wb * cth * sphi
        )
        fz = (
            m * (urq - vr * p - xg * p * r - yg * q * r + zg * (p * p + q * q))
            + z_w * urw + z_vv * vr * vr
            + z_q * urq + z_vp * vr * p + z_vr * vr * r
            + z_pp * p * p + z_pr * p * r + z_rr * r * r
            + urur * (z_ds * ds + z_db * db)
            + (z_qn * urq + z_wn * urw + z_dsn * urur * ds) * eps
            + cz
            + wb * cth * cphi
        )
        fk = (
            k_v * ur * vr + k_vw * vr * wr
            + k_p * urp + k_r * urr + k_vq * vr * q + k_wp * wr * p + k_wr * wr * r
            + k_pq * p * q + k_qr * q * r
            + (iyy - izz) * q * r - ixy * p * r - (r * r - q * q) * iyz + ixz * p * q
            - m * (yg * (vr * p - urq) - zg * (urr - wr * p))
            + k_pn * urp * eps + k_prop * urur + k_db * urur * db
            + ygw_ybb * cth * cphi - zgw_zbb * cth * sphi
        )
        fm = (
            mm_uw * urw + mm_vv * vr * vr
            + mm_uq * urq + mm_vp * vr * p + mm_vr * vr * r
            + mm_pp * p * p + mm_pr * p * r + mm_rr * r * r
            + (izz - ixx) * p * r + ixy * q * r - iyz * p * q - (p * p - r * r) * ixz
            + m * (xg * (vr * p - urq) + zg * (vr * r - wr * q))
            + (mm_qn * urq + mm_wn * urw + mm_dsn * urur * ds) * eps
            + urur * (mm_ds * ds + mm_db * db)
            + cm
            - zgw_zbb * sth - xgw_xbb * cth * cphi
        )
        fn = (
            n_v * ur * vr + n_vw * vr * wr
            + n_p * urp + n_r * urr + n_vq * vr * q + n_wp * wr * p + n_wr * wr * r
            + n_pq * p * q + n_qr * q * r
            + (ixx - iyy) * p * q + (p * p - q * q) * ixy + iyz * p * r - ixz * q * r
            - m * (xg * (urr - wr * p) - yg * (wr * q - vr * r))
            + n_prop * urur + n_dr * urur * dr
            + cnn
            + xgw_xbb * cth * sphi + ygw_ybb * sth
        )
        t0, t1, t2, t3, t4, t5 = tau_ext
        fx += t0
        fy += t1
        fz += t2
        fk += t3
        fm += t4
        fn += t5
        # ν̇ = M⁻¹ f - ω × ν_c
        du = m00 * fx + m01 * fy + m02 * fz + m03 * fk + m04 * fm + m05 * fn - (q * wc - r * vc)
        dv = m10 * fx + m11 * fy + m12 * fz + m13 * fk + m14 * fm + m15 * fn - (r * uc - p * wc)
        dw = m20 * fx + m21 * fy + m22 * fz + m23 * fk + m24 * fm + m25 * fn - (p * vc - q * uc)
        dp = m30 * fx + m31 * fy + m32 * fz + m33 * fk + m34 * fm + m35 * fn
        dq = m40 * fx + m41 * fy + m42 * fz + m43 * fk + m44 * fm + m45 * fn
        drr = m50 * fx + m51 * fy + m52 * fz + m53 * fk + m54 * fm + m55 * fn
        # η̇ = J(η) ν (Fossen eqs. (2.18), (2.41))
        return [
            du, dv, dw, dp, dq, drr,
            r00 * u + r01 * v + r02 * w,
            r10 * u + r11 * v + r12 * w,
            r20 * u + r21 * v + r22 * w,
            p + (q * sphi + r * cphi) * tan(theta),
            q * cphi - r * sphi,
            (q * sphi + r * cphi) / cth,
        ]

    return derivatives
