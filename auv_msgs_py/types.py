"""The plain data that crosses the wire between the cores, in core frames (NED/FRD, SI, rad).

Sensor readings, the active leg of the route, the guidance state and a controller's sliding
surface: what the nodes exchange, and what the headless runner passes between the same cores.
The codec (``auv_ros.messages``) turns these into ROS messages and back; nothing here
imports a core or ROS.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from auv_msgs_py.mission import Point, Segment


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


@dataclass(frozen=True)
class GuidanceOutput:
    """What the plane controllers and the analysis need of the guidance at one step."""

    waypoint: int            # index of the active target waypoint i (segment i-1 → i)
    mode: Mode
    cross_track_error: float  # e, m, + to starboard of the path
    path_heading: float       # ψ_i, rad NED
    heading_error: float      # ψ̃ = ψ + β - ψ_i, rad
    desired_heading: float    # ψ_LOS in LOS mode, ψ_i in CTE mode, rad NED
    distance_to_go: float     # S_i, m
    reference: Point          # look-ahead point (LOS) or projection on the path (CTE), NED
    along_track: float        # s, m along the route from its first waypoint
    depth: float              # D_d(s), m (down)
    depth_rate: float         # Ḋ_d, m/s
    desired_pitch: float = math.nan   # θ_d, rad (+ nose up), for a law that steers the pitch (NaN: none)
    desired_speed: float = math.nan   # u_d, m/s, for a speed law (NaN: none, the propeller is off or fixed)
    reference_velocity: Point = (math.nan, math.nan)       # ṗ_d (N, E), m/s, of a trajectory reference
    reference_acceleration: Point = (math.nan, math.nan)   # p̈_d (N, E), m/s², of a trajectory reference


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

    errors: tuple[float, ...]
    estimates: tuple[float, ...]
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
