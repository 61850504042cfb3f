"""Registry of vehicle model classes: the "model class" half of a vehicle.

A model module exposes ``ACTUATORS`` (joint order), ``REQUIRED_DATA`` (sections and keys it
reads from the vehicle YAML) and ``make_dynamics(params)``. New vehicles register here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from auv_dynamics import nps_auv2
from auv_dynamics.dynamics import Dynamics
from auv_dynamics.vehicle import VehicleParams


@dataclass(frozen=True)
class ModelClass:
    """What the plant needs to know about a model."""

    name: str
    actuators: tuple[str, ...]
    required_data: Mapping[str, tuple[str, ...]]
    make_dynamics: Callable[[VehicleParams], Dynamics]


MODELS: dict[str, ModelClass] = {
    'nps_auv2': ModelClass(
        name='nps_auv2',
        actuators=nps_auv2.ACTUATORS,
        required_data=nps_auv2.REQUIRED_DATA,
        make_dynamics=nps_auv2.make_dynamics,
    ),
}
