"""The world of a scenario (vehicle, sea, sensors, seed) as the plant core takes it."""

from __future__ import annotations

from auv_config.scenario import Scenario
from auv_dynamics.world import WorldConfig


def world_config(scenario: Scenario) -> WorldConfig:
    """The WorldConfig of a scenario."""
    return WorldConfig(
        vehicle=scenario.plant_vehicle if scenario.plant_vehicle is not None else scenario.vehicle,
        dt=scenario.timing.dt,
        control_period=scenario.timing.control_period,
        initial=scenario.initial,
        sensors=scenario.sensors,
        seabed=scenario.water_depth,
        current=scenario.sea.current,
        waves=scenario.sea.waves,
        seed=scenario.seed,
        disturbance=scenario.disturbance,
        obstacles=scenario.obstacles.field if scenario.obstacles is not None else None,
        obstacle_sensor=scenario.obstacles.sensor if scenario.obstacles is not None else None,
    )
