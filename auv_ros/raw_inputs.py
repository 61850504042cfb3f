"""Decoders of the serialized messages the lockstep chain takes most: each gives (stamp ns, the
core value or None for a malformed or non-finite message) straight from the CDR bytes
(``auv_msgs_py.cdr``), and falls back to rclpy's deserializer and the attribute parsers of
``auv_msgs_py.parse`` for a buffer the fast reader does not know (another encoding). The nodes
subscribe these topics raw: no Python message object is built on the hot path."""

from __future__ import annotations

import struct
from collections.abc import Callable
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import FluidPressure, Imu, JointState
from visualization_msgs.msg import MarkerArray

from auv_msgs_py import cdr
from auv_msgs_py import parse as mp
from auv_msgs_py.joints import FIELDS
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, GuidanceOutput, ImuReading, Leg, Obstacle

#: a decoder: serialized message → (stamp ns, value or None)
Decoder = Callable[[bytes], tuple[int, Any]]
_FAST_ERRORS = (ValueError, struct.error, IndexError)


def state(raw: bytes) -> tuple[int, list[float] | None]:
    """The 12-state (NED/FRD) of an Odometry."""
    try:
        t_ns, pose, twist = cdr.odometry(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, Odometry)
        return mp.to_ns(msg.header.stamp), mp.state_from_odometry(msg)
    return t_ns, mp.state_from_pose_twist(pose, twist)


def imu(raw: bytes) -> tuple[int, ImuReading | None]:
    """The marine-frame reading of an Imu."""
    try:
        t_ns, orientation, rates, force = cdr.imu(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, Imu)
        o, a, f = msg.orientation, msg.angular_velocity, msg.linear_acceleration
        return mp.to_ns(msg.header.stamp), mp.imu_reading((o.x, o.y, o.z, o.w), (a.x, a.y, a.z), (f.x, f.y, f.z))
    return t_ns, mp.imu_reading(orientation, rates, force)


def dvl(raw: bytes) -> tuple[int, DvlReading | None]:
    """The FRD velocity of a DVL's TwistWithCovarianceStamped."""
    try:
        t_ns, linear, variance = cdr.twist_linear(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, TwistWithCovarianceStamped)
        v = msg.twist.twist.linear
        return mp.to_ns(msg.header.stamp), mp.dvl_reading((v.x, v.y, v.z), msg.twist.covariance[0])
    return t_ns, mp.dvl_reading(linear, variance)


def fix(raw: bytes) -> tuple[int, FixReading | None]:
    """The NED position fix of a PoseWithCovarianceStamped (USBL, GPS)."""
    try:
        t_ns, position, variance = cdr.pose_position(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, PoseWithCovarianceStamped)
        p = msg.pose.pose.position
        return mp.to_ns(msg.header.stamp), mp.fix_reading((p.x, p.y, p.z), msg.pose.covariance[0])
    return t_ns, mp.fix_reading(position, variance)


def depth(raw: bytes) -> tuple[int, DepthReading | None]:
    """The pressure of a FluidPressure."""
    try:
        t_ns, pressure = cdr.fluid_pressure(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, FluidPressure)
        return mp.to_ns(msg.header.stamp), mp.depth_reading(msg.fluid_pressure)
    return t_ns, mp.depth_reading(pressure)


def _values(raw: bytes) -> tuple[int, dict[str, str] | None]:
    try:
        t_ns, kv = cdr.diagnostic_values(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, DiagnosticArray)
        return mp.to_ns(msg.header.stamp), mp.first_status_values(msg)
    return t_ns, kv or None


def guidance(raw: bytes) -> tuple[int, GuidanceOutput | None]:
    """The guidance state of a /guidance/state DiagnosticArray."""
    t_ns, kv = _values(raw)
    return t_ns, mp.guidance_from_values(kv)


def leg(raw: bytes) -> tuple[int, Leg | None]:
    """The active leg of a /guidance/leg DiagnosticArray."""
    t_ns, kv = _values(raw)
    return t_ns, mp.leg_from_values(kv)


def joint_state(raw: bytes) -> tuple[int, tuple[str, ...], dict[str, tuple[float, ...]]]:
    """(stamp ns, joint names, position/velocity/effort arrays) of a JointState."""
    try:
        t_ns, names, *arrays = cdr.joint_state(raw)
    except _FAST_ERRORS:
        msg = deserialize_message(raw, JointState)
        return mp.to_ns(msg.header.stamp), tuple(msg.name), {f: tuple(getattr(msg, f)) for f in FIELDS}
    return t_ns, names, dict(zip(FIELDS, arrays, strict=True))



def obstacles(raw: bytes) -> tuple[int, tuple[Obstacle, ...] | None]:
    """The obstacles of an obstacle MarkerArray (``messages.obstacle_markers``); its stamp is the
    first marker's."""
    got = mp.obstacles_from_markers(deserialize_message(raw, MarkerArray))
    return (got[0], got[1]) if got is not None else (0, None)
