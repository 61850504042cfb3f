"""Hybrid obstacle avoidance on top of a horizontal-plane tracking law (surge force τ_X, N, and
yaw moment τ_N, N·m, of an underactuated two-thruster vehicle), after the underactuated-vehicle
SMC tracking and obstacle-avoidance paper (§3.3, Figs 3-5, eqs (23)-(28)), its equations rebuilt
from its prose as a virtual-force steering law (the reconstruction and the paper's wording:
docs/papers/underactuated-smc.md). It takes the tracking law's (τ_X, τ_N) and returns what goes to
the saturation (22) and the thruster allocation.

Geometry (NED, ψ the heading, (N, E) the vehicle, an obstacle centre (N_o, E_o), radius R_o,
velocity (v_N, v_E), course χ_o = atan2(v_E, v_N); angles wrapped to (−π, π]):

* d = √((N_o−N)² + (E_o−E)²) − R_o − R_v, the clearance between the vehicle's hull circle (radius
  R_v, ``vehicle_radius``) and the obstacle's surface (m);
* θ = atan2(E_o−E, N_o−N), the line-of-sight bearing; θ_r = θ₁ = wrap(θ − ψ) (+ to starboard);
* θ₂ = wrap(χ_o − (θ + π)), the obstacle's course relative to the LOS from it back to the vehicle;
* θ_m = θ₁ + θ₂ ∈ (−2π, 2π), the moving angle of Fig. 5 (|θ_m| ≥ π: the obstacle has passed).

Static obstacle (speed < ``moving_speed``), eqs (23)-(26), for d < d_min and |θ_r| ≤ π/2:
f = a (d_min − d) + b (π/2 − |θ_r|) (23), τ_X = τ_X,track (25), τ_N = τ_N,track − k4 f s with
s = sgn θ_r (26), or a random side σ ∈ {−1, +1} from the seeded generator while |θ_r| <
``symmetry_band``.

Moving obstacle (speed ≥ ``moving_speed``) within d < d1_min, eqs (27)-(28), by θ_m:
|θ_m| < π/2 turn (left when θ₂ < 0, right when θ₂ > 0, away from the obstacle's side when θ₂ = 0;
the side kept for the encounter), π/2 ≤ |θ_m| < π stop and wait, |θ_m| ≥ π track;
f_m = a (d1_min − d) + b (π/2 − |θ_m|) (27); turn: τ_X = τ_X,track, τ_N = ∓k5 f_m (− left, + right),
plus the static moment of (26) if a static obstacle is also within d_min ahead (28); stop:
τ_X = −c_b u (``brake_gain``; 0 is the paper's power off), τ_N = 0.

State machine (``AvoidanceMode`` per step): a moving encounter starts with the nearest threat
(d < d1_min, |θ_m| < π) ahead of the beam (|θ₁| ≤ π/2) and lasts while that obstacle stays a
threat, remembering it and its turning side (LEFT/RIGHT or STOP, re-evaluated every step);
otherwise STATIC while a static obstacle with d < d_min and |θ_r| ≤ π/2 exists (the nearest is
avoided; its random side kept until another obstacle needs one); otherwise TRACK, (τ_X, τ_N)
unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, fields
from enum import StrEnum

import numpy as np

from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.state import View
from auv_msgs_py.types import Obstacle

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_U, _NORTH, _EAST, _YAW = map(int, (View.U, View.NORTH, View.EAST, View.YAW))

HALF_PI = math.pi / 2.0


class AvoidanceMode(StrEnum):
    """What the avoidance layer does this step."""

    TRACK = 'track'      # the tracking law alone
    STATIC = 'static'    # tracking + the virtual-force moment of a static obstacle, (25)-(26)
    LEFT = 'left'        # turn to port away from a moving obstacle, (28)
    RIGHT = 'right'      # turn to starboard away from a moving obstacle, (28)
    STOP = 'stop'        # brake and wait for a crossing obstacle


@dataclass(frozen=True)
class AvoidanceParams:
    """Gains and distances; defaults from the paper's §5.2 runs where it gives them (static:
    k4 = 1, a = 40, b = 2, d_min = 2; moving, Fig. 11: k5 = 10, d1_min = 3); the rest are ours."""

    d_min: float = 2.0            # m, static activation clearance
    a: float = 40.0               # N/m, distance gain of the virtual forces (23), (27)
    b: float = 2.0                # N/rad, bearing gain of the virtual forces (23), (27)
    k4: float = 1.0               # m, moment arm of the static force (26)
    d1_min: float = 3.0           # m, moving activation clearance
    k5: float = 10.0              # m, moment arm of the moving force (28)
    vehicle_radius: float = 0.3   # m, R_v of the hull circle (not in the paper)
    moving_speed: float = 0.1     # m/s, an obstacle this fast or faster is a moving one (≫ the sensor's σ)
    symmetry_band: float = math.radians(3.0)   # rad, |θ_r| below which the random side applies
    brake_gain: float = 100.0     # N·s/m, c_b of the stop-and-wait surge −c_b u

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if not math.isfinite(value) or value < 0.0:
                raise ValueError(f'AvoidanceParams.{f.name} must be a finite number ≥ 0, got {value!r}')
        for name in ('d_min', 'd1_min'):
            if getattr(self, name) <= 0.0:
                raise ValueError(f'AvoidanceParams.{name} must be > 0, got {getattr(self, name)!r}')


@dataclass(frozen=True)
class AvoidanceOutput:
    """The commands for the saturation (22) and the mode; ``obstacle`` the id of the obstacle
    avoided (None in TRACK)."""

    tau_x: float
    tau_n: float
    mode: AvoidanceMode
    obstacle: int | None = None


@dataclass(frozen=True)
class Sighting:
    """One obstacle seen from the vehicle: clearance d (m), θ₁ = θ_r, θ₂ and θ_m (rad)."""

    obstacle: Obstacle
    moving: bool
    clearance: float
    theta1: float
    theta2: float
    theta_m: float


def sight(obstacle: Obstacle, north: float, east: float, psi: float, params: AvoidanceParams) -> Sighting:
    """The geometry (24) and the moving angle θ_m = θ₁ + θ₂ of one obstacle (θ₂ = 0 for a static one)."""
    dn, de = obstacle.north - north, obstacle.east - east
    los = math.atan2(de, dn)
    theta1 = wrap_angle(los - psi)
    moving = math.hypot(obstacle.v_north, obstacle.v_east) >= params.moving_speed
    theta2 = wrap_angle(math.atan2(obstacle.v_east, obstacle.v_north) - los - math.pi) if moving else 0.0
    clearance = math.hypot(dn, de) - obstacle.radius - params.vehicle_radius
    return Sighting(obstacle, moving, clearance, theta1, theta2, theta1 + theta2)


def static_force(d: float, theta_r: float, params: AvoidanceParams) -> float:
    """Virtual force (23), N, of a static obstacle at clearance d < d_min and bearing |θ_r| ≤ π/2."""
    return params.a * (params.d_min - d) + params.b * (HALF_PI - abs(theta_r))


def moving_force(d: float, theta_m: float, params: AvoidanceParams) -> float:
    """Virtual force (27), N, of a moving obstacle at clearance d < d1_min and |θ_m| < π/2."""
    return params.a * (params.d1_min - d) + params.b * (HALF_PI - abs(theta_m))


def turn_side(s: Sighting) -> AvoidanceMode:
    """LEFT when θ_m < θ₁ (θ₂ < 0), RIGHT when θ_m > θ₁; θ₂ = 0: away from the obstacle's side."""
    if s.theta2 != 0.0:
        return AvoidanceMode.LEFT if s.theta2 < 0.0 else AvoidanceMode.RIGHT
    return AvoidanceMode.LEFT if s.theta1 >= 0.0 else AvoidanceMode.RIGHT


class ObstacleAvoidance:
    """The avoidance layer of the paper's Fig. 3 (see the module docstring for the laws and the
    state machine). ``rng`` draws the random side of the symmetric static case (26): the same
    seed gives the same run."""

    def __init__(self, params: AvoidanceParams, rng: np.random.Generator) -> None:
        self.params = params
        self._rng = rng
        self._moving_id: int | None = None
        self._side: AvoidanceMode | None = None
        self._static_id: int | None = None
        self._sigma = 0.0

    def update(self, x: Sequence[float], obstacles: Sequence[Obstacle], tau_x: float,
               tau_n: float) -> AvoidanceOutput:
        """(τ_X, τ_N) of the tracking law → the commands of this step; ``x`` the 12-state estimate
        [u v w p q r N E D φ θ ψ] (NED), ``obstacles`` those the sensor reports now."""
        north, east, psi = x[_NORTH], x[_EAST], x[_YAW]
        seen = [sight(o, north, east, psi, self.params) for o in obstacles]
        moment, static_id = self._static_moment(seen)
        threat = self._threat(seen)
        if threat is None:
            if static_id is None:
                return AvoidanceOutput(tau_x, tau_n, AvoidanceMode.TRACK)
            return AvoidanceOutput(tau_x, tau_n + moment, AvoidanceMode.STATIC, static_id)
        p, oid = self.params, threat.obstacle.id
        if abs(threat.theta_m) >= HALF_PI:
            return AvoidanceOutput(-p.brake_gain * x[_U], 0.0, AvoidanceMode.STOP, oid)
        if self._side is None:
            self._side = turn_side(threat)
        sign = -1.0 if self._side is AvoidanceMode.LEFT else 1.0
        return AvoidanceOutput(tau_x, sign * p.k5 * moving_force(threat.clearance, threat.theta_m, p) + moment,
                               self._side, oid)

    def _static_moment(self, seen: Sequence[Sighting]) -> tuple[float, int | None]:
        """The avoidance part −k4 f s of (26) for the nearest static obstacle within d_min ahead."""
        p = self.params
        near = [s for s in seen if not s.moving and s.clearance < p.d_min and abs(s.theta1) <= HALF_PI]
        if not near:
            return 0.0, None
        s = min(near, key=lambda c: c.clearance)
        if abs(s.theta1) >= p.symmetry_band:
            side = math.copysign(1.0, s.theta1)
        else:
            if s.obstacle.id != self._static_id:
                self._static_id = s.obstacle.id
                self._sigma = 1.0 if self._rng.random() < 0.5 else -1.0
            side = self._sigma
        return -p.k4 * static_force(s.clearance, s.theta1, p) * side, s.obstacle.id

    def _threat(self, seen: Sequence[Sighting]) -> Sighting | None:
        """The moving obstacle to avoid: the one already avoided while it stays a threat, else the
        nearest threat ahead of the beam (|θ₁| ≤ π/2)."""
        threats = [s for s in seen if s.moving and s.clearance < self.params.d1_min and abs(s.theta_m) < math.pi]
        kept = [s for s in threats if s.obstacle.id == self._moving_id]
        if kept:
            return kept[0]
        self._side = None
        ahead = [s for s in threats if abs(s.theta1) <= HALF_PI]
        if not ahead:
            self._moving_id = None
            return None
        s = min(ahead, key=lambda c: c.clearance)
        self._moving_id = s.obstacle.id
        return s
