"""The plain data that crosses the wire between the cores, in core frames (NED/FRD, SI, rad).

Sensor readings, the active leg of the route, the guidance state and a controller's sliding
surface: what the nodes exchange, and what the headless runner passes between the same cores.
The codec (``auv_ros.messages``) turns these into ROS messages and back; nothing here
imports a core or ROS.
"""

from __future__ import annotations

import math
from dataclasses import MISSING, dataclass, field, fields
from enum import StrEnum

from auv_msgs_py.mission import Point, Segment
from auv_msgs_py.records import by_name, numbered, wire


@dataclass(frozen=True)
class ImuReading:
    """Attitude (φ, θ, ψ), body rates (p, q, r) and specific force (FRD)."""

    attitude: tuple[float, float, float]
    rates: tuple[float, float, float]
    specific_force: tuple[float, float, float]


@dataclass(frozen=True)
class DvlReading:
    """Body velocity over ground (u, v, w), FRD; ``valid`` False: no bottom lock this ping (the
    velocity is then zero and means nothing)."""

    velocity: tuple[float, float, float]
    valid: bool = True


@dataclass(frozen=True)
class DepthReading:
    """Absolute pressure, Pa."""

    pressure: float


@dataclass(frozen=True)
class FixReading:
    """An absolute position fix (USBL/LBL acoustic fix, GPS at the surface): NED position (m) of
    the vehicle at the fix's measurement time, the 1σ the fix source claims for each axis (m),
    and ``valid`` False when there is no fix this cycle (out of range, submerged, lost reply)."""

    position: tuple[float, float, float]
    sigma: float
    valid: bool = True


Reading = ImuReading | DvlReading | DepthReading | FixReading


def is_finite(reading: Reading) -> bool:
    """Whether every value of a sensor reading is finite (a receiver rejects one that is not)."""
    isfinite = math.isfinite
    for value in vars(reading).values():
        if not (all(map(isfinite, value)) if isinstance(value, tuple) else isfinite(value)):
            return False
    return True


@dataclass(frozen=True)
class Leg:
    """The active leg the waypoint switcher hands to the guidance: segment ``index`` (from
    waypoint index-1 to index), the along-track distance at its start (m), and whether the
    route is complete (then no guidance follows)."""

    index: int
    segment: Segment
    along_start: float


class Mode(StrEnum):
    """Guidance mode: of the combined CTE/LOS law (Gao et al. 2012 §3.1), the phase of a
    glider's vertical mission (Nguyen et al. 2020 §3.3: glide down, cruise at depth, ascend), or
    tracking a reference in time."""

    CTE = 'cte'
    LOS = 'los'
    GLIDE = 'glide'
    CRUISE = 'cruise'
    ASCEND = 'ascend'
    TRACK = 'track'


#: guidance modes in the order of their integer codes (analysis columns)
MODE_NAMES = tuple(m.value for m in Mode)


_NAN2 = (math.nan, math.nan)


@dataclass(frozen=True)
class GuidanceOutput:
    """What the plane controllers and the analysis need of the guidance at one step, on the wire as
    /guidance/state (NED quantities keyed ``*_ned``, a point as its ``_north``/``_east`` pair; the
    optional references only where the law gives them, NaN where it gives none):

    waypoint: index i of the active target waypoint (segment i-1 → i); cross_track_error: e, m,
    + to starboard of the path; path_heading: ψ_i, rad NED; heading_error: ψ̃ = ψ + β - ψ_i, rad;
    desired_heading: ψ_d, rad NED, a heading command any heading law can fly as it stands — on a
    path, a line of sight that steers back to it (ψ_d = ψ_i - atan(e/Δ) and its variants, Fossen
    2021 §12.4.2), never the bare path heading; desired_heading_rate: ψ̇_d, rad/s, where the law
    gives it (NaN: take it as 0); distance_to_go: S_i, m;
    reference: the look-ahead point (LOS) or the projection on the path (CTE), NED, m;
    along_track: s, m along the route from its first waypoint; depth: D_d(s), m (down);
    depth_rate: Ḋ_d, m/s; desired_pitch: θ_d, rad (+ nose up), for a law that steers the pitch;
    desired_speed: u_d, m/s, for a speed law; reference_velocity, reference_acceleration: ṗ_d (m/s)
    and p̈_d (m/s²), (N, E), of a trajectory reference.
    """

    waypoint: int
    mode: Mode
    cross_track_error: float
    path_heading: float = field(metadata=wire('path_heading_ned'))
    heading_error: float
    desired_heading: float = field(metadata=wire('desired_heading_ned'))
    distance_to_go: float
    reference: Point = field(metadata=wire('reference_north', 'reference_east'))
    along_track: float
    depth: float = field(metadata=wire('depth_reference'))
    depth_rate: float = field(metadata=wire('depth_reference_rate'))
    desired_pitch: float = math.nan
    desired_speed: float = math.nan
    reference_velocity: Point = field(default=_NAN2, metadata=wire('reference_velocity_north',
                                                                   'reference_velocity_east'))
    reference_acceleration: Point = field(default=_NAN2, metadata=wire('reference_acceleration_north',
                                                                       'reference_acceleration_east'))
    desired_heading_rate: float = field(default=math.nan, metadata=wire('desired_heading_rate_ned'))


#: the references a guidance law may give or not (NaN where it gives none): what a controller may
#: need beyond the fields every guidance law gives (``GuidanceEntry.provides``, ``ControllerEntry.needs``)
OPTIONAL_REFERENCES: tuple[str, ...] = tuple(f.name for f in fields(GuidanceOutput) if f.default is not MISSING)


@dataclass(frozen=True)
class Obstacle:
    """A circular obstacle at one instant: its id, centre (N, E) m, radius m and velocity (N, E)
    m/s — as the world moves it, or as the vehicle's obstacle sensor reports it."""

    id: int
    north: float
    east: float
    radius: float
    v_north: float = 0.0
    v_east: float = 0.0


@dataclass(frozen=True)
class AdaptiveState:
    """An adaptive law's tracking errors and parameter estimates (Nguyen et al. 2020: e₁, e₂ and
    the nine â₂ of the pitch law, e₃ and the six â₃ of the speed law) and whether it adapted this
    step (a law off in the present phase holds its estimates)."""

    errors: tuple[float, ...] = field(metadata=numbered('e'))
    estimates: tuple[float, ...] = field(metadata=numbered('a'))
    active: bool


@dataclass(frozen=True)
class SlidingState:
    """σ (surface value), φ (boundary-layer thickness, same unit), the equivalent part of
    the command and whether the layer could keep the command within its limits."""

    sigma: float
    phi: float
    equivalent: float
    feasible: bool
    mode: str = ''            # a law with modes (e.g. obstacle avoidance): the present one


@dataclass(frozen=True)
class JointSaturation:
    """The fraction of commands the limiter clipped at a joint's amplitude and at its rate limit."""

    name: str
    amplitude_fraction: float = field(metadata=wire('amplitude_fraction', fmt='.4f'))
    rate_fraction: float = field(metadata=wire('rate_fraction', fmt='.4f'))


@dataclass(frozen=True)
class LimiterStatus:
    """The limiter's counts (/control/limiter_status): commands rejected as non-finite, whether the
    failsafe is on, each joint's saturation fractions (keys ``<joint>.amplitude_fraction``), and
    the faults of its input messages (``auv_pipeline.command_parts``; keys left off at 0): stamps
    whose parts never all arrived, joints commanded twice for one stamp, commands for joints no
    plane drives, and commands stamped at no plant step."""

    rejected: int
    failsafe: bool
    joints: tuple[JointSaturation, ...] = field(metadata=by_name())
    incomplete: int = 0
    duplicate: int = 0
    undriven: int = 0
    off_step: int = 0
