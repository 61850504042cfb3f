"""Bag analysis on synthetic bags with known answers, written with the project's bag writer:
cross-track and depth metrics, missing topics, damaged bags, the CLI and the comparison."""

from __future__ import annotations

import json
import math
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from mcap.records import Chunk, ChunkIndex, Message
from mcap.stream_reader import StreamReader, breakup_chunk
from rclpy.serialization import serialize_message
from rosbags.highlevel import AnyReader

from auv_analysis.analysis import analyze, profile_from_reference
from auv_analysis.report import analyze_bag, compare_bags
from auv_bag.errors import BagReadError
from auv_bag.reader import read_bag
from auv_bag.writer import BagWriter
from auv_msgs_py import topics as tp
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.types import GuidanceOutput, Mode
from auv_ros import messages as mm

DT_NS = 50_000_000
TOPICS = (tp.TRUTH_ODOM, tp.NAV_ODOM, tp.GUIDANCE_STATE, tp.MISSION_PATH, tp.MISSION_STATUS, tp.ACTUATOR_STATE)


def _write_run(path: Path, east: float = 2.0, depth_at=lambda t: 10.0, reference_at=lambda s: 10.0,
               topics: tuple[tp.Topic, ...] = TOPICS, steps: int = 2000, vertical: bool = True,
               route: tuple[tuple[float, float], ...] = ((0.0, 0.0), (100.0, 0.0))) -> Path:
    """A northbound straight run at 1 m/s, ``east`` m to starboard of the route (0,0)→(100,0)
    (what /mission/path says: ``route``)."""
    bag = BagWriter(path, topics)
    names = set(t.name for t in topics)

    def put(topic: tp.Topic, t_ns: int, msg: object) -> None:
        if topic.name in names:
            bag.write(topic.name, t_ns, serialize_message(msg))

    put(tp.MISSION_PATH, 0, mm.path(0, route, 10.0))
    for k in range(steps):
        t_ns, t = k * DT_NS, k * 0.05
        north = t * 1.0
        x = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, north, east, depth_at(t), 0.0, 0.0, 0.0]
        put(tp.TRUTH_ODOM, t_ns, mm.odometry(t_ns, x))
        put(tp.NAV_ODOM, t_ns, mm.odometry(t_ns, x))
        g = GuidanceOutput(1, Mode.CTE, east, 0.0, 0.0, 0.0, 100.0 - north, (north, 0.0), north,
                           reference_at(north), 0.0)
        state = mm.guidance_state(t_ns, g)
        if not vertical:   # the contract before the depth reference joined /guidance/state
            state.status[0].values = [v for v in state.status[0].values
                                      if v.key not in ('along_track', 'depth_reference', 'depth_reference_rate')]
        put(tp.GUIDANCE_STATE, t_ns, state)
        put(tp.ACTUATOR_STATE, t_ns, mm.joint_state(t_ns, ('rudder', 'propeller'), ('position', 'velocity'),
                                                    (0.01 * math.sin(t), 125.0)))
    put(tp.MISSION_STATUS, steps * DT_NS, mm.status('mission', tp.COMPLETE, 'last waypoint reached'))
    bag.close()
    return path


def test_a_straight_track_offset_by_2_m_has_a_cross_track_rms_of_2_m(tmp_path: Path) -> None:
    an = analyze(read_bag(_write_run(tmp_path / 'b')))
    (leg,) = an.run.route.legs
    assert leg.rms == pytest.approx(2.0, abs=1e-9) and leg.max == pytest.approx(2.0, abs=1e-9)
    assert leg.samples == 2000 - 800          # the first 40 m (40 s at 1 m/s) are the turn transient
    assert an.metrics['navigation']['horizontal_error_max_m'] == 0.0
    assert an.metrics['mission']['state'] == tp.COMPLETE
    assert an.run.route.reached == (1,) and an.run.route.arrivals == (pytest.approx(100.0),)
    rudder = an.metrics['actuators']['rudder']
    assert rudder['max'] == pytest.approx(0.01, rel=1e-3)
    assert rudder['effort'] == pytest.approx(np.abs(np.diff(0.01 * np.sin(np.arange(2000) * 0.05))).sum())
    assert an.metrics['actuators']['propeller']['min'] == 125.0    # a thruster's velocity column


def test_a_depth_step_with_a_known_settling_time(tmp_path: Path) -> None:
    """10 → 20 m at s = 30 m (t = 30 s), approached as 20 - 10 e^{-(t-30)/5}: the 2 % band
    (0.2 m) is entered at 5 ln 50 = 19.56 s, no overshoot."""
    bag = _write_run(tmp_path / 'b', depth_at=lambda t: 10.0 if t < 30.0 else 20.0 - 10.0 * math.exp(-(t - 30.0) / 5.0),
                     reference_at=lambda s: 10.0 if s < 30.0 else 20.0)
    an = analyze(read_bag(bag))
    (step,) = an.run.depth.steps
    assert (step.before, step.after) == (10.0, 20.0) and step.distance == pytest.approx(30.0)
    assert step.settling_time == pytest.approx(5.0 * math.log(50.0), abs=0.05)
    assert step.overshoot == 0.0
    first, second = an.run.depth.levels
    assert first.rms == 0.0 and second.max <= 0.05 + 1e-12   # steady once within 0.5 % of the step


def test_the_profile_is_rebuilt_from_the_reference() -> None:
    z = DepthProfile.from_points([(0, 80), (250, 80), (250, 40), (500, 40), (600, 60), (750, 60), (750, 40)])
    along = np.arange(0.0, 900.0, 0.09)
    ref = np.array([z.reference(s)[0] for s in along])
    got = profile_from_reference(along, ref)
    assert [(round(s), a, b) for s, a, b in got.steps()] == [(250, 80.0, 40.0), (750, 60.0, 40.0)]
    assert [v.depth for v in got.levels()] == [80.0, 40.0, 60.0, 40.0]
    np.testing.assert_allclose([got.reference(s)[0] for s in along], ref, atol=1e-9)


def test_missing_topics_skip_their_metrics_and_figures_with_a_note(tmp_path: Path) -> None:
    bag = _write_run(tmp_path / 'b', topics=(tp.TRUTH_ODOM,), steps=100)
    report = analyze_bag(bag, tmp_path / 'out', 'svg')
    assert set(report.figures) == {'trajectory'} and report.figures['trajectory'].suffix == '.svg'
    assert 'needs /control/depth/state' in report.skipped['sliding_surface']
    notes = '\n'.join(report.analysis.notes)
    assert 'no closed-loop metrics' in notes and 'no mission outcome' in notes
    metrics = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert metrics['bag']['topics'] == {tp.TRUTH_ODOM.name: 100} and 'route' not in metrics
    assert '![trajectory](trajectory.svg)' in (tmp_path / 'out' / 'report.md').read_text()


def test_a_cut_short_bag_is_analysed_up_to_the_damage_with_a_warning(tmp_path: Path) -> None:
    bag = _write_run(tmp_path / 'b')
    mcap = next(bag.glob('*.mcap'))
    data = mcap.read_bytes()
    cut = tmp_path / 'cut.mcap'
    cut.write_bytes(data[: len(data) * 2 // 3])
    record = read_bag(cut)
    assert any('cut short' in w for w in record.warnings)
    assert 0 < record.counts[tp.TRUTH_ODOM.name] < 2000


def test_an_empty_mission_path_gives_a_note_and_the_rest_of_the_analysis(tmp_path: Path) -> None:
    report = analyze_bag(_write_run(tmp_path / 'b', route=(), steps=400), tmp_path / 'out')
    an = report.analysis
    assert an.notes == ['no lockstep counts: /sim/plant_status is missing',
                        'the mission path is empty: no route metrics, no route in the trajectory figure',
                        'no saturation fractions: /control/limiter_status is missing']
    assert an.run is None and 'route' not in an.metrics and an.metrics['mission']['state'] == tp.COMPLETE
    assert an.metrics['navigation']['horizontal_error_max_m'] == 0.0
    assert an.metrics['heading_error_rms_deg'] == 0.0
    assert set(report.figures) == {'trajectory', 'depth', 'heading', 'navigation_error'}
    assert report.skipped['cross_track_error'] == 'needs /truth/odom, /nav/odom, /guidance/state and /mission/path'


def _damage_a_chunk(bag: Path, k: int) -> tuple[ChunkIndex, int]:
    """Flip the zstd frame magic of chunk ``k`` (it will not decompress, whatever the payload);
    the chunk and how many /truth/odom messages come before its first stamp (mcap's reader)."""
    mcap = next(bag.glob('*.mcap'))
    with mcap.open('rb') as stream:
        summary = make_reader(stream).get_summary()
    chunks = sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)
    bad = chunks[k]
    truth = next(c.id for c in summary.channels.values() if c.topic == tp.TRUTH_ODOM.name)
    with mcap.open('rb') as stream:
        records = [r for r in StreamReader(stream, emit_chunks=True).records if isinstance(r, Chunk)]
    before = sum(1 for r in records[:k] for m in breakup_chunk(r)
                 if isinstance(m, Message) and m.channel_id == truth and m.log_time < bad.message_start_time)
    data = bytearray(mcap.read_bytes())
    magic = bad.chunk_start_offset + bad.chunk_length - bad.compressed_size
    data[magic:magic + 4] = bytes(b ^ 0xFF for b in data[magic:magic + 4])
    mcap.write_bytes(bytes(data))
    return bad, before


DAMAGE_NOTE = ('damaged bag (b_0.mcap chunk 3 at byte {offset}: zstd decompression failed (error determining '
               'content size from frame header)): analysed the {read} messages before the damage; '
               '`auv-sim bag reindex` recovers the intact chunks after it')


def test_a_bag_with_a_damaged_chunk_is_analysed_up_to_it_with_a_note(tmp_path: Path) -> None:
    bag = _write_run(tmp_path / 'b')
    bad, before = _damage_a_chunk(bag, 2)
    an = analyze(read_bag(bag))
    # per stamp: truth, nav, guidance, actuators; /mission/path first
    assert an.notes[0] == DAMAGE_NOTE.format(offset=bad.chunk_start_offset, read=1 + 4 * before)
    assert len(an.trace.t) == before and an.trace.t[-1] < bad.message_start_time / 1e9
    (leg,) = an.run.route.legs
    assert leg.rms == pytest.approx(2.0, abs=1e-9) and leg.samples == before - 800
    assert an.metrics['navigation']['horizontal_error_max_m'] == 0.0


@pytest.mark.slow
def test_cli_analyze_of_a_damaged_bag_prints_the_damage_as_a_note(tmp_path: Path) -> None:
    bag = _write_run(tmp_path / 'b')
    bad, before = _damage_a_chunk(bag, 2)
    out = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'analyze', str(bag)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    assert 'Traceback' not in out.stderr
    lines = out.stdout.splitlines()
    assert lines[0] == 'note: ' + DAMAGE_NOTE.format(offset=bad.chunk_start_offset, read=1 + 4 * before)
    assert lines[-1].startswith(f'analysis    : {bag / "analysis" / "report.md"} (')
    assert json.loads((bag / 'analysis' / 'metrics.json').read_text())['route']['legs'][0]['cte_rms_m'] == \
        pytest.approx(2.0)


@pytest.mark.slow
def test_a_file_that_is_not_a_bag_is_one_clear_error(tmp_path: Path) -> None:
    junk = tmp_path / 'junk.mcap'
    junk.write_bytes(b'\x00' * 100)
    with pytest.raises(BagReadError, match='unreadable bag'):
        read_bag(junk)
    out = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'analyze', str(junk)], capture_output=True,
                         text=True, timeout=60, check=False)
    assert out.returncode == 2 and out.stderr.startswith('auv-sim: ') and 'Traceback' not in out.stderr
    out = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'analyze', str(tmp_path / 'none')],
                         capture_output=True, text=True, timeout=60, check=False)
    assert out.returncode == 2 and 'no such bag' in out.stderr
    (tmp_path / 'empty').mkdir()
    with pytest.raises(BagReadError, match=r'not a rosbag2 directory or \.mcap file'):
        read_bag(tmp_path / 'empty')


@pytest.mark.slow
def test_cli_analyze_writes_metrics_figures_and_report(tmp_path: Path) -> None:
    bag = _write_run(tmp_path / 'b')
    out = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'analyze', str(bag)], capture_output=True,
                         text=True, timeout=120, check=False)
    assert out.returncode == 0, out.stderr
    metrics = json.loads((bag / 'analysis' / 'metrics.json').read_text())
    assert metrics['route']['legs'][0]['cte_rms_m'] == pytest.approx(2.0)
    assert (bag / 'analysis' / 'trajectory.png').stat().st_size > 10_000


@pytest.mark.slow
def test_compare_puts_runs_side_by_side(tmp_path: Path) -> None:
    a, b = _write_run(tmp_path / 'two', east=2.0), _write_run(tmp_path / 'one', east=-1.0)
    report = compare_bags([a, b], tmp_path / 'cmp')
    table = (report.out / 'comparison.md').read_text()
    assert '| two | complete | 99.95 | 1 | 2.000 | 2.000 |' in table
    assert '| one | complete | 99.95 | 1 | 1.000 | 1.000 |' in table
    assert {'trajectory', 'cross_track_error', 'depth'} <= set(report.figures)


def test_fast_cdr_readers_agree_with_rosbags() -> None:
    from auv_bag.reader import TYPESTORE
    from auv_msgs_py import cdr

    x = [1.5, -0.1, 0.02, 0.01, -0.03, 0.2, 10.0, -5.0, 30.0, 0.05, -0.1, 2.0]
    raw = serialize_message(mm.odometry(123_456_789_012, x, covariance=[0.1 * i for i in range(36)]))
    t, pose, twist = cdr.odometry(raw)
    ref = TYPESTORE.deserialize_cdr(raw, 'nav_msgs/msg/Odometry')
    p, o, lin, ang = ref.pose.pose.position, ref.pose.pose.orientation, ref.twist.twist.linear, ref.twist.twist.angular
    assert t == 123_456_789_012
    assert pose == (p.x, p.y, p.z, o.x, o.y, o.z, o.w) and twist == (lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)
    raw = serialize_message(mm.joint_state(5, ('rudder', 'stern_plane', 'propeller'),
                                           ('position', 'position', 'velocity'), (0.1, -0.2, 125.0)))
    assert cdr.joint_state(raw) == (5, ('rudder', 'stern_plane', 'propeller'), (0.1, -0.2, 0.0), (0.0, 0.0, 125.0),
                                   (0.0, 0.0, 0.0))
    g = GuidanceOutput(3, Mode.LOS, 1.25, 0.5, -0.7, 0.1, 42.0, (1.0, 2.0), 300.5, 20.0, -0.01, -0.5, 1.0,
                          (0.25, -0.5), (0.01, 0.02))
    raw = serialize_message(mm.guidance_state(7, g))
    ref = TYPESTORE.deserialize_cdr(raw, 'diagnostic_msgs/msg/DiagnosticArray')
    assert cdr.diagnostic_values(raw) == (7, {v.key: v.value for v in ref.status[0].values})
    with pytest.raises(ValueError, match='little-endian'):
        cdr.odometry(b'\x00\x00\x00\x00' + bytes(raw[4:]))
    with pytest.raises((ValueError, struct.error)):   # cut short: the bag reader falls back to rosbags
        cdr.diagnostic_values(bytes(raw[:60]))


@pytest.mark.slow
def test_a_bag_without_the_vertical_guidance_keys_still_gets_its_route_metrics(tmp_path: Path) -> None:
    an = analyze(read_bag(_write_run(tmp_path / 'b', vertical=False)))
    assert an.run.route.legs[0].rms == pytest.approx(2.0) and an.run.depth is None
    assert 'depth' not in an.metrics and any('no depth metrics' in n for n in an.notes)


def _bag_of(path: Path, topics: tuple[tp.Topic, ...], n: int = 5) -> Path:
    """``n`` messages a topic whose bytes decode as nothing: reading one would show."""
    bag = BagWriter(path, topics)
    for k in range(n):
        for topic in topics:
            bag.write(topic.name, k * DT_NS, b'not CDR')
    bag.close()
    return path


def test_a_bag_without_the_contract_s_topics_is_not_read_and_says_so(tmp_path: Path,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """Another system's bag: counted from its index, no message read (rosbags would read every
    connection when given none), nothing called undecodable that the analysis never wanted."""
    monkeypatch.setattr(AnyReader, 'messages', lambda *_, **__: pytest.fail('a message was read'))
    foreign = (tp.Topic('/scan', 'sensor_msgs/msg/LaserScan'), tp.Topic('/cmd_vel', 'geometry_msgs/msg/Twist'),
               tp.Topic('/odom', 'nav_msgs/msg/Odometry'), tp.Topic('/camera/image', 'sensor_msgs/msg/Image'))
    record = read_bag(_bag_of(tmp_path / 'foreign', foreign))
    note = ("the bag holds none of the contract's topics (auv_msgs_py.topics), only /camera/image, /cmd_vel, "
            '/odom and 1 more: nothing to analyse')
    assert record.warnings == (note,)
    assert record.counts == {'/scan': 5, '/cmd_vel': 5, '/odom': 5, '/camera/image': 5}
    assert (record.truth, record.nav, record.guidance, record.route, record.actuators) == (None,) * 5
    an = analyze(record)
    assert an.notes[0] == note and not any('could not be decoded' in n for n in an.notes)
    assert an.metrics['bag']['messages'] == 20
    assert read_bag(_bag_of(tmp_path / 'empty', ())).warnings == ('the bag holds no topics: nothing to analyse',)
    clock = read_bag(_bag_of(tmp_path / 'clock', (tp.CLOCK,)))     # a contract topic, none the analysis decodes
    assert clock.warnings == () and clock.counts == {tp.CLOCK.name: 5}


def test_joint_quantities_come_from_the_recorder_metadata_or_the_field_that_carries_them(tmp_path: Path) -> None:
    """A joint's unit follows its quantity, never its name: declared in the bag's metadata, or
    guessed from the JointState field (position → angle, velocity → shaft speed, effort → force)."""
    for declared in (True, False):
        custom = {'joints': json.dumps({'a': 'angle', 'b': 'shaft_speed', 'c': 'force', 'd': 'position'}),
                  'planes': json.dumps({'heading': ['a', 'c']})} if declared else {}
        path = tmp_path / f'bag{declared}'
        bag = BagWriter(path, (tp.ACTUATOR_STATE,), custom_data=custom)
        for k in range(10):
            msg = mm.joint_state(k * DT_NS, ('a', 'b', 'c', 'd'), ('position', 'velocity', 'effort', 'position'),
                                 (0.1 * k, 100.0, 5.0 * k, 0.02 * k))
            bag.write(tp.ACTUATOR_STATE.name, k * DT_NS, serialize_message(msg))
        bag.close()
        record = read_bag(path)
        joints = analyze(record).metrics['actuators']
        assert {j: joints[j]['quantity'] for j in 'abcd'} == {
            'a': 'angle', 'b': 'shaft_speed', 'c': 'force', 'd': 'position' if declared else 'angle'}
        assert joints['c']['max'] == pytest.approx(45.0) and joints['b']['min'] == 100.0
        assert record.planes == ({'heading': ('a', 'c')} if declared else {})


@pytest.mark.slow
def test_a_run_too_short_to_reach_anything_prints_no_empty_metrics() -> None:
    """One second of the S-route: no waypoint, no steady leg — said in words, no `[]`, no `nan`."""
    from auv_config.scenario import load_scenario
    from auv_sim.headless import headless_metrics, run_headless

    scenario = load_scenario('gao2012_3d')
    lines = headless_metrics(run_headless(scenario, duration=1.0), scenario).lines()
    text = '\n'.join(lines)
    assert lines[0] == 'no waypoint reached'
    assert '[]' not in text and 'nan' not in text.lower() and 't =  s' not in text
