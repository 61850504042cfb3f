"""NPS AUV II 6-DOF nonlinear model (Healey & Lienard 1993), the plant of Gao et al. 2012 §2.

Equations of motion in Fossen's form (Fossen 2021, eq. (8.3) with currents, eq. (10.1)):

    η̇ = J(η) ν                                   (Gao eq. (1); Fossen eq. (2.53))
    M ν̇_r = f(ν_r, η, δ) ,   ν̇ = ν̇_r - S(ω) ν_c  (Gao eq. (2); Fossen eq. (10.28))

where ν_r = ν - ν_c is the velocity relative to the water: a current that is constant and
irrotational in NED (so its body-frame derivative is ν̇_c = -ω × ν_c), plus in waves the
particle velocity at the hull, whose own rate of change enters through the wave load
(``auv_dynamics.wave_loads``). M = M_RB + M_A is constant, and f gathers:

* the rigid-body Coriolis/centripetal terms of Fossen eq. (3.59) moved to the right-hand
  side (written out per axis below; Healey & Lienard eqs. (1a)-(1f));
* the hydrodynamic derivatives of Healey & Lienard's Table (prime-scaled by ½ρL^k);
* cross-flow drag by strip theory over the hull, Healey & Lienard eq. (2), with
  block-shaped sections and Gauss-Legendre quadrature along the body (3 stations by default:
  steady turns and pitch responses agree with 40 stations to 1e-4, see the tests);
* restoring forces g(η), Fossen eq. (4.6);
* control surfaces and the Healey & Lienard propeller model: η_p = k_η n / u,
  X_prop = ½ρL² C_d0 ((k_η n)|k_η n| - u|u|) (so the steady surge speed is u = k_η n),
  and the thrust-loading factor ε(n, u) that scales the propeller-wash terms;
* external generalised forces τ_ext (waves), passed in by the caller.

Deviations, all documented: the propeller drag uses u|u| instead of u² so that a drifting
hull is damped in both directions, and ε is evaluated with |u| ≥ 0.1 m/s to keep it
finite at rest. The rotating-arm derivatives (the terms in products of two angular rates,
X_pp p², X_qq q², …, Z_pp, K_pq, M_rr, N_qr, …) are steady-turn forces measured under way;
below ``U_ROTARY`` = 0.5 m/s through the water they fade out with (u_r/U_ROTARY)², so that a
drifting hull's wave-frequency roll and pitch do not swim it (X_pp p² alone is 14 N of thrust
at a 4° roll in a beam sea) — under way (every scenario flies at 1.5 m/s or more) they are
untouched. The bow-plane pair is one joint (δ_bp = δ_bs = δ_b).

The right-hand side is a compiled kernel (``auv_dynamics.jit``, ``auv_dynamics.dynamics.Kernel``)
reading one flat float64 array of coefficients built at construction (``coefficients``; the
layout is the index constants below): the rigid-body, inertia-product and hydrodynamic terms that
multiply the same velocity product are merged into one coefficient, and every term that involves
only the actuator positions is folded once per integration step in ``forcing``. ``advance`` is
the plant's whole RK4 step loop for this model in one compiled call.
"""

from __future__ import annotations

import math

import numpy as np

from auv_dynamics.actuators import clip_command, servo_step
from auv_dynamics.design import DivingDerivatives, YawDerivatives
from auv_dynamics.dynamics import Dynamics, Forcing, Kernel
from auv_dynamics.environment import Environment, water_and_load
from auv_dynamics.jit import njit
from auv_dynamics.vehicle import VehicleParams
from auv_dynamics.wave_loads import BROACH_WETTED
from auv_msgs_py.joints import ActuatorKind, Quantity
from auv_msgs_py.state import View

#: Non-dimensional derivatives the model needs from the vehicle data's ``hydrodynamics``.
HYDRO_KEYS: tuple[str, ...] = tuple((
    'Xpp Xqq Xrr Xpr Xudot Xwq Xvp Xvr Xqds Xqdb2 Xrdr Xvv Xww Xvdr Xwds Xwdb2 Xdsds Xdrdr '
    'Xqdsn Xwdsn Xdsdsn '
    'Ypdot Yrdot Ypq Yqr Yvdot Yp Yr Yvq Ywp Ywr Yv Yvw Ydr '
    'Zqdot Zpp Zpr Zrr Zwdot Zq Zvp Zvr Zw Zvv Zds Zdb2 Zqn Zwn Zdsn '
    'Kpdot Krdot Kpq Kqr Kvdot Kp Kr Kvq Kwp Kwr Kv Kvw Kdb2 Kpn Kprop '
    'Mqdot Mpp Mpr Mrr Mwdot Muq Mvp Mvr Muw Mvv Mds Mdb2 Mqn Mwn Mdsn '
    'Npdot Nrdot Npq Nqr Nvdot Np Nr Nvq Nwp Nwr Nv Nvw Ndr Nprop'
).split())
CROSS_FLOW_KEYS: tuple[str, ...] = ('cdy', 'cdz', 'section_height', 'section_width')
PROPULSION_KEYS: tuple[str, ...] = ('k_eta', 'cd0', 'ct_scale')
#: Joints in the order ``derivatives`` takes them: the fins' angles and the propeller's shaft speed.
ACTUATORS: tuple[tuple[str, ActuatorKind, Quantity], ...] = (
    ('rudder', ActuatorKind.FIN, Quantity.ANGLE),
    ('stern_plane', ActuatorKind.FIN, Quantity.ANGLE),
    ('bow_plane', ActuatorKind.FIN, Quantity.ANGLE),
    ('propeller', ActuatorKind.THRUSTER, Quantity.SHAFT_SPEED),
)
REQUIRED_DATA: dict[str, tuple[str, ...]] = {
    'hydrodynamics': HYDRO_KEYS,
    'cross_flow': CROSS_FLOW_KEYS,
    'propulsion': PROPULSION_KEYS,
}

#: the 6-DOF view's entries (the state, its derivative, M's rows and columns in ν), as plain ints:
#: numba takes them as constants, and the interpreter indexes with an exact int fastest
_U, _V, _W, _P, _Q, _R, _NORTH, _EAST, _DOWN, _ROLL, _PITCH, _YAW = (int(m) for m in View)

_EPS_U_MIN = 0.1  # m/s, floor on |u| inside the thrust-loading factor ε
#: m/s through the water below which the rotating-arm derivatives fade out (see the module docstring)
U_ROTARY = 0.5

# The layout of the coefficient array (``coefficients``). Each force is Σ coefficient × velocity
# product (Healey & Lienard eqs. (1a)-(1f)), with the rigid-body Coriolis terms of Fossen eq.
# (3.59) merged into the same coefficients; X_VR multiplies v_r r, and so on (u_r, v_r, w_r
# relative to the water; p, q, r absolute). Then the hydrodynamic share of the rotating-arm terms
# (R*, faded at low speed), the control-surface coefficients (folded with δ once per step), the
# propulsion and cross-flow constants, the restoring moments, M⁻¹ (row-major, 36 values from
# M_INV) and the cross-flow stations (position, weight pairs from CROSS_FLOW_NODES to the end).
(X_VR, X_WQ, X_VV, X_WW, X_VP, X_QQ, X_RR, X_PQ, X_PR, X_PP, X_PROP,
 Y_UR, Y_WP, Y_UV, Y_VW, Y_UP, Y_VQ, Y_WR, Y_PQ, Y_QR, Y_PP, Y_RR,
 Z_UQ, Z_VP, Z_UW, Z_VV, Z_VR, Z_PP, Z_QQ, Z_PR, Z_QR, Z_RR, Z_QN, Z_WN,
 K_UV, K_VW, K_UP, K_VQ, K_UR, K_WP, K_WR, K_UQ, K_VP, K_PQ, K_QR, K_PR, K_RR, K_QQ, K_PN, K_PROP,
 M_UW, M_VV, M_VP, M_UQ, M_VR, M_WQ, M_PP, M_RR, M_PR, M_QR, M_PQ, M_QN, M_WN,
 N_UV, N_VW, N_UP, N_VQ, N_UR, N_WP, N_WR, N_WQ, N_VR, N_PQ, N_QR, N_PP, N_QQ, N_PR, N_PROP,
 RX_QQ, RX_RR, RX_PR, RX_PP, RY_PQ, RY_QR, RZ_PP, RZ_PR, RZ_RR, RK_PQ, RK_QR, RM_PP, RM_RR, RM_PR, RN_PQ, RN_QR,
 X_RDR, X_QDS, X_QDB, X_VDR, X_WDS, X_WDB, X_DSDS, X_DRDR, X_QDSN, X_WDSN, X_DSDSN,
 Y_DR, Z_DS, Z_DB, Z_DSN, K_DB, M_DS, M_DB, M_DSN, N_DR,
 K_ETA, CT_K, EPS_DEN, CF_Y, CF_Z, WB, XGW_XBB, YGW_YBB, ZGW_ZBB, M_INV) = range(124)
CROSS_FLOW_NODES = M_INV + 36


def rigid_body_mass(params: VehicleParams) -> np.ndarray:
    """M_RB about the body origin, Fossen (2021) eq. (3.44)."""
    rb = params.rigid_body
    m = rb.mass
    xg, yg, zg = rb.r_g
    ixx, iyy, izz, ixy, iyz, ixz = rb.inertia
    s_rg = np.array([[0.0, -zg, yg], [zg, 0.0, -xg], [-yg, xg, 0.0]])
    i_g = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]])
    return np.block([[m * np.eye(3), -m * s_rg], [m * s_rg, i_g]])


def added_mass(params: VehicleParams) -> np.ndarray:
    """M_A: Healey & Lienard's added-mass derivatives scaled by ½ρL³·T⁻¹(·)T⁻¹ with
    T = diag(1, 1, 1, 1/L, 1/L, 1/L) (Fossen 2021, App. D.2 prime system; eq. (6.77) sign)."""
    rb = params.rigid_body
    h = params.data['hydrodynamics']
    a = np.zeros((6, 6))
    a[_U, _U] = h['Xudot']
    a[_V, _V], a[_V, _P], a[_V, _R] = h['Yvdot'], h['Ypdot'], h['Yrdot']
    a[_W, _W], a[_W, _Q] = h['Zwdot'], h['Zqdot']
    a[_P, _V], a[_P, _P], a[_P, _R] = h['Kvdot'], h['Kpdot'], h['Krdot']
    a[_Q, _W], a[_Q, _Q] = h['Mwdot'], h['Mqdot']
    a[_R, _V], a[_R, _P], a[_R, _R] = h['Nvdot'], h['Npdot'], h['Nrdot']
    L = rb.length
    t_inv = np.diag([1.0, 1.0, 1.0, L, L, L])
    return -0.5 * rb.rho * L**3 * (t_inv @ a @ t_inv)


def mass_matrix(params: VehicleParams) -> np.ndarray:
    """M = M_RB + M_A about the body origin, Fossen (2021) eq. (6.77)."""
    m: np.ndarray = rigid_body_mass(params) + added_mass(params)
    return m


def yaw_derivatives(params: VehicleParams) -> YawDerivatives:
    """The steering subsystem of Healey & Lienard 1993 §V (Gao eq. (23)): N_r, N_ṙ, N_δr from
    the prime derivatives, N_r = ½ρL⁴ N_r' U, N_ṙ = ½ρL⁵ N_ṙ', N_δ = ½ρL³ N_δr' U² (Fossen 2021
    App. D.2), on the rudder."""
    h = params.data['hydrodynamics']
    rb = params.rigid_body
    half_rho = 0.5 * rb.rho
    return YawDerivatives(
        inertia=rb.inertia[2] - half_rho * rb.length**5 * h['Nrdot'],
        n_r=half_rho * rb.length**4 * h['Nr'],
        n_delta=half_rho * rb.length**3 * h['Ndr'],
        joint='rudder',
    )


def diving_derivatives(params: VehicleParams) -> DivingDerivatives:
    """The diving subsystem of Healey & Lienard 1993 §V (Gao eq. (34)): Z_w, Z_q, M_w, M_q,
    Z_δs, M_δs scaled by ½ρL^k, the heave/pitch block of M_RB + M_A and the metacentric
    moment M_θ = -(z_G W - z_B B), on the stern plane."""
    rb = params.rigid_body
    h = params.data['hydrodynamics']
    r2, r3, r4 = (0.5 * rb.rho * rb.length**k for k in (2, 3, 4))
    return DivingDerivatives(
        inertia=mass_matrix(params)[np.ix_((_W, _Q), (_W, _Q))],
        z_w=r2 * h['Zw'], z_q=rb.mass + r3 * h['Zq'], m_w=r3 * h['Muw'], m_q=r4 * h['Muq'],
        m_theta=-(rb.r_g[2] * rb.weight - rb.r_b[2] * rb.buoyancy),
        z_delta=r2 * h['Zds'], m_delta=r3 * h['Mds'],
        joint='stern_plane',
    )


def coefficients(params: VehicleParams, cross_flow_stations: int = 3) -> np.ndarray:
    """The kernel's coefficient array for ``params`` (layout: the index constants above), the
    cross-flow drag integrated over ``cross_flow_stations`` Gauss-Legendre stations."""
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
    nodes, node_weights = np.polynomial.legendre.leggauss(cross_flow_stations)
    stations = np.column_stack([nodes * L / 2.0, node_weights * L / 2.0]).ravel()
    a = np.full(CROSS_FLOW_NODES + stations.size, np.nan)

    def c(key: str, scale: float) -> float:
        return scale * h[key]

    # X
    a[X_VR], a[X_WQ] = c('Xvr', r3) + m, c('Xwq', r3) - m
    a[X_VV], a[X_WW], a[X_VP] = c('Xvv', r2), c('Xww', r2), c('Xvp', r3)
    a[X_QQ], a[X_RR] = c('Xqq', r4) + m * xg, c('Xrr', r4) + m * xg
    a[X_PQ], a[X_PR], a[X_PP] = -m * yg, c('Xpr', r4) - m * zg, c('Xpp', r4)
    a[X_PROP] = r2 * pr['cd0']
    # Y
    a[Y_UR], a[Y_WP] = c('Yr', r3) - m, c('Ywp', r3) + m
    a[Y_UV], a[Y_VW], a[Y_UP], a[Y_VQ], a[Y_WR] = c('Yv', r2), c('Yvw', r2), c('Yp', r3), c('Yvq', r3), c('Ywr', r3)
    a[Y_PQ], a[Y_QR] = c('Ypq', r4) - m * xg, c('Yqr', r4) - m * zg
    a[Y_PP] = a[Y_RR] = m * yg
    # Z
    a[Z_UQ], a[Z_VP] = c('Zq', r3) + m, c('Zvp', r3) - m
    a[Z_UW], a[Z_VV], a[Z_VR] = c('Zw', r2), c('Zvv', r2), c('Zvr', r3)
    a[Z_PP], a[Z_QQ] = c('Zpp', r4) + m * zg, m * zg
    a[Z_PR], a[Z_QR], a[Z_RR] = c('Zpr', r4) - m * xg, -m * yg, c('Zrr', r4)
    a[Z_QN], a[Z_WN] = c('Zqn', r3), c('Zwn', r2)
    # K (inertia products from Fossen eq. (3.59))
    a[K_UV], a[K_VW], a[K_UP], a[K_VQ] = c('Kv', r3), c('Kvw', r3), c('Kp', r4), c('Kvq', r4)
    a[K_UR], a[K_WP], a[K_WR] = c('Kr', r4) + m * zg, c('Kwp', r4) - m * zg, c('Kwr', r4)
    a[K_UQ], a[K_VP] = m * yg, -m * yg
    a[K_PQ], a[K_QR] = c('Kpq', r5) + ixz, c('Kqr', r5) + iyy - izz
    a[K_PR], a[K_RR], a[K_QQ] = -ixy, -iyz, iyz
    a[K_PN], a[K_PROP] = c('Kpn', r4), c('Kprop', r3)
    # M
    a[M_UW], a[M_VV], a[M_VP] = c('Muw', r3), c('Mvv', r3), c('Mvp', r4) + m * xg
    a[M_UQ], a[M_VR], a[M_WQ] = c('Muq', r4) - m * xg, c('Mvr', r4) + m * zg, -m * zg
    a[M_PP], a[M_RR] = c('Mpp', r5) - ixz, c('Mrr', r5) + ixz
    a[M_PR], a[M_QR], a[M_PQ] = c('Mpr', r5) + izz - ixx, ixy, -iyz
    a[M_QN], a[M_WN] = c('Mqn', r4), c('Mwn', r3)
    # N
    a[N_UV], a[N_VW], a[N_UP], a[N_VQ] = c('Nv', r3), c('Nvw', r3), c('Np', r4), c('Nvq', r4)
    a[N_UR], a[N_WP], a[N_WR] = c('Nr', r4) - m * xg, c('Nwp', r4) + m * xg, c('Nwr', r4)
    a[N_WQ], a[N_VR] = m * yg, -m * yg
    a[N_PQ], a[N_QR] = c('Npq', r5) + ixx - iyy, c('Nqr', r5) - ixz
    a[N_PP], a[N_QQ], a[N_PR] = ixy, -ixy, iyz
    a[N_PROP] = r3 * h['Nprop']
    # The hydrodynamic share of the rotating-arm terms (products of two rates), faded at low speed
    a[RX_QQ], a[RX_RR], a[RX_PR], a[RX_PP] = c('Xqq', r4), c('Xrr', r4), c('Xpr', r4), c('Xpp', r4)
    a[RY_PQ], a[RY_QR] = c('Ypq', r4), c('Yqr', r4)
    a[RZ_PP], a[RZ_PR], a[RZ_RR] = c('Zpp', r4), c('Zpr', r4), c('Zrr', r4)
    a[RK_PQ], a[RK_QR] = c('Kpq', r5), c('Kqr', r5)
    a[RM_PP], a[RM_RR], a[RM_PR] = c('Mpp', r5), c('Mrr', r5), c('Mpr', r5)
    a[RN_PQ], a[RN_QR] = c('Npq', r5), c('Nqr', r5)
    # Control-surface coefficients, folded with δ once per step in ``forcing``
    a[X_RDR], a[X_QDS], a[X_QDB] = c('Xrdr', r3), c('Xqds', r3), 2.0 * c('Xqdb2', r3)
    a[X_VDR], a[X_WDS], a[X_WDB] = c('Xvdr', r2), c('Xwds', r2), 2.0 * c('Xwdb2', r2)
    a[X_DSDS], a[X_DRDR] = c('Xdsds', r2), c('Xdrdr', r2)
    a[X_QDSN], a[X_WDSN], a[X_DSDSN] = c('Xqdsn', r3), c('Xwdsn', r2), c('Xdsdsn', r2)
    a[Y_DR] = c('Ydr', r2)
    a[Z_DS], a[Z_DB], a[Z_DSN] = c('Zds', r2), 2.0 * c('Zdb2', r2), c('Zdsn', r2)
    a[K_DB] = 2.0 * c('Kdb2', r3)
    a[M_DS], a[M_DB], a[M_DSN] = c('Mds', r3), 2.0 * c('Mdb2', r3), c('Mdsn', r3)
    a[N_DR] = c('Ndr', r3)
    # Propulsion (Healey & Lienard 1993, eq. (3))
    a[K_ETA] = pr['k_eta']
    a[CT_K] = pr['ct_scale'] * L * L / 2.0
    a[EPS_DEN] = math.sqrt(a[CT_K] + 1.0) - 1.0
    # Cross-flow drag stations and weights (Healey & Lienard eq. (2))
    a[CF_Y] = 0.5 * rho * cf['cdy'] * cf['section_height']
    a[CF_Z] = 0.5 * rho * cf['cdz'] * cf['section_width']
    a[CROSS_FLOW_NODES:] = stations
    # Restoring (Fossen eq. (4.6))
    a[WB] = W - B
    a[XGW_XBB], a[YGW_YBB], a[ZGW_ZBB] = xg * W - xb * B, yg * W - yb * B, zg * W - zb * B
    a[M_INV:CROSS_FLOW_NODES] = np.linalg.inv(mass_matrix(params)).ravel()
    assert not np.isnan(a).any()   # every slot of the layout filled
    return a


@njit
def forcing(delta: np.ndarray, env: Environment, c: np.ndarray) -> Forcing:
    """The terms held over one integration step: the environment (water velocity, τ_ext) and
    everything that involves only the actuator positions δ = [δ_r δ_s δ_b n]."""
    dr, ds, db, n = delta[0], delta[1], delta[2], delta[3]
    kn = c[K_ETA] * n
    return (
        env[0], env[1], env[2], env[3], env[4], env[5], env[6], env[7], env[8], kn, math.copysign(1.0, n),
        # X: u r, u q, u v, u w, u², then the ε terms u q, u w, u²; thrust
        c[X_RDR] * dr, c[X_QDS] * ds + c[X_QDB] * db, c[X_VDR] * dr, c[X_WDS] * ds + c[X_WDB] * db,
        c[X_DSDS] * ds * ds + c[X_DRDR] * dr * dr,
        c[X_QDSN] * ds, c[X_WDSN] * ds, c[X_DSDSN] * ds * ds, c[X_PROP] * kn * abs(kn),
        c[Y_DR] * dr,                                    # Y: u²
        c[Z_DS] * ds + c[Z_DB] * db, c[Z_DSN] * ds,      # Z: u², ε u²
        c[K_PROP] + c[K_DB] * db,                        # K: u²
        c[M_DS] * ds + c[M_DB] * db, c[M_DSN] * ds,      # M: u², ε u²
        c[N_PROP] + c[N_DR] * dr,                        # N: u²
    )


@njit
def rhs(x: np.ndarray, f: Forcing, c: np.ndarray, out: np.ndarray) -> None:
    """ẋ at state x = [u v w p q r N E D φ θ ψ] (ν absolute, FRD; η in NED) under the step's
    ``forcing`` f, written to ``out``."""
    u, v, w, p, q, r = x[_U], x[_V], x[_W], x[_P], x[_Q], x[_R]
    phi, theta, psi = x[_ROLL], x[_PITCH], x[_YAW]
    (cn, ce, cd, t0, t1, t2, t3, t4, t5, kn, sign_n,
     xa_ur, xa_uq, xa_uv, xa_uw, xa_uu, xe_uq, xe_uw, xe_uu, x_thrust,
     ya_uu, za_uu, ze_uu, ka_uu, ma_uu, me_uu, na_uu) = f
    cos, sin, sqrt, copysign = math.cos, math.sin, math.sqrt, math.copysign
    cphi, sphi = cos(phi), sin(phi)
    cth, sth = cos(theta), sin(theta)
    cpsi, spsi = cos(psi), sin(psi)
    # R_b^n (Fossen eq. (2.18)); body current ν_c = Rᵀ v_c^n
    r00, r01, r02 = cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth
    r10, r11, r12 = spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi
    r20, r21, r22 = -sth, cth * sphi, cth * cphi
    uc = r00 * cn + r10 * ce + r20 * cd
    vc = r01 * cn + r11 * ce + r21 * cd
    wc = r02 * cn + r12 * ce + r22 * cd
    ur, vr, wr = u - uc, v - vc, w - wc

    # Thrust-loading factor ε (Healey & Lienard eq. (3))
    u_eps = ur if abs(ur) > _EPS_U_MIN else copysign(_EPS_U_MIN, ur)
    eta = kn / u_eps
    eps = -1.0 + sign_n * copysign(1.0, u_eps) * (sqrt(c[CT_K] * eta * eta + 1.0) - 1.0) / c[EPS_DEN]

    # Cross-flow drag integrals
    cf_y, cf_z = c[CF_Y], c[CF_Z]
    cy = cz = cm = cnn = 0.0
    for j in range(CROSS_FLOW_NODES, len(c), 2):
        xs, ws = c[j], c[j + 1]
        vl = vr + xs * r
        wl = wr - xs * q
        ucf = sqrt(vl * vl + wl * wl)
        if ucf > 1e-9:
            drag = (cf_y * vl * vl + cf_z * wl * wl) * ws / ucf
            cy -= drag * vl
            cz -= drag * wl
            cm += drag * wl * xs
            cnn -= drag * vl * xs

    uu, uv, uw, up, uq, ur_ = ur * ur, ur * vr, ur * wr, ur * p, ur * q, ur * r
    vv, ww, vw, vp, vq, vr_ = vr * vr, wr * wr, vr * wr, vr * p, vr * q, vr * r
    wp, wq, wr_ = wr * p, wr * q, wr * r
    pp, qq, rr, pq, pr_, qr = p * p, q * q, r * r, p * q, p * r, q * r
    wb, xgw_xbb, ygw_ybb, zgw_zbb = c[WB], c[XGW_XBB], c[YGW_YBB], c[ZGW_ZBB]
    restore_y, restore_z = wb * cth * sphi, wb * cth * cphi
    fx = (
        c[X_VR] * vr_ + c[X_WQ] * wq + c[X_VV] * vv + c[X_WW] * ww + c[X_VP] * vp
        + c[X_QQ] * qq + c[X_RR] * rr + c[X_PQ] * pq + c[X_PR] * pr_ + c[X_PP] * pp
        + xa_ur * ur_ + xa_uq * uq + xa_uv * uv + xa_uw * uw + xa_uu * uu
        + (xe_uq * uq + xe_uw * uw + xe_uu * uu) * eps
        + x_thrust - c[X_PROP] * ur * abs(ur) - wb * sth + t0
    )
    fy = (
        c[Y_UR] * ur_ + c[Y_WP] * wp + c[Y_UV] * uv + c[Y_VW] * vw + c[Y_UP] * up + c[Y_VQ] * vq + c[Y_WR] * wr_
        + c[Y_PQ] * pq + c[Y_QR] * qr + c[Y_PP] * pp + c[Y_RR] * rr
        + ya_uu * uu + cy + restore_y + t1
    )
    fz = (
        c[Z_UQ] * uq + c[Z_VP] * vp + c[Z_UW] * uw + c[Z_VV] * vv + c[Z_VR] * vr_
        + c[Z_PP] * pp + c[Z_QQ] * qq + c[Z_PR] * pr_ + c[Z_QR] * qr + c[Z_RR] * rr
        + za_uu * uu + (c[Z_QN] * uq + c[Z_WN] * uw + ze_uu * uu) * eps
        + cz + restore_z + t2
    )
    fk = (
        c[K_UV] * uv + c[K_VW] * vw + c[K_UP] * up + c[K_VQ] * vq + c[K_UR] * ur_ + c[K_WP] * wp + c[K_WR] * wr_
        + c[K_UQ] * uq + c[K_VP] * vp + c[K_PQ] * pq + c[K_QR] * qr + c[K_PR] * pr_ + c[K_RR] * rr + c[K_QQ] * qq
        + c[K_PN] * up * eps + ka_uu * uu
        + ygw_ybb * cth * cphi - zgw_zbb * cth * sphi + t3
    )
    fm = (
        c[M_UW] * uw + c[M_VV] * vv + c[M_VP] * vp + c[M_UQ] * uq + c[M_VR] * vr_ + c[M_WQ] * wq
        + c[M_PP] * pp + c[M_RR] * rr + c[M_PR] * pr_ + c[M_QR] * qr + c[M_PQ] * pq
        + (c[M_QN] * uq + c[M_WN] * uw + me_uu * uu) * eps + ma_uu * uu
        + cm - zgw_zbb * sth - xgw_xbb * cth * cphi + t4
    )
    fn = (
        c[N_UV] * uv + c[N_VW] * vw + c[N_UP] * up + c[N_VQ] * vq + c[N_UR] * ur_ + c[N_WP] * wp + c[N_WR] * wr_
        + c[N_WQ] * wq + c[N_VR] * vr_ + c[N_PQ] * pq + c[N_QR] * qr + c[N_PP] * pp + c[N_QQ] * qq + c[N_PR] * pr_
        + na_uu * uu + cnn + xgw_xbb * cth * sphi + ygw_ybb * sth + t5
    )
    if abs(ur) < U_ROTARY:
        lost = 1.0 - (ur / U_ROTARY) ** 2
        fx -= lost * (c[RX_QQ] * qq + c[RX_RR] * rr + c[RX_PR] * pr_ + c[RX_PP] * pp)
        fy -= lost * (c[RY_PQ] * pq + c[RY_QR] * qr)
        fz -= lost * (c[RZ_PP] * pp + c[RZ_PR] * pr_ + c[RZ_RR] * rr)
        fk -= lost * (c[RK_PQ] * pq + c[RK_QR] * qr)
        fm -= lost * (c[RM_PP] * pp + c[RM_RR] * rr + c[RM_PR] * pr_)
        fn -= lost * (c[RN_PQ] * pq + c[RN_QR] * qr)
    # ν̇ = M⁻¹ f - ω × ν_c (M⁻¹'s row i is ν̇'s entry i, the view's first six)
    mi = c[M_INV:CROSS_FLOW_NODES]
    for i in range(6):
        k = 6 * i
        out[i] = mi[k] * fx + mi[k + 1] * fy + mi[k + 2] * fz + mi[k + 3] * fk + mi[k + 4] * fm + mi[k + 5] * fn
    out[_U] -= q * wc - r * vc
    out[_V] -= r * uc - p * wc
    out[_W] -= p * vc - q * uc
    # η̇ = J(η) ν (Fossen eqs. (2.18), (2.41))
    tq = math.tan(theta)
    out[_NORTH] = r00 * u + r01 * v + r02 * w
    out[_EAST] = r10 * u + r11 * v + r12 * w
    out[_DOWN] = r20 * u + r21 * v + r22 * w
    out[_ROLL] = p + (q * sphi + r * cphi) * tq
    out[_PITCH] = q * cphi - r * sphi
    out[_YAW] = (q * sphi + r * cphi) / cth


@njit
def derivatives(x: np.ndarray, delta: np.ndarray, env: Environment, c: np.ndarray, out: np.ndarray) -> None:
    """ẋ at state x under actuator positions δ and the environment ``env``, written to ``out``."""
    rhs(x, forcing(delta, env, c), c, out)


@njit
def advance(x: np.ndarray, rate: np.ndarray, delta: np.ndarray, command: np.ndarray, servos: np.ndarray,
            c: np.ndarray, current: tuple[float, float, float], components: np.ndarray, hull: np.ndarray,
            disturbance: np.ndarray, step0: int, h: float, steps: int) -> float:
    """``Plant.advance`` for this model (``auv_dynamics.dynamics.Kernel``): the command clipped to
    the hard limits, then classical RK4 with the actuator positions and the environment held
    over each step — the environment evaluated at the step's midpoint t + h/2, x + (h/2) ẋ with
    ẋ the last step's final slope ``rate`` — then the servos move; the hull's wetted fraction at
    the first midpoint is returned, and below ``BROACH_WETTED`` nothing is integrated."""
    varying = components.shape[1] > 0 or disturbance.size > 0
    h2, h6 = h / 2.0, h / 6.0
    target = np.empty(delta.size)
    clip_command(command, servos, target)
    k1, k2, k3, stage = np.empty(x.size), np.empty(x.size), np.empty(x.size), np.empty(x.size)
    env = (current[0], current[1], current[2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    wetted = 1.0
    for i in range(steps):
        if varying:
            for j in range(x.size):
                stage[j] = x[j] + h2 * rate[j]
            env = water_and_load(stage, (step0 + i) * h + h2, current, components, hull, disturbance)
            if i == 0:
                wetted = env[9]
                if wetted < BROACH_WETTED:
                    return wetted
        f = forcing(delta, env, c)
        rhs(x, f, c, k1)
        for j in range(x.size):
            stage[j] = x[j] + h2 * k1[j]
        rhs(stage, f, c, k2)
        for j in range(x.size):
            stage[j] = x[j] + h2 * k2[j]
        rhs(stage, f, c, k3)
        for j in range(x.size):
            stage[j] = x[j] + h * k3[j]
        rhs(stage, f, c, rate)
        for j in range(x.size):
            x[j] = x[j] + h6 * (k1[j] + 2.0 * (k2[j] + k3[j]) + rate[j])
        servo_step(delta, target, servos)
    return wetted


def make_dynamics(params: VehicleParams, cross_flow_stations: int = 3) -> Dynamics:
    """Build ẋ for ``params``, integrating the cross-flow drag over ``cross_flow_stations``.

    The state is x = [u v w p q r  N E D φ θ ψ] (ν absolute, FRD; η in NED), the actuator
    positions δ = [δ_r δ_s δ_b n] (rad, rad, rad, rad/s), the water velocity is NED (m/s)
    and τ_ext is a generalised force on the body (N, N·m).
    """
    return Dynamics(kernel=Kernel(coefficients(params, cross_flow_stations), derivatives, advance))
