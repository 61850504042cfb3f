"""The Maritime I (the underactuated SMC tracking paper's vehicle) on the planar twin-thruster
model: the vehicle file carries Pettersen & Egeland's set with its quadratic damping, and the
model's hand solutions (rest, top speed, steady turn, drift in a current, the paper's circle)
hold through the plant as every vehicle runs; the thrust allocation inverts the thrusters."""

from __future__ import annotations

import copy
import math

import numpy as np
import pytest
from plant_helpers import planar_plant, sample

from auv_config.errors import ConfigError
from auv_config.files import config_dir, read_yaml
from auv_config.vehicles import load_vehicle, parse_vehicle
from auv_control.yaw_allocation import DifferentialThrust
from auv_dynamics import planar_twin_thruster
from auv_dynamics.current import CurrentParams
from auv_dynamics.design import PlanarDesign
from auv_dynamics.models import model_class
from auv_dynamics.plant import Plant

VEHICLE = load_vehicle('maritime_i')
P = planar_twin_thruster.planar_design(VEHICLE)
LIMITS = tuple((VEHICLE.actuator(j).limits.low, VEHICLE.actuator(j).limits.high) for j in P.joints)
DEPTH = 5.0
DT = 0.01


def _plant(thrust: tuple[float, float] = (0.0, 0.0), velocity=(0.0,) * 6, heading: float = 0.0,
           current: CurrentParams | None = None) -> Plant:
    return planar_plant(VEHICLE, DEPTH, thrust, velocity, heading, current)


def _run(p: Plant, thrust: tuple[float, float], seconds: float, every: float = 0.5) -> tuple[np.ndarray, np.ndarray]:
    return sample(p, thrust, seconds, every)


def _steady(d: float, dq: float, force: float) -> float:
    """The x > 0 with d x + dq x² = force (force > 0): the balance of linear and quadratic damping."""
    return (-d + math.sqrt(d * d + 4.0 * dq * force)) / (2.0 * dq)


def _from_rest(m: float, d: float, dq: float, force: float, t: np.ndarray) -> np.ndarray:
    """m ẋ = F - d x - dq x|x| from x(0) = 0, F > 0: ẋ = -(dq/m)(x - x₊)(x - x₋) with x₊ > 0 > x₋
    the roots of dq x² + d x - F, so x = x₊ (1 - e^{-kt}) / (1 - (x₊/x₋) e^{-kt}), k = dq (x₊ - x₋)/m."""
    plus = _steady(d, dq, force)
    minus = (-d - math.sqrt(d * d + 4.0 * dq * force)) / (2.0 * dq)
    decay = np.exp(-dq * (plus - minus) / m * t)
    return plus * (1.0 - decay) / (1.0 - plus / minus * decay)


def test_the_vehicle_file_carries_the_published_set_and_the_papers_limits() -> None:
    assert VEHICLE.model == 'planar_twin_thruster'
    assert VEHICLE.actuator_names == ('thruster_port', 'thruster_starboard') == P.joints
    assert VEHICLE.joint_fields == ('effort', 'effort')
    assert VEHICLE.sensor_names == ('imu', 'dvl', 'depth')
    # Pettersen & Egeland 1999 (M, linear damping) with the quadratic damping of the planar literature
    published = PlanarDesign(m11=215.0, m22=265.0, m33=80.0, d11=70.0, d22=100.0, d33=50.0,
                             d11q=100.0, d22q=200.0, d33q=100.0, arm=0.5, joints=P.joints)
    for name in ('m11', 'm22', 'm33', 'd11', 'd22', 'd33', 'd11q', 'd22q', 'd33q', 'arm'):
        assert getattr(P, name) == pytest.approx(getattr(published, name), rel=1e-12, abs=1e-12), name
    design = model_class(VEHICLE).design
    assert set(design) == {'thrust_yaw', 'planar'} and design['planar'](VEHICLE) == P
    yaw = design['thrust_yaw'](VEHICLE)
    assert (yaw.inertia, yaw.damping, yaw.arm, yaw.surge_drag, yaw.joints) == (P.m33, P.d33q, P.arm, P.d11q, P.joints)
    # neutrally buoyant; the rigid body and the added mass make up M
    body = VEHICLE.rigid_body
    assert body.buoyancy == pytest.approx(body.weight, rel=1e-6)
    assert body.mass < P.m11 < P.m22 and body.inertia[2] < P.m33
    # the saturation (22) of the paper: τ_X ∈ [-200, 200] N and |τ_N| ≤ 100 N m, exactly
    (lp, hp), (ls, hs) = LIMITS
    assert (lp + ls, hp + hs) == (-200.0, 200.0)
    assert P.arm * (hp - ls) == 100.0 == -P.arm * (lp - hs)


def test_without_input_it_stays_exactly_at_rest() -> None:
    dynamics = model_class(VEHICLE).make_dynamics(VEHICLE)
    rest = [0.0, 0.0, 0.0, 0.0, 0.0, DEPTH, 0.7]
    assert list(dynamics.derivatives(rest, (0.0, 0.0), (0.0, 0.0, 0.0), (0.0,) * 6)) == [0.0] * 7
    p = _plant(heading=0.7)
    p.advance((0.0, 0.0), 60000)                      # 600 s
    assert list(p.view()) == [0.0] * 8 + [DEPTH, 0.0, 0.0, 0.7]


@pytest.mark.parametrize(('surge', 'moment'), [(0.0, 0.0), (200.0, 0.0), (0.0, 100.0), (0.0, -100.0), (100.0, 50.0),
                                               (-120.0, -30.0), (170.0, 12.0), (-60.0, 70.0)])
def test_the_thrust_allocation_round_trips_through_the_thrusters(surge: float, moment: float) -> None:
    """Inside the thrusters' reach (|τ_X|/200 + |τ_N|/100 ≤ 1) DifferentialThrust gives thrusts within the
    limits that make exactly (τ_X, τ_N), and the model's forcing applies the same τ."""
    allocation = DifferentialThrust(planar_twin_thruster.thrust_yaw_design(VEHICLE), 1.0, 200.0, LIMITS)
    thrusts = allocation.thrusts(moment, surge)
    port, starboard = thrusts['thruster_port'], thrusts['thruster_starboard']
    assert LIMITS[0][0] <= port <= LIMITS[0][1] and LIMITS[1][0] <= starboard <= LIMITS[1][1]
    assert allocation.forces(port, starboard) == pytest.approx((surge, moment), abs=1e-12)
    dynamics = model_class(VEHICLE).make_dynamics(VEHICLE)
    du, dv, dr, *_ = dynamics.derivatives([0.0, 0.0, 0.0, 0.0, 0.0, DEPTH, 0.0], (port, starboard), (0.0,) * 3,
                                          (0.0,) * 6)
    assert (du * P.m11, dv, dr * P.m33) == pytest.approx((surge, 0.0, moment), abs=1e-9)


def test_beyond_the_thrusters_reach_the_yaw_moment_keeps_priority() -> None:
    """(22)'s corner τ_X = 200 N with τ_N = 100 N m is out of reach of two ±100 N thrusters: the
    allocation keeps the moment and the common thrust gives way."""
    allocation = DifferentialThrust(planar_twin_thruster.thrust_yaw_design(VEHICLE), 1.0, 200.0, LIMITS)
    thrusts = allocation.thrusts(100.0, 200.0)
    assert thrusts == {'thruster_port': 100.0, 'thruster_starboard': -100.0}
    assert allocation.forces(*thrusts.values()) == (0.0, 100.0)
    assert allocation.forces(*allocation.thrusts(40.0, 200.0).values()) == pytest.approx((120.0, 40.0))


def test_the_top_speed_at_full_thrust_is_the_damping_balance() -> None:
    """m11 u̇ = τ_X - d11 u - d11q u|u| at τ_X = 200 N from rest: U = 1.107 m/s, just above the
    paper's 1 m/s circle."""
    top = _steady(P.d11, P.d11q, 200.0)
    assert top == pytest.approx((-70.0 + math.sqrt(70.0**2 + 4.0 * 100.0 * 200.0)) / 200.0, rel=1e-12)
    assert top == pytest.approx(1.1069, abs=1e-4)
    p = _plant((100.0, 100.0))
    t, x = _run(p, (100.0, 100.0), 30.0)
    np.testing.assert_allclose(x[:, 0], _from_rest(P.m11, P.d11, P.d11q, 200.0, t), rtol=0, atol=1e-7)
    assert np.all(x[:, [1, 5, 7, 11]] == 0.0)         # straight ahead: no sway, yaw or drift
    p.advance((100.0, 100.0), 6000)
    assert p.x[0] == pytest.approx(top, rel=1e-9)
    # without its linear damping the same hull would make √(200/100) = 1.41 m/s
    assert top < math.sqrt(200.0 / P.d11q) - 0.3


@pytest.mark.parametrize('moment', [100.0, 20.0, -50.0])
def test_a_yaw_moment_gives_the_steady_turn_rate_of_its_damping(moment: float) -> None:
    """Pure yaw from rest, m33 ṙ = τ_N - d33 r - d33q r|r|: r → (-d33 + √(d33² + 4 d33q |τ_N|)) / (2 d33q),
    0.781 rad/s at the paper's τ_Nmax = 100 N m; the turn stays on the spot (u = v = 0)."""
    sign = math.copysign(1.0, moment)
    rate = sign * _steady(P.d33, P.d33q, abs(moment))
    thrust = (moment / (2.0 * P.arm), -moment / (2.0 * P.arm))
    p = _plant(thrust)
    t, x = _run(p, thrust, 20.0, every=0.1)
    np.testing.assert_allclose(x[:, 5], sign * _from_rest(P.m33, P.d33, P.d33q, abs(moment), t), rtol=0, atol=1e-7)
    assert np.all(x[:, [0, 1, 6, 7]] == 0.0)
    p.advance(thrust, 3000)
    assert p.x[2] == pytest.approx(rate, rel=1e-9)
    if moment == 100.0:
        assert rate == pytest.approx(0.7808, abs=1e-4)


def test_drifting_with_the_current_it_feels_no_water() -> None:
    """ν = ν_c (the body's velocity that of the water, no rotation): no relative velocity, no damping, no
    Munk moment, so the vehicle drifts with the current indefinitely."""
    heading, beta, speed = 0.4, 1.1, 0.5
    velocity = (speed * math.cos(beta - heading), speed * math.sin(beta - heading), 0.0, 0.0, 0.0, 0.0)
    p = _plant(velocity=velocity, heading=heading, current=CurrentParams(speed=speed, alpha=0.0, beta=beta))
    _, x = _run(p, (0.0, 0.0), 100.0, every=5.0)
    np.testing.assert_allclose(x[:, :6], np.array([velocity] * len(x)), rtol=0, atol=1e-12)
    np.testing.assert_allclose(x[-1, 6:8], [100.0 * speed * math.cos(beta), 100.0 * speed * math.sin(beta)],
                               rtol=0, atol=1e-9)
    assert x[-1, 11] == pytest.approx(heading, abs=1e-12)


@pytest.mark.parametrize(('beta_deg', 'axis', 'm', 'd', 'dq'), [(0.0, 0, P.m11, P.d11, P.d11q),
                                                                (90.0, 1, P.m22, P.d22, P.d22q)])
def test_a_current_carries_the_hull_by_its_relative_velocity_damping(beta_deg: float, axis: int, m: float, d: float,
                                                                      dq: float) -> None:
    """From rest, heading north in a 0.5 m/s current along (β = 0) or across (β = 90°) the hull: the
    slip w = V_c - u through the water obeys m ẇ = -d w - dq w², so 1/w = (1/V_c + dq/d) e^{(d/m) t} - dq/d
    and the hull speeds up to the current's velocity; no yaw (no Munk moment with one axis moving)."""
    current = CurrentParams(speed=0.5, alpha=0.0, beta=math.radians(beta_deg))
    t, x = _run(_plant(current=current), (0.0, 0.0), 60.0)
    slip = 1.0 / ((1.0 / 0.5 + dq / d) * np.exp(d / m * t) - dq / d)
    np.testing.assert_allclose(x[:, axis], 0.5 - slip, rtol=0, atol=1e-8)
    np.testing.assert_allclose(x[:, [1 - axis, 5, 11]], 0.0, atol=1e-12)
    assert x[-1, axis] > 0.499


def test_the_papers_circle_is_a_steady_turn_near_saturation() -> None:
    """The 1 m/s circle of radius 10 m (u = 1 m/s, r = 0.1 rad/s): the sway balance m11 u r = -(d22 v + d22q v|v|)
    gives the drift v, then τ_X = d11 u + d11q u² - m22 v r (87 % of 200 N) and τ_N = d33 r + d33q r² -
    (m11 - m22) u v; held by those constant thrusts, a perturbed turn settles back onto it."""
    u, r = 1.0, 0.1
    v = -_steady(P.d22, P.d22q, P.m11 * u * r)
    surge = P.d11 * u + P.d11q * u * u - P.m22 * v * r
    moment = P.d33 * r + P.d33q * r * r - (P.m11 - P.m22) * u * v
    assert (v, surge, moment) == pytest.approx((-0.1623, 174.301, -2.116), abs=1e-3)
    assert 0.85 < surge / 200.0 < 0.9
    thrust = (surge / 2.0 + moment / (2.0 * P.arm), surge / 2.0 - moment / (2.0 * P.arm))
    assert all(low <= f <= high for f, (low, high) in zip(thrust, LIMITS, strict=True))
    dynamics = model_class(VEHICLE).make_dynamics(VEHICLE)
    assert dynamics.derivatives([u, v, r, 0.0, 0.0, DEPTH, 0.0], thrust, (0.0,) * 3, (0.0,) * 6)[:3] == pytest.approx(
        (0.0, 0.0, 0.0), abs=1e-12)
    p = _plant(thrust, velocity=(0.98, -0.15, 0.0, 0.0, 0.0, 0.105))
    p.advance(thrust, 15000)                           # 150 s
    assert p.x[:3] == pytest.approx([u, v, r], abs=2e-4)


@pytest.mark.parametrize(('speed', 'stable'), [(0.5, True), (1.0, False)])
def test_straight_ahead_is_stable_only_below_the_munk_bound(speed: float, stable: bool) -> None:
    """Linearised about v = r = 0 at speed U, the sway-yaw pair is stable iff d22 d33 > m11 (m22 - m11) U²:
    below U = 0.68 m/s a sway push dies away, above it starts a turn."""
    bound = math.sqrt(P.d22 * P.d33 / (P.m11 * (P.m22 - P.m11)))
    assert bound == pytest.approx(0.682, abs=1e-3)
    half = (P.d11 * speed + P.d11q * speed * speed) / 2.0
    p = _plant((half, half), velocity=(speed, 0.01, 0.0, 0.0, 0.0, 0.0))
    p.advance((half, half), 6000)                      # 60 s
    if stable:
        assert abs(p.x[1]) < 1e-4 and abs(p.x[2]) < 1e-4 and p.x[0] == pytest.approx(speed, abs=1e-6)
    else:
        assert abs(p.x[2]) > 0.1 and abs(p.x[6]) > 1.0  # turning at > 0.1 rad/s, heading off by > 57°


def test_the_linear_damping_is_optional_and_every_derivative_must_damp() -> None:
    """Xu, Yv, Nr may be left out (0: the AUV-HM1's quadratic-only hull); a positive derivative (a
    negative added mass, damping that feeds energy in) or an unknown key is refused."""
    data = read_yaml(config_dir() / 'vehicles' / 'maritime_i.yaml', 'maritime_i')
    quadratic_only = copy.deepcopy(data)
    for key in ('Xu', 'Yv', 'Nr'):
        del quadratic_only['hydrodynamics'][key]
    lean = planar_twin_thruster.planar_design(parse_vehicle(quadratic_only, 'test'))
    assert (lean.d11, lean.d22, lean.d33, lean.d11q) == (0.0, 0.0, 0.0, P.d11q)
    for key, value, message in (('Nr', 50.0, 'hydrodynamics.Nr'), ('Yvdot', 10.0, 'hydrodynamics.Yvdot'),
                                ('Yr', -1.0, 'Yr')):
        bad = copy.deepcopy(data)
        bad['hydrodynamics'][key] = value
        with pytest.raises(ConfigError, match=message):
            parse_vehicle(bad, 'test')
