"""The hybrid underwater glider (HUG) of Nguyen, Choi, Jin, Huang & Lee 2020 ("Robust adaptive depth
control of hybrid underwater glider in vertical plane", Adv. Technol. Innov. 5(3), 135-146): a
torpedo-shaped glider with a buoyancy engine, a moving mass and a stern propeller, modelled in the
vertical plane (surge, heave, pitch; the heading is north and stays so). The equations rebuilt
from Nguyen's prose and regressors, Prestero 2001 and Fossen 2021, the lift terms, and every
number and how it was resolved against the paper: docs/models/hybrid-glider.md.

Equations of motion, Nguyen eq. (1), body FRD / NED:

    η̇ = J(η) ν ,   M ν̇ + C(ν) ν + D(ν) ν + g(η) = τ + g₀ + Jᵀ τ_e ,   ν = [u w q],  η = [N D θ] ,

M = M_RB + M_A, g(η) the restoring forces of the neutral vehicle, g₀ the buoyancy engine's ballast
force, τ = [τ_u 0 τ_q] the propeller's thrust and the moving mass's moment, τ_e the 6-DOF body load
[X Y Z K M N] of the waves and a prescribed disturbance (X, Z and M act). The rows are Nguyen
eq. (2) (Prestero 2001 ch. 3 with v = p = r = 0, y_g = 0; Fossen 2021 eq. (3.44), §3.3, eq. (4.6)),
with the CG at (x_g, z_g) and Ṅ = u cos θ + w sin θ, Ḋ = -u sin θ + w cos θ, θ̇ = q (Fossen eq. (2.18)).

* Buoyancy engine, Nguyen (3)-(4): B = B₀ + τ_w, τ_w = π R_c² u_b ρ g, and the centre of buoyancy
  moving with the piston, x_b B = x_b0 B₀ + τ_w (X_p + u_b/2); u_b the piston travel (m, + forward).
* Moving mass, Nguyen (5)-(8): x_g = x_g0 + m_m u_m/m, the moment τ_q = k_m u_m cos θ with
  k_m = -m_m g (N·m/m; mass forward, nose down), I_yy = I_ny + m_m u_m²; u_m the position (m, + forward).
* Currents: every hydrodynamic term acts on ν_r = ν - ν_c, ν_c = R(θ)ᵀ [v_N, v_D] (the current's
  east part is ignored); ν̇ = ν̇_r - ω × ν_c (Fossen 2021 eq. (10.28)).

Units SI. State x = [u w q N D θ] (absolute ν, NED north and down, pitch); its 6-DOF view has v, p,
r, E, φ and ψ zero. Actuators: the buoyancy engine's piston travel (m), the moving mass's position
(m), the propeller's thrust (N, on the centre line). Controllers get ``glider_design``: m11, m33,
the moment and net buoyancy per metre, and Nguyen's parameter vectors a₂ (18) and a₃ (29).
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
