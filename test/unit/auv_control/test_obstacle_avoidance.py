"""Obstacle avoidance after the underactuated-vehicle SMC tracking paper (§3.3, §5.2): the time
functions of its references and obstacles, the world's obstacles and the range-limited sensor,
the hybrid avoidance decisions on hand-made geometry, and closed loops of a unicycle-like 3-DOF
vehicle (written here, with a simple tracking law standing in for the paper's SMC) in the
paper's static and moving-obstacle situations."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from auv_control.obstacle_avoidance import (
    AvoidanceMode,
    AvoidanceOutput,
    AvoidanceParams,
    ObstacleAvoidance,
    Sighting,
    sight,
    static_force,
    turn_side,
)
from auv_dynamics.obstacles import ObstacleField, ObstacleSensor, ObstacleSensorParams, ObstacleSpec
from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.mission import Point
from auv_msgs_py.trajectory import Motion, PlanarMotion, Sinusoid
from auv_msgs_py.types import Obstacle

Mode = AvoidanceMode

# --- the paper's paths (x north, y east) ------------------------------------------------------

CIRCLE = PlanarMotion(Motion(sinusoids=(Sinusoid(10.0, 0.1),)), Motion(sinusoids=(Sinusoid(10.0, 0.1, -math.pi / 2),)))
SINUSOID = PlanarMotion(Motion(rate=0.5), Motion(sinusoids=(Sinusoid(5.0, 0.1),)))
LINE = PlanarMotion(Motion(rate=0.5), Motion())
CROSSING = PlanarMotion(Motion(14.0, -0.2), Motion(6.0, -0.1))
WAVING = PlanarMotion(Motion(rate=0.5), Motion(4.0, 0.0, (Sinusoid(1.0, 0.2),)))
PATHS = (CIRCLE, SINUSOID, LINE, CROSSING, WAVING,
         PlanarMotion(Motion(-1.0, 0.3, (Sinusoid(2.0, 0.7, 0.4), Sinusoid(0.5, 1.9, -2.0))), Motion(3.0)))


def test_the_papers_paths_have_their_closed_forms() -> None:
    for t in (0.0, 3.7, 27.0, 150.0):
        assert CIRCLE.position(t) == pytest.approx((10 * math.sin(0.1 * t), -10 * math.cos(0.1 * t)), abs=1e-12)
        assert CIRCLE.velocity(t) == pytest.approx((math.cos(0.1 * t), math.sin(0.1 * t)), abs=1e-12)
        assert SINUSOID.position(t) == pytest.approx((0.5 * t, 5 * math.sin(0.1 * t)), abs=1e-12)
        assert CROSSING.position(t) == pytest.approx((14 - 0.2 * t, 6 - 0.1 * t), abs=1e-12)
        assert CROSSING.velocity(t) == (-0.2, -0.1)
        assert CROSSING.acceleration(t) == CROSSING.jerk(t) == (0.0, 0.0)
        assert WAVING.position(t) == pytest.approx((0.5 * t, 4 + math.sin(0.2 * t)), abs=1e-12)
        assert WAVING.jerk(t) == pytest.approx((0.0, -0.008 * math.cos(0.2 * t)), abs=1e-15)


@pytest.mark.parametrize('path', PATHS)
def test_each_derivative_is_the_finite_difference_of_the_one_below(path: PlanarMotion) -> None:
    h = 1e-4
    orders = (path.position, path.velocity, path.acceleration, path.jerk)
    for t in (0.0, 1.3, 17.2, 88.8):
        for below, above in itertools.pairwise(orders):
            fd = tuple((p - m) / (2 * h) for p, m in zip(below(t + h), below(t - h), strict=True))
            assert above(t) == pytest.approx(fd, rel=1e-6, abs=1e-8)


@pytest.mark.parametrize(('make', 'message'), [
    (lambda: Motion(offset=math.nan), 'Motion.offset must be a finite number'),
    (lambda: Motion(rate=math.inf), 'Motion.rate must be a finite number'),
    (lambda: Motion(rate='0.5'), 'Motion.rate must be a finite number'),
    (lambda: Motion(offset=True), 'Motion.offset must be a finite number'),
    (lambda: Motion(sinusoids=[Sinusoid(1.0, 0.1)]), 'Motion.sinusoids must be a tuple of Sinusoid'),
    (lambda: Motion(sinusoids=((1.0, 0.1, 0.0),)), 'Motion.sinusoids must be a tuple of Sinusoid'),
    (lambda: Sinusoid(1.0, -0.1), 'Sinusoid.omega must be ≥ 0'),
    (lambda: Sinusoid(math.nan, 0.1), 'Sinusoid.amplitude must be a finite number'),
    (lambda: Sinusoid(1.0, 0.1, math.inf), 'Sinusoid.phase must be a finite number'),
    (lambda: PlanarMotion(Motion(), (0.0, 1.0)), 'PlanarMotion.east must be a Motion'),
    (lambda: Motion().at(math.nan), 'Motion.at.t must be a finite number'),
    (lambda: Motion().at(1.0, 4), 'order must be an integer in 0..3'),
    (lambda: Motion().at(1.0, 1.0), 'order must be an integer in 0..3'),
])
def test_bad_motions_are_refused_by_name(make: Callable[[], object], message: str) -> None:
    with pytest.raises(ValueError, match=message):
        make()


# --- the world's obstacles and the vehicle's sensor -------------------------------------------


def test_the_field_moves_each_obstacle_on_its_motion() -> None:
    field = ObstacleField((ObstacleSpec(7, 1.5, CROSSING), ObstacleSpec(2, 0.5, PlanarMotion(Motion(4.0), Motion()))))
    assert field.at(10.0) == (Obstacle(7, 12.0, 5.0, 1.5, -0.2, -0.1), Obstacle(2, 4.0, 0.0, 0.5, 0.0, 0.0))
    with pytest.raises(ValueError, match='ids must be unique'):
        ObstacleField((ObstacleSpec(1, 1.0, LINE), ObstacleSpec(1, 2.0, CROSSING)))
    with pytest.raises(ValueError, match=r'ObstacleSpec.radius must be a finite number > 0'):
        ObstacleSpec(1, 0.0, LINE)


def test_the_sensor_sees_only_what_is_within_its_range_of_the_surface() -> None:
    sensor = ObstacleSensor(ObstacleSensorParams(range=5.0), np.random.default_rng(0))
    near = Obstacle(1, 6.9, 0.0, 2.0, 0.1, 0.2)      # surface 4.9 m away
    far = Obstacle(2, 0.0, -7.1, 2.0)                 # surface 5.1 m away
    around = Obstacle(3, 0.5, 0.5, 1.0)               # the vehicle is inside it
    assert sensor.sense((near, far, around), 0.0, 0.0) == (near, around)   # σ = 0: exact
    assert sensor.sense((near, far, around), 0.0, -2.0) == (far, around)   # near is now 5.18 m off
    assert sensor.sense((near,), 20.0, 20.0) == ()


def test_sensor_noise_is_seeded_and_has_its_sigma() -> None:
    params = ObstacleSensorParams(range=50.0, position_sigma=0.3, velocity_sigma=0.05)
    truth = (Obstacle(1, 10.0, 2.0, 1.0, 0.5, 0.0), Obstacle(2, -3.0, 4.0, 0.5))

    def readings(seed: int, n: int) -> list[tuple[Obstacle, ...]]:
        sensor = ObstacleSensor(params, np.random.default_rng(seed))
        return [sensor.sense(truth, 0.0, 0.0) for _ in range(n)]

    assert readings(3, 50) == readings(3, 50)
    assert readings(3, 50) != readings(4, 50)
    samples = readings(5, 2000)
    north = np.array([r[0].north for r in samples])
    v_north, v_east = np.array([r[0].v_north for r in samples]), np.array([r[1].v_east for r in samples])
    assert abs(north.mean() - 10.0) < 0.03 and north.std() == pytest.approx(0.3, rel=0.08)
    assert abs(v_north.mean() - 0.5) < 0.005 and v_north.std() == pytest.approx(0.05, rel=0.08)
    assert abs(v_east.mean()) < 0.005 and v_east.std() == pytest.approx(0.05, rel=0.08)
    assert {r[0].radius for r in samples} == {1.0} and {r[1].id for r in samples} == {2}


@pytest.mark.parametrize(('field', 'value'), [('range', 0.0), ('position_sigma', -0.1), ('velocity_sigma', math.nan),
                                              ('rate', math.inf)])
def test_bad_sensor_params_are_refused_by_name(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=f'ObstacleSensorParams.{field}'):
        ObstacleSensorParams(**{field: value})


# --- avoidance decisions on hand-made geometry ---------------------------------------------------

P = AvoidanceParams()                       # the paper's a = 40, b = 2, k4 = 1, d_min = 2, k5 = 10, d1_min = 3
TAU_X, TAU_N = 80.0, 12.0                   # what the tracking law asks


def estimate(north: float = 0.0, east: float = 0.0, psi: float = 0.0, u: float = 0.5) -> list[float]:
    """The 12-state [u v w p q r N E D φ θ ψ]."""
    x = [0.0] * 12
    x[0], x[6], x[7], x[11] = u, north, east, psi
    return x


def at_bearing(bearing_deg: float, clearance: float, radius: float = 0.5, course_deg: float | None = None,
               speed: float = 0.3, oid: int = 1) -> Obstacle:
    """An obstacle seen from a vehicle at the origin heading north: bearing (° from north, + east),
    surface clearance (m) and, when moving, its course (°) and speed."""
    r = clearance + radius + P.vehicle_radius
    b = math.radians(bearing_deg)
    v = (0.0, 0.0) if course_deg is None else (speed * math.cos(math.radians(course_deg)),
                                               speed * math.sin(math.radians(course_deg)))
    return Obstacle(oid, r * math.cos(b), r * math.sin(b), radius, *v)


def avoid(*obstacles: Obstacle, seed: int = 0, x: list[float] | None = None) -> AvoidanceOutput:
    return ObstacleAvoidance(P, np.random.default_rng(seed)).update(x or estimate(), obstacles, TAU_X, TAU_N)


def test_the_geometry_of_one_sighting() -> None:
    s = sight(Obstacle(1, 3.0, 3.0, 1.0, 0.0, -0.4), 0.0, 0.0, 0.0, P)   # NE, moving west
    assert s.moving and s.clearance == pytest.approx(math.hypot(3, 3) - 1.0 - P.vehicle_radius)
    assert math.degrees(s.theta1) == pytest.approx(45.0)
    assert math.degrees(s.theta2) == pytest.approx(45.0)        # from the LOS back to the vehicle (225°) to 270°
    assert math.degrees(s.theta_m) == pytest.approx(90.0)       # the rays meet at a right angle
    still = sight(Obstacle(2, -1.0, 1.0, 0.5, 0.01, 0.0), 0.0, 0.0, math.radians(90.0), P)
    assert not still.moving and math.degrees(still.theta1) == pytest.approx(45.0) and still.theta2 == 0.0


@pytest.mark.parametrize('bearing', [20.0, -20.0, 60.0, -85.0])
def test_a_static_obstacle_ahead_within_d_min_turns_the_bow_away(bearing: float) -> None:
    out = avoid(at_bearing(bearing, 1.2))
    force = P.a * (P.d_min - 1.2) + P.b * (math.pi / 2 - math.radians(abs(bearing)))   # (23)
    assert out.mode is Mode.STATIC and out.obstacle == 1
    assert out.tau_x == TAU_X                                                           # (25)
    assert out.tau_n == pytest.approx(TAU_N - math.copysign(P.k4 * force, bearing))     # (26): to port for + θ_r


def test_the_static_force_is_linear_in_the_distance_and_the_bearing() -> None:
    assert static_force(0.5, 0.3, P) - static_force(1.5, 0.3, P) == pytest.approx(P.a)
    assert static_force(1.0, 0.1, P) - static_force(1.0, 0.6, P) == pytest.approx(0.5 * P.b)
    assert static_force(P.d_min, math.pi / 2, P) == 0.0


@pytest.mark.parametrize('obstacle', [at_bearing(0.0, P.d_min + 0.01), at_bearing(30.0, 5.0),
                                      at_bearing(95.0, 0.5), at_bearing(-179.0, 0.2)],
                         ids=['just-outside-d_min', 'far', 'abaft-the-beam', 'astern'])
def test_a_static_obstacle_outside_d_min_or_behind_changes_nothing(obstacle: Obstacle) -> None:
    assert avoid(obstacle) == AvoidanceOutput(TAU_X, TAU_N, Mode.TRACK)
    assert avoid() == AvoidanceOutput(TAU_X, TAU_N, Mode.TRACK)


def test_dead_ahead_the_random_moment_picks_a_side_by_seed_reproducibly() -> None:
    ahead = at_bearing(0.0, 1.0)
    magnitude = P.k4 * static_force(1.0, 0.0, P)
    moments = [avoid(ahead, seed=seed).tau_n - TAU_N for seed in range(20)]
    assert {round(m, 9) for m in moments} == {round(magnitude, 9), round(-magnitude, 9)}
    assert moments == [avoid(ahead, seed=seed).tau_n - TAU_N for seed in range(20)]
    # the side drawn for an obstacle is kept while it stays ahead within the band ...
    layer = ObstacleAvoidance(P, np.random.default_rng(1))
    first = layer.update(estimate(), (ahead,), TAU_X, TAU_N).tau_n
    slightly = at_bearing(math.degrees(P.symmetry_band) / 2, 0.9)
    assert all(math.copysign(1, layer.update(estimate(), (ahead if k % 2 else slightly,), TAU_X, TAU_N).tau_n - TAU_N)
               == math.copysign(1, first - TAU_N) for k in range(10))
    # ... and out of the band the bearing decides, whatever was drawn
    assert layer.update(estimate(), (at_bearing(10.0, 0.9),), TAU_X, TAU_N).tau_n < TAU_N
    assert layer.update(estimate(), (at_bearing(-10.0, 0.9),), TAU_X, TAU_N).tau_n > TAU_N


def test_the_nearest_static_obstacle_is_the_one_avoided() -> None:
    out = avoid(at_bearing(30.0, 1.5, oid=1), at_bearing(-30.0, 0.5, oid=2), at_bearing(120.0, 0.1, oid=3))
    assert out.mode is Mode.STATIC and out.obstacle == 2 and out.tau_n > TAU_N


@pytest.mark.parametrize(('bearing', 'course', 'mode'), [
    (-45.0, 90.0, Mode.STOP),     # ahead to port, crossing to starboard ahead of the bow
    (45.0, -90.0, Mode.STOP),     # ahead to starboard, crossing to port
    (-30.0, 60.0, Mode.STOP),
    (30.0, -160.0, Mode.LEFT),    # ahead to starboard, coming down the starboard side (θ₂ < 0)
    (-30.0, 160.0, Mode.RIGHT),   # the mirror image
    (20.0, -140.0, Mode.RIGHT),   # to starboard, about to cross the bow at a shallow angle (θ₂ > 0): pass astern
    (-20.0, 140.0, Mode.LEFT),
    (10.0, 185.0, Mode.LEFT),     # nearly head-on, to pass close down the starboard side
])
def test_a_moving_obstacle_within_d1_min_is_turned_from_or_waited_for(bearing: float, course: float,
                                                                       mode: Mode) -> None:
    x = estimate(u=0.6)
    out = avoid(at_bearing(bearing, 1.5, course_deg=course), x=x)
    assert out.mode is mode and out.obstacle == 1
    if mode is Mode.STOP:
        assert (out.tau_x, out.tau_n) == (-P.brake_gain * 0.6, 0.0)
    else:
        s = sight(at_bearing(bearing, 1.5, course_deg=course), 0.0, 0.0, 0.0, P)
        force = P.a * (P.d1_min - 1.5) + P.b * (math.pi / 2 - abs(s.theta_m))               # (27)
        assert out.tau_x == TAU_X
        assert out.tau_n == pytest.approx(P.k5 * force * (-1 if mode is Mode.LEFT else 1))  # (28): no tracking τ_N


@pytest.mark.parametrize(('bearing', 'clearance', 'course'), [
    (45.0, P.d1_min + 0.05, -90.0),   # crossing, but not yet within d1_min
    (10.0, 1.0, 5.0),                 # ahead, moving away between the heading and the line of sight: passed
    (150.0, 1.0, 160.0),              # astern, moving away
    (170.0, 1.0, -10.0),              # overtaking from astern: nothing to do ahead
])
def test_a_moving_obstacle_that_is_far_or_past_changes_nothing(bearing: float, clearance: float,
                                                                course: float) -> None:
    assert avoid(at_bearing(bearing, clearance, course_deg=course)) == AvoidanceOutput(TAU_X, TAU_N, Mode.TRACK)


def test_straight_at_the_vehicle_it_turns_away_from_the_obstacles_side() -> None:
    def head_on(theta1: float) -> Sighting:
        return Sighting(Obstacle(1, 2.0, 0.0, 0.5, -0.3, 0.0), True, 1.0, theta1, 0.0, theta1)

    assert turn_side(head_on(0.2)) is turn_side(head_on(0.0)) is Mode.LEFT
    assert turn_side(head_on(-0.2)) is Mode.RIGHT


def test_an_encounter_keeps_its_side_and_ends_when_the_obstacle_has_passed() -> None:
    layer = ObstacleAvoidance(P, np.random.default_rng(0))

    def step(obstacle: Obstacle) -> AvoidanceOutput:
        return layer.update(estimate(), (obstacle,), TAU_X, TAU_N)

    assert step(at_bearing(30.0, 1.5, course_deg=-160.0)).mode is Mode.LEFT
    assert step(at_bearing(20.0, 1.2, course_deg=-140.0)).mode is Mode.LEFT      # alone it would be RIGHT
    assert step(at_bearing(40.0, 1.0, course_deg=-60.0)).mode is Mode.STOP       # |θ_m| ≥ π/2 now
    assert step(at_bearing(100.0, 1.0, course_deg=-160.0)).mode is Mode.LEFT     # kept, though abaft the beam
    passed = at_bearing(-175.0, 1.0, course_deg=-160.0)                        # astern now: |θ_m| ≥ π
    assert step(passed) == AvoidanceOutput(TAU_X, TAU_N, Mode.TRACK)
    assert step(at_bearing(20.0, 1.2, course_deg=-140.0)).mode is Mode.RIGHT     # a new encounter chooses anew


def test_while_turning_from_a_moving_obstacle_a_static_one_still_pushes() -> None:
    moving = at_bearing(30.0, 1.5, course_deg=-160.0, oid=1)
    alone, both = avoid(moving), avoid(moving, at_bearing(-40.0, 1.0, oid=2))
    assert alone.mode is both.mode is Mode.LEFT and both.obstacle == 1
    assert both.tau_n - alone.tau_n == pytest.approx(P.k4 * static_force(1.0, math.radians(-40.0), P))


@pytest.mark.parametrize(('field', 'value'), [('a', -1.0), ('d_min', 0.0), ('d1_min', math.nan), ('k5', math.inf)])
def test_bad_avoidance_params_are_refused_by_name(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=f'AvoidanceParams.{field}'):
        AvoidanceParams(**{field: value})


# --- closed loops: a unicycle-like 3-DOF vehicle and a stand-in tracking law ----------------------

MASS, X_U, INERTIA, N_R = 80.0, 60.0, 20.0, 30.0    # kg, N·s/m, kg·m², N·m·s
TAU_X_MAX, TAU_N_MAX = 200.0, 100.0                 # the paper's saturation (22)
DT = 0.05
Reference = Callable[[float], tuple[Point, Point]]


def stand_in_tracking(x: list[float], position: Point, velocity: Point) -> tuple[float, float]:
    """Steer for ṗ_d + 0.5 (p_d − p), speed at most 1 m/s (not the paper's SMC: someone else writes that)."""
    u, r, psi = x[0], x[5], x[11]
    cn, ce = velocity[0] + 0.5 * (position[0] - x[6]), velocity[1] + 0.5 * (position[1] - x[7])
    speed = min(math.hypot(cn, ce), 1.0)
    return (MASS * (speed - u) + X_U * u,
            INERTIA * (wrap_angle(math.atan2(ce, cn) - psi) - 2.0 * r) + N_R * r)


@dataclass(frozen=True)
class Step:
    t: float
    north: float
    east: float
    mode: AvoidanceMode
    obstacle: int | None
    clearance: float     # to the nearest true obstacle surface, m
    error: float         # distance to the reference, m


def fly(reference: Reference, field: ObstacleField, start: tuple[float, float, float], duration: float,
        params: AvoidanceParams, seed: int = 0, sigma: float = 0.02, sees: bool = True) -> list[Step]:
    """m u̇ = τ_X − X_u u,  I ṙ = τ_N − N_r r,  Ṅ = u cos ψ,  Ė = u sin ψ,  ψ̇ = r (Euler, 0.05 s)."""
    sensor_rng, avoidance_rng = (np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(2))
    sensor = ObstacleSensor(ObstacleSensorParams(range=6.0, position_sigma=sigma, velocity_sigma=sigma), sensor_rng)
    layer = ObstacleAvoidance(params, avoidance_rng)
    x = estimate(*start, u=0.0)
    log = []
    for k in range(round(duration / DT)):
        t = k * DT
        position, velocity = reference(t)
        truth = field.at(t)
        seen = sensor.sense(truth, x[6], x[7]) if sees else ()
        out = layer.update(x, seen, *stand_in_tracking(x, position, velocity))
        tau_x = max(-TAU_X_MAX, min(TAU_X_MAX, out.tau_x))
        tau_n = max(-TAU_N_MAX, min(TAU_N_MAX, out.tau_n))
        clearance = min(math.hypot(o.north - x[6], o.east - x[7]) - o.radius - params.vehicle_radius for o in truth)
        log.append(Step(t, x[6], x[7], out.mode, out.obstacle, clearance, math.dist(position, (x[6], x[7]))))
        u, r, psi = x[0], x[5], x[11]
        x[0] += DT * (tau_x - X_U * u) / MASS
        x[5] += DT * (tau_n - N_R * r) / INERTIA
        x[6] += DT * u * math.cos(psi)
        x[7] += DT * u * math.sin(psi)
        x[11] = wrap_angle(psi + DT * r)
    return log


def on(path: PlanarMotion) -> Reference:
    return lambda t: (path.position(t), path.velocity(t))


#: the paper's static run: a closed piecewise line at 0.5 m/s through its obstacles obs1 (5, 4) and obs2 (4, 0)
#: (the route and the 0.5 m radii are ours: the paper gives neither)
SQUARE = ((0.0, 0.0), (8.0, 0.0), (8.0, 4.0), (0.0, 4.0), (0.0, 0.0))


def square(t: float) -> tuple[Point, Point]:
    s = 0.5 * t
    for a, b in itertools.pairwise(SQUARE):
        length = math.dist(a, b)
        if s <= length:
            un, ue = (b[0] - a[0]) / length, (b[1] - a[1]) / length
            return (a[0] + s * un, a[1] + s * ue), (0.5 * un, 0.5 * ue)
        s -= length
    return SQUARE[-1], (0.0, 0.0)


def still(oid: int, north: float, east: float, radius: float) -> ObstacleSpec:
    return ObstacleSpec(oid, radius, PlanarMotion(Motion(north), Motion(east)))


STATIC_FIELD = ObstacleField((still(1, 5.0, 4.0, 0.5), still(2, 4.0, 0.0, 0.5)))
STATIC_PARAMS = AvoidanceParams(k4=1.0, a=40.0, b=2.0, d_min=2.0)


def episodes(log: list[Step], mode: AvoidanceMode, gap: float) -> int:
    """How many separate stretches of ``mode`` (a gap shorter than ``gap`` s joins two)."""
    times = [s.t for s in log if s.mode is mode]
    return sum(1 for a, b in zip([-math.inf, *times], times, strict=False) if b - a > gap)


def test_the_papers_static_run_never_enters_an_obstacle_for_any_seed() -> None:
    for seed in range(20):
        log = fly(square, STATIC_FIELD, (-1.0, 0.5, 0.0), 56.0, STATIC_PARAMS, seed=seed)
        assert min(s.clearance for s in log) > 0.3, seed
        assert {s.mode for s in log} == {Mode.TRACK, Mode.STATIC}, seed
        assert 2 in {s.obstacle for s in log if s.t < 15.0}, seed        # obs2 on the first leg ...
        assert {s.obstacle for s in log if s.t > 15.0} == {None, 1}, seed  # ... obs1 on the third
        assert log[-1].error < 0.3 and log[-1].mode is Mode.TRACK, seed
    blind = fly(square, STATIC_FIELD, (-1.0, 0.5, 0.0), 56.0, STATIC_PARAMS, sees=False)
    assert min(s.clearance for s in blind) < -0.5            # without the layer the vehicle goes through both


def test_head_on_at_a_static_obstacle_the_seed_picks_the_side_of_the_pass() -> None:
    field = ObstacleField((still(1, 6.0, 0.0, 0.5),))

    def side(seed: int) -> float:
        log = fly(on(LINE), field, (0.0, 0.0, 0.0), 30.0, STATIC_PARAMS, seed=seed, sigma=0.0)
        assert min(s.clearance for s in log) > 0.3 and log[-1].error < 0.1
        return min(log, key=lambda s: abs(s.north - 6.0)).east

    sides = [side(seed) for seed in range(8)]
    assert min(sides) < -1.0 and max(sides) > 1.0
    assert side(5) == sides[5]


def first(log: list[Step], mode: AvoidanceMode, after: float) -> float:
    return next(s.t for s in log if s.mode is mode and s.t > after)


def test_sinusoid_with_an_obstacle_on_its_axis_stops_and_waits() -> None:
    field = ObstacleField((ObstacleSpec(1, 0.2, LINE),))
    log = fly(on(SINUSOID), field, (0.0, 2.0, 0.0), 100.0, AvoidanceParams(k5=1.0, d1_min=2.0))
    assert 25.0 < first(log, Mode.STOP, after=10.0) < 28.0             # the paper: 27 s
    assert {s.mode for s in log} == {Mode.TRACK, Mode.STOP}
    assert min(s.clearance for s in log) > 1.0
    assert episodes(log, Mode.STOP, gap=10.0) == 4                    # at the start, then each time the paths meet
    assert min(s.error for s in log if 40.0 < s.t < 55.0) < 0.3      # and tracks again in between


def test_line_with_an_obstacle_coming_from_starboard_turns_left() -> None:
    field = ObstacleField((ObstacleSpec(1, 2.0, CROSSING),))
    log = fly(on(LINE), field, (0.0, 0.0, 0.0), 60.0, AvoidanceParams(k5=10.0, d1_min=3.0))
    avoiding = next(s for s in log if s.mode is not Mode.TRACK)
    assert avoiding.mode is Mode.LEFT and 15.2 < avoiding.t < 16.4     # the paper: 15.7 s
    assert min(s.east for s in log) < -1.0 and max(s.east for s in log if s.t < 20.0) < 0.01   # to port
    assert min(s.clearance for s in log) > 2.0
    assert all(s.mode is Mode.TRACK for s in log if s.t > 30.0) and log[-1].error < 0.05


def test_line_with_a_waving_obstacle_alongside_keeps_clear_and_on_the_line() -> None:
    field = ObstacleField((ObstacleSpec(1, 2.0, WAVING),))
    log = fly(on(LINE), field, (0.0, 0.0, 0.0), 60.0, AvoidanceParams(k5=10.0, d1_min=3.0))
    assert {s.mode for s in log} == {Mode.TRACK, Mode.STOP}           # it waits when the obstacle swings in
    assert min(s.clearance for s in log) > 1.5
    assert max(abs(s.east) for s in log) < 0.01
