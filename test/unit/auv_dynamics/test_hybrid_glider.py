"""Physics of the hybrid-glider model (Nguyen et al. 2020): the vehicle file, the buoyancy engine's and
the moving mass's forces by hand, rest, level cruise and the trimmed ±30° glides, Nguyen's regressor
identities (18) and (29) against the model's own right-hand side, and currents through the relative
velocity, through the plant and the world as every vehicle runs."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from plant_helpers import sample

from auv_config.vehicles import load_vehicle
from auv_dynamics import hybrid_glider
from auv_dynamics.current import Current, CurrentParams
from auv_dynamics.models import model_class
from auv_dynamics.plant import InitialState, Plant
from auv_dynamics.waves import WaveParams
from auv_dynamics.world import World, WorldConfig

VEHICLE = load_vehicle('hybrid_glider')
H = VEHICLE.data['hydrodynamics']
BODY = VEHICLE.rigid_body
ENGINE = VEHICLE.data['buoyancy_engine']
M_M = VEHICLE.data['moving_mass']['mass']
M, W, Z_G = BODY.mass, BODY.weight, BODY.r_g[2]
M11, D_U = M - H['Xudot'], -H['Xuu']
I_NY = BODY.inertia[1]
#: net buoyancy per metre of piston travel, π R_c² ρ g, and moment per metre of mass travel, -m_m g (by hand:
#: the 13.59 kg battery pack that gives Fig. 8(b)'s 20 N m at 0.15 m)
K_B = math.pi * 0.05**2 * 1025.0 * 9.81
K_M = -13.59 * 9.81
DESIGN = hybrid_glider.glider_design(VEHICLE)
DYNAMICS = model_class(VEHICLE).make_dynamics(VEHICLE)
DEPTH = 100.0
DT = 0.02


def _plant(actuators=(0.0, 0.0, 0.0), velocity=(0.0,) * 6, pitch: float = 0.0,
           current: CurrentParams | None = None) -> Plant:
    """The glider at 100 m, its actuators already at ``actuators`` (no servo transient)."""
    cur = Current(current, DT, np.random.default_rng(0)) if current is not None else None
    return Plant(VEHICLE, DT, InitialState((0.0, 0.0, DEPTH), (0.0, pitch, 0.0), velocity, actuators), cur)


def _run(p: Plant, command, seconds: float, every: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    return sample(p, command, seconds, every)


def _mass_matrix(mass_position: float) -> np.ndarray:
    """M = M_RB + M_A on [u w q] from the file's numbers, x_g = m_m u_m / m, I_yy = I_ny + m_m u_m²."""
    mxg = M_M * mass_position
    return np.array([[M11, 0.0, M * Z_G],
                     [0.0, M - H['Zwdot'], -mxg - H['Zqdot']],
                     [M * Z_G, -mxg - H['Mwdot'], I_NY + M_M * mass_position**2 - H['Mqdot']]])


def test_the_vehicle_file_carries_table_1_and_the_resolutions() -> None:
    assert VEHICLE.model == 'hybrid_glider'
    assert VEHICLE.actuator_names == ('buoyancy_engine', 'moving_mass', 'propeller')
    assert [a.kind.value for a in VEHICLE.actuators] == ['buoyancy_engine', 'moving_mass', 'thruster']
    assert VEHICLE.joint_fields == ('position', 'position', 'effort')
    assert VEHICLE.sensor_names == ('imu', 'dvl', 'depth')
    # Table 1 (its m_m = 1.5 kg resolved below)
    assert M == 70.0
    assert [H[k] for k in ('Xudot', 'Zwdot', 'Zqdot', 'Mwdot', 'Mqdot', 'Xuu', 'Zww', 'Mqq')] == [
        -0.93, -35.5, -1.93, -1.93, -4.88, -3.9, -131.0, -188.0]
    assert BODY.buoyancy == W                       # neutral at u_b = 0
    # the engine's full stroke is Table 1's W - B = ±0.7 kg; the glide setting Fig. 8(a)'s 2 N
    engine = VEHICLE.actuator('buoyancy_engine').hard_limits
    assert engine.high * K_B / 9.81 == pytest.approx(0.7, abs=0.002) and engine.low == -engine.high
    assert ENGINE['glide_net_buoyancy'] == 2.0
    # the full stroke in tens of seconds, the mass's travel in a few
    assert 20.0 <= (engine.high - engine.low) / engine.rate_high <= 60.0
    mover = VEHICLE.actuator('moving_mass').hard_limits
    assert 2.0 <= (mover.high - mover.low) / mover.rate_high <= 10.0
    # m_m: Fig. 8(b)'s ±20 N m on ±0.15 m of travel, not Table 1's 1.5 kg (which would need 1.36 m);
    # a battery pack's share of a glider (19 %; Slocum's 17 %); REMUS's metacentric height 19.6 mm
    assert (mover.low, mover.high) == (-0.15, 0.15) and M_M == 13.59
    assert M_M * 9.81 * mover.high == pytest.approx(20.0, abs=0.005) and 20.0 / (1.5 * 9.81) > 1.33
    assert M_M / M == pytest.approx(0.194, abs=0.001) and Z_G == 0.0196
    # I_yy: REMUS's radius of gyration (Prestero: 3.45 kg m² at 30.48 kg), not the printed 1.29
    assert I_NY == pytest.approx(70.0 * 3.45 / 30.48, rel=1e-4)
    # lift: Prestero's combined terms plus 3 x REMUS's stern-plane pair (Z_uuδs -9.64, M_uuδs -6.15)
    assert (H['Zuw'], H['Zuq'], H['Muw']) == pytest.approx((-28.6 - 3 * 9.64, -5.22 - 3 * 6.15, 24.0 - 3 * 6.15))
    assert H['Muq'] == pytest.approx(-2.0 - 3 * 6.15**2 / 9.64, abs=1e-4)
    assert set(model_class(VEHICLE).design) == {'glider'}


def test_the_design_model_holds_the_controllers_numbers() -> None:
    assert DESIGN.m11 == pytest.approx(70.93)
    assert DESIGN.m33 == pytest.approx(70.0 * 3.45 / 30.48 + 4.88, rel=1e-4)
    assert (DESIGN.weight, DESIGN.buoyancy) == (W, W)
    assert DESIGN.buoyancy_per_metre == pytest.approx(78.9737, rel=1e-5) == K_B
    assert DESIGN.moment_per_metre == pytest.approx(-133.3179) == K_M
    assert DESIGN.surge_drag == 3.9 and DESIGN.engine_arm == 0.45
    assert (DESIGN.buoyancy_engine, DESIGN.moving_mass, DESIGN.propeller) == VEHICLE.actuator_names
    assert len(DESIGN.a2) == 9 and len(DESIGN.a3) == 6
    assert DESIGN.a2[-1] == DESIGN.m33 and DESIGN.a3[-1] == DESIGN.m11
    # Nguyen (18) and (29) at u_b = u_m = 0 by hand: m z_g = 70 x 0.0196 = 1.372 kg m, z_g W = 13.45932 N m
    assert DESIGN.a2 == pytest.approx((1.372, 1.93, 13.7705, -5.55, 1.372, 188.0, 13.45932, 0.0, DESIGN.m33))
    assert DESIGN.a3 == pytest.approx((1.372, 1.93, 105.5, 3.9, 0.0, 70.93))


def test_the_buoyancy_engine_and_the_moving_mass_by_hand() -> None:
    c = hybrid_glider.Coefficients.of(VEHICLE)
    # (3): 2 N of net buoyancy is 25.3 mm of piston travel
    assert c.piston(2.0) == pytest.approx(0.0253249, rel=1e-5)
    assert c.net_buoyancy(0.05) == pytest.approx(3.94869, rel=1e-5)
    # (4): the 0.05 m slice (392.7 cm³) centred at X_p + u_b/2 = 0.475 m shifts the CB 2.716 mm forward
    assert c.buoyancy_centre(0.05) == pytest.approx(3.92699e-4 * 0.475 / (70.0 / 1025.0 + 3.92699e-4), rel=1e-5)
    assert c.buoyancy_centre(0.05) * (W + 3.94869) == pytest.approx(3.94869 * 0.475, rel=1e-5)
    # (7): 0.1 m forward is 13.33179 N m nose down at θ = 0
    assert c.moment_per_metre * 0.1 == pytest.approx(-13.33179)
    # through the model: M ν̇ = the restoring forces at rest, for engine, mass and pitch together
    for piston, mass_position, deg in ((0.05, 0.0, 0.0), (0.0, 0.1, 0.0), (-0.03, -0.12, 25.0), (0.08, 0.15, -40.0)):
        theta = math.radians(deg)
        nu_dot = DYNAMICS.derivatives([0.0, 0.0, 0.0, 0.0, DEPTH, theta], (piston, mass_position, 0.0),
                                      (0.0, 0.0, 0.0), (0.0,) * 6)
        tau_w = K_B * piston
        moment = (-Z_G * W * math.sin(theta) - (M_M * 9.81 * mass_position - tau_w * (0.45 + piston / 2.0))
                  * math.cos(theta))
        forces = [tau_w * math.sin(theta), -tau_w * math.cos(theta), moment]
        np.testing.assert_allclose(_mass_matrix(mass_position) @ nu_dot[:3], forces, rtol=1e-12, atol=1e-12)
        assert nu_dot[3:] == (0.0, 0.0, 0.0)
    # nose-heavy with the mass forward: the bow drops; light with the piston out: the vehicle rises
    assert DYNAMICS.derivatives([0.0] * 6, (0.0, 0.1, 0.0), (0.0,) * 3, (0.0,) * 6)[2] < 0.0
    assert DYNAMICS.derivatives([0.0] * 6, (0.05, 0.0, 0.0), (0.0,) * 3, (0.0,) * 6)[1] < 0.0


def test_neutral_at_rest_it_stays_at_rest() -> None:
    p = _plant()
    p.advance((0.0, 0.0, 0.0), 30000)                 # 600 s
    assert list(p.view()) == [0.0] * 8 + [DEPTH] + [0.0] * 3


def test_the_propeller_cruises_it_level_at_1_m_s() -> None:
    """Level at 1 m/s with T = d_u u² = 3.9 N is an exact equilibrium; from rest it gets there, the
    thrust on the centre line (above the CG) pitching the nose down by a fraction of a degree on the way:
    under the surge acceleration u̇ ≤ T/m11 the pendulous hull's CG swings aft, quasi-statically by
    asin(T/(m11 g)) = 0.32° of pitch, and the hull swings past that lean, but not to twice it."""
    thrust = D_U * 1.0**2
    assert thrust == pytest.approx(3.9) and VEHICLE.actuator('propeller').limits.high >= 4.0 * thrust
    p = _plant((0.0, 0.0, thrust), velocity=(1.0, 0.0, 0.0, 0.0, 0.0, 0.0))
    p.advance((0.0, 0.0, thrust), 15000)
    assert list(p.view()) == [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, pytest.approx(300.0, rel=1e-12), 0.0, DEPTH, 0.0, 0.0, 0.0]
    p = _plant((0.0, 0.0, thrust))
    t, x = _run(p, (0.0, 0.0, thrust), 300.0)
    lean = math.asin(thrust / (M11 * 9.81))
    assert -2.0 * lean < np.min(x[:, 10]) < -lean          # -0.57°
    assert 0.0 < np.max(x[:, 8] - DEPTH) < 0.1          # it sinks 5.7 cm meanwhile
    np.testing.assert_allclose(x[:, 0], np.tanh(t * math.sqrt(thrust * D_U) / M11), rtol=0, atol=0.01)
    assert (x[-1, 0], x[-1, 10]) == pytest.approx((1.0, 0.0), abs=1e-6)


def test_with_the_cg_on_the_centre_line_surge_decouples_into_the_drag_law() -> None:
    """z_g = 0: M is block-diagonal in surge, so m11 u̇ = T - d_u u|u| exactly: from rest
    u = U tanh(t √(T d_u) / m11), U = √(T / d_u); and a north current carries the hull from rest by
    u = V_c - V_c / (1 + d_u V_c t / m11) (m11 u̇_r = -d_u u_r|u_r|, u_r(0) = -V_c); level throughout."""
    vehicle = replace(VEHICLE, rigid_body=replace(BODY, r_g=(0.0, 0.0, 0.0)))
    for thrust, current, law in (
        (2.0, None, lambda t: math.sqrt(2.0 / D_U) * np.tanh(t * math.sqrt(2.0 * D_U) / M11)),
        (0.0, CurrentParams(speed=0.5, alpha=0.0, beta=0.0), lambda t: 0.5 - 0.5 / (1.0 + D_U * 0.5 * t / M11)),
    ):
        cur = Current(current, DT, np.random.default_rng(0)) if current is not None else None
        p = Plant(vehicle, DT, InitialState((0.0, 0.0, DEPTH), (0.0, 0.0, 0.0), (0.0,) * 6, (0.0, 0.0, thrust)), cur)
        t, x = _run(p, (0.0, 0.0, thrust), 200.0, every=5.0)
        np.testing.assert_allclose(x[:, 0], law(t), rtol=0, atol=1e-8)
        assert np.all(x[:, [2, 4, 10]] == 0.0) and np.all(x[:, 8] == DEPTH)


def test_a_hull_at_rest_over_ground_is_carried_to_the_current_velocity() -> None:
    """In ν_r the current drops out and the relative motion decays: over ground the hull takes the
    current's velocity, within twice the pure surge law's u_r = -V_c / (1 + d_u V_c t / m11),
    pitching on the way (the water meets it stern first, where the lift terms turn destabilising) and
    level again once it moves with the water."""
    current = CurrentParams(speed=0.5, alpha=math.radians(5.0), beta=0.0)
    p = _plant(current=current)
    _, x = _run(p, (0.0, 0.0, 0.0), 1200.0, every=20.0)
    ground = p.view_derivatives()[6:9]
    gap = math.hypot(ground[0] - 0.5 * math.cos(math.radians(5.0)), ground[2] - 0.5 * math.sin(math.radians(5.0)))
    assert 0.0 < gap < 2.0 * 0.5 / (1.0 + D_U * 0.5 * p.time / M11)
    assert np.max(np.abs(x[:, 10])) > math.radians(1.0) and np.max(np.abs(x[-10:, 10])) < math.radians(0.5)


@pytest.mark.parametrize('deg', [-60.0, -45.0, -30.0, -15.0, -5.0, 5.0, 15.0, 30.0, 45.0, 60.0])
def test_the_trimmed_glide_is_an_equilibrium_of_the_model(deg: float) -> None:
    trim = hybrid_glider.glide_trim(VEHICLE, math.radians(deg))
    assert trim.net_buoyancy == math.copysign(2.0, deg)
    x = [trim.u, trim.w, 0.0, 0.0, DEPTH, trim.pitch]
    rate = DYNAMICS.derivatives(x, (trim.piston, trim.mass_position, 0.0), (0.0,) * 3, (0.0,) * 6)
    assert rate[:3] == pytest.approx((0.0, 0.0, 0.0), abs=1e-15) and rate[5] == 0.0
    assert rate[4] == pytest.approx(trim.sink_rate) and math.copysign(1.0, trim.sink_rate) == -math.copysign(1.0, deg)
    # surge: X_|u|u u² = |B - W| |sin θ|; the glide path is steeper than the pitch (α of the same sign)
    assert trim.u == pytest.approx(math.sqrt(2.0 * abs(math.sin(trim.pitch)) / D_U), rel=1e-12)
    assert abs(trim.path_angle) > abs(trim.pitch)


@pytest.mark.parametrize('deg', [-30.0, 30.0])
def test_the_trimmed_actuators_hold_a_30_degree_glide_with_margin(deg: float) -> None:
    """From rest, level, with the trimmed piston and mass: the glide the trim predicts, the moving mass
    within 70 % of its travel (35 % in fact), the piston within its stroke, the propeller off."""
    trim = hybrid_glider.glide_trim(VEHICLE, math.radians(deg))
    mover, engine = VEHICLE.actuator('moving_mass').limits, VEHICLE.actuator('buoyancy_engine').limits
    assert abs(trim.mass_position) <= 0.7 * min(mover.high, -mover.low)
    assert trim.mass_position == pytest.approx(0.052914 if deg < 0.0 else -0.052534, abs=1e-6)
    # pitch by hand: the mass balances the metacentric moment, the engine's (τ_w at X_p + u_b/2) and M_uw u w
    theta = math.radians(deg)
    moment = (H['Muw'] * trim.u * trim.w - Z_G * W * math.sin(theta)
              + math.copysign(2.0, deg) * (0.45 + trim.piston / 2.0) * math.cos(theta))
    assert K_M * trim.mass_position * math.cos(theta) == pytest.approx(-moment, rel=1e-9)
    assert engine.low < trim.piston < engine.high
    assert trim.piston == pytest.approx(math.copysign(0.0253249, deg), rel=1e-5)
    # 0.51 m/s through the water, α 5.5°: the glide path 35.5°, sinking (or rising) 0.30 m/s
    assert (trim.u, abs(trim.w)) == pytest.approx((0.50637, 0.04877), abs=1e-5)
    assert abs(math.degrees(trim.path_angle)) == pytest.approx(35.50, abs=0.01)
    command = (trim.piston, trim.mass_position, 0.0)
    p = _plant(command)
    _, x = _run(p, command, 300.0, every=10.0)
    assert math.degrees(x[-1, 10]) == pytest.approx(deg, abs=1.0)
    assert x[-1, 10] == pytest.approx(trim.pitch, abs=1e-6)     # in fact to a micro-radian
    assert (x[-1, 0], x[-1, 2]) == pytest.approx((trim.u, trim.w), rel=1e-5)
    assert abs(math.degrees(x[3, 10]) - deg) < 1.0             # the pitch settles within 30 s
    assert p.view_derivatives()[8] == pytest.approx(trim.sink_rate, rel=1e-5)


def _eigenvalues(vehicle, x0, delta) -> np.ndarray:
    """Eigenvalues of the model linearised in [u w q θ] about x0 (central differences), actuators held."""
    dynamics = model_class(vehicle).make_dynamics(vehicle)
    rows, eps = (0, 1, 2, 5), 1e-6
    jac = np.zeros((4, 4))
    for j, k in enumerate(rows):
        up, down = list(x0), list(x0)
        up[k] += eps
        down[k] -= eps
        diff = np.subtract(dynamics.derivatives(up, delta, (0.0,) * 3, (0.0,) * 6),
                           dynamics.derivatives(down, delta, (0.0,) * 3, (0.0,) * 6))
        jac[:, j] = diff[list(rows)] / (2.0 * eps)
    return np.linalg.eigvals(jac)


def test_the_glides_and_the_cruise_are_open_loop_stable() -> None:
    """Linearised with the actuators held, the ±30° glides (propeller off) and level cruise at 1 m/s are
    stable: the surge mode -2 d_u u / m11 (the drag law's), the heave-pitch modes well damped. With
    REMUS's own stern planes (Prestero's totals, not the 4 K_R tail) the cruise diverges."""
    for deg in (-30.0, 30.0):
        trim = hybrid_glider.glide_trim(VEHICLE, math.radians(deg))
        ev = _eigenvalues(VEHICLE, [trim.u, trim.w, 0.0, 0.0, DEPTH, trim.pitch],
                          (trim.piston, trim.mass_position, 0.0))
        assert np.max(ev.real) < 0.0
        assert np.min(np.abs(ev + 2.0 * D_U * trim.u / M11)) < 5e-4            # -0.056 s⁻¹
        pair = ev[np.argmax(ev.imag)]
        assert pair == pytest.approx(-0.288 + 1.037j if deg < 0.0 else -0.276 + 1.040j, abs=1e-3)
        assert -pair.real / abs(pair) > 0.25
    cruise = (1.0, 0.0, 0.0, 0.0, DEPTH, 0.0), (0.0, 0.0, D_U)
    ev = _eigenvalues(VEHICLE, *cruise)
    assert np.max(ev.real) < 0.0 and np.min(np.abs(ev + 2.0 * D_U / M11)) < 1e-5   # -0.110 s⁻¹
    assert ev[np.argmax(ev.imag)] == pytest.approx(-0.459 + 0.724j, abs=1e-3)
    remus = dict(H, Zuw=-28.6, Zuq=-5.22, Muw=24.0, Muq=-2.0)
    ev = _eigenvalues(replace(VEHICLE, data=dict(VEHICLE.data, hydrodynamics=remus)), *cruise)
    assert np.max(ev.real) == pytest.approx(0.192, abs=1e-3)


def _regressor_check(piston: float, mass_position: float, rng: np.random.Generator, a2, a3) -> None:
    """Y₂·a₂ = m33 q̇_d - f₂ and Y₃·a₃ = m11 u̇_d - f₃ at random states in still water, with f₂, f₃ the
    model's own pitch and surge rows less the control and the disturbance."""
    m33 = I_NY + M_M * mass_position**2 - H['Mqdot']
    for _ in range(200):
        u, w, q = rng.uniform(-1.5, 1.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)
        theta, thrust = rng.uniform(-1.4, 1.4), rng.uniform(-10.0, 20.0)
        tau = rng.uniform(-5.0, 5.0, 6)
        du, dw, dq, *_ = DYNAMICS.derivatives([u, w, q, 10.0, DEPTH, theta], (piston, mass_position, thrust),
                                              (0.0, 0.0, 0.0), tuple(tau))
        f2 = m33 * dq - K_M * mass_position * math.cos(theta) - tau[4]
        f3 = M11 * du - thrust - tau[0]
        qd_dot, ud_dot = rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)
        y2 = [du, dw, q * u, w * u, q * w, abs(q) * q, math.sin(theta), math.cos(theta), qd_dot]
        y3 = [dq, q * q, w * q, abs(u) * u, math.sin(theta), ud_dot]
        assert np.dot(y2, a2) == pytest.approx(m33 * qd_dot - f2, rel=1e-9, abs=1e-9)
        assert np.dot(y3, a3) == pytest.approx(M11 * ud_dot - f3, rel=1e-9, abs=1e-9)


def test_nguyens_regressors_are_exact_for_the_model_in_still_water() -> None:
    rng = np.random.default_rng(5)
    _regressor_check(0.0, 0.0, rng, DESIGN.a2, DESIGN.a3)
    for _ in range(5):
        piston, mass_position = rng.uniform(-0.087, 0.087), rng.uniform(-0.15, 0.15)
        a2, a3 = hybrid_glider.regressor_parameters(VEHICLE, piston, mass_position)
        _regressor_check(piston, mass_position, rng, a2, a3)
        # the engine enters a₂ through x_b B (4) and a₃ through W - B; the mass through m x_g and m33
        assert a2[7] == pytest.approx(-K_B * piston * (0.45 + piston / 2.0))
        assert a3[4] == pytest.approx(-K_B * piston)
        assert a2[1] == pytest.approx(1.93 - M_M * mass_position)


def test_a_hull_at_rest_in_the_water_drifts_with_the_current() -> None:
    """A neutral hull moving with a uniform current (0.4 m/s, 10° down) feels no load: it drifts with it."""
    current = CurrentParams(speed=0.4, alpha=math.radians(10.0), beta=0.0)
    cn, cd = 0.4 * math.cos(math.radians(10.0)), 0.4 * math.sin(math.radians(10.0))
    p = _plant(velocity=(cn, 0.0, cd, 0.0, 0.0, 0.0), current=current)
    t, x = _run(p, (0.0, 0.0, 0.0), 300.0, every=10.0)
    np.testing.assert_allclose(x[:, [0, 2]], np.tile([cn, cd], (len(t), 1)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(x[:, 6], cn * t, rtol=1e-10)
    np.testing.assert_allclose(x[:, 8], DEPTH + cd * t, rtol=1e-10)
    assert np.all(x[:, [4, 10]] == 0.0)


def test_a_glide_in_a_uniform_current_is_the_still_water_glide_carried_by_it() -> None:
    """Galilean invariance: released with the water, the trimmed dive pitches and flies through the
    water exactly as in still water (the -ω × ν_c term keeps it so while it pitches), and the current
    adds its own velocity over ground."""
    trim = hybrid_glider.glide_trim(VEHICLE, math.radians(-30.0))
    command = (trim.piston, trim.mass_position, 0.0)
    cn, cd = 0.3 * math.cos(math.radians(-20.0)), 0.3 * math.sin(math.radians(-20.0))
    still = _plant(command)
    moving = _plant(command, velocity=(cn, 0.0, cd, 0.0, 0.0, 0.0),
                    current=CurrentParams(speed=0.3, alpha=math.radians(-20.0), beta=0.0))
    t, xs = _run(still, command, 200.0, every=5.0)
    _, xm = _run(moving, command, 200.0, every=5.0)
    theta = xm[:, 10]
    np.testing.assert_allclose(theta, xs[:, 10], rtol=0, atol=1e-9)
    ur = xm[:, 0] - (np.cos(theta) * cn - np.sin(theta) * cd)
    wr = xm[:, 2] - (np.sin(theta) * cn + np.cos(theta) * cd)
    np.testing.assert_allclose(np.column_stack([ur, wr, xm[:, 4]]), xs[:, [0, 2, 4]], rtol=0, atol=1e-9)
    np.testing.assert_allclose(xm[:, [6, 8]] - xs[:, [6, 8]], np.column_stack([cn * t, cd * t]), rtol=0, atol=1e-7)
    assert abs(np.degrees(theta[-1]) + 30.0) < 0.01


def test_in_waves_it_is_loaded_in_its_plane_only() -> None:
    """10 m below a 1 m sea running north, cruising: the waves load surge, heave and pitch (the
    added-mass matrix has its heave-pitch coupling) and nothing else; the sensors report at their rates."""
    assert model_class(VEHICLE).added_mass_matrix(VEHICLE)[2, 4] == 1.93
    cruise = (0.0, 0.0, 3.9)
    initial = InitialState((0.0, 0.0, 10.0), (0.0, 0.0, 0.0), (1.0, 0.0, 0.0, 0.0, 0.0, 0.0), cruise)
    world = World(WorldConfig(VEHICLE, DT, 0.1, initial, VEHICLE.sensors, None,
                              WaveParams(hs=1.0, tp=6.0, direction=0.0), seed=1))
    readings = dict.fromkeys(VEHICLE.sensor_names, 0)
    views = []
    for _ in range(300):                                           # 30 s
        for kind, reading in world.sample_sensors().items():
            readings[kind] += reading is not None
        world.step(cruise)
        views.append(list(world.plant.view()))
    x = np.array(views)
    assert readings == {'imu': 300, 'dvl': 60, 'depth': 150}
    _, tau, wetted = world.plant.environment(world.plant.x, world.plant.time)
    assert wetted == 1.0 and tau[0] != 0.0 and tau[2] != 0.0 and tau[4] != 0.0
    assert tau[1] == tau[3] == tau[5] == 0.0
    assert np.all(x[:, [1, 3, 5, 7, 9, 11]] == 0.0)
    assert np.std(x[:, 2]) > 0.01 and np.max(np.abs(x[:, 8] - 10.0)) < 1.0
