"""Physics of the NPS AUV II plant core (Healey & Lienard 1993)."""

from __future__ import annotations

import gc
import math
import sys
from dataclasses import replace

import numpy as np
import pytest

from auv_config.scenario import load_scenario
from auv_config.vehicles import load_vehicle
from auv_config.world import world_config
from auv_dynamics.current import CurrentParams
from auv_dynamics.nps_auv2 import make_dynamics, mass_matrix
from auv_dynamics.plant import InitialState, Plant
from auv_dynamics.world import World

_NPS = load_vehicle('nps_auv2')
#: exactly neutral (W = B to the last bit), so "at rest stays at rest" can be asserted tightly
VEHICLE = replace(_NPS, rigid_body=replace(_NPS.rigid_body, buoyancy=_NPS.rigid_body.mass * _NPS.rigid_body.g))


def _plant(velocity=(0.0,) * 6, n=0.0, depth=30.0, current=None) -> Plant:
    from auv_dynamics.current import Current

    cur = Current(current, 0.01, np.random.default_rng(0)) if current else None
    return Plant(VEHICLE, 0.01, InitialState((0.0, 0.0, depth), (0.0, 0.0, 0.0), velocity, (0, 0, 0, n)), cur)


def test_mass_matrix_is_symmetric_positive_definite() -> None:
    m = mass_matrix(VEHICLE)
    assert np.all(np.linalg.eigvalsh((m + m.T) / 2) > 0)
    assert m[0, 0] == pytest.approx(VEHICLE.rigid_body.mass + 0.5 * 1025 * 5.3**3 * 7.6e-3)


def test_zero_input_neutral_buoyancy_stays_at_rest() -> None:
    p = _plant()
    p.advance((0.0, 0.0, 0.0, 0.0), 6000)
    assert max(abs(v) for v in p.x[:6]) < 1e-9
    assert p.x[6:9] == pytest.approx([0.0, 0.0, 30.0], abs=1e-9)


@pytest.mark.parametrize('n', [50.0, 100.0, 150.0])
def test_steady_surge_speed_follows_propeller_speed(n: float) -> None:
    """Healey & Lienard's propeller law η = 0.012 n/u balances drag at η = 1: u_ss = 0.012 n."""
    p = _plant(velocity=(0.9 * 0.012 * n, 0, 0, 0, 0, 0), n=n)
    p.advance((0.0, 0.0, 0.0, n), 60000)  # 600 s: several surge time constants
    assert p.x[0] == pytest.approx(0.012 * n, rel=2e-3)


def _turning_diameter(rudder_deg: float, n: float = 125.0) -> tuple[float, float]:
    """Steady turning diameter D = 2U/|r| once the turn has settled, and the yaw rate r."""
    p = _plant(velocity=(0.012 * n, 0, 0, 0, 0, 0), n=n)
    p.advance((math.radians(rudder_deg), 0.0, 0.0, n), 40000)  # 400 s to settle
    u, v, _, _, _, r = p.x[:6]
    r0 = r
    p.advance((math.radians(rudder_deg), 0.0, 0.0, n), 1000)
    assert p.x[5] == pytest.approx(r0, rel=1e-3)  # steady
    return 2.0 * math.hypot(u, v) / abs(r), r


def test_small_rudder_turn_matches_linear_theory() -> None:
    """Steady turn of the linear sway-yaw model with Healey & Lienard's derivatives:
    r'/δ = -(Y_v N_δ - N_v Y_δ) / (Y_v N_r - (Y_r - m') N_v), D = 2L/|r'| (Fossen 2021 §7.1)."""
    h = VEHICLE.data['hydrodynamics']
    m_prime = VEHICLE.rigid_body.mass / (0.5 * 1025 * 5.3**3)
    det = h['Yv'] * h['Nr'] - (h['Yr'] - m_prime) * h['Nv']
    r_per_delta = -(h['Yv'] * h['Ndr'] - h['Nv'] * h['Ydr']) / det
    delta = math.radians(1.0)
    d_linear = 2.0 * 5.3 / abs(r_per_delta * delta)
    d_sim, r = _turning_diameter(1.0)
    assert r < 0  # positive rudder turns to port (N_δ < 0)
    assert d_sim == pytest.approx(d_linear, rel=0.10)


def test_turning_circle_tightens_with_rudder() -> None:
    diameters = [_turning_diameter(a)[0] for a in (5.0, 10.0, 20.0)]
    assert diameters[0] > diameters[1] > diameters[2]
    assert 20.0 < diameters[2] < 60.0  # about 6 hull lengths at 20° (see docs/models/nps-auv2.md)


def test_hull_moving_with_the_water_drifts_with_the_current() -> None:
    cur = CurrentParams(speed=0.4, alpha=0.0, beta=math.radians(30.0))
    vc = (0.4 * math.cos(math.radians(30.0)), 0.4 * math.sin(math.radians(30.0)), 0.0)
    p = _plant(velocity=(*vc, 0.0, 0.0, 0.0), current=cur)  # ψ = 0: body axes = NED axes
    p.advance((0.0, 0.0, 0.0, 0.0), 60000)
    assert p.x[6:9] == pytest.approx([600 * vc[0], 600 * vc[1], 30.0], abs=1e-6)


def test_hull_at_rest_is_carried_downstream() -> None:
    cur = CurrentParams(speed=0.4, alpha=0.0, beta=math.radians(30.0))
    p = _plant(current=cur)
    p.advance((0.0, 0.0, 0.0, 0.0), 60000)
    v_ned = np.array(p.rotation()) @ np.array(p.x[:3])
    rel = np.linalg.norm(v_ned - np.array([0.4 * math.cos(0.5236), 0.2, 0.0]))
    assert rel < 0.35 * 0.4  # quadratic drag only: the relative speed decays like 1/t
    assert math.degrees(math.atan2(v_ned[1], v_ned[0])) == pytest.approx(30.0, abs=15.0)


def test_actuators_never_exceed_hard_limits() -> None:
    p = _plant(velocity=(1.5, 0, 0, 0, 0, 0), n=125.0)
    limits = [a.hard_limits for a in VEHICLE.actuators]
    prev = list(p.actuators.positions)
    rng = np.random.default_rng(3)
    for _ in range(300):
        cmd = rng.uniform(-5.0, 5.0, 4) * np.array([1, 1, 1, 100])
        p.advance(cmd, 1)
        for x, x0, lim in zip(p.actuators.positions, prev, limits, strict=True):
            assert lim.low - 1e-12 <= x <= lim.high + 1e-12
            assert lim.rate_low * 0.01 - 1e-12 <= x - x0 <= lim.rate_high * 0.01 + 1e-12
        prev = list(p.actuators.positions)


def test_same_seed_same_trajectory_different_seed_differs() -> None:
    sc = load_scenario('turning_circle', sea='current+waves')

    def run(seed: int) -> list[float]:
        w = World(world_config(replace(sc, seed=seed)))
        for _ in range(200):
            w.sample_sensors()
            w.step((0.1, 0.0, 0.0, 125.0))
        return w.plant.x

    assert run(4) == run(4)
    assert run(4) != run(5)


def _steady_turn(vehicle, stations: int, rudder_deg: float = 30.0, n: float = 125.0) -> tuple[float, float, float]:
    dyn = make_dynamics(vehicle, stations)
    x = [0.012 * n, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 30.0, 0.0, 0.0, 0.0]
    delta, h = (math.radians(rudder_deg), 0.0, 0.0, n), 0.01
    for _ in range(30000):  # explicit Euler is enough to reach the same fixed point
        x = [a + h * b for a, b in zip(x, dyn.derivatives(x, delta, (0.0, 0.0, 0.0), (0.0,) * 6), strict=True)]
    return x[0], x[1], x[5]


@pytest.mark.slow
def test_three_cross_flow_stations_suffice_for_steady_turns() -> None:
    """The default 3-point quadrature of the cross-flow integral (Healey & Lienard eq. (2))
    matches 24 points in a hard turn, where the cross-flow drag itself is a ~15 % effect."""
    coarse, fine = _steady_turn(VEHICLE, 3), _steady_turn(VEHICLE, 24)
    assert coarse == pytest.approx(fine, rel=1e-4)
    no_drag = replace(VEHICLE, data={**VEHICLE.data, 'cross_flow': {**VEHICLE.data['cross_flow'], 'cdy': 0.0,
                                                                     'cdz': 0.0}})
    _, _, r_free = _steady_turn(no_drag, 3)
    assert abs(r_free) > 1.05 * abs(fine[2])


def test_world_memory_is_flat_over_a_long_run() -> None:
    """No per-step growth in plant, environment or sensors: 6000 more control steps (5 min
    of sim time in waves and a random current) leave the count of live allocations as it was.
    A leak of one object per step would add 6000 blocks."""
    world = World(world_config(load_scenario('turning_circle', sea='current+waves')))

    def blocks_after(steps: int) -> int:
        for _ in range(steps):
            world.sample_sensors()
            world.step((0.1, 0.0, 0.0, 125.0))
        gc.collect()
        return sys.getallocatedblocks()

    before = blocks_after(500)
    assert abs(blocks_after(6000) - before) < 200
