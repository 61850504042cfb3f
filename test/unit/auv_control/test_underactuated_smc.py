"""The underactuated tracking SMC (``auv_control.underactuated_smc``) on an exact model of its plant: the
paper's circle and sinusoid with a model error (and a surge disturbance), its thrust limits (22), the
boundary layer's smooth commands, and the singular cases of the desired heading (4).

The plant: the §2 model integrated by RK4 (0.01 s steps, the command held over the 0.05 s control
period), its thrusts split by ``DifferentialThrust`` within ±100 N a thruster at ±0.5 m (so
|τ_X|/2 + |τ_N| ≤ 100, inside (22)). Parameters: the small AUV of Pettersen & Egeland 1999 (IEEE TAC
44(1)), m11 = 215, m22 = 265 kg, m33 = 80 kg·m², d11 = 70, d22 = 100 kg/s, d33 = 50 N·m·s, with the
quadratic damping d11q = 100, d22q = 200 kg/m, d33q = 100 kg·m² the planar-AUV literature adds to it
(Repoulias & Papadopoulos 2007) — the set config/vehicles/maritime_i.yaml carries: 1.11 m/s at 200 N,
1 m/s at 170 N in a straight line.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pytest

from auv_control.underactuated_smc import SmcModel, UnderactuatedSmc, UnderactuatedSmcParams, sideslip
from auv_control.yaw_allocation import DifferentialThrust
from auv_dynamics.design import ThrustYawModel
from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.types import GuidanceOutput, Mode

PERIOD = 0.05
SUBSTEPS = 5
PLANT = SmcModel(m11=215.0, m22=265.0, m33=80.0, d11=70.0, d22=100.0, d33=50.0, d11q=100.0, d22q=200.0,
                 d33q=100.0)
ARM = 0.5
THRUST = 100.0
ALLOCATION = DifferentialThrust(ThrustYawModel(inertia=PLANT.m33, damping=PLANT.d33q, arm=ARM,
                                               surge_drag=PLANT.d11q, joints=('port', 'starboard')),
                                cruise_speed=0.0, k_speed=0.0, limits=((-THRUST, THRUST), (-THRUST, THRUST)))


def scaled(model: SmcModel, mass: float, damping: float) -> SmcModel:
    """The model with its masses times ``mass`` and its damping times ``damping``."""
    return SmcModel(model.m11 * mass, model.m22 * mass, model.m33 * mass, model.d11 * damping,
                    model.d22 * damping, model.d33 * damping, model.d11q * damping, model.d22q * damping,
                    model.d33q * damping)


def derivative(s: np.ndarray, tau_x: float, tau_n: float) -> np.ndarray:
    """ṡ of s = [u v r x y ψ] under §2's equations, written out here (not the law's model)."""
    u, v, r, _, _, psi = s
    m = PLANT
    return np.array([(m.m22 * v * r - m.d11 * u - m.d11q * abs(u) * u + tau_x) / m.m11,
                     (-m.m11 * u * r - m.d22 * v - m.d22q * abs(v) * v) / m.m22,
                     ((m.m11 - m.m22) * u * v - m.d33 * r - m.d33q * abs(r) * r + tau_n) / m.m33,
                     u * math.cos(psi) - v * math.sin(psi), u * math.sin(psi) + v * math.cos(psi), r])


def rk4(s: np.ndarray, tau_x: float, tau_n: float, h: float) -> np.ndarray:
    k1 = derivative(s, tau_x, tau_n)
    k2 = derivative(s + 0.5 * h * k1, tau_x, tau_n)
    k3 = derivative(s + 0.5 * h * k2, tau_x, tau_n)
    k4 = derivative(s + h * k3, tau_x, tau_n)
    return s + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def guidance(position: tuple[float, float], velocity: tuple[float, float],
             acceleration: tuple[float, float]) -> GuidanceOutput:
    """A trajectory reference (the other fields unused by the law)."""
    return GuidanceOutput(waypoint=1, mode=Mode.CTE, cross_track_error=0.0, path_heading=0.0, heading_error=0.0,
                          desired_heading=0.0, distance_to_go=0.0, reference=position, along_track=0.0, depth=0.0,
                          depth_rate=0.0, reference_velocity=velocity, reference_acceleration=acceleration)


def circle(t: float) -> GuidanceOutput:
    """x_d = 10 sin 0.1t, y_d = -10 cos 0.1t (the paper's §4.1.1)."""
    a = 0.1 * t
    return guidance((10.0 * math.sin(a), -10.0 * math.cos(a)), (math.cos(a), math.sin(a)),
                    (-0.1 * math.sin(a), 0.1 * math.cos(a)))


def sinusoid(t: float) -> GuidanceOutput:
    """x_d = 0.5t, y_d = 5 sin 0.1t (the paper's §4.1.2)."""
    return guidance((0.5 * t, 5.0 * math.sin(0.1 * t)), (0.5, 0.5 * math.cos(0.1 * t)),
                    (0.0, -0.05 * math.sin(0.1 * t)))


@dataclass(frozen=True)
class Run:
    """Per control step: time (s), position error (m), the law's τ_X, τ_N after (22) and their demands
    before it, the forces the thrusters made (N, N·m), the thrusts (N), S1, S2 and ψ_d (unwrapped)."""

    t: np.ndarray
    error: np.ndarray
    tau: np.ndarray
    demand: np.ndarray
    made: np.ndarray
    thrusts: np.ndarray
    s: np.ndarray
    psi_d: np.ndarray


def fly(params: UnderactuatedSmcParams, reference, start: tuple[float, float, float], duration: float,
        disturbance: float = 0.0) -> Run:
    """Closed loop from rest at ``start`` (x, y, ψ) for ``duration`` s, a constant surge force
    ``disturbance`` (N) on the plant; the estimate is the truth, its ψ wrapped to (-π, π]."""
    law = UnderactuatedSmc(params, ALLOCATION, PERIOD)
    n = round(duration / PERIOD)
    run = Run(np.arange(n) * PERIOD, np.empty(n), *(np.empty((n, 2)) for _ in range(5)), np.empty(n))
    s = np.array([0.0, 0.0, 0.0, *start])
    x = [0.0] * 12
    for i in range(n):
        g = reference(run.t[i])
        x[0], x[1], x[5], x[6], x[7], x[11] = s[0], s[1], s[2], s[3], s[4], wrap_angle(s[5])
        out = law.law(x, g)
        port, starboard = out.commands['port'], out.commands['starboard']
        tau_x, tau_n = ALLOCATION.forces(port, starboard)
        f = law.last_forces
        run.error[i] = math.hypot(s[3] - g.reference[0], s[4] - g.reference[1])
        run.tau[i] = f.tau_x, f.tau_n
        run.demand[i] = f.tau_x_demand, f.tau_n_demand
        run.made[i] = tau_x, tau_n
        run.thrusts[i] = port, starboard
        run.s[i] = law.surfaces.s1, law.surfaces.s2
        run.psi_d[i] = law.surfaces.psi_d
        for _ in range(SUBSTEPS):
            s = rk4(s, tau_x + disturbance, tau_n, PERIOD / SUBSTEPS)
    return run


def flips(series: np.ndarray) -> float:
    """The fraction of steps at which the increment of ``series`` changes sign (chattering: ~1)."""
    return float(np.mean(np.diff(np.sign(np.diff(series))) != 0.0))


#: the paper's circle: 10 % model error (masses +10 %, damping -10 %), k = 0.1, k1..3 = 0.5
CIRCLE = UnderactuatedSmcParams(model=scaled(PLANT, 1.1, 0.9), k=0.1, k1=0.5, k2=0.5, k3=0.5)
#: the paper's sinusoid: 5 % model error (masses -5 %, damping +5 %), k = 0.2
SINUSOID = UnderactuatedSmcParams(model=scaled(PLANT, 0.95, 1.05), k=0.2, k1=0.5, k2=0.5, k3=0.5)
CIRCLE_START = (0.0, -12.0, 0.0)


@pytest.fixture(scope='module')
def circle_run() -> Run:
    """The circle with a constant 20 N pushing forward."""
    return fly(CIRCLE, circle, CIRCLE_START, 150.0, disturbance=20.0)


@pytest.fixture(scope='module')
def head_disturbance_run() -> Run:
    """The circle with the 20 N against the motion: 1 m/s then takes 191 N of the 200 the thrusters
    make, |τ_X|/2 + |τ_N| ≤ 100 leaves 5 N·m to steer, and the vehicle's top speed, 1.04 m/s, leaves
    4 % to catch the reference up with."""
    return fly(CIRCLE, circle, CIRCLE_START, 150.0, disturbance=-20.0)


@pytest.fixture(scope='module')
def backwards_run() -> Run:
    """The circle with the vehicle pointing south at the start."""
    return fly(CIRCLE, circle, (0.0, -12.0, math.pi), 100.0, disturbance=20.0)


@pytest.fixture(scope='module')
def sinusoid_run() -> Run:
    return fly(SINUSOID, sinusoid, (0.0, 2.0, 0.0), 100.0)


def report(name: str, run: Run, after: float) -> None:
    late = run.t > after
    print(f'{name}: error {run.error[0]:.2f} m at 0 s, last above 0.5 m at {run.t[run.error > 0.5].max():.1f} s, '
          f'max {run.error[late].max():.4f} m after {after:.0f} s, {run.error[-1]:.4f} m at the end; '
          f'|τ_N| max {np.abs(run.made[:, 1]).max():.1f} N·m')


def test_circle_converges_with_model_error_and_disturbance(circle_run: Run, head_disturbance_run: Run) -> None:
    """(a) the paper's circle from (0, -12, 0), 10 % model error, 20 N on the surge, within 150 s."""
    report('circle, 20 N forward', circle_run, 80.0)
    report('circle, 20 N against', head_disturbance_run, 80.0)
    for run in (circle_run, head_disturbance_run):
        assert run.error[0] == pytest.approx(2.0)
        assert run.error[run.t > 40.0].max() < 0.5
        assert run.error[run.t > 80.0].max() < 0.02
        assert run.error[-1] < 0.005


def test_sinusoid_converges_with_model_error(sinusoid_run: Run) -> None:
    """(b) the paper's sinusoid from (0, 2, 0), 5 % model error, k = 0.2, within 100 s."""
    report('sinusoid', sinusoid_run, 50.0)
    assert sinusoid_run.error[0] == pytest.approx(2.0)
    assert sinusoid_run.error[sinusoid_run.t > 20.0].max() < 0.1
    assert sinusoid_run.error[sinusoid_run.t > 50.0].max() < 0.01
    assert sinusoid_run.error[-1] < 0.005


def test_limits_hold_and_the_layer_keeps_the_commands_smooth(circle_run: Run, backwards_run: Run,
                                                             sinusoid_run: Run) -> None:
    """(c) (22) and the thrusters' limits never exceeded, though the starts ask for more; once converged
    both surfaces stay inside their layers and the commands do not switch — as they do with a layer
    so thin that sat() is sgn()."""
    for run in (circle_run, backwards_run, sinusoid_run):
        assert np.all(np.abs(run.tau[:, 0]) <= 200.0) and np.all(np.abs(run.tau[:, 1]) <= 100.0)
        assert np.all(np.abs(run.thrusts) <= THRUST)
        assert np.all(np.abs(run.made[:, 0]) / 2.0 + np.abs(run.made[:, 1]) <= THRUST * (1.0 + 1e-12))
    early = backwards_run.t < 10.0
    assert np.abs(backwards_run.demand[early, 0]).max() > 200.0 and np.abs(backwards_run.demand[early, 1]).max() > 100.0
    assert np.any(circle_run.made[circle_run.t < 20.0, 0] < circle_run.tau[circle_run.t < 20.0, 0] - 1.0)
    for run, layers in ((circle_run, CIRCLE), (sinusoid_run, SINUSOID)):
        late = run.t > 60.0
        assert np.abs(run.s[late, 0]).max() < layers.surge_layer
        assert np.abs(run.s[late, 1]).max() < layers.yaw_layer
        assert flips(run.made[late, 0]) < 0.05 and flips(run.made[late, 1]) < 0.05
    thin = fly(replace(CIRCLE, surge_layer=1e-4, yaw_layer=1e-4), circle, CIRCLE_START, 100.0, disturbance=20.0)
    late = thin.t > 60.0
    print(f'flips after 60 s: layers {flips(circle_run.made[circle_run.t > 60.0, 1]):.3f}, '
          f'sgn-like {flips(thin.made[late, 1]):.3f}')
    assert flips(thin.made[late, 1]) > 0.3


def test_anti_windup_lets_a_start_heading_backwards_recover(backwards_run: Run) -> None:
    """The circle started pointing south, away from the reference: both forces spend the first seconds
    on their limits (the yaw-priority split gives the surge up), and the integrals held there do not
    overshoot the turn and the catch-up afterwards (integrating through it leaves 1.5 m after 60 s)."""
    report('circle, starting backwards', backwards_run, 60.0)
    assert backwards_run.error[backwards_run.t > 60.0].max() < 0.3


def at_rest(north: float, east: float, psi: float) -> list[float]:
    x = [0.0] * 12
    x[6], x[7], x[11] = north, east, psi
    return x


def test_desired_heading_is_finite_in_the_singular_cases_of_4(circle_run: Run) -> None:
    """(d) zero reference velocity (on the reference point: no direction; the present heading held),
    NaN derivatives, ẋ_d = 0, u = 0 with sway; and ψ_d continuous round the circle though ψ wraps."""
    law = UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD)
    still = guidance((3.0, 4.0), (0.0, 0.0), (0.0, 0.0))
    for _ in range(3):
        forces = law.forces(at_rest(3.0, 4.0, 2.5), still)
        assert all(map(math.isfinite, forces[:2]))
        assert law.surfaces.psi_d == pytest.approx(2.5) and law.surfaces.psi_d_rate == 0.0
    law.forces(at_rest(3.0, 4.0, -1.0), still)
    assert law.surfaces.psi_d == pytest.approx(2.5)   # held, not the new heading
    nan = guidance((3.0, 4.0), (math.nan, math.nan), (math.nan, math.nan))
    assert all(map(math.isfinite, UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD).forces(at_rest(3.0, 4.0, 0.3), nan)[:2]))
    for east_rate, heading in ((0.5, math.pi / 2.0), (-0.5, -math.pi / 2.0)):
        fresh = UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD)
        fresh.forces(at_rest(0.0, 0.0, 0.0), guidance((0.0, 0.0), (0.0, east_rate), (0.0, 0.0)))
        assert fresh.surfaces.psi_d == pytest.approx(heading)
    assert sideslip(0.0, 0.0, CIRCLE.min_surge) == 0.0
    assert sideslip(0.0, 0.01, CIRCLE.min_surge) == pytest.approx(math.atan(0.01 / (CIRCLE.min_surge / 2.0)))
    edge = CIRCLE.min_surge
    assert sideslip(edge * (1.0 - 1e-9), 0.05, edge) == pytest.approx(sideslip(edge, 0.05, edge))
    assert sideslip(0.0, 50.0, CIRCLE.min_surge) == pytest.approx(math.pi / 2.0, abs=0.01)
    assert sideslip(0.0, -50.0, CIRCLE.min_surge) == pytest.approx(-math.pi / 2.0, abs=0.01)
    assert sideslip(1.0, 0.2, CIRCLE.min_surge) == pytest.approx(math.atan(0.2), rel=1e-12)   # exact in motion
    moving = UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD)
    x = at_rest(0.0, -10.0, 0.0)
    x[1] = 0.3   # sway at u = 0
    assert all(map(math.isfinite, moving.forces(x, circle(0.0))[:2]))
    assert abs(moving.surfaces.psi_d) < math.pi / 2.0
    assert np.abs(np.diff(circle_run.psi_d)).max() < 0.05
    assert circle_run.psi_d[-1] - circle_run.psi_d[0] > 2.0 * 2.0 * math.pi


def test_forces_then_allocate_is_the_law() -> None:
    """The obstacle layer's split: law = allocate(forces); a changed pair is clipped by (22) again, split
    with yaw priority, and reported infeasible when either cut it."""
    one, two = UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD), UnderactuatedSmc(CIRCLE, ALLOCATION, PERIOD)
    x = at_rest(0.0, -12.0, 0.0)
    for t in (0.0, 0.05, 0.1):
        assert one.law(x, circle(t)) == two.allocate(*two.forces(x, circle(t)))
    changed = two.allocate(10.0, 150.0)   # τ_N clipped to 100 N·m, which takes all of both thrusters
    assert ALLOCATION.forces(*changed.commands.values()) == pytest.approx((0.0, 100.0))
    assert not changed.diagnostics.feasible
    assert two.allocate(10.0, 20.0).diagnostics.feasible


def test_parameters_are_checked() -> None:
    with pytest.raises(ValueError, match='m22 > m11'):
        UnderactuatedSmcParams(model=replace(PLANT, m22=PLANT.m11))
    with pytest.raises(ValueError, match='k3'):
        UnderactuatedSmcParams(model=PLANT, k3=0.0)
    with pytest.raises(ValueError, match='damping'):
        replace(PLANT, d22=-1.0)
