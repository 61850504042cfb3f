"""The planar twin-thruster vehicle: a 3-DOF surge/sway/yaw manoeuvring model at constant depth,
driven and steered by two stern thrusters at ±l from the centre line, with no sway force (an
underactuated vehicle: two inputs, three degrees of freedom). Vehicles ``auv_hm1`` and
``maritime_i``, each with a section below saying where its numbers come from.

Equations of motion: Fossen 2021 (Handbook of Marine Craft Hydrodynamics and Motion Control,
2nd ed.) ch. 6-7, the 3-DOF manoeuvring model in the velocity relative to the water,

    M ν̇_r + C(ν_r) ν_r + D(ν_r) ν_r = τ + τ_ext ,   ν = [u v r] ,  ν_r = ν - ν_c ,
    M = diag(m11, m22, m33) = diag(m - X_u̇, m - Y_v̇, I_z - N_ṙ) ,
    C(ν_r) ν_r = [-m22 v_r r,  m11 u_r r,  (m22 - m11) u_r v_r]   (rigid-body plus added-mass
                 Coriolis of a diagonal M, CG at the origin; the last entry is the Munk moment),
    D(ν_r) ν_r = -[(X_u + X_|u|u |u_r|) u_r,  (Y_v + Y_|v|v |v_r|) v_r,  (N_r + N_|r|r |r|) r] ,
    τ = [T_port + T_stbd,  0,  l (T_port - T_stbd)] ,

and ν̇ = ν̇_r - ω × ν_c for a current constant and irrotational in NED (ν_c = R(ψ)ᵀ v_c^n, so
ν̇_c = -ω × ν_c: u̇ gains r v_c, v̇ loses r u_c; Fossen 2021 eq. (10.28)), as ``nps_auv2``
does (the rigid-body terms written in ν and in ν_r agree exactly for such a current). For
u_r = v_r = 0 the yaw row is Guo's eq. (1) with m33 = I and -N_|r|r = b.

The damping is linear plus quadratic (Fossen 2021 ch. 6, D(ν) = D + D_n(ν), diagonal for a
vehicle with port-starboard and fore-aft symmetry); the linear part X_u, Y_v, N_r is optional in
the vehicle data (0 when left out). With d11 = -X_u, d11q = -X_|u|u etc. (all ≥ 0) the model is
the underactuated-vessel model of Ashrafiuon, Muske, McNinch & Soltan 2008 ("Sliding-mode
tracking control of surface vessels", IEEE Trans. Ind. Electron. 55(11)), in the water,

    m11 u̇_r = m22 v_r r - d11 u_r - d11q |u_r| u_r + τ_X
    m22 v̇_r = -m11 u_r r - d22 v_r - d22q |v_r| v_r
    m33 ṙ   = (m11 - m22) u_r v_r - d33 r - d33q |r| r + τ_N ,

the horizontal plane of Pettersen & Egeland 1999 ("Time-varying exponential stabilization of the
position and attitude of an underactuated autonomous underwater vehicle", IEEE Trans. Autom.
Control 44(1)) with quadratic damping added. Controllers get ``thrust_yaw`` (``ThrustYawModel``,
Guo eq. (1): m33, d33q, l and the surge drag d11q; the linear terms are not in it) and ``planar``
(``PlanarDesign``: M, both dampings, l; an underactuated tracking law's nominal model), both from
the numbers the dynamics use.

The state is x = [u v r N E D ψ] (absolute ν, NED position, heading); the depth is held
(Ḋ = 0), so the plant's wave model sees the vehicle at its depth. τ_ext is the 6-DOF body
load [X Y Z K M N] (the wave loads); this model uses X, Y and N.

AUV-HM1 (Guo, Chiu & Huang 2003)
--------------------------------

AUV-HM1, the testbed of Guo, Chiu & Huang 2003 ("Design of a sliding mode fuzzy controller
for the guidance and control of an autonomous underwater vehicle", Ocean Eng. 30, 2137-2155):
a 3-DOF surge/sway/yaw manoeuvring model at constant depth, driven by two stern thrusters.

The vehicle. A flat streamlined body of 2 × 1 × 0.6 m (L × W × D), cruising at 0.8 m/s in the
tank, sea trials 2 m below the surface, a 300 kHz DVL and a fibre-optic gyro (Guo §6). The paper
gives only its yaw design model, eq. (1),

    I ṙ + b r|r| = u + d ,   u = l (T_port - T_stbd) ,

with I = 24.13 kgf·m·s² = 236.63 kg·m² (rigid body plus added inertia), b = 32.50 kgf·m·s² =
318.72 N·m·s² (quadratic yaw damping), |d|max = 1.02 kgf·m = 10.0 N·m at a 0.5 m/s current
(Guo §6: I measured with a planar motion mechanism, b from yaw step responses, d in towing-tank
tests) and the largest command Gu = 9.5 kgf·m = 93.2 N·m (5 V).
No linear damping: X_u = Y_v = N_r = 0.

The coefficients (all in config/vehicles/auv_hm1.yaml, which repeats these numbers):

* hull: the equivalent ellipsoid of semi-axes a, b, c = 1.0, 0.5, 0.3 m inscribed in the
  2 × 1 × 0.6 m box: ∇ = 4/3 π a b c = 0.6283 m³, so neutral buoyancy at ρ = 1025 kg/m³ gives
  m = ρ∇ = 644.03 kg (W = B = 6317.9 N);
* added mass: Lamb 1932 (Hydrodynamics, §§114-115) for the triaxial ellipsoid, with
  α₀, β₀, γ₀ = abc ∫₀^∞ dλ / ((s² + λ) Δ(λ)), s = a, b, c, Δ = √((a²+λ)(b²+λ)(c²+λ)):
  α₀, β₀, γ₀ = 0.2548, 0.6359, 1.1093; translation k = α₀/(2 - α₀) etc. gives
  X_u̇ = -94.02 kg (k₁₁ = 0.146), Y_v̇ = -300.26 kg (0.466), Z_ẇ = -802.06 kg (1.245);
  rotation, e.g. N_ṙ = -(ρ∇/5) (a²-b²)² (β₀-α₀) / (2(a²-b²) + (a²+b²)(α₀-β₀)) = -26.98 kg·m²,
  K_ṗ = -9.81, M_q̇ = -102.57 kg·m² (heave, roll and pitch only for the wave loads);
* yaw inertia: I_z = I - (-N_ṙ) = 236.63 - 26.98 = 209.65 kg·m² so that m33 = I of eq. (1);
  a uniform ellipsoid would have m(a²+b²)/5 = 161.0 kg·m², so the YAML's rigid body carries
  more of its mass towards bow and stern (Σ m x² = 177.45 instead of 128.81 kg·m²), with
  I_x, I_y = 43.79, 189.05 kg·m² consistent with that distribution;
* surge drag: X_|u|u = -½ ρ C_D A_x with A_x = π b c = 0.4712 m² and C_D = 0.6: -144.9 kg/m.
  Hoerner 1965 (Fluid-Dynamic Drag, ch. 6), C_D = C_f (3 l/d + 4.5 (d/l)^½ + 21 (d/l)²), gives
  0.06 for a clean body of this fineness (l/d = 2/√(1·0.6) = 2.58, C_f = 0.0042 at
  Re = 1.6·10⁶); the identified yaw damping b is 5.5 times the clean strip-theory value below,
  so the hull is taken as appended (open thrusters, DVL and sensor housings) throughout.
  It cruises at 0.8 m/s with 92.7 N of total thrust (46 N each), makes 1.44 m/s at full
  thrust (2 × 150 N) and -1.17 m/s at full reverse (2 × -100 N);
* sway drag: cross-flow drag by strip theory (Fossen 2021 ch. 6; Healey & Lienard 1993
  eq. (2)), every section a similar 1 × 0.6 m ellipse, its flow along the 1 m axis: Y_|v|v = -½ ρ C_Dc ∫ h(x) dx,
  ∫ h dx = π a c = 0.9425 m² (the hull's side projection), C_Dc = 0.7 (an elliptic cylinder of
  fineness 5:3 at subcritical Re ~ 10⁵, between Hoerner's / Lindsey's (NACA TR 619, 1938)
  0.6 for a 2:1 ellipse and 1.2 for a circle): -338.1 kg/m. The same strip integral for yaw,
  ½ρ C_Dc ∫ h |x|³ dx = 57.4, is what the measured b = 318.7 exceeds;
* yaw damping: N_|r|r = -b = -318.72 kg·m², Guo eq. (1);
* thrusters: two horizontal stern thrusters at y = ∓l, l = 0.4 m (inside the 0.5 m half
  width), τ_X = T_port + T_stbd, τ_N = l (T_port - T_stbd): N > 0 (FRD) turns the bow to
  starboard (r > 0). With T ∈ [-100, 150] N the largest differential moment is
  l (150 + 100) = 100 N·m ≥ Gu = 93.2 N·m.

Open loop the hull is directionally unstable: it has no fins, and nothing but the quadratic yaw
damping resists the Munk moment -(m22 - m11) u_r v_r (m22 - m11 = 206 kg), so a sway
disturbance (waves off the bow, a cross current) starts a turn; it needs its heading controller,
as the AUV-HM1 had. The potential-flow Munk moment is an upper bound: at 0.5 m/s through the
water and 45° of drift it is 25.8 N·m, 2.6 times the |d|max = 10.0 N·m Guo measured in the towing
tank for a 0.5 m/s current (viscous lift at the stern reduces it on a real hull).

Maritime I (underactuated SMC tracking with obstacle avoidance)
---------------------------------------------------------------

The "Maritime I" of Shanghai Maritime University, the vehicle of the underactuated sliding-mode
tracking and obstacle-avoidance paper (shared/papers/underactuated-smc-tracking-obstacle-avoidance.txt):
two horizontal thrusters off the centre line, no side thruster (its Fig. 1), the model of its eq. (2)
after its ref. [15], Ashrafiuon et al. 2008 (above), and the saturation (22) |τ_X| ≤ 200 N,
|τ_N| ≤ 100 N·m. Its parameter Table 1 is lost from our copy.

In its place: Pettersen & Egeland 1999's AUV, m11 = 215 kg, m22 = 265 kg, m33 = 80 kg·m² and
linear damping d11 = 70 kg/s, d22 = 100 kg/s, d33 = 50 kg·m²/s, with the quadratic damping
d11q = 100 kg/m, d22q = 200 kg/m, d33q = 100 kg·m² that the planar underactuated-AUV literature
adds to it (Repoulias & Papadopoulos 2007, "Planar trajectory planning and tracking control design
for underactuated AUVs", Ocean Eng. 34, 1650-1667). The numbers come from public re-implementations
of those simulations (found with the library's code search, one labelled with Pettersen & Egeland's
title; the papers' own tables were not available here). Why this set: a published 3-DOF set of a
small AUV in exactly the paper's model form, and of a scale that fits (22):

* top speed at τ_X = 200 N: 70 U + 100 U² = 200, U = 1.107 m/s, so the paper's 1 m/s circle
  (x_d = 10 sin 0.1t, y_d = -10 cos 0.1t) runs close to saturation, as the paper describes: the
  steady turn u = 1 m/s, r = 0.1 rad/s drifts at v = -0.162 m/s (m11 u r = -d22 v - d22q v|v|) and
  needs τ_X = 174 N (87 % of the limit) and τ_N = -2.1 N·m;
* steady turn rate at τ_N = 100 N·m: 50 r + 100 r² = 100, r = 0.781 rad/s (45 °/s);
* the other candidates are surface vessels: Ashrafiuon et al. 2008's and Yu, Zhu & Xu 2012's
  ("Improved sliding mode controller for underactuated surface vessels") tables were not found in
  the library, and Fossen's MSS CyberShip II (m11 = 25.8 kg) is a 1:70 model ship, which 200 N
  would drive far past any speed its model is valid for.

The split of M into rigid body and added mass is ours (config/vehicles/maritime_i.yaml: a neutrally
buoyant 1.9 × 0.348 m cylinder of m = 184.81 kg, strip-theory N_ṙ); only the wave loads (the hull's
volume and M_A) see it. Thrusters: T ∈ [-100, 100] N each at l = 0.5 m, so τ_X ∈ [-200, 200] N and
|τ_N| ≤ 100 N·m are exactly (22)'s limits, reached one at a time (|τ_X|/200 + |τ_N|/100 ≤ 1, a
diamond inside (22)'s box). Open loop, straight-ahead motion at speed U is stable only while the
linear damping outweighs the Munk moment, d22 d33 > m11 (m22 - m11) U² (the sway-yaw determinant
about v = r = 0): below U = 0.68 m/s; faster, a sway disturbance starts a turn, as on the AUV-HM1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from enum import IntEnum

import numpy as np

from auv_dynamics.design import PlanarDesign, ThrustYawModel
from auv_dynamics.dynamics import Dynamics, Forcing
from auv_dynamics.vehicle import VehicleParams
from auv_msgs_py.joints import ActuatorKind, Quantity

#: Added-mass and quadratic damping derivatives (dimensional, SI, Fossen's sign convention:
#: negative), read from the vehicle data's ``hydrodynamics``.
HYDRO_KEYS: tuple[str, ...] = ('Xudot', 'Yvdot', 'Zwdot', 'Kpdot', 'Mqdot', 'Nrdot', 'Xuu', 'Yvv', 'Nrr')
THRUSTER_KEYS: tuple[str, ...] = ('arm',)
ACTUATORS: tuple[tuple[str, ActuatorKind, Quantity], ...] = (
    ('thruster_port', ActuatorKind.THRUSTER, Quantity.FORCE),
    ('thruster_starboard', ActuatorKind.THRUSTER, Quantity.FORCE),
)
REQUIRED_DATA: dict[str, tuple[str, ...]] = {'hydrodynamics': HYDRO_KEYS, 'thrusters': THRUSTER_KEYS}
#: the linear damping derivatives X_u, Y_v, N_r (kg/s, kg/s, kg m²/s; negative), optional: 0 when absent
OPTIONAL_DATA: dict[str, Mapping[str, float]] = {'hydrodynamics': {'Xu': 0.0, 'Yv': 0.0, 'Nr': 0.0}}


class State(IntEnum):
    """Index of each entry of the state [u v r N E D ψ], named as the entry of the 6-DOF view it is
    (``auv_msgs_py.state.View``); the view's w, p, q, φ and θ are zero, the depth a constant."""

    U = 0        # surge velocity, m/s
    V = 1        # sway velocity, m/s
    R = 2        # yaw rate, rad/s
    NORTH = 3    # m
    EAST = 4     # m
    DOWN = 5     # depth, m (held)
    YAW = 6      # ψ, rad


def view(x: Sequence[float]) -> list[float]:
    """The 6-DOF view [u v w p q r N E D φ θ ψ] of a state (or of its derivative)."""
    u, v, r, north, east, down, psi = x
    return [u, v, 0.0, 0.0, 0.0, r, north, east, down, 0.0, 0.0, psi]


def planar_design(params: VehicleParams) -> PlanarDesign:
    """The model's coefficients: M = M_RB + M_A on the manoeuvring axes (CG at the origin), the
    linear and quadratic damping magnitudes (d11 = -X_u, d11q = -X_|u|u etc., ≥ 0) and the
    thrusters' lateral arm l (m). The dynamics are built from these same numbers."""
    rb, h = params.rigid_body, params.data['hydrodynamics']
    return PlanarDesign(m11=rb.mass - h['Xudot'], m22=rb.mass - h['Yvdot'], m33=rb.inertia[2] - h['Nrdot'],
                        d11=-h['Xu'], d22=-h['Yv'], d33=-h['Nr'], d11q=-h['Xuu'], d22q=-h['Yvv'], d33q=-h['Nrr'],
                        arm=params.data['thrusters']['arm'], joints=(ACTUATORS[0][0], ACTUATORS[1][0]))


def added_mass(params: VehicleParams) -> np.ndarray:
    """M_A = -diag(X_u̇, Y_v̇, Z_ẇ, K_ṗ, M_q̇, N_ṙ) in the 6-DOF view [u v w p q r] (the AUV-HM1's
    from Lamb's ellipsoid, see the module docstring: diagonal for a body with three planes of
    symmetry). Heave, roll and pitch enter only the wave loads."""
    h = params.data['hydrodynamics']
    return -np.diag([h[k] for k in ('Xudot', 'Yvdot', 'Zwdot', 'Kpdot', 'Mqdot', 'Nrdot')])


def thrust_yaw_design(params: VehicleParams) -> ThrustYawModel:
    """The yaw row of the model in pure yaw, Guo 2003 eq. (1): I = I_z - N_ṙ, b = -N_|r|r, and the
    surge drag d_u = -X_|u|u for a speed law (the linear damping is not in this model: see
    ``planar_design``)."""
    c = planar_design(params)
    return ThrustYawModel(inertia=c.m33, damping=c.d33q, arm=c.arm, surge_drag=c.d11q, joints=c.joints)


def make_dynamics(params: VehicleParams) -> Dynamics:
    """Build ẋ for ``params``: x = [u v r N E D ψ], δ = [T_port T_stbd] (N), the water velocity
    v_c in NED (m/s, its vertical part unused) and τ_ext = [X Y Z K M N] on the body."""
    c = planar_design(params)
    m11, m22, m33, arm = c.m11, c.m22, c.m33, c.arm
    d_u, d_v, d_r, l_u, l_v, l_r = c.d11q, c.d22q, c.d33q, c.d11, c.d22, c.d33
    munk = m22 - m11
    inv11, inv22, inv33 = 1.0 / m11, 1.0 / m22, 1.0 / m33
    cos, sin = math.cos, math.sin

    def forcing(delta: Sequence[float], current_ned: Sequence[float], tau_ext: Sequence[float]) -> Forcing:
        port, starboard = delta
        return (current_ned[0], current_ned[1],
                port + starboard + tau_ext[0], tau_ext[1], arm * (port - starboard) + tau_ext[5])

    def rhs(x: Sequence[float], f: Forcing) -> tuple[float, ...]:
        u, v, r, _, _, _, psi = x
        cn, ce, tx, ty, tn = f
        cp, sp = cos(psi), sin(psi)
        uc = cp * cn + sp * ce           # ν_c = R(ψ)ᵀ v_c^n
        vc = -sp * cn + cp * ce
        ur, vr = u - uc, v - vc
        # damping (d |x| + d_lin) x: with no linear damping (0.0) exactly the quadratic-only terms
        fx = tx + m22 * vr * r - (d_u * abs(ur) + l_u) * ur
        fy = ty - m11 * ur * r - (d_v * abs(vr) + l_v) * vr
        fn = tn - munk * ur * vr - (d_r * abs(r) + l_r) * r
        return (
            fx * inv11 + r * vc,         # ν̇ = ν̇_r - ω × ν_c
            fy * inv22 - r * uc,
            fn * inv33,
            u * cp - v * sp,             # η̇ = R(ψ) ν (planar kinematics), depth held
            u * sp + v * cp,
            0.0,
            r,
        )

    return Dynamics(forcing, rhs)
