"""The hybrid underwater glider (HUG) of Nguyen, Choi, Jin, Huang & Lee 2020 ("Robust adaptive depth
control of hybrid underwater glider in vertical plane", Adv. Technol. Innov. 5(3), 135-146): a
torpedo-shaped glider with a buoyancy engine, a moving mass and a stern propeller, modelled in the
vertical plane (surge, heave, pitch; the heading is north and stays so).

The vehicle (Nguyen §2, §4). Table 1 prints m = 70 kg, I_yy = 1.29 kg·m², a moving mass m_m = 1.5 kg,
W - B = ±0.7 kg and eight REMUS coefficients taken from Prestero 2001 ("Verification of a
six-degree of freedom simulation model for the REMUS autonomous underwater vehicle", MIT/WHOI MS
thesis; Nguyen's ref. [15], "the same hull dimension as the developed HUG"): X_u̇ = -0.93 kg,
Z_ẇ = -35.5 kg, Z_q̇ = -1.93 kg·m/rad, M_ẇ = -1.93 kg·m, M_q̇ = -4.88 kg·m²/rad,
X_|u|u = -3.9 kg/m (Prestero's is -1.62; Table 1's kept), Z_|w|w = -131 kg/m, M_|q|q = -188 kg·m²/rad².
The paper's equations were lost in the text we have; they are rebuilt below from its prose, its
regressor vectors (18), (29) and Prestero's and Fossen's equations (Fossen 2021, Handbook of
Marine Craft Hydrodynamics and Motion Control, 2nd ed.), which (2) expands.

Equations of motion, Nguyen eq. (1): η̇ = J(η) ν and

    M ν̇ + C(ν) ν + D(ν) ν + g(η) = τ + g₀ + Jᵀ τ_e ,   ν = [u w q],  η = [N D θ] ,

M = M_RB + M_A, g(η) the restoring forces of the neutral vehicle, g₀ the buoyancy engine's ballast
force, τ = [τ_u 0 τ_q] the propeller's thrust and the moving mass's moment, τ_e the environment's
load (here τ_ext, the 6-DOF body load [X Y Z K M N] of the waves and a prescribed disturbance, of
which X, Z and M act). Written out (Nguyen eq. (2); Prestero 2001 ch. 3 with v = p = r = 0 and
y_g = 0; Fossen 2021 eq. (3.44) for M_RB, §3.3 for C_RB, eq. (4.6) for g(η)), the CG at (x_g, z_g):

    (m - X_u̇) u̇ + m z_g q̇ = -(m - Z_ẇ) w q + (m x_g + Z_q̇) q² + X_|u|u |u| u + (B - W) sin θ + τ_u + τ_eu
    (m - Z_ẇ) ẇ - (m x_g + Z_q̇) q̇ = (m + Z_uq) u q + m z_g q² + Z_uw u w + Z_|w|w |w| w + (W - B) cos θ + τ_ew
    m z_g u̇ - (m x_g + M_ẇ) ẇ + (I_yy - M_q̇) q̇ = (M_uq - m x_g) u q - m z_g w q + M_uw u w + M_|q|q |q| q
                                                   - (z_g W - z_b B) sin θ - (x_g W - x_b B) cos θ + τ_eq

    Ṅ = u cos θ + w sin θ ,   Ḋ = -u sin θ + w cos θ ,   θ̇ = q      (J(η), Fossen eq. (2.18) at φ = ψ = 0).

The added-mass Coriolis terms are Fossen's C_A(ν)ν for this M_A (ch. 6): X_wq = Z_ẇ and X_qq = Z_q̇ in
surge; in heave and pitch they are part of Prestero's combined coefficients, Z_uq ∋ Z_uqa = -X_u̇,
M_uq ∋ M_uqa = -Z_q̇ and the Munk moment M_uw ∋ M_uwa = -(Z_ẇ - X_u̇) = 34.57 kg (Table 1's added
masses are Prestero's, so the two agree). With W = B and x_g = x_b = z_b = 0 the pitch row is
Nguyen's (9)-(11) and the surge row his (23)-(25).

Lift (Table 1 has none). Prestero's combined coefficients are Z_uw = Z_uwl + Z_uwf = -28.6 kg/m,
Z_uq = Z_uqa + Z_uqf = -5.22 kg/rad, M_uw = M_uwa + M_uwl + M_uwf = 24.0 kg and M_uq = M_uqa + M_uqf =
-2.00 kg·m/rad: added mass, body lift (l) and the stern planes' lift (f). The planes at zero
deflection see the local incidence (w - x_f q)/u, so their share is fixed by his plane derivatives
Z_uuδs = -K_R = -9.64 kg/m/rad and M_uuδs = K_R x_f = -6.15 kg/rad (x_f = -0.638 m):
Z_uwf = -K_R, Z_uqf = M_uwf = K_R x_f = -6.15, M_uqf = -K_R x_f² = -3.92 (check: -X_u̇ + K_R x_f =
-5.22, -Z_q̇ - K_R x_f² = -1.99, Prestero's totals). With REMUS's planes and REMUS's metacentric
height z_g = 19.6 mm this 70 kg hull glides open loop, barely damped (the ±30° glides' pitch mode
-0.032 ± 0.99i / -0.027 ± 0.99i s⁻¹, ζ = 0.03), but it cannot cruise: level at 1 m/s the
Munk-dominated M_uw, whose moment grows with u² while the metacentric one does not, makes it
diverge (+0.19 ± 0.52i s⁻¹). The cruise is stable only with more than 1.93 K_R of tail, and at 2 K_R
barely (-0.014 ± 0.65i s⁻¹). The HUG is given a horizontal tail of 4 K_R (four times the lift of
REMUS's plane pair, at the same station), which damps that mode to -0.46 ± 0.72i s⁻¹ (ζ = 0.54),
i.e. 3 K_R added to Prestero's totals:

    Z_uw = -28.6 - 3·9.64 = -57.52 kg/m ,        Z_uq = -5.22 - 3·6.15 = -23.67 kg/rad ,
    M_uw = 24.0 - 3·6.15 = 5.55 kg ,             M_uq = -2.00 - 3·6.15²/9.64 = -13.77 kg·m/rad .

Prestero's M_|w|w = 3.18 kg and Z_|q|q = -0.632 kg·m/rad² are left out, as in Nguyen's (2) (at the
glide's w = 0.05 m/s, M_|w|w w² = 0.008 N·m), so that his regressors are exact for this model.

The buoyancy engine, Nguyen (3)-(4). A piston of travel u_b (m, + forward: more displaced volume)
in a cylinder of radius R_c that opens to the sea ahead of it. The water in the cylinder is sea,
not vehicle: W is constant and

    B = B₀ + τ_w ,   τ_w = π R_c² u_b ρ g                                                       (3)
    x_b = (x_b0 V_nb + π R_c² u_b (X_p + u_b/2)) / (V_nb + π R_c² u_b)                          (4)

(V_nb = B₀/(ρg) the neutral volume, X_p the piston face at u_b = 0: the slice between X_p and
X_p + u_b turns from water to vehicle; x_b0 = 0 gives the paper's form), so that
x_b B = x_b0 B₀ + τ_w (X_p + u_b/2): the engine in the nose lifts the bow as it makes the hull light
and drops it as it makes it heavy.
R_c = 0.05 m and X_p = 0.45 m are ours; the stroke ±0.087 m is Table 1's ±0.7 kg (±6.87 N).

The moving mass, Nguyen (5)-(8). Its position u_m (m, + forward) moves the CG (5),
x_g = (m_stat x_stat + m_m u_m)/m = x_g0 + m_m u_m/m exactly when the vehicle trims level at
u_m = 0 (m_stat x_stat = m x_g0; (6) is x_g0 = 0). In g(η) that is the moment

    τ_q = -m_m g u_m cos θ = k_m u_m cos θ ,   k_m = -m_m g = -133.32 N·m/m                    (7)

(mass forward, nose down; (7) prints its θ = 0 value in W x_g), and M_RB and C_RB carry m x_g. The
inertia (8) is I_yy = I_ny + m_m u_m², the parallel-axis term of a point mass moved by u_m from where
I_ny was taken (≤ 0.31 kg·m² at ±0.15 m): it grows whichever way the mass moves, so the printed
sgn(u_m), which would shrink it for an aft mass, is dropped; the CG moves by ≤ 29 mm. Left out, as the
paper does: the mass's own motion in the hull (its momentum m_m u̇_m, ≤ 0.68 N·s at ≤ 0.05 m/s, 2 % of
the hull's 35.9 N·s in the glide, and the reaction m_m ü_m).

Resolutions of the paper's numbers:

* I_yy: Table 1's 1.29 kg·m² puts the radius of gyration at 0.136 m, a tenth of the 1.33 m hull: no
  70 kg body of that length has it (a uniform cylinder has 10.6 kg·m²). We take REMUS's mass
  distribution, k_y = √(3.45/30.48) = 0.336 m (Prestero): I_ny = 70 × 3.45/30.48 = 7.923 kg·m²
  (I_xx likewise 0.4065), so m33 = I_ny - M_q̇ = 12.80 kg·m² against the paper's 6.17.
* The hull: 70 kg neutral displaces ∇ = 0.0683 m³, 2.2 times REMUS's 30.5 kg; at REMUS's length
  1.33 m that is an equivalent cylinder 0.256 m across (REMUS 0.191 m), which the waves see. The
  coefficients stay REMUS's, as the paper uses them.
* W - B = ±0.7 kg exceeds Fig. 8(a)'s ±2 N of the simulated net buoyancy: ±0.7 kg is the engine's
  full stroke (its hard limit), ±2 N the glide setting between which the paper's "on and off"
  engine is switched (``glide_net_buoyancy``: u_b = ∓0.0253 m); the vehicle is neutral at u_b = 0.
* m_m: Table 1's 1.5 kg and Fig. 8(b)'s ±20 N·m of mass moment cannot both hold: 1.5 kg needs
  20/14.7 = 1.36 m of travel for it, more than the 1.33 m hull, and on a ball screw's ±0.15 m it gives
  ±2.21 N·m, too little for §4's 2 N·m pitch disturbance (a sine): trimmed at -30° (with a 5 mm
  metacentric height) the 1.5 kg mass had 0.82 N·m between its trim and its forward limit, and in the
  §4 mission (``nguyen2020_dive_cruise_ascend``, seed 1) it left 16.2° and 15.5° RMS of pitch error
  in the dive and the ascent after their first 300 s, on its limits 41 % of the time (1.3° and 1.1°
  with the numbers below, |u_m| ≤ 0.058 m). We keep Fig. 8's moment and ±0.15 m of travel:
  m_m = 20/(9.81 × 0.15) = 13.59 kg (±20.0 N·m at θ = 0), 19 % of the 70 kg vehicle, as a glider's
  moving mass is its battery pack (Slocum's ≈ 9 kg of 52 kg, 17 %); and REMUS's metacentric height
  z_g = 19.6 mm (Prestero). The ±30° glides trim at u_m = +0.0529 / -0.0525 m (35 % of the travel,
  11.2 N·m left towards the nearer limit): at -30° the metacentric moment -z_g W sin θ (6.73 N·m)
  and M_uw u w (0.14 N·m), nose up, are met by the mass (6.11 N·m) and the engine in the nose
  (0.76 N·m), nose down. Level cruise at 1 m/s needs 3.9 N of the propeller's 20 N.

Open loop with these numbers (the linearisation in [u w q θ], actuators held) the ±30° glides are
stable, u = 0.506 m/s, w = ±0.049 m/s, α = ±5.5°, the path at ±35.5° (eigenvalues -0.056 surge, -0.42
and -0.29 ± 1.04i s⁻¹ at -30°, -0.28 ± 1.04i at +30°: ζ = 0.26-0.27, a 6 s pitch period), and so is
level cruise at 1 m/s (-0.78, -0.11 surge, -0.46 ± 0.72i s⁻¹).

Currents. Every hydrodynamic term acts on the velocity relative to the water, ν_r = ν - ν_c with
ν_c = R(θ)ᵀ [v_N, v_D] (the current's east part would push the hull out of its plane: ignored). For a
current constant and irrotational in NED the rigid-body terms above read the same in ν and in ν_r
(they enter as u̇ + w q and ẇ - u q), so M ν̇_r = f(ν_r, η) and ν̇ = ν̇_r - ω × ν_c:
u̇ = u̇_r - q w_c, ẇ = ẇ_r + q u_c (Fossen 2021 eq. (10.28), as ``nps_auv2`` and ``planar_twin_thruster``).

The state is x = [u w q N D θ] (absolute ν, NED north and down, pitch); its 6-DOF view has v, p, r, E,
φ and ψ zero. Actuators: the buoyancy engine's piston travel (m), the moving mass's position (m),
the propeller's thrust (N, on the centre line). Controllers get ``glider_design``: m11, m33, the
moment and net buoyancy per metre, and Nguyen's parameter vectors a₂ (18) and a₃ (29).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from auv_dynamics.design import GliderDesign
from auv_dynamics.dynamics import Dynamics, Forcing
from auv_dynamics.vehicle import VehicleParams
from auv_msgs_py.joints import ActuatorKind, Quantity
from auv_msgs_py.state import View

#: dimensional coefficients (SI, Fossen's signs) read from the vehicle data's ``hydrodynamics``
HYDRO_KEYS: tuple[str, ...] = ('Xudot', 'Zwdot', 'Zqdot', 'Mwdot', 'Mqdot', 'Xuu', 'Zww', 'Mqq',
                               'Zuw', 'Zuq', 'Muw', 'Muq')
#: R_c (m), X_p (m) and the glide's net buoyancy magnitude (N)
ENGINE_KEYS: tuple[str, ...] = ('cylinder_radius', 'piston_x', 'glide_net_buoyancy')
MOVING_MASS_KEYS: tuple[str, ...] = ('mass',)
ACTUATORS: tuple[tuple[str, ActuatorKind, Quantity], ...] = (
    ('buoyancy_engine', ActuatorKind.BUOYANCY_ENGINE, Quantity.POSITION),
    ('moving_mass', ActuatorKind.MOVING_MASS, Quantity.POSITION),
    ('propeller', ActuatorKind.THRUSTER, Quantity.FORCE),
)
REQUIRED_DATA: dict[str, tuple[str, ...]] = {
    'hydrodynamics': HYDRO_KEYS,
    'buoyancy_engine': ENGINE_KEYS,
    'moving_mass': MOVING_MASS_KEYS,
}


class State(IntEnum):
    """Index of each entry of the state [u w q N D θ], named as the entry of the 6-DOF view it is
    (``auv_msgs_py.state.View``); the view's v, p, r, E, φ and ψ are zero."""

    U = 0        # surge velocity, m/s
    W = 1        # heave velocity, m/s
    Q = 2        # pitch rate, rad/s
    NORTH = 3    # m
    DOWN = 4     # depth, m
    PITCH = 5    # θ, rad


def view(x: Sequence[float]) -> list[float]:
    """The 6-DOF view [u v w p q r N E D φ θ ψ] of a state (or of its derivative)."""
    u, w, q, north, down, theta = x
    return [u, 0.0, w, 0.0, q, 0.0, north, 0.0, down, 0.0, theta, 0.0]


@dataclass(frozen=True)
class Coefficients:
    """The vertical-plane model's constants: the rigid body at u_m = 0 (mass, W, the neutral B₀, g,
    ρ, CG and CB, I_ny), the hydrodynamic derivatives (SI, Fossen's signs), the buoyancy engine
    (cylinder area π R_c², neutral volume V_nb, piston face X_p, the glide's net buoyancy) and the
    moving mass m_m."""

    mass: float
    weight: float
    buoyancy: float
    g: float
    rho: float
    x_g: float
    z_g: float
    x_b: float
    z_b: float
    inertia: float
    x_udot: float
    z_wdot: float
    z_qdot: float
    m_wdot: float
    m_qdot: float
    x_uu: float
    z_ww: float
    m_qq: float
    z_uw: float
    z_uq: float
    m_uw: float
    m_uq: float
    cylinder_area: float
    neutral_volume: float
    piston_x: float
    glide_net_buoyancy: float
    moving_mass: float

    @classmethod
    def of(cls, params: VehicleParams) -> Coefficients:
        """The coefficients of ``params`` (ValueError for an engine or a moving mass that cannot be)."""
        rb, h = params.rigid_body, params.data['hydrodynamics']
        engine, mover = params.data['buoyancy_engine'], params.data['moving_mass']
        if not engine['cylinder_radius'] > 0.0:
            raise ValueError(f'buoyancy_engine.cylinder_radius must be > 0 m, got {engine["cylinder_radius"]}')
        if not 0.0 < mover['mass'] < rb.mass:
            raise ValueError(f'moving_mass.mass must be in (0, {rb.mass:g}) kg, got {mover["mass"]}')
        if not engine['glide_net_buoyancy'] > 0.0:
            raise ValueError(f'buoyancy_engine.glide_net_buoyancy must be > 0 N, got {engine["glide_net_buoyancy"]}')
        return cls(
            mass=rb.mass, weight=rb.weight, buoyancy=rb.buoyancy, g=rb.g, rho=rb.rho,
            x_g=rb.r_g[0], z_g=rb.r_g[2], x_b=rb.r_b[0], z_b=rb.r_b[2], inertia=rb.inertia[1],
            x_udot=h['Xudot'], z_wdot=h['Zwdot'], z_qdot=h['Zqdot'], m_wdot=h['Mwdot'], m_qdot=h['Mqdot'],
            x_uu=h['Xuu'], z_ww=h['Zww'], m_qq=h['Mqq'], z_uw=h['Zuw'], z_uq=h['Zuq'], m_uw=h['Muw'], m_uq=h['Muq'],
            cylinder_area=math.pi * engine['cylinder_radius'] ** 2,
            neutral_volume=rb.displaced_volume, piston_x=engine['piston_x'],
            glide_net_buoyancy=engine['glide_net_buoyancy'], moving_mass=mover['mass'],
        )

    @property
    def m11(self) -> float:
        """m - X_u̇ (Nguyen (24)), kg."""
        return self.mass - self.x_udot

    def m33(self, mass_position: float = 0.0) -> float:
        """I_yy(u_m) - M_q̇ with I_yy = I_ny + m_m u_m² (Nguyen (8), (10)), kg·m²."""
        return self.inertia + self.moving_mass * mass_position**2 - self.m_qdot

    @property
    def buoyancy_per_metre(self) -> float:
        """k_b = π R_c² ρ g (N per m of piston travel, Nguyen (3))."""
        return self.cylinder_area * self.rho * self.g

    @property
    def moment_per_metre(self) -> float:
        """k_m = -m_m g (N·m per m): the moving mass's moment τ_q = k_m u_m cos θ (Nguyen (7))."""
        return -self.moving_mass * self.g

    def engine_force(self, piston: float) -> float:
        """τ_w = π R_c² u_b ρ g (Nguyen (3)), N, + rising."""
        return self.buoyancy_per_metre * piston

    def net_buoyancy(self, piston: float) -> float:
        """B - W at piston travel u_b, N (+ rising)."""
        return self.buoyancy - self.weight + self.engine_force(piston)

    def piston(self, net_buoyancy: float) -> float:
        """The piston travel u_b (m) that makes the net buoyancy B - W = ``net_buoyancy`` (N)."""
        return (net_buoyancy - (self.buoyancy - self.weight)) / self.buoyancy_per_metre

    def buoyancy_centre(self, piston: float) -> float:
        """x_b at piston travel u_b (Nguyen (4)), m."""
        slice_volume = self.cylinder_area * piston
        return ((self.x_b * self.neutral_volume + slice_volume * (self.piston_x + piston / 2.0))
                / (self.neutral_volume + slice_volume))

    def cg_x(self, mass_position: float) -> float:
        """x_g with the moving mass at u_m (Nguyen (5)-(6)), m."""
        return self.x_g + self.moving_mass * mass_position / self.mass

    def static_pitch_restoring(self, piston: float) -> tuple[float, float]:
        """The pitch restoring moment of everything but the moving mass, k_s sin θ + k_c cos θ:
        k_s = -(z_g W - z_b B), k_c = -(x_g0 W - x_b B) with x_b B = x_b0 B₀ + τ_w (X_p + u_b/2), the
        product of (3) and (4) (the slice lies on the centre line: z_b B = z_b0 B₀). N·m."""
        xb_b = self.x_b * self.buoyancy + self.engine_force(piston) * (self.piston_x + 0.5 * piston)
        return -(self.z_g * self.weight - self.z_b * self.buoyancy), -(self.x_g * self.weight - xb_b)

    def mass_matrix(self, mass_position: float) -> np.ndarray:
        """M = M_RB + M_A on [u w q] with the moving mass at u_m."""
        mxg = self.mass * self.cg_x(mass_position)
        mzg = self.mass * self.z_g
        return np.array([
            [self.m11, 0.0, mzg],
            [0.0, self.mass - self.z_wdot, -mxg - self.z_qdot],
            [mzg, -mxg - self.m_wdot, self.m33(mass_position)],
        ])


def added_mass(params: VehicleParams) -> np.ndarray:
    """M_A in the 6-DOF view [u v w p q r]: -X_u̇, -Z_ẇ, -M_q̇ and the heave-pitch coupling -Z_q̇, -M_ẇ
    (the wave loads' diffraction part; sway, roll and yaw are outside the model)."""
    c = Coefficients.of(params)
    a = np.zeros((6, 6))
    u, w, q = View.U, View.W, View.Q
    a[u, u], a[w, w], a[q, q] = -c.x_udot, -c.z_wdot, -c.m_qdot
    a[w, q], a[q, w] = -c.z_qdot, -c.m_wdot
    return a


def regressor_parameters(params: VehicleParams, piston: float = 0.0,
                         mass_position: float = 0.0) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """Nguyen's a₂ (18) and a₃ (29) of this model, with the piston at u_b and the mass at u_m.

    With Y₂ = [u̇, ẇ, q u, w u, q w, |q| q, sin θ, cos θ, q̇_d] and Y₃ = [q̇, q², w q, |u| u, sin θ, u̇_d]
    they satisfy Y₂·a₂ = m33 q̇_d - f₂ and Y₃·a₃ = m11 u̇_d - f₃ exactly in still water, where f₂
    (11) is the pitch row m33 q̇ = τ_q + τ_eq + f₂ without the moving mass's moment τ_q = k_m u_m cos θ
    and the disturbance, and f₃ (25) the surge row m11 u̇ = τ_u + τ_eu + f₃ without the thrust:

        a₂ = [m z_g, -(m x_g + M_ẇ), m x_g - M_uq, -M_uw, m z_g, -M_|q|q, z_g W - z_b B, x_g0 W - x_b B, m33]
        a₃ = [m z_g, -(m x_g + Z_q̇), m - Z_ẇ, -X_|u|u, W - B, m11]

    (x_g = x_g0 + m_m u_m/m, B and x_b B of (3)-(4) at u_b, m33 = I_ny + m_m u_m² - M_q̇). M_uq and
    M_uw are Prestero's combined coefficients: without the lift (M_uq = -Z_q̇, M_uw = -(Z_ẇ - X_u̇))
    a₂,₃ = m x_g + Z_q̇ and a₂,₄ = Z_ẇ - X_u̇ as printed in (18). Nguyen names a₂,₇ -(z_g W - z_b B);
    here its sign follows from the identity. In a current the model acts on ν_r: the regressors in
    ν then leave the current's terms to the disturbance.
    """
    c = Coefficients.of(params)
    mxg, mzg = c.mass * c.cg_x(mass_position), c.mass * c.z_g
    k_sin, k_cos = c.static_pitch_restoring(piston)
    a2 = (mzg, -(mxg + c.m_wdot), mxg - c.m_uq, -c.m_uw, mzg, -c.m_qq, -k_sin, -k_cos, c.m33(mass_position))
    a3 = (mzg, -(mxg + c.z_qdot), c.mass - c.z_wdot, -c.x_uu, c.weight - c.buoyancy - c.engine_force(piston), c.m11)
    return a2, a3


def glider_design(params: VehicleParams) -> GliderDesign:
    """The design model of Nguyen's controllers at the neutral engine and mass (u_b = u_m = 0)."""
    c = Coefficients.of(params)
    a2, a3 = regressor_parameters(params)
    return GliderDesign(
        m11=c.m11, m33=c.m33(), weight=c.weight, buoyancy=c.buoyancy,
        moment_per_metre=c.moment_per_metre, buoyancy_per_metre=c.buoyancy_per_metre,
        engine_arm=c.piston_x, surge_drag=-c.x_uu, glide_net_buoyancy=c.glide_net_buoyancy,
        a2=a2, a3=a3,
        buoyancy_engine=ACTUATORS[0][0], moving_mass=ACTUATORS[1][0], propeller=ACTUATORS[2][0],
    )


@dataclass(frozen=True)
class GlideTrim:
    """A steady, straight glide with the propeller off: its pitch θ (rad), net buoyancy B - W (N),
    the piston travel u_b and mass position u_m (m) that hold it, and the body velocity u, w (m/s,
    through the water)."""

    pitch: float
    net_buoyancy: float
    piston: float
    mass_position: float
    u: float
    w: float

    @property
    def speed(self) -> float:
        """√(u² + w²), m/s."""
        return math.hypot(self.u, self.w)

    @property
    def angle_of_attack(self) -> float:
        """α = atan2(w, u), rad."""
        return math.atan2(self.w, self.u)

    @property
    def path_angle(self) -> float:
        """The glide path above the horizontal, θ - α (rad; negative descending)."""
        return self.pitch - self.angle_of_attack

    @property
    def sink_rate(self) -> float:
        """Ḋ = -u sin θ + w cos θ, m/s (positive descending)."""
        return -self.u * math.sin(self.pitch) + self.w * math.cos(self.pitch)


def glide_trim(params: VehicleParams, pitch: float, net_buoyancy: float | None = None) -> GlideTrim:
    """The trimmed glide at pitch θ (0 < |θ| < 90°) with the propeller off, in still water: heavy
    (B - W = -|net|) nose down, light nose up, |net| the vehicle's glide setting unless given (N).

    The model's rows at u̇ = ẇ = q̇ = q = 0 solve in turn: surge X_|u|u u|u| + (B - W) sin θ = 0 gives u;
    heave Z_uw u w + Z_|w|w |w| w + (W - B) cos θ = 0 gives w; pitch
    M_uw u w + k_s sin θ + (k_c + k_m u_m) cos θ = 0 gives u_m (k_s, k_c of ``static_pitch_restoring``).
    """
    c = Coefficients.of(params)
    magnitude = c.glide_net_buoyancy if net_buoyancy is None else net_buoyancy
    if not 0.0 < abs(pitch) < 0.5 * math.pi:
        raise ValueError(f'a glide needs 0 < |pitch| < 90°, got {math.degrees(pitch):g}°')
    if not magnitude > 0.0:
        raise ValueError(f'a glide needs a net buoyancy magnitude > 0 N, got {magnitude:g}')
    if not (c.x_uu < 0.0 and c.z_uw <= 0.0 and c.z_ww <= 0.0 and c.z_uw + c.z_ww < 0.0):
        raise ValueError('a glide needs surge drag X_|u|u < 0 and heave lift or drag Z_uw, Z_|w|w ≤ 0')
    net = math.copysign(magnitude, pitch)
    sin, cos = math.sin(pitch), math.cos(pitch)
    u = math.sqrt(net * sin / -c.x_uu)
    lift, drag, load = -c.z_uw * u, -c.z_ww, -net * cos       # lift w + drag |w| w = load
    w = math.copysign(2.0 * abs(load) / (lift + math.sqrt(lift * lift + 4.0 * drag * abs(load))), load)
    piston = c.piston(net)
    k_sin, k_cos = c.static_pitch_restoring(piston)
    mass_position = -(c.m_uw * u * w + k_sin * sin + k_cos * cos) / (c.moment_per_metre * cos)
    return GlideTrim(pitch, net, piston, mass_position, u, w)


def make_dynamics(params: VehicleParams) -> Dynamics:
    """Build ẋ for ``params``: x = [u w q N D θ], δ = [u_b u_m T] (m, m, N), the water velocity in
    NED (m/s; its east part unused) and τ_ext = [X Y Z K M N] on the body (X, Z and M used)."""
    c = Coefficients.of(params)
    mass, mzg = c.mass, c.mass * c.z_g
    x_wq, x_qq = c.z_wdot - mass, c.z_qdot                  # -(m - Z_ẇ) w q + (m x_g + Z_q̇) q²
    z_uq, z_uw, z_ww = mass + c.z_uq, c.z_uw, c.z_ww
    m_uw, m_uq, m_qq = c.m_uw, c.m_uq, c.m_qq
    x_uu = c.x_uu
    cos, sin = math.cos, math.sin

    def forcing(delta: Sequence[float], current_ned: Sequence[float], tau_ext: Sequence[float]) -> Forcing:
        piston, mass_position, thrust = delta
        mxg = mass * c.cg_x(mass_position)
        k_sin, k_cos = c.static_pitch_restoring(piston)
        (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = np.linalg.inv(c.mass_matrix(mass_position)).tolist()
        return (current_ned[0], current_ned[2], thrust + tau_ext[0], tau_ext[2], tau_ext[4],
                c.net_buoyancy(piston), k_sin, k_cos + c.moment_per_metre * mass_position, mxg,
                i00, i01, i02, i10, i11, i12, i20, i21, i22)

    def rhs(x: Sequence[float], f: Forcing) -> tuple[float, ...]:
        u, w, q, _, _, theta = x
        cn, cd, tx, tz, tm, net, k_sin, k_cos, mxg, i00, i01, i02, i10, i11, i12, i20, i21, i22 = f
        ct, st = cos(theta), sin(theta)
        uc = ct * cn - st * cd                                # ν_c = R(θ)ᵀ v_c^n
        wc = st * cn + ct * cd
        ur, wr = u - uc, w - wc
        qq = q * q
        fx = tx + x_wq * wr * q + (x_qq + mxg) * qq + x_uu * abs(ur) * ur + net * st
        fz = tz + z_uq * ur * q + mzg * qq + z_uw * ur * wr + z_ww * abs(wr) * wr - net * ct
        fm = (tm + (m_uq - mxg) * ur * q - mzg * wr * q + m_uw * ur * wr + m_qq * abs(q) * q
              + k_sin * st + k_cos * ct)
        return (
            i00 * fx + i01 * fz + i02 * fm - q * wc,           # ν̇ = ν̇_r - ω × ν_c
            i10 * fx + i11 * fz + i12 * fm + q * uc,
            i20 * fx + i21 * fz + i22 * fm,
            u * ct + w * st,                                  # η̇ = J(η) ν in the vertical plane
            -u * st + w * ct,
            q,
        )

    return Dynamics(forcing, rhs)
