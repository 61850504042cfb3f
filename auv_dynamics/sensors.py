"""Sensor models with datasheet error terms, seeded, each at its own rate.

A vehicle declares the sensors it carries in its data (``sensors:`` of its YAML, parsed into
the specs below; a scenario may add the position aids); the world builds one model per spec.
Each draws from its own ``numpy.random.Generator`` (spawned from the scenario seed, in the
sensors' order), so adding or removing one sensor never changes the others' errors. The error
terms of each quantity are those of ``auv_dynamics.sensor_errors``. A sensor reads the
vehicle's 6-DOF view (``auv_dynamics.models.StateLayout``), whatever its model's own state;
readings are in the core frames (NED/FRD) and ``auv_msgs_py.frames`` converts them for the
messages.

* IMU / AHRS: attitude (φ, θ from the attitude terms; ψ from the heading terms plus, for a
  magnetic compass, the one-cycle deviation δψ = B sin ψ + C cos ψ of the vehicle's residual
  hard iron, B and C drawn once per run — Bowditch 2019, *American Practical Navigator* §6,
  "the deviation equation"), body rates (p, q, r) and specific force f = v̇ + ω×v - Rᵀ g^n.
* DVL: body velocity over ground (u, v, w) — bottom lock, so currents do not enter — seen
  through a mounting misalignment (small rotation drawn once per run), with one scale factor
  for the three axes (a Doppler shift gives velocity in units of the sound speed assumed at the
  transducer: an error in it scales every beam alike; Brumley et al. 1991, IEEE J. Ocean. Eng.
  16(4), 402-407). It loses bottom lock above its maximum altitude over the seabed, out of the
  water, and in random dropouts (Poisson onsets at ``dropout_rate``, exponential durations of
  mean ``dropout_duration``); a ping without lock is a reading with ``valid`` False.
* Depth: absolute pressure p = p_atm + ρ g D (Pa).
* USBL (or LBL) fix: the transponder's position as the ship's transceiver sees it, with noise
  σ(r) = √(σ_0² + (k r)²) growing with slant range r (k the datasheet's "% of slant range"),
  a latency L (the fix is of the position at t - L, extrapolated back with the velocity), lost
  replies, outliers (multipath) and a maximum range.
* GPS: a fix only while the antenna is out of the water (depth below ``max_depth``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, fields
from typing import Any, Protocol

import numpy as np

from auv_dynamics.kinematics import Matrix3, rotation_matrix
from auv_dynamics.noise import GaussianStream
from auv_dynamics.sensor_errors import ErrorGroup, ErrorModel, ErrorProcess
from auv_msgs_py.frames import vec3
from auv_msgs_py.state import NU, POSITION, View
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, ImuReading, Reading

ATMOSPHERE_PA = 101325.0
_U, _V, _W, _DOWN, _ROLL, _PITCH, _YAW = map(int, (View.U, View.V, View.W, View.DOWN, View.ROLL, View.PITCH, View.YAW))
NO_GLITCH = (math.inf, math.inf)
#: a DVL ping without bottom lock
NO_LOCK = DvlReading((0.0, 0.0, 0.0), valid=False)
#: a cycle without a position fix
NO_FIX = FixReading((0.0, 0.0, 0.0), 0.0, valid=False)
#: the error terms of a quantity a spec gives none for: an exact sensor (a suite in
#: config/sensors.yaml gives them)
EXACT = ErrorModel()


@dataclass(frozen=True)
class ImuSpec:
    """IMU / AHRS: sample rate (Hz), the error terms of roll and pitch (``attitude``), heading,
    body rates and specific force, the 1σ of the compass deviation amplitudes (rad; 0: no
    magnetic heading), and for fault studies the last sim time (s) it reports (``inf``: never
    fails) and a sim-time window [start, end] (s) in which every reading it sends is NaN (a
    glitching sensor; ``(inf, inf)``: none)."""

    rate: float = 20.0
    attitude: ErrorModel = EXACT
    heading: ErrorModel = EXACT
    heading_deviation: float = 0.0
    gyro: ErrorModel = EXACT
    accel: ErrorModel = EXACT
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'imu'

    def variances(self) -> tuple[tuple[float, float, float], float, float]:
        """Error variances of (roll, pitch, heading), rate and specific force (the message covariances)."""
        att, head = self.attitude.variance(), self.heading.variance() + 2.0 * self.heading_deviation ** 2
        return (att, att, head), self.gyro.variance(), self.accel.variance()


@dataclass(frozen=True)
class DvlSpec:
    """Bottom-lock DVL: rate (Hz), velocity error terms, mounting misalignment 1σ per axis (rad),
    maximum altitude for bottom lock (m), random dropouts (onsets per s, mean duration s), last
    report time (s), NaN window (s)."""

    rate: float = 5.0
    velocity: ErrorModel = EXACT
    misalignment: float = 0.0
    max_altitude: float = math.inf
    dropout_rate: float = 0.0
    dropout_duration: float = 10.0
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'dvl'

    def variances(self) -> tuple[float]:
        """Error variance of the velocity."""
        return (self.velocity.variance(),)


@dataclass(frozen=True)
class DepthSpec:
    """Pressure depth sensor: rate (Hz), pressure error terms (Pa), last report time (s), NaN window (s)."""

    rate: float = 10.0
    pressure: ErrorModel = EXACT
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'depth'

    def variances(self) -> tuple[float]:
        """Error variance of the pressure."""
        return (self.pressure.variance(),)


class _FixSource:
    """A position-fix source: its message carries each fix's own σ, not the spec's variances."""

    def variances(self) -> tuple[()]:
        """None: each fix carries its own σ."""
        return ()


@dataclass(frozen=True)
class UsblSpec(_FixSource):
    """USBL/LBL fixes: rate (Hz), transceiver position (NED, m), noise floor σ_0 (m) and fraction
    k of slant range, latency (s), maximum slant range (m), probability of a lost reply and of an
    outlier, the outliers' σ (m), last report time (s), NaN window (s)."""

    rate: float = 0.5
    transceiver: tuple[float, float, float] = (0.0, 0.0, 0.0)
    sigma: float = 0.1
    range_fraction: float = 0.005
    latency: float = 1.0
    max_range: float = 2000.0
    loss_probability: float = 0.05
    outlier_probability: float = 0.0
    outlier_sigma: float = 20.0
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'usbl'


@dataclass(frozen=True)
class GpsSpec(_FixSource):
    """GPS at the surface: rate (Hz), position σ per axis (m), the greatest depth the antenna
    still clears the water at (m), latency (s), last report time (s), NaN window (s)."""

    rate: float = 1.0
    sigma: float = 1.5
    max_depth: float = 0.3
    latency: float = 0.0
    until: float = math.inf
    glitch: tuple[float, float] = NO_GLITCH
    kind = 'gps'


SensorSpec = ImuSpec | DvlSpec | DepthSpec | UsblSpec | GpsSpec
#: the sensors that fix the position, which a scenario may add to the vehicle's own
AIDS = ('usbl', 'gps')


@dataclass(frozen=True)
class Environment:
    """What a sensor may need of the world besides the vehicle's state: water ρ g, gravity,
    the seabed's depth (m; inf: not modelled, the bottom always within a DVL's reach)."""

    rho: float
    g: float
    seabed: float = math.inf


class Body(Protocol):
    """What a sensor reads of the plant: the 6-DOF view, its derivative and R_b^n."""

    def view(self) -> Sequence[float]: ...

    def view_derivatives(self) -> Sequence[float]: ...

    def rotation(self) -> Matrix3: ...


class Imu:
    """Attitude, rates and specific force at the body origin."""

    def __init__(self, spec: ImuSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        noise = GaussianStream(rng)
        period = 1.0 / spec.rate
        self.deviation = tuple(spec.heading_deviation * d for d in noise.take(2))   # (B, C), rad
        # each quantity's constants drawn in this order; each sample's draws: heading, roll and
        # pitch, rates, specific force (the generator is the stream's alone: ``ErrorGroup``)
        attitude = ErrorProcess(spec.attitude, 2, period, noise)
        heading = ErrorProcess(spec.heading, 1, period, noise)
        gyro = ErrorProcess(spec.gyro, 3, period, noise)
        accel = ErrorProcess(spec.accel, 3, period, noise)
        self._errors = ErrorGroup((heading, attitude, gyro, accel), noise)
        self._g = env.g

    def read(self, body: Body) -> ImuReading:
        """Sample the body's 6-DOF view with its acceleration ν̇ and rotation R_b^n."""
        x = body.view()
        u, v, w, p, q, r = x[NU]
        a = body.view_derivatives()
        phi, theta, psi = x[_ROLL], x[_PITCH], x[_YAW]
        cth = math.cos(theta)
        down = (-math.sin(theta), cth * math.sin(phi), cth * math.cos(phi))   # R_b^n's last row
        g = self._g
        ax = a[_U] + q * w - r * v - down[0] * g
        ay = a[_V] + r * u - p * w - down[1] * g
        az = a[_W] + p * v - q * u - down[2] * g
        b, c = self.deviation
        y = self._errors.apply((psi + b * math.sin(psi) + c * math.cos(psi), phi, theta, p, q, r, ax, ay, az))
        return ImuReading((y[1], y[2], y[0]), (y[3], y[4], y[5]), (y[6], y[7], y[8]))


class Dvl:
    """Velocity over ground, body frame, while in bottom lock."""

    def __init__(self, spec: DvlSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._rng = rng
        noise = GaussianStream(rng)
        self.misalignment = tuple(spec.misalignment * d for d in noise.take(3))   # (roll, pitch, yaw), rad
        self._mount = rotation_matrix(*self.misalignment)
        # one scale factor for the three axes: the sound speed at the transducer scales every beam alike
        self._velocity = ErrorProcess(spec.velocity, 3, 1.0 / spec.rate, noise, common_scale=True)
        self._seabed = env.seabed
        self._period = 1.0 / spec.rate
        self._t = 0.0
        self._dropout_end = 0.0
        self._next_dropout = self._draw_onset(0.0)

    def _draw_onset(self, after: float) -> float:
        rate = self.spec.dropout_rate
        return after + self._rng.exponential(1.0 / rate) if rate > 0.0 else math.inf

    def locked(self, depth: float) -> bool:
        """Whether the ping at this sample has bottom lock (advances the dropout schedule)."""
        t = self._t
        self._t = t + self._period
        if t >= self._next_dropout:
            self._dropout_end = self._next_dropout + self._rng.exponential(self.spec.dropout_duration)
            self._next_dropout = self._draw_onset(self._dropout_end)
        in_reach = self._seabed == math.inf or self._seabed - depth <= self.spec.max_altitude
        return t >= self._dropout_end and 0.0 <= depth and in_reach

    def read(self, body: Body) -> DvlReading:
        """Sample the body's 6-DOF view (velocity through the mounting, C^T ν)."""
        x = body.view()
        if not self.locked(x[_DOWN]):
            return NO_LOCK
        m = self._mount
        u, v, w = x[_U], x[_V], x[_W]
        seen = (m[0][0] * u + m[1][0] * v + m[2][0] * w, m[0][1] * u + m[1][1] * v + m[2][1] * w,
                m[0][2] * u + m[1][2] * v + m[2][2] * w)
        return DvlReading(velocity=vec3(self._velocity.apply(seen)))


class PressureDepth:
    """Absolute pressure at the body origin."""

    def __init__(self, spec: DepthSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._pressure = ErrorProcess(spec.pressure, 1, 1.0 / spec.rate, GaussianStream(rng))
        self._rho_g = env.rho * env.g

    def read(self, body: Body) -> DepthReading:
        """Sample the body's depth."""
        return DepthReading(pressure=self._pressure.apply((ATMOSPHERE_PA + self._rho_g * body.view()[_DOWN],))[0])


def _position_back(body: Body, latency: float) -> tuple[float, float, float]:
    """The body's NED position ``latency`` s ago, to first order: p - L R ν."""
    x, rot = body.view(), body.rotation()
    u, v, w = x[_U], x[_V], x[_W]
    return vec3([c - latency * (row[0] * u + row[1] * v + row[2] * w) for c, row in zip(x[POSITION], rot, strict=True)])


class Usbl:
    """Acoustic position fixes from a transceiver at a known position."""

    def __init__(self, spec: UsblSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._rng = rng
        self._noise = GaussianStream(rng)

    def read(self, body: Body) -> FixReading:
        """One fix cycle: a fix of the position L s ago, or no fix (lost reply, out of range)."""
        s = self.spec
        p = _position_back(body, s.latency)
        slant = math.dist(p, s.transceiver)
        lost, outlier = self._rng.random(2)
        if slant > s.max_range or lost < s.loss_probability:
            return NO_FIX
        sigma = math.hypot(s.sigma, s.range_fraction * slant)
        spread = math.hypot(sigma, s.outlier_sigma) if outlier < s.outlier_probability else sigma
        return FixReading(vec3([c + spread * n for c, n in zip(p, self._noise.take(3), strict=True)]), sigma)


class Gps:
    """Position fixes while the antenna is out of the water."""

    def __init__(self, spec: GpsSpec, rng: np.random.Generator, env: Environment) -> None:
        self.spec = spec
        self._noise = GaussianStream(rng)

    def read(self, body: Body) -> FixReading:
        """A fix at the surface, else none."""
        s = self.spec
        if body.view()[_DOWN] > s.max_depth:
            return NO_FIX
        p = _position_back(body, s.latency)
        return FixReading(vec3([c + s.sigma * n for c, n in zip(p, self._noise.take(3), strict=True)]), s.sigma)


Sensor = Imu | Dvl | PressureDepth | Usbl | Gps
#: sensor kind → (spec class, model class): the sensors a vehicle can declare
SENSOR_KINDS: dict[str, tuple[type[SensorSpec], Callable[..., Sensor]]] = {
    'imu': (ImuSpec, Imu),
    'dvl': (DvlSpec, Dvl),
    'depth': (DepthSpec, PressureDepth),
    'usbl': (UsblSpec, Usbl),
    'gps': (GpsSpec, Gps),
}


def glitched(reading: Reading) -> Reading:
    """``reading`` with every value NaN (what a glitching sensor sends)."""
    nans: dict[str, Any] = {f.name: _nan_like(getattr(reading, f.name)) for f in fields(reading)}
    return type(reading)(**nans)


def _nan_like(value: bool | float | tuple[float, ...]) -> bool | float | tuple[float, ...]:
    if isinstance(value, bool):   # a validity flag stays: a glitch is a reading gone bad
        return value
    return (math.nan,) * len(value) if isinstance(value, tuple) else math.nan


def make_sensor(spec: SensorSpec, rng: np.random.Generator, env: Environment) -> Sensor:
    """The model of one declared sensor."""
    return SENSOR_KINDS[spec.kind][1](spec, rng, env)

