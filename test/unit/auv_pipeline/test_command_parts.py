"""The limiter's input side (``auv_pipeline.command_parts``): the planes' parts of a stamp are
merged once all are in, and each fault of the messages is warned of once, then counted exactly."""

from __future__ import annotations

import math

from auv_msgs_py import parse as mp
from auv_msgs_py.records import codec
from auv_msgs_py.types import JointSaturation, LimiterStatus
from auv_pipeline.command_parts import CommandParts, PartCounts, nan_if_missing

PLANES = {'heading': ('rudder',), 'depth': ('stern', 'bow')}
JOINTS = ('rudder', 'stern', 'bow', 'propeller')
STEP = 50_000_000          # 0.05 s
LAST = 200 * STEP          # a 10 s run
NOTE = "; counting such faults in /control/limiter_status '{}', warned of only once"


def _parts(planes: dict[str, tuple[str, ...]] = PLANES) -> tuple[CommandParts, list[str]]:
    warned: list[str] = []
    return CommandParts(planes, JOINTS, STEP, LAST, warned.append), warned


def _step(parts: CommandParts, k: int, *planes: str) -> dict[str, float] | None:
    """Each of ``planes`` sends its joints for step k (value k + the joint's index); what the last returned."""
    got = None
    for plane in planes:
        joints = PLANES[plane]
        got = parts.add(k * STEP, joints, [k + JOINTS.index(j) for j in joints])
    return got


def test_a_stamp_is_complete_once_every_plane_has_sent_in_any_order() -> None:
    parts, warned = _parts()
    assert _step(parts, 1, 'depth') is None
    assert _step(parts, 1, 'heading') == {'stern': 2, 'bow': 3, 'rudder': 1}
    assert _step(parts, 2, 'heading', 'depth') == {'rudder': 2, 'stern': 3, 'bow': 4}
    assert parts.counts == PartCounts() and warned == []


def test_stamps_that_never_complete_are_counted_once_each_when_a_later_one_completes() -> None:
    parts, warned = _parts()
    _step(parts, 1, 'heading')            # depth never answers steps 1 and 2
    _step(parts, 2, 'heading')
    assert parts.counts.incomplete == 0   # not yet given up: they may still complete
    assert _step(parts, 3, 'heading', 'depth') is not None
    assert _step(parts, 1, 'depth') is None      # too late for step 1: already counted
    _step(parts, 0, 'depth')                     # a stamp older than any completed: given up at once
    assert parts.counts == PartCounts(incomplete=3)
    assert warned == ['t = 0.050 s never got all its parts (no command for stern (depth), bow (depth)) before a '
                      'later step was complete' + NOTE.format('incomplete')]


def test_a_joint_commanded_twice_for_one_stamp_keeps_the_first() -> None:
    parts, warned = _parts()
    assert parts.add(STEP, ('rudder',), [0.1]) is None
    assert parts.add(STEP, ('rudder',), [0.2]) is None       # a second heading controller
    assert _step(parts, 1, 'depth') == {'rudder': 0.1, 'stern': 2, 'bow': 3}
    assert parts.add(STEP, ('rudder',), [0.3]) is None       # after the stamp was answered: not again
    assert parts.add(2 * STEP, ('rudder', 'rudder'), [0.4, 0.5]) is None   # twice in one message
    assert parts.counts == PartCounts(duplicate=3)
    assert warned == ["joint 'rudder' commanded twice for t = 0.050 s (two publishers commanding it?); the first "
                      'command is kept' + NOTE.format('duplicate')]


def test_commands_for_joints_no_plane_drives_are_dropped_and_counted_per_joint() -> None:
    parts, warned = _parts()
    assert parts.add(STEP, ('rudder', 'propeller', 'flap'), [0.1, 50.0, 1.0]) is None
    assert _step(parts, 1, 'depth') == {'rudder': 0.1, 'stern': 2, 'bow': 3}
    assert parts.counts == PartCounts(undriven=2)
    assert warned == ["command for joint 'propeller' at t = 0.050 s dropped: no plane drives it; driven: rudder "
                      '(heading), stern (depth), bow (depth)' + NOTE.format('undriven')]


def test_open_loop_counts_the_joints_the_vehicle_does_not_have() -> None:
    parts, warned = _parts({})
    assert parts.check(STEP, ('rudder', 'propeller', 'flap')) is True
    assert parts.counts == PartCounts(undriven=1)
    assert warned == ["command for joint 'flap' at t = 0.050 s dropped: the vehicle has no such joint"
                      + NOTE.format('undriven')]


def test_stamps_at_no_plant_step_are_dropped_and_counted() -> None:
    parts, warned = _parts()
    off = [STEP + 1, -STEP, LAST + STEP, 1_700_000_000_123_456_789]    # between, before 0, past the end, wall time
    for t_ns in off:
        assert parts.add(t_ns, ('rudder', 'stern', 'bow'), [0.0, 0.0, 0.0]) is None
    assert parts.check(0, ()) and parts.check(LAST, ())
    assert _step(parts, 1, 'heading', 'depth') is not None        # nothing of those was left pending
    assert parts.counts == PartCounts(off_step=4)
    assert warned == ['command stamped 50000001 ns (t = 0.050 s) dropped: at no plant step (every 0.05 s from 0 '
                      'to 10 s)' + NOTE.format('off_step')]


def test_each_kind_is_warned_of_once_and_all_are_counted() -> None:
    parts, warned = _parts()
    for k in range(1, 6):
        parts.add(k * STEP + 7, ('rudder',), [0.0])              # off step
        parts.add(k * STEP, ('rudder', 'rudder', 'propeller'), [0.0, 0.0, 0.0])   # duplicate, undriven
        _step(parts, k, *(('depth',) if k % 2 else ()))          # steps 2 and 4 incomplete
    _step(parts, 6, 'heading', 'depth')
    assert parts.counts == PartCounts(incomplete=2, duplicate=5, undriven=5, off_step=5)
    assert [w.rsplit("'", 2)[1] for w in warned] == ['off_step', 'undriven', 'duplicate', 'incomplete']


def test_values_of_an_invalid_command_are_nan() -> None:
    index = {j: i for i, j in enumerate(JOINTS)}
    assert nan_if_missing([0.1, 0.2, 0.3, 40.0], index, ('bow', 'flap', 'rudder'))[::2] == [0.3, 0.1]
    assert math.isnan(nan_if_missing([0.1, 0.2, 0.3, 40.0], index, ('flap',))[0])
    assert all(map(math.isnan, nan_if_missing(None, index, ('bow', 'rudder'))))


def test_the_counts_cross_the_wire_and_are_left_off_at_zero() -> None:
    """/control/limiter_status carries them as keys of their own; a status without them (an older
    bag) reads as zero."""
    status = LimiterStatus(1, False, (JointSaturation('rudder', 0.5, 0.25),), incomplete=2, duplicate=3,
                           undriven=4, off_step=5)
    kv = dict(codec(LimiterStatus).encode(status))
    assert kv == {'rejected': '1', 'failsafe': 'False', 'rudder.amplitude_fraction': '0.5000',
                  'rudder.rate_fraction': '0.2500', 'incomplete': '2', 'duplicate': '3', 'undriven': '4',
                  'off_step': '5'}
    assert mp.limiter_from_values(kv) == status
    plain = {k: v for k, v in kv.items() if k in ('rejected', 'failsafe') or '.' in k}
    assert mp.limiter_from_values(plain) == LimiterStatus(1, False, status.joints)
