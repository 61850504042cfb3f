"""Parsers of the contract's messages into core values: plain attribute access only, so
they read rclpy messages and rosbags-deserialised ones alike (no ROS needed for a bag)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from auv_msgs_py import frames
from auv_msgs_py.records import codec
from auv_msgs_py.types import (
    AdaptiveState,
    DepthReading,
    DvlReading,
    FixReading,
    GuidanceOutput,
    ImuReading,
    Leg,
    LimiterStatus,
    Obstacle,
    SlidingState,
)

NS = 1_000_000_000


def to_ns(t: Any) -> int:
    """Integer nanoseconds of a builtin_interfaces/Time."""
    return int(t.sec) * NS + int(t.nanosec)


def state_from_odometry(msg: Any) -> list[float] | None:
    """The 12-state (NED/FRD) of an Odometry, or None if any field is not finite."""
    p, o = msg.pose.pose.position, msg.pose.pose.orientation
    lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
    return state_from_pose_twist((p.x, p.y, p.z, o.x, o.y, o.z, o.w), (lin.x, lin.y, lin.z, ang.x, ang.y, ang.z))


def state_from_pose_twist(pose: Sequence[float], twist: Sequence[float]) -> list[float] | None:
    """The 12-state (NED/FRD) of an ENU pose (x y z qx qy qz qw) and FLU twist (v, ω), or None
    if any is not finite."""
    if not all(map(math.isfinite, pose)) or not all(map(math.isfinite, twist)):
        return None
    return [
        *frames.flu_to_frd((twist[0], twist[1], twist[2])),
        *frames.flu_to_frd((twist[3], twist[4], twist[5])),
        *frames.enu_to_ned((pose[0], pose[1], pose[2])),
        *frames.quaternion_enu_to_attitude_ned((pose[3], pose[4], pose[5], pose[6])),
    ]


def imu_reading(orientation: Sequence[float], rates: Sequence[float], force: Sequence[float]) -> ImuReading | None:
    """The marine-frame IMU reading of an Imu's ENU/FLU orientation (x y z w), angular velocity
    and linear acceleration, or None if not finite."""
    if not all(map(math.isfinite, (*orientation, *rates, *force))):
        return None
    return ImuReading(frames.quaternion_enu_to_attitude_ned(frames.quat(orientation)),
                      frames.flu_to_frd(frames.vec3(rates)), frames.flu_to_frd(frames.vec3(force)))


def dvl_reading(linear: Sequence[float], variance: float) -> DvlReading | None:
    """The FRD velocity of a DVL's FLU linear velocity (a ping without bottom lock if its variance
    is negative: ``messages.dvl_cdr``), or None if not finite."""
    if variance < 0.0:
        return DvlReading((0.0, 0.0, 0.0), valid=False)
    if not all(map(math.isfinite, linear)):
        return None
    return DvlReading(frames.flu_to_frd(frames.vec3(linear)))


def fix_reading(position: Sequence[float], variance: float) -> FixReading | None:
    """The NED fix of a PoseWithCovarianceStamped's ENU position and x variance (no fix if it is
    negative: ``messages.fix_cdr``), or None if not finite."""
    if variance < 0.0:
        return FixReading((0.0, 0.0, 0.0), 0.0, valid=False)
    if not all(map(math.isfinite, (*position, variance))):
        return None
    return FixReading(frames.enu_to_ned(frames.vec3(position)), math.sqrt(variance))


def depth_reading(pressure: float) -> DepthReading | None:
    """The pressure reading, or None if not finite."""
    return DepthReading(pressure) if math.isfinite(pressure) else None


def status_values(msg: Any) -> dict[str, str]:
    """The key/values of a DiagnosticStatus as a dict."""
    return {kv.key: kv.value for kv in msg.values}


def guidance_from_values(kv: Mapping[str, str] | None) -> GuidanceOutput | None:
    """The GuidanceOutput of the key/values of a /guidance/state status, or None if malformed or not
    finite."""
    return None if kv is None else codec(GuidanceOutput).decode(kv)


def leg_from_values(kv: Mapping[str, str] | None) -> Leg | None:
    """The Leg of the key/values of a /guidance/leg status, or None if malformed or not finite."""
    return None if kv is None else codec(Leg).decode(kv)


#: the marker namespaces of an obstacle's cylinder and velocity arrow, and the cylinders' height (m)
OBSTACLE_NS, VELOCITY_NS, OBSTACLE_HEIGHT = 'obstacle', 'obstacle_velocity', 10.0
_ADD, _CYLINDER, _ARROW, _DELETEALL = 0, 3, 0, 3   # visualization_msgs/Marker constants


def obstacles_from_markers(msg: Any) -> tuple[int, tuple[Obstacle, ...]] | None:
    """(stamp ns, obstacles) of an obstacle MarkerArray (``messages.obstacle_markers``): the
    cylinders give centre and radius, the arrows of the same id the velocity; None if it has no
    stamped first marker or a value is not finite."""
    markers = list(msg.markers)
    if not markers:
        return None
    t_ns = to_ns(markers[0].header.stamp)
    velocity = {}
    for m in markers:
        if m.ns == VELOCITY_NS and m.type == _ARROW and len(m.points) == 2:
            a, b = m.points
            velocity[m.id] = (b.y - a.y, b.x - a.x)               # ENU → (N, E)
    out = []
    for m in markers:
        if m.ns == OBSTACLE_NS and m.type == _CYLINDER and m.action == _ADD:
            p = m.pose.position
            vn, ve = velocity.get(m.id, (0.0, 0.0))
            values = (p.y, p.x, m.scale.x / 2.0, vn, ve)
            if not all(map(math.isfinite, values)):
                return None
            out.append(Obstacle(int(m.id), *values))
    return t_ns, tuple(out)


def wire_obstacles(obstacles: Sequence[Obstacle]) -> tuple[Obstacle, ...]:
    """The obstacles as a receiver decodes them from ``obstacle_markers``: the velocity comes back
    as the arrow's tip minus its tail, (p + v) - p, which the headless pipeline reproduces."""
    return tuple(Obstacle(o.id, o.north, o.east, o.radius, (o.north + o.v_north) - o.north,
                          (o.east + o.v_east) - o.east) for o in obstacles)


def first_status_values(msg: Any) -> dict[str, str] | None:
    """The key/values of the first status of a DiagnosticArray (None if it has none)."""
    return {v.key: v.value for v in msg.status[0].values} if msg.status else None


def command_from_fields(names_in: Sequence[str], arrays: Mapping[str, Sequence[float]], names: Sequence[str],
                        fields: Sequence[str], previous: Sequence[float]) -> list[float] | None:
    """Joint values in ``names`` order from a JointState's ``names_in`` and its ``arrays``
    (position, velocity, effort), each joint read from its quantity's field; joints the
    message omits keep ``previous``. None if a named joint's value is missing or not finite."""
    out = list(previous)
    index = {n: i for i, n in enumerate(names)}
    for k, name in enumerate(names_in):
        i = index.get(name)
        if i is None:
            continue
        arr = arrays[fields[i]]
        if k >= len(arr) or not math.isfinite(arr[k]):
            return None
        out[i] = float(arr[k])
    return out


def adaptive_from_values(kv: Mapping[str, str]) -> AdaptiveState | None:
    """The AdaptiveState of the key/values of a /control/<plane>/state status (None: not one)."""
    return codec(AdaptiveState).decode(kv, finite=False)


def sliding_from_values(kv: Mapping[str, str]) -> SlidingState | None:
    """The SlidingState of the key/values of a /control/<plane>/state status (None: not one)."""
    return codec(SlidingState).decode(kv, finite=False)


def limiter_from_values(kv: Mapping[str, str]) -> LimiterStatus | None:
    """The LimiterStatus of the key/values of a /control/limiter_status (None: not one)."""
    return codec(LimiterStatus).decode(kv, finite=False)
