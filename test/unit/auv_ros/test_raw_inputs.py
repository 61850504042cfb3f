"""The nodes' raw decoders: the fast CDR path and the general-deserializer fallback give the
same stamps and values as the message objects, for every hot input of the lockstep chain."""

from __future__ import annotations

import math

import pytest
from rclpy.serialization import serialize_message

from auv_dynamics.sensors import NO_FIX, NO_LOCK
from auv_msgs_py import cdr
from auv_msgs_py import parse as mp
from auv_msgs_py.mission import Route
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, GuidanceOutput, ImuReading, Leg, Mode
from auv_ros import messages as mm
from auv_ros import raw_inputs

T_NS = 12_345_678_901
X = [1.5, 0.01, -0.02, 0.001, -0.002, 0.003, 10.0, 20.0, 5.0, 0.01, -0.05, 2.0]
LEG = Leg(2, Route.from_points([(0.0, 0.0), (275.0, 60.0), (275.0, 120.0)]).segments[1], 281.46)
GUIDANCE = GuidanceOutput(3, Mode.LOS, 1.25, 0.5, -0.7, 0.1, 42.0, (1.0, 2.0), 300.5, 20.0, -0.01, -0.5, 1.0,
                          (0.25, -0.5), (0.01, 0.02))
IMU = ImuReading((0.01, -0.05, 2.0), (0.001, -0.002, 0.003), (0.1, -0.2, -9.8))


def _cases() -> list[tuple[str, bytes, object]]:
    imu = mm.imu(T_NS, IMU.attitude, IMU.rates, IMU.specific_force, (1e-6, 1e-6, 4e-6), 1e-6, 1e-4)
    o, a, f = imu.orientation, imu.angular_velocity, imu.linear_acceleration
    return [
        ('state', serialize_message(mm.odometry(T_NS, X)), mp.state_from_odometry(mm.odometry(T_NS, X))),
        ('leg', serialize_message(mm.leg_state(T_NS, LEG)), LEG),
        ('guidance', serialize_message(mm.guidance_state(T_NS, GUIDANCE)), GUIDANCE),
        ('imu', serialize_message(imu), mp.imu_reading((o.x, o.y, o.z, o.w), (a.x, a.y, a.z), (f.x, f.y, f.z))),
        ('dvl', serialize_message(mm.dvl(T_NS, (1.5, 0.01, -0.02), 1e-4)), DvlReading((1.5, 0.01, -0.02))),
        ('dvl', serialize_message(mm.dvl(T_NS, (0.0, 0.0, 0.0), 1e-4, valid=False)), NO_LOCK),
        ('depth', serialize_message(mm.depth(T_NS, 151_000.5, 2500.0)), DepthReading(151_000.5)),
        ('fix', serialize_message(mm.fix(T_NS, (10.0, -20.0, 5.0), 0.25)), FixReading((10.0, -20.0, 5.0), 0.25)),
        ('fix', serialize_message(mm.fix(T_NS, (0.0, 0.0, 0.0), 0.0, valid=False)), NO_FIX),
    ]


@pytest.mark.parametrize(('decoder', 'raw', 'want'), _cases(), ids=[c[0] for c in _cases()])
def test_fast_path_decodes_stamp_and_value_exactly(decoder: str, raw: bytes, want: object) -> None:
    assert getattr(raw_inputs, decoder)(raw) == (T_NS, want)


@pytest.mark.parametrize(('decoder', 'raw', 'want'), _cases(), ids=[c[0] for c in _cases()])
def test_the_fallback_deserializer_gives_the_same(decoder: str, raw: bytes, want: object,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*_args: object) -> None:
        raise ValueError('unknown layout')

    for name in ('odometry', 'diagnostic_values', 'imu', 'twist_linear', 'pose_position', 'fluid_pressure',
                 'joint_state'):
        monkeypatch.setattr(cdr, name, refuse)
    assert getattr(raw_inputs, decoder)(raw) == (T_NS, want)


def test_the_imu_reading_is_the_marine_frame_attitude_within_rounding() -> None:
    raw = serialize_message(mm.imu(T_NS, IMU.attitude, IMU.rates, IMU.specific_force, (0.0,) * 3, 0.0, 0.0))
    _, reading = raw_inputs.imu(raw)
    assert reading is not None
    assert all(math.isclose(a, b, abs_tol=1e-12) for a, b in zip(reading.attitude, IMU.attitude, strict=True))
    assert reading.rates == IMU.rates and reading.specific_force == IMU.specific_force


def test_joint_states_decode_every_field_and_non_finite_values_are_refused() -> None:
    raw = serialize_message(mm.joint_state(T_NS, ('rudder', 'thrust', 'propeller'), ('position', 'effort', 'velocity'),
                                           (0.1, 40.0, 125.0)))
    t_ns, names, arrays = raw_inputs.joint_state(raw)
    assert (t_ns, names) == (T_NS, ('rudder', 'thrust', 'propeller'))
    assert arrays == {'position': (0.1, 0.0, 0.0), 'velocity': (0.0, 0.0, 125.0), 'effort': (0.0, 40.0, 0.0)}
    joints, fields = ('propeller', 'rudder', 'thrust'), ('velocity', 'position', 'effort')
    assert mp.command_from_fields(names, arrays, joints, fields, [0.0] * 3) == [125.0, 0.1, 40.0]
    bad = serialize_message(mm.odometry(T_NS, [*X[:6], math.nan, *X[7:]]))
    assert raw_inputs.state(bad) == (T_NS, None)
