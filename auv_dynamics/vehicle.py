"""Vehicle parameters: the data half of "a vehicle is data + a model class".

A vehicle YAML (config/vehicles/) is parsed by ``auv_sim.scenario`` into these frozen
dataclasses; the model class named by ``VehicleParams.model`` turns them into dynamics.
Everything here is SI and radians.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from enum import StrEnum


class ActuatorKind(StrEnum):
    """What an actuator's command means."""

    FIN = 'fin'            # command is a deflection angle, rad (JointState.position)
    THRUSTER = 'thruster'  # command is a shaft speed, rad/s (JointState.velocity)


@dataclass(frozen=True)
class Limits:
    """Symmetric amplitude and rate limits of one actuator.

    amplitude: |x| ≤ amplitude (rad for fins, rad/s for thrusters).
    rate: |ẋ| ≤ rate (rad/s for fins, rad/s² for thrusters).
    """

    amplitude: float
    rate: float


@dataclass(frozen=True)
class ActuatorSpec:
    """One control surface or thruster.

    ``limits`` are enforced on every command by the limiter; ``hard_limits`` are the
    physical ones the plant's actuator model enforces again (limits ⊆ hard_limits).
    """

    name: str
    kind: ActuatorKind
    time_constant: float
    limits: Limits
    hard_limits: Limits


@dataclass(frozen=True)
class RigidBody:
    """Mass properties, Fossen (2021) §3.3: M_RB about the body origin (CB here)."""

    length: float
    mass: float
    buoyancy: float
    rho: float
    g: float
    r_g: tuple[float, float, float]
    r_b: tuple[float, float, float]
    inertia: tuple[float, float, float, float, float, float]  # Ixx Iyy Izz Ixy Iyz Ixz

    @property
    def weight(self) -> float:
        """W = m g, N."""
        return self.mass * self.g

    @property
    def displaced_volume(self) -> float:
        """∇ = B / (ρ g), m³."""
        return self.buoyancy / (self.rho * self.g)


@dataclass(frozen=True)
class VehicleParams:
    """A vehicle: its model class name, rigid body, actuators and model-specific data."""

    name: str
    model: str
    rigid_body: RigidBody
    actuators: tuple[ActuatorSpec, ...]
    data: Mapping[str, Mapping[str, float]]

    @property
    def actuator_names(self) -> tuple[str, ...]:
        """Joint names in the order the model expects them."""
        return tuple(a.name for a in self.actuators)

    def actuator(self, name: str) -> ActuatorSpec:
        """The actuator called ``name``."""
        for spec in self.actuators:
            if spec.name == name:
                return spec
        msg = f'vehicle {self.name!r} has no actuator {name!r}'
        raise KeyError(msg)
