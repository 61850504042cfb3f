"""Records are defined once: the wire keys, their order and the table columns of every per-step
record come from its dataclass fields, and each crosses the wire bit for bit."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import pytest

from auv_msgs_py.mission import Segment
from auv_msgs_py.records import codec, table_columns, wire
from auv_msgs_py.types import (
    AdaptiveState,
    GuidanceOutput,
    JointSaturation,
    Leg,
    LimiterStatus,
    Mode,
    SlidingState,
)

THIRD = 1.0 / 3.0
GUIDANCE = GuidanceOutput(3, Mode.LOS, -THIRD, 1.25, 2e-17, -3.1, 55.5, (10.1, -20.2), 123.4, 6.0, -0.01)


def test_the_guidance_keys_are_its_fields_in_order() -> None:
    assert codec(GuidanceOutput).keys == (
        'waypoint', 'mode', 'cross_track_error', 'path_heading_ned', 'heading_error', 'desired_heading_ned',
        'distance_to_go', 'reference_north', 'reference_east', 'along_track', 'depth_reference',
        'depth_reference_rate', 'desired_pitch', 'desired_speed', 'reference_velocity_north',
        'reference_velocity_east', 'reference_acceleration_north', 'reference_acceleration_east',
        'desired_heading_rate_ned')


def test_optional_references_are_left_off_while_unset_and_read_back_as_nan() -> None:
    kv = dict(codec(GuidanceOutput).encode(GUIDANCE))
    assert 'desired_pitch' not in kv and 'reference_velocity_north' not in kv
    assert kv['mode'] == 'los' and kv['cross_track_error'] == repr(-THIRD) and kv['waypoint'] == '3'
    back = codec(GuidanceOutput).decode(kv)
    assert repr(back) == repr(GUIDANCE)   # NaN included, bit for bit


@pytest.mark.parametrize('record', [
    GuidanceOutput(1, Mode.TRACK, 0.5, 0.0, 0.1, 0.2, 3.0, (1.0, 2.0), 4.0, 5.0, 0.0, -0.1, 1.0, (0.5, -0.5),
                   (1e-3, -2e-3)),
    Leg(2, Segment((0.0, 0.0), (275.0, 60.0), math.hypot(275.0, 60.0), math.atan2(60.0, 275.0)), 281.5),
    SlidingState(0.1, THIRD, -0.7, False, 'left'),
    SlidingState(0.1, 0.2, 0.3, True),
    AdaptiveState((0.1, -0.2), (THIRD, -2.5e-7, 3.0), True),
    LimiterStatus(2, True, (JointSaturation('rudder', 0.0312, 0.5), JointSaturation('stern_plane', 0.0, 1.0))),
])
def test_every_record_crosses_the_wire_exactly(record: object) -> None:
    c = codec(type(record))
    assert c.decode(dict(c.encode(record)), finite=False) == record


def test_nested_numbered_and_named_fields_have_their_keys() -> None:
    leg = Leg(2, Segment((1.0, 2.0), (3.0, 4.0), 5.0, 0.5), 6.0)
    assert [k for k, _ in codec(Leg).encode(leg)] == ['index', 'start_north', 'start_east', 'end_north', 'end_east',
                                                       'length', 'heading_ned', 'along_start']
    assert [k for k, _ in codec(AdaptiveState).encode(AdaptiveState((1.0, 2.0), (3.0,), False))] == [
        'e1', 'e2', 'a1', 'active']
    status = LimiterStatus(0, False, (JointSaturation('rudder', 0.12345, 0.0),))
    assert codec(LimiterStatus).encode(status) == [('rejected', '0'), ('failsafe', 'False'),
                                                   ('rudder.amplitude_fraction', '0.1235'),
                                                   ('rudder.rate_fraction', '0.0000')]


def test_a_missing_or_non_finite_required_value_is_refused() -> None:
    kv = dict(codec(GuidanceOutput).encode(GUIDANCE))
    assert codec(GuidanceOutput).decode({k: v for k, v in kv.items() if k != 'along_track'}) is None
    assert codec(GuidanceOutput).decode({**kv, 'heading_error': 'nan'}) is None
    assert codec(GuidanceOutput).decode({**kv, 'mode': 'sideways'}) is None
    assert codec(GuidanceOutput).decode({**kv, 'heading_error': 'nan'}, finite=False) is not None


def test_an_incomplete_record_reads_its_missing_floats_as_nan() -> None:
    """A bag from before a key joined the contract (or another system's): the floats it lacks are NaN."""
    kv = dict(codec(GuidanceOutput).encode(GUIDANCE))
    old = {k: v for k, v in kv.items() if k not in ('along_track', 'depth_reference')}
    back = codec(GuidanceOutput).decode(old, complete=False)
    assert back is not None and math.isnan(back.along_track) and math.isnan(back.depth)
    assert codec(GuidanceOutput).decode({k: v for k, v in kv.items() if k != 'waypoint'}, complete=False) is None


def test_a_new_field_is_one_line() -> None:
    """A guidance law's extra output: one field, and the wire and the table follow."""

    @dataclass(frozen=True)
    class Extended(GuidanceOutput):
        desired_roll: float = field(default=math.nan, metadata=wire('desired_roll_ned'))

    record = Extended(**{**vars(GUIDANCE), 'desired_roll': 0.25})
    kv = dict(codec(Extended).encode(record))
    assert kv['desired_roll_ned'] == '0.25' and codec(Extended).decode(kv) == record
    assert ('desired_roll', float, 0) in list(table_columns(record))


def test_table_columns_follow_the_fields() -> None:
    assert list(table_columns(GUIDANCE))[:3] == [('waypoint', int, 0), ('mode', Mode, 0),
                                                 ('cross_track_error', float, 0)]
    assert ('reference', float, 2) in list(table_columns(GUIDANCE))
    assert list(table_columns(AdaptiveState((1.0,), (1.0, 2.0, 3.0), True))) == [
        ('errors', float, 1), ('estimates', float, 3), ('active', bool, 0)]


def test_a_fixed_tuple_without_a_key_per_element_is_refused() -> None:
    @dataclass(frozen=True)
    class Bad:
        point: tuple[float, float]

    with pytest.raises(TypeError, match='one wire key per element'):
        codec(Bad)
