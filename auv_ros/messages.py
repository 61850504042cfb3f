"""Builders for the contract's messages (and the sensor parsers the navigator needs); every
frame change goes through ``frames``. The ROS-free parsers are in ``auv_msgs_py.parse``.

Builders take core quantities (NED/FRD, SI, rad, time in integer nanoseconds) and return
ROS messages in ENU/FLU; parsers do the reverse and return None for a message carrying
NaN or inf, which callers count and drop. The messages of every lockstep step are written as
serialized CDR (``*_cdr``, ``cdr.Writer``), which the nodes publish as is: building an
Odometry that way takes ~3 µs against ~30 µs for the message object, its conversion and
serialization. The message object of each (``odometry``, …) is that CDR read back, so both
forms are one definition.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Point, PoseStamped, PoseWithCovarianceStamped, TwistWithCovarianceStamped, Vector3Stamped
from nav_msgs.msg import Odometry, Path
from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure, Imu, JointState
from std_msgs.msg import Header
from visualization_msgs.msg import Marker, MarkerArray

from auv_msgs_py import cdr, frames
from auv_msgs_py.parse import NS, OBSTACLE_HEIGHT, OBSTACLE_NS, VELOCITY_NS, command_from_fields
from auv_msgs_py.records import codec
from auv_msgs_py.types import (
    AdaptiveState,
    DvlReading,
    FixReading,
    GuidanceOutput,
    ImuReading,
    Leg,
    LimiterStatus,
    Obstacle,
    Reading,
    SlidingState,
)

_ZERO36 = (0.0,) * 36


def stamp(t_ns: int) -> Time:
    """builtin_interfaces/Time of an integer nanosecond time."""
    return Time(sec=t_ns // NS, nanosec=t_ns % NS)


def clock_cdr(t_ns: int) -> bytes:
    """rosgraph_msgs/Clock at t, serialized."""
    return cdr.Writer().time(t_ns).data()


def clock(t_ns: int) -> Clock:
    """rosgraph_msgs/Clock at t."""
    return deserialize_message(clock_cdr(t_ns), Clock)


def odometry_cdr(t_ns: int, x: Sequence[float], child_frame: str = frames.BASE_FRAME,
                 frame: str = frames.MAP_FRAME, covariance: Sequence[float] | None = None) -> bytes:
    """Odometry of the 12-state x = [u v w p q r N E D φ θ ψ] (NED/FRD) in ENU/FLU, serialized;
    ``covariance`` the pose's in NED/FRD order [N E D φ θ ψ] (zero if None), the twist's zero."""
    u, v, w, p, q, r, north, east, down, roll, pitch, yaw = x
    pose = (*frames.ned_to_enu((north, east, down)), *frames.attitude_ned_to_quaternion_enu(roll, pitch, yaw))
    twist = (*frames.frd_to_flu((u, v, w)), *frames.frd_to_flu((p, q, r)))
    pose_cov = _ZERO36 if covariance is None else frames.pose_covariance_ned_to_enu(covariance)
    return (cdr.Writer().header(t_ns, frame).string(child_frame)
            .doubles(pose).doubles(pose_cov).doubles(twist).doubles(_ZERO36)
            .data())


def odometry(t_ns: int, x: Sequence[float], child_frame: str = frames.BASE_FRAME,
             frame: str = frames.MAP_FRAME, covariance: Sequence[float] | None = None) -> Odometry:
    """``odometry_cdr`` as a message."""
    return deserialize_message(odometry_cdr(t_ns, x, child_frame, frame, covariance), Odometry)


def imu_cdr(t_ns: int, attitude: Sequence[float], rates: Sequence[float], specific_force: Sequence[float],
            attitude_var: Sequence[float], rate_var: float, accel_var: float) -> bytes:
    """sensor_msgs/Imu in base_link (FLU) from marine attitude, FRD rates and specific force,
    serialized; ``attitude_var`` the variances of roll, pitch and heading."""
    roll, pitch, heading = attitude_var
    return (cdr.Writer().header(t_ns, frames.BASE_FRAME)
            .doubles(frames.attitude_ned_to_quaternion_enu(*attitude))
            .doubles([roll, 0.0, 0.0, 0.0, pitch, 0.0, 0.0, 0.0, heading])
            .doubles(frames.frd_to_flu(frames.vec3(rates))).doubles(_diag3(rate_var))
            .doubles(frames.frd_to_flu(frames.vec3(specific_force))).doubles(_diag3(accel_var))
            .data())


def imu(t_ns: int, attitude: Sequence[float], rates: Sequence[float], specific_force: Sequence[float],
        attitude_var: Sequence[float], rate_var: float, accel_var: float) -> Imu:
    """``imu_cdr`` as a message."""
    return deserialize_message(imu_cdr(t_ns, attitude, rates, specific_force, attitude_var, rate_var, accel_var),
                               Imu)


def dvl_cdr(t_ns: int, velocity: Sequence[float], var: float, valid: bool = True) -> bytes:
    """Bottom-lock DVL velocity (FRD in, FLU out) as TwistWithCovarianceStamped, serialized; a ping
    without bottom lock (``valid`` False) has a zero velocity and its variances -1 ("no data", as
    sensor_msgs/Imu marks a field it does not provide, REP 145)."""
    cov = [0.0] * 36
    for i in range(3):
        cov[7 * i] = var if valid else -1.0
    return (cdr.Writer().header(t_ns, frames.BASE_FRAME)
            .doubles((*frames.frd_to_flu(frames.vec3(velocity)), 0.0, 0.0, 0.0)).doubles(cov)
            .data())


def dvl(t_ns: int, velocity: Sequence[float], var: float, valid: bool = True) -> TwistWithCovarianceStamped:
    """``dvl_cdr`` as a message."""
    return deserialize_message(dvl_cdr(t_ns, velocity, var, valid), TwistWithCovarianceStamped)


#: the orientation variance of a position fix, rad²: not measured (a consumer must not fuse it)
FIX_ORIENTATION_VAR = 1.0e6


def fix_cdr(t_ns: int, position: Sequence[float], sigma: float, valid: bool = True) -> bytes:
    """A position fix (NED in, ENU out) as a map-frame PoseWithCovarianceStamped, serialized: the
    variance σ² on each position axis, the orientation not measured (identity, variance 1e6); a
    cycle without a fix (``valid`` False) has its position variances -1."""
    var = sigma * sigma if valid else -1.0
    cov = [0.0] * 36
    for i in range(6):
        cov[7 * i] = var if i < 3 else FIX_ORIENTATION_VAR
    return (cdr.Writer().header(t_ns, frames.MAP_FRAME)
            .doubles((*frames.ned_to_enu(frames.vec3(position)), 0.0, 0.0, 0.0, 1.0)).doubles(cov)
            .data())


def fix(t_ns: int, position: Sequence[float], sigma: float, valid: bool = True) -> PoseWithCovarianceStamped:
    """``fix_cdr`` as a message."""
    return deserialize_message(fix_cdr(t_ns, position, sigma, valid), PoseWithCovarianceStamped)


def depth_cdr(t_ns: int, pressure: float, var: float) -> bytes:
    """Absolute pressure at the depth sensor, Pa, serialized."""
    return cdr.Writer().header(t_ns, frames.BASE_FRAME).doubles((pressure, var)).data()


def depth(t_ns: int, pressure: float, var: float) -> FluidPressure:
    """``depth_cdr`` as a message."""
    return deserialize_message(depth_cdr(t_ns, pressure, var), FluidPressure)


def current_cdr(t_ns: int, velocity_ned: Sequence[float]) -> bytes:
    """Water velocity at the vehicle, in the ENU map frame (Vector3Stamped), serialized."""
    return cdr.Writer().header(t_ns, frames.MAP_FRAME).doubles(frames.ned_to_enu(frames.vec3(velocity_ned))).data()


def current(t_ns: int, velocity_ned: Sequence[float]) -> Vector3Stamped:
    """``current_cdr`` as a message."""
    return deserialize_message(current_cdr(t_ns, velocity_ned), Vector3Stamped)


def float64_cdr(value: float) -> bytes:
    """std_msgs/Float64, serialized."""
    return cdr.Writer().doubles((value,)).data()


def joint_state_cdr(t_ns: int, names: Sequence[str], fields: Sequence[str], values: Sequence[float]) -> bytes:
    """Actuator command/state, serialized: each joint's value in the JointState field of its quantity
    (``auv_msgs_py.joints``: a fin's angle in ``position``, a thruster's rad/s in ``velocity``
    or its force in ``effort``, …), 0.0 in the other two.

    position, velocity and effort are filled for every joint: rosbags' CDR reader rejects the
    padding Fast-CDR writes after empty trailing arrays.
    """
    return (cdr.Writer().header(t_ns, '').string_sequence(names)
            .double_sequence([v if f == 'position' else 0.0 for v, f in zip(values, fields, strict=True)])
            .double_sequence([v if f == 'velocity' else 0.0 for v, f in zip(values, fields, strict=True)])
            .double_sequence([v if f == 'effort' else 0.0 for v, f in zip(values, fields, strict=True)])
            .data())


def joint_state(t_ns: int, names: Sequence[str], fields: Sequence[str], values: Sequence[float]) -> JointState:
    """``joint_state_cdr`` as a message."""
    return deserialize_message(joint_state_cdr(t_ns, names, fields, values), JointState)


def command_from_joint_state(msg: JointState, names: Sequence[str], fields: Sequence[str],
                             previous: Sequence[float]) -> list[float] | None:
    """``parse.command_from_fields`` of a JointState message."""
    return command_from_fields(msg.name, {'position': msg.position, 'velocity': msg.velocity, 'effort': msg.effort},
                               names, fields, previous)


def limiter_status(s: LimiterStatus) -> DiagnosticStatus:
    """/control/limiter_status: the limiter's counts and each joint's saturation fractions."""
    return status('limiter', 'running', '', dict(codec(LimiterStatus).encode(s)))


def status(name: str, state: str, reason: str = '', values: Mapping[str, object] | None = None,
           error: bool = False) -> DiagnosticStatus:
    """A DiagnosticStatus with message = state and key/values {state, reason, ...}."""
    msg = DiagnosticStatus()
    msg.level = DiagnosticStatus.ERROR if error else DiagnosticStatus.OK
    msg.name = name
    msg.message = state
    msg.hardware_id = 'auv_gnc'
    kv = [KeyValue(key='state', value=state), KeyValue(key='reason', value=reason)]
    kv += [KeyValue(key=str(k), value=str(v)) for k, v in (values or {}).items()]
    msg.values = kv
    return msg


def _diag3(var: float) -> list[float]:
    return [var, 0.0, 0.0, 0.0, var, 0.0, 0.0, 0.0, var]


def _diagnostic_array_cdr(t_ns: int, frame: str, level: int, name: str, message: str,
                          values: Sequence[tuple[str, str]]) -> bytes:
    """A DiagnosticArray of one status (hardware_id ``auv_gnc``), serialized."""
    return (cdr.Writer().header(t_ns, frame).length(1)
            .octet(level).string(name).string(message).string('auv_gnc').key_values(values).data())


def guidance_state_cdr(t_ns: int, g: GuidanceOutput) -> bytes:
    """/guidance/state, serialized: one DiagnosticStatus 'guidance' whose values carry ``g`` exactly
    (``auv_msgs_py.records``: floats as repr; the optional references only where the law gives
    them)."""
    return _diagnostic_array_cdr(t_ns, frames.MAP_FRAME, cdr.OK, 'guidance', g.mode.value,
                                 codec(GuidanceOutput).encode(g))


def guidance_state(t_ns: int, g: GuidanceOutput) -> DiagnosticArray:
    """``guidance_state_cdr`` as a message."""
    return deserialize_message(guidance_state_cdr(t_ns, g), DiagnosticArray)


def leg_state_cdr(t_ns: int, leg: Leg) -> bytes:
    """/guidance/leg, serialized: one DiagnosticStatus 'leg' with the active segment and the
    along-track distance at its start (floats as repr: the guidance parses back the same bits)."""
    return _diagnostic_array_cdr(t_ns, frames.MAP_NED_FRAME, cdr.OK, 'leg', f'leg {leg.index}', codec(Leg).encode(leg))


def leg_state(t_ns: int, leg: Leg) -> DiagnosticArray:
    """``leg_state_cdr`` as a message."""
    return deserialize_message(leg_state_cdr(t_ns, leg), DiagnosticArray)


def controller_state_cdr(t_ns: int, plane: str, s: SlidingState | AdaptiveState) -> bytes:
    """/control/<plane>/state, serialized: one DiagnosticStatus ``plane``. A sliding-mode law's σ,
    φ, equivalent command (rad) and feasibility, and its ``mode`` if it has one (level WARN when
    infeasible); an adaptive law's errors ``e1``, ``e2``, … and estimates ``a1``, ``a2``, … and
    ``active`` (floats as repr: exact)."""
    values = codec(type(s)).encode(s)
    if isinstance(s, AdaptiveState):
        return _diagnostic_array_cdr(t_ns, frames.BASE_FRD_FRAME, cdr.OK, plane,
                                     'adapting' if s.active else 'holding', values)
    return _diagnostic_array_cdr(t_ns, frames.BASE_FRD_FRAME, cdr.OK if s.feasible else cdr.WARN, plane,
                                 'sliding' if s.feasible else 'limits bind', values)


def controller_state(t_ns: int, plane: str, s: SlidingState | AdaptiveState) -> DiagnosticArray:
    """``controller_state_cdr`` as a message."""
    return deserialize_message(controller_state_cdr(t_ns, plane, s), DiagnosticArray)


def obstacle_markers(t_ns: int, obstacles: Sequence[Obstacle]) -> MarkerArray:
    """/world/obstacles and /sensors/obstacles: a DELETEALL marker stamped t (the array's stamp,
    present when no obstacle is), then per obstacle a CYLINDER (ns ``obstacle``, id = the
    obstacle's, map frame ENU, scale x = y = its diameter, OBSTACLE_HEIGHT m tall from the
    surface) and an ARROW (ns ``obstacle_velocity``, same id, points p → p + v·1 s): position,
    radius and velocity in standard messages that Foxglove draws."""
    header = Header(stamp=stamp(t_ns), frame_id=frames.MAP_FRAME)
    markers = [Marker(header=header, action=Marker.DELETEALL)]
    for o in obstacles:
        east, north, up = frames.ned_to_enu((o.north, o.east, OBSTACLE_HEIGHT / 2.0))
        cylinder = Marker(header=header, ns=OBSTACLE_NS, id=o.id, type=Marker.CYLINDER, action=Marker.ADD)
        cylinder.pose.position.x, cylinder.pose.position.y, cylinder.pose.position.z = east, north, up
        cylinder.pose.orientation.w = 1.0
        cylinder.scale.x = cylinder.scale.y = 2.0 * o.radius
        cylinder.scale.z = OBSTACLE_HEIGHT
        cylinder.color.r, cylinder.color.a = 0.9, 0.6
        arrow = Marker(header=header, ns=VELOCITY_NS, id=o.id, type=Marker.ARROW, action=Marker.ADD)
        tip = frames.ned_to_enu((o.north + o.v_north, o.east + o.v_east, 0.0))
        arrow.points = [Point(x=east, y=north, z=0.0), Point(x=tip[0], y=tip[1], z=0.0)]
        arrow.pose.orientation.w = 1.0
        arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.1, 0.2, 0.2
        arrow.color.g, arrow.color.a = 0.8, 1.0
        markers += [cylinder, arrow]
    return MarkerArray(markers=markers)


def pose_stamped_cdr(t_ns: int, north: float, east: float, down: float, heading_ned: float) -> bytes:
    """A map-frame (ENU) pose at a NED point with a level orientation of NED heading ψ, serialized."""
    return (cdr.Writer().header(t_ns, frames.MAP_FRAME).doubles(frames.ned_to_enu((north, east, down)))
            .doubles(frames.attitude_ned_to_quaternion_enu(0.0, 0.0, heading_ned)).data())


def pose_stamped(t_ns: int, north: float, east: float, down: float, heading_ned: float) -> PoseStamped:
    """``pose_stamped_cdr`` as a message."""
    return deserialize_message(pose_stamped_cdr(t_ns, north, east, down, heading_ned), PoseStamped)


def path(t_ns: int, waypoints: Sequence[tuple[float, float]], down: float) -> Path:
    """nav_msgs/Path of NED waypoints, in the ENU map frame, each pose heading along its leg."""
    msg = Path()
    msg.header.stamp = stamp(t_ns)
    msg.header.frame_id = frames.MAP_FRAME
    poses = []
    for i, (n, e) in enumerate(waypoints):
        j = min(i, len(waypoints) - 2)
        (n0, e0), (n1, e1) = waypoints[j], waypoints[j + 1]
        poses.append(pose_stamped(t_ns, n, e, down, math.atan2(e1 - e0, n1 - n0)))
    msg.poses = poses
    return msg


def reading_cdr(t_ns: int, value: Reading, variances: Sequence[Any]) -> bytes:
    """The sensor message of a reading (its error variances in the covariance fields; a fix
    carries its own σ), serialized."""
    if isinstance(value, ImuReading):
        return imu_cdr(t_ns, value.attitude, value.rates, value.specific_force, *variances)
    if isinstance(value, DvlReading):
        return dvl_cdr(t_ns, value.velocity, *variances, valid=value.valid)
    if isinstance(value, FixReading):
        return fix_cdr(t_ns, value.position, value.sigma, value.valid)
    return depth_cdr(t_ns, value.pressure, *variances)
