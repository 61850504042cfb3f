"""The one frame boundary: marine NED/FRD inside the cores, REP-103 ENU/FLU on the wire.

World: NED (x north, y east, z down) ↔ ENU (x east, y north, z up).
Body:  FRD (x forward, y right, z down) ↔ FLU (x forward, y left, z up).

Orientation: R_ENU^FLU = R_ENU^NED · R_NED^FRD(φ, θ, ψ) · R_FRD^FLU, which for zyx Euler
angles is roll_ENU = φ, pitch_ENU = -θ, yaw_ENU = π/2 - ψ (REP-103; Fossen 2021 §2.2.1).
Quaternions are (x, y, z, w), the geometry_msgs order. Pure math, no ROS imports.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]

MAP_FRAME = 'map'            # ENU world
BASE_FRAME = 'base_link'     # FLU body
BASE_ESTIMATE_FRAME = 'base_link_estimate'   # FLU body where the navigator puts it
MAP_NED_FRAME = 'map_ned'    # REP-156-style names for the marine frames
BASE_FRD_FRAME = 'base_link_frd'


def vec3(v: Sequence[float]) -> Vec3:
    """A 3-vector of any sequence of three numbers."""
    x, y, z = v
    return x, y, z


def quat(q: Sequence[float]) -> Quat:
    """A quaternion (x y z w) of any sequence of four numbers."""
    x, y, z, w = q
    return x, y, z, w


def wrap_angle(angle: float) -> float:
    """Wrap an angle to (-π, π]."""
    wrapped = math.fmod(angle + math.pi, 2.0 * math.pi)
    if wrapped <= 0.0:
        wrapped += 2.0 * math.pi
    return wrapped - math.pi


def ned_to_enu(v: Vec3) -> Vec3:
    """A world vector or position NED → ENU."""
    return (v[1], v[0], -v[2])


def enu_to_ned(v: Vec3) -> Vec3:
    """A world vector or position ENU → NED."""
    return (v[1], v[0], -v[2])


def frd_to_flu(v: Vec3) -> Vec3:
    """A body vector FRD → FLU."""
    return (v[0], -v[1], -v[2])


def flu_to_frd(v: Vec3) -> Vec3:
    """A body vector FLU → FRD."""
    return (v[0], -v[1], -v[2])


def euler_to_quaternion(roll: float, pitch: float, yaw: float) -> Quat:
    """Quaternion (x, y, z, w) of zyx Euler angles (same convention in any frame pair)."""
    cr, sr = math.cos(roll / 2.0), math.sin(roll / 2.0)
    cp, sp = math.cos(pitch / 2.0), math.sin(pitch / 2.0)
    cy, sy = math.cos(yaw / 2.0), math.sin(yaw / 2.0)
    return (
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def quaternion_to_euler(q: Quat) -> Vec3:
    """zyx Euler angles (roll, pitch, yaw) of a unit quaternion (x, y, z, w)."""
    x, y, z, w = q
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    sinp = max(-1.0, min(1.0, 2.0 * (w * y - z * x)))
    pitch = math.asin(sinp)
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return (roll, pitch, yaw)


def euler_ned_to_enu(phi: float, theta: float, psi: float) -> Vec3:
    """Marine (φ, θ, ψ) of FRD in NED → (roll, pitch, yaw) of FLU in ENU."""
    return (phi, -theta, wrap_angle(math.pi / 2.0 - psi))


def euler_enu_to_ned(roll: float, pitch: float, yaw: float) -> Vec3:
    """(roll, pitch, yaw) of FLU in ENU → marine (φ, θ, ψ) of FRD in NED."""
    return (roll, -pitch, wrap_angle(math.pi / 2.0 - yaw))


def attitude_ned_to_quaternion_enu(phi: float, theta: float, psi: float) -> Quat:
    """The ENU/FLU orientation quaternion of a marine attitude."""
    return euler_to_quaternion(*euler_ned_to_enu(phi, theta, psi))


def quaternion_enu_to_attitude_ned(q: Quat) -> Vec3:
    """Marine (φ, θ, ψ) of an ENU/FLU orientation quaternion."""
    return euler_enu_to_ned(*quaternion_to_euler(q))


def attitude_through_quaternion(phi: float, theta: float, psi: float) -> Vec3:
    """A marine attitude as a receiver of it in a message sees it (ψ wrapped, rounding
    of the quaternion round trip included): the headless runner applies this where the
    node graph sends an attitude, so that both see bit-identical numbers.

    The same operations as ``quaternion_enu_to_attitude_ned(attitude_ned_to_quaternion_enu(…))``
    in the same order, written out in one function (it runs several times a control step), and
    in the subset of Python numba compiles: ``wrap_angle``'s fmod(a + π, 2π), raised by 2π when
    ≤ 0, as (a + π) % 2π raised by 2π when 0 — Python's float % is that fmod, raised by the
    divisor when negative, so both give the same number."""
    two_pi, half_pi = 2.0 * math.pi, math.pi / 2.0
    yaw = (half_pi - psi + math.pi) % two_pi   # wrap_angle(π/2 − ψ)
    if yaw <= 0.0:
        yaw += two_pi
    yaw -= math.pi
    pitch = -theta
    cr, sr = math.cos(phi / 2.0), math.sin(phi / 2.0)
    cp, sp = math.cos(pitch / 2.0), math.sin(pitch / 2.0)
    cy, sy = math.cos(yaw / 2.0), math.sin(yaw / 2.0)
    x = sr * cp * cy - cr * sp * sy
    y = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    w = cr * cp * cy + sr * sp * sy
    roll = math.atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2.0 * (w * y - z * x))))
    yaw = (half_pi - math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)) + math.pi) % two_pi
    if yaw <= 0.0:
        yaw += two_pi
    return (roll, -pitch, yaw - math.pi)


def wire_state(x: Sequence[float]) -> list[float]:
    """A 12-state [u v w p q r N E D φ θ ψ] as the receiver of its Odometry message sees it (the
    attitude through the quaternion; the other fields cross exactly)."""
    out = list(x)
    out[9:12] = attitude_through_quaternion(out[9], out[10], out[11])
    return out


#: the pose perturbation in ENU/FLU (x y z roll pitch yaw) as signed components of the NED/FRD one
#: (N E D φ θ ψ): δx = δE, δy = δN, δz = -δD, δroll = δφ, δpitch = -δθ, δyaw = -δψ
_POSE_NED_INDEX = (1, 0, 2, 3, 4, 5)
_POSE_NED_SIGN = (1.0, 1.0, -1.0, 1.0, -1.0, -1.0)


def pose_covariance_ned_to_enu(cov: Sequence[float]) -> list[float]:
    """A 6×6 pose covariance (row-major) in NED/FRD order [N E D φ θ ψ] as ROS orders it, ENU/FLU
    [x y z roll pitch yaw]: C' = T C Tᵀ with T the signed permutation above (an involution, so the
    same map converts back)."""
    idx, sign = _POSE_NED_INDEX, _POSE_NED_SIGN
    return [sign[i] * sign[j] * cov[6 * idx[i] + idx[j]] for i in range(6) for j in range(6)]


pose_covariance_enu_to_ned = pose_covariance_ned_to_enu
