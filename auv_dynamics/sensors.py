"""Sensor models with seeded noise, constant biases and their own rates.

A vehicle declares the sensors it carries in its data (``sensors:`` of its YAML, parsed into
the specs below); the world builds one model per spec. Each draws from its own
``numpy.random.Generator`` (spawned from the scenario seed, in the vehicle's sensor order),
so adding or removing one sensor never changes the others' noise. A sensor reads the
vehicle's 6-DOF view (``auv_dynamics.models.StateLayout``), whatever its model's own state;
readings are in the core frames (NED/FRD) and ``auv_msgs_py.frames`` converts them for the
messages.

* IMU: attitude (φ, θ, ψ), body rates (p, q, r) and specific force f = v̇ + ω×v - Rᵀ g^n.
* DVL: body velocity over ground (u, v, w) — bottom-lock, so currents do not enter.
* Depth: absolute pressure p = p_atm + ρ g D (Pa).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Protocol

import numpy as np

from auv_dynamics.kinematics import Matrix3
from auv_dynamics.noise import GaussianStream
from auv_msgs_py.types import DepthReading, DvlReading, ImuReading, Reading

ATMOSPHERE_PA = 101325.0
NO_GLITCH = (math.inf, math.inf)


@dataclass(frozen=True)
class NoiseParams:
    """White noise σ and constant bias of one measured quantity (SI units)."""

    sigma: float = 0.0
    bias: float = 0.0


@dataclass(frozen=True)
class ImuSpec:
    """IMU sample rate (Hz), noise per quantity, and for fault studies the last sim time (s)
    it reports (``inf``: never fails) and a sim-time window [start, end] (s) in which every
    reading it sends is NaN (a glitching sensor; ``(inf, inf)``: none)."""

    rate: float = 20.0
    attitude: NoiseParams = NoiseParams(sigma=0.002)
    gyro: NoiseParams = NoiseParams(sigma=0.001, bias=0.0005)
    accel: NoiseParams = NoiseParams(sigma=0.02)
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'imu'

    def variances(self) -> tuple[float, float, float]:
        """σ² of attitude, rate and specific force (the message covariances)."""
        return self.attitude.sigma ** 2, self.gyro.sigma ** 2, self.accel.sigma ** 2


@dataclass(frozen=True)
class DvlSpec:
    """Bottom-lock DVL: rate (Hz), velocity noise, last report time (s), NaN window (s)."""

    rate: float = 5.0
    velocity: NoiseParams = NoiseParams(sigma=0.01, bias=0.002)
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'dvl'

    def variances(self) -> tuple[float]:
        """σ² of the velocity."""
        return (self.velocity.sigma ** 2,)


@dataclass(frozen=True)
class DepthSpec:
    """Pressure depth sensor: rate (Hz), pressure noise (Pa), last report time (s), NaN window (s)."""

    rate: float = 10.0
    pressure: NoiseParams = NoiseParams(sigma=50.0)
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'depth'

    def variances(self) -> tuple[float]:
        """σ² of the pressure."""
        return (self.pressure.sigma ** 2,)


SensorSpec = ImuSpec | DvlSpec | DepthSpec


@dataclass(frozen=True)
class Environment:
    """What a sensor may need of the world besides the vehicle's state: water ρ g, gravity."""

    rho: float
    g: float


class Body(Protocol):
    """What a sensor reads of the plant: the 6-DOF view, its derivative and R_b^n."""

    def view(self) -> Sequence[float]: ...

    def view_derivatives(self) -> Sequence[float]: ...

    def rotation(self) -> Matrix3: ...


def _noisy(stream: GaussianStream, values: tuple[float, ...], noise: NoiseParams) -> tuple[float, ...]:
    bias, sigma = noise.bias, noise.sigma
    return tuple([v + bias + sigma * n for v, n in zip(values, stream.take(len(values)), strict=True)])


class Imu:
    """Attitude, rates and specific force at the body origin."""

    def __init__(self, spec: ImuSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._noise = GaussianStream(rng)
        self._g = env.g

    def read(self, body: Body) -> ImuReading:
        """Sample the body's 6-DOF view with its acceleration ν̇ and rotation R_b^n."""
        x = body.view()
        u, v, w, p, q, r = x[0:6]
        a, (_, _, down) = body.view_derivatives(), body.rotation()
        g = self._g
        ax = a[0] + q * w - r * v - down[0] * g
        ay = a[1] + r * u - p * w - down[1] * g
        az = a[2] + p * v - q * u - down[2] * g
        s, noise = self.spec, self._noise
        return ImuReading(_noisy(noise, (x[9], x[10], x[11]), s.attitude), _noisy(noise, (p, q, r), s.gyro),
                          _noisy(noise, (ax, ay, az), s.accel))


class Dvl:
    """Velocity over ground, body frame."""

    def __init__(self, spec: DvlSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._noise = GaussianStream(rng)

    def read(self, body: Body) -> DvlReading:
        """Sample the body's 6-DOF view."""
        x = body.view()
        return DvlReading(velocity=_noisy(self._noise, (x[0], x[1], x[2]), self.spec.velocity))


class PressureDepth:
    """Absolute pressure at the body origin."""

    def __init__(self, spec: DepthSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._noise = GaussianStream(rng)
        self._rho_g = env.rho * env.g

    def read(self, body: Body) -> DepthReading:
        """Sample the body's depth."""
        pressure = ATMOSPHERE_PA + self._rho_g * body.view()[8]
        return DepthReading(pressure=_noisy(self._noise, (pressure,), self.spec.pressure)[0])


Sensor = Imu | Dvl | PressureDepth
#: sensor kind → (spec class, model class): the sensors a vehicle can declare
SENSOR_KINDS: dict[str, tuple[type[SensorSpec], Callable[[SensorSpec, np.random.Generator, Environment], Sensor]]] = {
    'imu': (ImuSpec, Imu),
    'dvl': (DvlSpec, Dvl),
    'depth': (DepthSpec, PressureDepth),
}


def glitched(reading: Reading) -> Reading:
    """``reading`` with every value NaN (what a glitching sensor sends)."""
    return type(reading)(**{f.name: _nan_like(getattr(reading, f.name)) for f in fields(reading)})


def _nan_like(value: float | tuple[float, ...]) -> float | tuple[float, ...]:
    return (math.nan,) * len(value) if isinstance(value, tuple) else math.nan


def make_sensor(spec: SensorSpec, rng: np.random.Generator, env: Environment) -> Sensor:
    """The model of one declared sensor."""
    return SENSOR_KINDS[spec.kind][1](spec, rng, env)

