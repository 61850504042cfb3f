"""Headless runner: the same cores as the node graph, stepped in a plain loop without ROS.

It reproduces lockstep exactly: at step k the sensors are sampled, the command source
answers t_k, the limiter limits it, and the world holds the result over [t_k, t_{k+1}).
Truth is stored in arrays preallocated for the whole run.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.world import World, WorldConfig
from auv_sim.scenario import Scenario


def world_config(scenario: Scenario) -> WorldConfig:
    """The WorldConfig of a scenario."""
    return WorldConfig(
        vehicle=scenario.vehicle,
        dt=scenario.timing.dt,
        control_period=scenario.timing.control_period,
        initial=scenario.initial,
        sensors=scenario.sensors,
        current=scenario.sea.current,
        waves=scenario.sea.waves,
        seed=scenario.seed,
    )


def make_limiter(scenario: Scenario) -> SaturationRateLimiter:
    """The limiter of a scenario's vehicle, starting from the initial actuator positions."""
    vehicle = scenario.vehicle
    initial = scenario.initial.actuators or (0.0,) * len(vehicle.actuators)
    return SaturationRateLimiter([a.limits for a in vehicle.actuators], initial)


@dataclass(frozen=True)
class HeadlessResult:
    """Truth at every control step: t (s), x (12-state NED/FRD), actuators, commands."""

    t: np.ndarray
    x: np.ndarray
    actuators: np.ndarray
    commands: np.ndarray
    limiter: SaturationRateLimiter
    complete: bool


def run_headless(scenario: Scenario, duration: float | None = None) -> HeadlessResult:
    """Run ``scenario`` for its open-loop duration (or ``duration`` s)."""
    world = World(world_config(scenario))
    table = scenario.open_loop
    limiter = make_limiter(scenario)
    end = min(duration if duration is not None else table.duration, scenario.time_limit)
    steps = round(end / scenario.timing.control_period)
    n_act = len(scenario.vehicle.actuators)
    t = np.empty(steps + 1)
    x = np.empty((steps + 1, 12))
    act = np.empty((steps + 1, n_act))
    cmd = np.empty((steps + 1, n_act))
    for k in range(steps + 1):
        tk = world.time
        t[k] = tk
        x[k] = world.plant.x
        act[k] = world.plant.actuators.positions
        world.sample_sensors()
        command = limiter(tk, table.command_at(tk))
        cmd[k] = command
        if k < steps:
            world.step(command)
    return HeadlessResult(t, x, act, cmd, limiter, table.complete(t[-1]))
