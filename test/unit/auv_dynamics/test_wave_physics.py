"""Wave–body physics of the NPS AUV II in the sea-state-5 ``waves`` sea: linear waves neither
propel nor lift a submerged hull. Their mean effects are second order: a passive hull drifts
with the Stokes drift, a propelled one is not sped up, and a hull that reaches the surface
broaches — reported, never flying.

The reference numbers: Stokes drift U_s = Σ ω k A² e^{-2kd} of the sampled sea (≈ 0.025 m/s at
6 m, 0.002 m/s at 30 m); the calm-water speed of the same propeller setting.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
from launch_helpers import bag_truth

from auv_config.scenario import load_scenario
from auv_config.world import world_config
from auv_dynamics.errors import BroachError
from auv_dynamics.plant import BROACH_WETTED, InitialState
from auv_dynamics.wave_loads import wetted_fraction
from auv_dynamics.world import World
from auv_sim.headless import run_headless
from auv_sim.launcher import RunOptions, run_in_process

CONTROL_PERIOD = 0.05


def _world(depth: float, heading_deg: float, seed: int, sea: str = 'waves') -> World:
    cfg = world_config(load_scenario('drift', sea=sea, seed=seed))
    initial = InitialState((0.0, 0.0, depth), (0.0, 0.0, math.radians(heading_deg)))
    return World(dataclasses.replace(cfg, initial=initial))


def _passive(depth: float, heading_deg: float, seed: int, duration: float) -> tuple[World, np.ndarray]:
    """The 6-DOF view at every control step of a hull with no thrust and neutral fins."""
    world = _world(depth, heading_deg, seed)
    steps = round(duration / CONTROL_PERIOD)
    x = np.empty((steps + 1, 12))
    x[0] = world.plant.view()
    for k in range(steps):
        world.step((0.0, 0.0, 0.0, 0.0))
        x[k + 1] = world.plant.view()
    return world, x


def _mean_drift(x: np.ndarray, duration: float) -> float:
    return math.hypot(x[-1, 6] - x[0, 6], x[-1, 7] - x[0, 7]) / duration


def _running_mean(values: np.ndarray, window_s: float) -> np.ndarray:
    n = round(window_s / CONTROL_PERIOD)
    return np.convolve(values, np.ones(n) / n, mode='valid')


def test_wetted_fraction_of_a_circular_section() -> None:
    r = 0.5
    assert wetted_fraction(0.0, r) == pytest.approx(0.5)
    assert wetted_fraction(r, r) == 1.0 and wetted_fraction(3.0, r) == 1.0
    assert wetted_fraction(-r, r) == 0.0 and wetted_fraction(-3.0, r) == 0.0
    # centre 0.25 m below the surface (y up from the centre, the surface at y = 0.25): quadrature
    y = np.linspace(-r, r, 200_001)
    width = 2.0 * np.sqrt(r * r - y * y)
    wet = np.trapezoid(np.where(y < 0.25, width, 0.0), y) / (math.pi * r * r)
    assert wetted_fraction(0.25, r) == pytest.approx(wet, abs=1e-4)
    assert wetted_fraction(-0.25, r) == pytest.approx(1.0 - wet, abs=1e-4)


def test_a_hull_released_in_waves_moves_with_the_water() -> None:
    world = _world(6.0, 0.0, seed=3)
    water, _, wetted = world.plant.environment(world.plant.x, 0.0)
    assert wetted == 1.0
    np.testing.assert_allclose(world.plant.view()[0:3], water, atol=1e-12)   # heading north, level: body = NED
    assert math.hypot(*water) > 0.1                                            # the orbital velocity is there


def test_a_passive_hull_deep_down_stays_where_the_water_takes_it() -> None:
    """30 m: the waves reach there attenuated (e^{-kd}); the mean drift is Stokes', ≈ 0.002 m/s."""
    _, x = _passive(30.0, 0.0, seed=3, duration=600.0)
    assert _mean_drift(x, 600.0) <= 0.02
    assert np.all(np.abs(x[:, 8] - 30.0) < 2.0)


@pytest.mark.parametrize('seed', [1, 3])
def test_a_passive_hull_near_the_surface_drifts_with_the_stokes_drift(seed: int) -> None:
    """6 m, heading with the waves: the mean horizontal drift within 0.03 m/s of the sampled sea's
    Stokes drift, and the depth, averaged over 30 s (the wave orbit alone moves a water particle
    at 6 m by up to ±2.4 m in this sea), within 2 m of the start."""
    world, x = _passive(6.0, 0.0, seed, duration=600.0)
    stokes = world.plant.waves.stokes_drift(6.0)
    assert 0.02 < stokes < 0.03
    assert _mean_drift(x, 600.0) <= stokes + 0.03
    depth = _running_mean(x[:, 8], 30.0)
    assert np.all(np.abs(depth - 6.0) < 2.0), (depth.min(), depth.max())


def _speed_through_water(sea: str, heading_deg: float, duration: float = 400.0) -> float:
    """Mean surge speed through the water at 30 m, propeller at 125 rad/s, fins at 0, after 100 s."""
    world = _world(30.0, heading_deg, seed=3, sea=sea)
    plant = world.plant
    steps = round(duration / CONTROL_PERIOD)
    u = np.empty(steps)
    for k in range(steps):
        world.step((0.0, 0.0, 0.0, 125.0))
        water, _, _ = plant.environment(plant.x, plant.time)
        rot = plant.rotation()
        u[k] = plant.view()[0] - sum(rot[i][0] * water[i] for i in range(3))
    return float(u[round(100.0 / CONTROL_PERIOD):].mean())


def test_waves_do_not_speed_up_a_propelled_hull() -> None:
    """Head, following and beam seas at 30 m: the speed through the water at most 1 % above calm
    water's (linear waves give no mean thrust; their mean effect on a propelled hull is added
    resistance)."""
    calm = _speed_through_water('calm', 0.0)
    assert calm == pytest.approx(1.477, abs=0.005)          # k_η n = 1.5 m/s less the fins' drag
    for heading in (180.0, 0.0, 90.0):                     # head, following, beam
        assert _speed_through_water('waves', heading) <= 1.01 * calm, heading


def _wetted(scenario_world: World, t: np.ndarray, x: np.ndarray) -> np.ndarray:
    plant = scenario_world.plant
    return np.array([plant.environment(xi, ti)[2] for ti, xi in zip(t, x, strict=True)])


def test_a_passive_hull_just_below_the_surface_moves_with_the_water(short_scenario) -> None:
    """Started at 1 m (its top 0.44 m down) with no thrust, the hull rides the orbits of the
    particles around it; should it break the surface the run ends there, aborted."""
    path = short_scenario('drift', 300.0, sea='waves', seed=3,
                          initial={'position': [0.0, 0.0, 1.0], 'attitude_deg': [0.0, 0.0, 0.0],
                                   'velocity': [0.0] * 6})
    scenario = load_scenario(str(path))
    res = run_headless(scenario)
    wetted = _wetted(World(world_config(scenario)), res.t, res.x)
    if res.aborted is None:
        assert res.complete and np.all(wetted >= BROACH_WETTED)
    else:
        assert res.aborted.startswith('plant: broached at t = ')
        assert np.all(wetted[:-1] >= BROACH_WETTED) and wetted[-1] < BROACH_WETTED


def _driven_to_the_surface(short_scenario) -> Path:
    """Pitched up 15° at 3 m under way, fins at 0: it breaks the surface within seconds."""
    return short_scenario('drift', 120.0, sea='waves', seed=3,
                          initial={'position': [0.0, 0.0, 3.0], 'attitude_deg': [0.0, 15.0, 0.0],
                                   'velocity': [1.5, 0.0, 0.0, 0.0, 0.0, 0.0], 'actuators': {'propeller': 125.0}},
                          command_source={'type': 'open_loop', 'duration': 120.0, 'table': [
                              {'t': 0.0, 'rudder_deg': 0.0, 'stern_plane_deg': 0.0, 'propeller': 125.0}]})


def test_a_hull_driven_to_the_surface_broaches_and_the_run_is_aborted(short_scenario) -> None:
    """The run ends aborted at the first step that finds the hull more than 5 % out of the water;
    no recorded state has it out."""
    scenario = load_scenario(str(_driven_to_the_surface(short_scenario)))
    res = run_headless(scenario)
    assert not res.complete
    assert res.aborted is not None and res.aborted.startswith('plant: broached at t = '), res.aborted
    assert 2.0 < res.t[-1] < 20.0
    wetted = _wetted(World(world_config(scenario)), res.t, res.x)
    assert np.all(wetted[:-1] >= BROACH_WETTED) and 0.5 < wetted[-1] < BROACH_WETTED


@pytest.mark.graph
def test_the_plant_node_reports_the_broach_and_the_run_ends(short_scenario, tmp_path: Path) -> None:
    path = _driven_to_the_surface(short_scenario)
    scenario = load_scenario(str(path))
    headless = run_headless(scenario)
    bag = tmp_path / 'bag'
    result = run_in_process(scenario, RunOptions(str(path), None, None, 'lockstep', bag, True, quiet=True))
    assert not result.ok
    assert result.plant['cause'] == 'broached' and result.plant['state'] == 'stopped'
    assert result.reason == f'plant stopped: {headless.aborted.removeprefix("plant: ")}'
    assert result.plant['steps'] == str(len(headless.t) - 1)
    assert len(bag_truth(bag)) == len(headless.t)


def test_the_plant_raises_the_broach_with_its_reason() -> None:
    world = _world(0.3, 0.0, seed=3)
    with pytest.raises(BroachError, match=r'broached at t = 0.00 s: the hull is \d+% out of the water'):
        world.step((0.0, 0.0, 0.0, 0.0))
