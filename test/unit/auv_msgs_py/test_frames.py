"""The one frame boundary, both ways and against hand-worked cases."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from auv_dynamics.kinematics import rotation_matrix
from auv_msgs_py import frames
from auv_msgs_py import parse as mp
from auv_ros import messages as mm

angles = st.floats(-math.pi + 1e-3, math.pi - 1e-3)
pitches = st.floats(-1.5, 1.5)


def test_yaw_enu_is_ninety_minus_psi() -> None:
    # heading north (ψ = 0) is yaw 90° in ENU; heading east (ψ = 90°) is yaw 0
    assert frames.euler_ned_to_enu(0.0, 0.0, 0.0)[2] == pytest.approx(math.pi / 2)
    assert frames.euler_ned_to_enu(0.0, 0.0, math.pi / 2)[2] == pytest.approx(0.0)
    assert frames.euler_ned_to_enu(0.0, 0.0, math.pi)[2] == pytest.approx(-math.pi / 2)


def test_pitch_sign_flips_and_roll_keeps() -> None:
    roll, pitch, _ = frames.euler_ned_to_enu(0.1, 0.2, 0.0)
    assert roll == pytest.approx(0.1)
    assert pitch == pytest.approx(-0.2)  # nose up is θ > 0 in NED/FRD and pitch < 0 in ENU/FLU


def test_positions_and_body_vectors() -> None:
    assert frames.ned_to_enu((1.0, 2.0, 3.0)) == (2.0, 1.0, -3.0)
    assert frames.frd_to_flu((1.0, 2.0, 3.0)) == (1.0, -2.0, -3.0)


@given(angles, pitches, angles)
def test_quaternion_round_trip(phi: float, theta: float, psi: float) -> None:
    back = frames.quaternion_enu_to_attitude_ned(frames.attitude_ned_to_quaternion_enu(phi, theta, psi))
    assert back == pytest.approx((phi, theta, psi), abs=1e-9)


@given(st.floats(-10.0, 10.0), st.floats(-2.0, 2.0), st.floats(-10.0, 10.0))
def test_the_wire_round_trip_is_that_of_the_two_conversions_bit_for_bit(phi: float, theta: float,
                                                                       psi: float) -> None:
    """``attitude_through_quaternion`` writes the two conversions out in one function: the same
    numbers to the last bit, so the headless runner and the node graph still agree exactly."""
    composed = frames.quaternion_enu_to_attitude_ned(frames.attitude_ned_to_quaternion_enu(phi, theta, psi))
    assert frames.attitude_through_quaternion(phi, theta, psi) == composed
    state = [0.1 * i for i in range(9)] + [phi, theta, psi]
    assert frames.wire_state(state) == [*state[:9], *composed]


@pytest.mark.parametrize('psi', [0.0, -0.0, math.pi / 2.0, -math.pi / 2.0, math.pi, -math.pi, 1.5 * math.pi,
                                 -1.5 * math.pi, 2.5 * math.pi, math.nextafter(math.pi / 2.0, 0.0)])
def test_the_wire_round_trip_at_the_wraps_edges(psi: float) -> None:
    """Where π/2 − ψ + π is a multiple of 2π (fmod's zero, % 's zero) or next to one."""
    for phi, theta in ((0.0, 0.0), (0.3, -0.2)):
        composed = frames.quaternion_enu_to_attitude_ned(frames.attitude_ned_to_quaternion_enu(phi, theta, psi))
        assert frames.attitude_through_quaternion(phi, theta, psi) == composed


@given(angles, pitches, angles)
def test_quaternion_matches_rotation_matrix_product(phi: float, theta: float, psi: float) -> None:
    """R_ENU^FLU = R_ENU^NED R_NED^FRD R_FRD^FLU, checked on the matrices."""
    enu_ned = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1.0]])
    frd_flu = np.diag([1.0, -1.0, -1.0])
    expected = enu_ned @ rotation_matrix(phi, theta, psi) @ frd_flu
    x, y, z, w = frames.attitude_ned_to_quaternion_enu(phi, theta, psi)
    r = np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])
    np.testing.assert_allclose(r, expected, atol=1e-12)


def test_odometry_round_trip() -> None:
    x = [1.5, -0.1, 0.05, 0.01, -0.02, 0.03, 100.0, -20.0, 35.0, 0.05, -0.1, 2.5]
    msg = mm.odometry(1_250_000_000, x)
    assert msg.header.frame_id == 'map' and msg.child_frame_id == 'base_link'
    assert (msg.pose.pose.position.x, msg.pose.pose.position.y, msg.pose.pose.position.z) == (-20.0, 100.0, -35.0)
    assert msg.twist.twist.linear.y == pytest.approx(0.1)
    assert mp.state_from_odometry(msg) == pytest.approx(x, abs=1e-12)


def test_non_finite_odometry_is_rejected() -> None:
    msg = mm.odometry(0, [0.0] * 12)
    msg.pose.pose.position.x = math.nan
    assert mp.state_from_odometry(msg) is None


def test_a_pose_covariance_converts_both_ways_as_the_perturbations_do() -> None:
    """C_enu = T C_ned Tᵀ for δx = δE, δy = δN, δz = -δD, δroll = δφ, δpitch = -δθ, δyaw = -δψ:
    checked against the linear map, and back."""
    rng = np.random.default_rng(3)
    a = rng.normal(size=(6, 6))
    ned = a @ a.T
    t = np.zeros((6, 6))
    for row, (col, sign) in enumerate(((1, 1), (0, 1), (2, -1), (3, 1), (4, -1), (5, -1))):
        t[row, col] = sign
    enu = np.array(frames.pose_covariance_ned_to_enu(ned.ravel().tolist())).reshape(6, 6)
    np.testing.assert_allclose(enu, t @ ned @ t.T, atol=1e-12)
    assert enu[0, 0] == ned[1, 1] and enu[0, 1] == ned[1, 0] and enu[2, 5] == ned[2, 5]
    np.testing.assert_array_equal(np.array(frames.pose_covariance_enu_to_ned(enu.ravel().tolist())).reshape(6, 6), ned)
    msg = mm.odometry(0, [0.0] * 12, covariance=ned.ravel().tolist())
    np.testing.assert_allclose(np.array(msg.pose.covariance).reshape(6, 6), enu, atol=0)
