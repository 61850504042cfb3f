"""A bag whose recorder was SIGKILLed mid-run (no metadata.yaml, no MCAP summary) is recovered by
``auv_bag.recover.reindex`` — everything the writer handed to the OS, exactly — and every other
state of a bag directory gets a clear outcome."""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from mcap.reader import make_reader
from mcap.writer import MCAP0_MAGIC
from rclpy.serialization import serialize_message
from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.typesys import Stores, get_typestore

from auv_bag.errors import BagRecoveryError
from auv_bag.reader import read_bag
from auv_bag.recover import bag_state, reindex
from auv_bag.writer import CUSTOM_METADATA, BagWriter
from auv_msgs_py import topics as tp
from auv_ros import messages as mm

TOPICS = (tp.TRUTH_ODOM, tp.ACTUATOR_STATE, tp.CLOCK, tp.MISSION_STATUS)
CUSTOM = {'scenario': 'killed', 'sea': 'calm', 'seed': '7', 'joints': '{"rudder": "angle"}'}
WRITTEN = 20_000
CHUNK = 1 << 20          # BagWriter's default chunk size
RECORD_OVERHEAD = 9 + 22  # an MCAP message record: opcode, length, channel, sequence, two times
STORE = get_typestore(Stores.ROS2_JAZZY)

#: the child: write WRITTEN messages with BagWriter, then die without close()
CHILD = f"""
import os, signal, sys
from pathlib import Path
sys.path.insert(0, {str(Path(__file__).parent)!r})
from test_bag_recovery import CUSTOM, TOPICS, WRITTEN, messages
from auv_bag.writer import BagWriter
bag = BagWriter(Path(sys.argv[1]), TOPICS, custom_data=CUSTOM)
for topic, t, data in messages(WRITTEN):
    bag.write(topic, t, data)
os.kill(os.getpid(), signal.SIGKILL)
"""


def messages(n: int) -> list[tuple[str, int, bytes]]:
    """(topic, log time, CDR) of a deterministic run: odometry, rudder, clock, a status now and then."""
    out = []
    for k in range(n):
        t = k * 10_000_000
        if k % 3 == 0:
            x = [1.5, 0.0, 0.0, 0.0, 0.0, 0.01 * k, 0.1 * k, 2.0, 10.0, 0.0, 0.0, 0.001 * k]
            out.append((tp.TRUTH_ODOM.name, t, serialize_message(mm.odometry(t, x))))
        elif k % 3 == 1:
            msg = mm.joint_state(t, ['rudder'], ['position'], [1e-4 * k])
            out.append((tp.ACTUATOR_STATE.name, t, serialize_message(msg)))
        elif k % 999 == 2:
            out.append((tp.MISSION_STATUS.name, t, serialize_message(mm.status('mission', 'running', f'leg {k}'))))
        else:
            out.append((tp.CLOCK.name, t, serialize_message(mm.clock(t))))
    return out


def _killed_bag(path: Path) -> None:
    done = subprocess.run([sys.executable, '-c', CHILD, str(path)], capture_output=True, text=True, check=False)
    assert done.returncode == -signal.SIGKILL, done.stderr


def _read_all(path: Path) -> list[tuple[str, int, bytes]]:
    with AnyReader([path], default_typestore=STORE) as reader:
        return [(c.topic, t, bytes(raw)) for c, t, raw in reader.messages()]


def _canonical(rows: list[tuple[str, int, bytes]]) -> list[tuple[str, int, bytes]]:
    """The rows with each CDR payload re-serialized by rosbags: rclpy leaves alignment padding
    uninitialised, so the same message serialized in another process differs in those bytes."""
    types = {t.name: t.type for t in TOPICS}
    return [(topic, t, bytes(STORE.serialize_cdr(STORE.deserialize_cdr(raw, types[topic]), types[topic])))
            for topic, t, raw in rows]


def _metadata(path: Path) -> dict:
    return yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']


def _closed_bag(path: Path, n: int = 3000) -> list[tuple[str, int, bytes]]:
    written = messages(n)
    bag = BagWriter(path, TOPICS, custom_data=CUSTOM)
    for topic, t, data in written:
        bag.write(topic, t, data)
    bag.close()
    return written


@pytest.mark.slow
def test_a_sigkilled_recorder_s_bag_is_reindexed_with_everything_that_reached_the_disk(tmp_path: Path) -> None:
    path = tmp_path / 'run'
    _killed_bag(path)
    assert bag_state(path) == 'damaged' and not (path / 'metadata.yaml').exists()
    with pytest.raises((OSError, AnyReaderError)):
        _read_all(path)
    damaged = (path / 'run_0.mcap').read_bytes()

    report = reindex(path)

    written = messages(WRITTEN)
    got = _read_all(path)
    assert _canonical(got) == _canonical(written[:len(got)])    # a prefix, in order, exactly
    lost = written[len(got):]
    # only the chunk being built in memory is lost: it was not full (≤ chunk_size bytes of records)
    assert sum(RECORD_OVERHEAD + len(d) for _, _, d in lost) <= CHUNK
    assert len(got) >= WRITTEN - CHUNK // min(RECORD_OVERHEAD + len(d) for _, _, d in lost)
    assert report.messages == len(got) and report.rewritten and report.cut
    assert report.damaged_tail_bytes == 0      # write-through: the file ends on a record boundary
    expected = {t.name: sum(1 for topic, _, _ in got if topic == t.name) for t in TOPICS}
    assert report.counts == expected
    info = _metadata(path)
    assert info['message_count'] == len(got) and info['custom_data'] == CUSTOM
    assert {t['topic_metadata']['name']: t['message_count'] for t in info['topics_with_message_count']} == expected
    assert info['starting_time']['nanoseconds_since_epoch'] == 0
    assert info['duration']['nanoseconds'] == got[-1][1]
    assert report.kept == (path / 'run_0.mcap.damaged',)
    assert (path / 'run_0.mcap.damaged').read_bytes() == damaged    # the user's data, untouched

    with (path / 'run_0.mcap').open('rb') as f:
        reader = make_reader(f)
        channels = {c.topic: c for c in reader.get_summary().channels.values()}
        sequences = [m.sequence for _, _, m in reader.iter_messages(topics=[tp.CLOCK.name])]
        records = {m.name: m.metadata for m in reader.iter_metadata()}
    assert 'durability: transient_local' in channels[tp.MISSION_STATUS.name].metadata['offered_qos_profiles']
    assert channels[tp.TRUTH_ODOM.name].metadata['topic_type_hash'].startswith('RIHS01_')
    assert sequences == list(range(expected[tp.CLOCK.name]))
    assert records[CUSTOM_METADATA] == CUSTOM
    assert yaml.safe_load(records['rosbag2']['serialized_metadata']) == info

    record = read_bag(path)
    assert record.warnings == () and record.counts == expected and record.metadata == CUSTOM
    assert record.truth is not None and len(record.truth.t) == expected[tp.TRUTH_ODOM.name]
    assert bag_state(path) == 'ok'
    with pytest.raises(BagRecoveryError, match='already intact'):
        reindex(path)


def test_an_intact_bag_is_refused_and_left_as_it_was(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    _closed_bag(path)
    before = {p.name: p.read_bytes() for p in path.iterdir()}
    assert bag_state(path) == 'ok'
    with pytest.raises(BagRecoveryError, match='already intact'):
        reindex(path)
    assert {p.name: p.read_bytes() for p in path.iterdir()} == before
    with (path / 'bag_0.mcap').open('rb') as f:
        assert {m.name: m.metadata for m in make_reader(f).iter_metadata()}[CUSTOM_METADATA] == CUSTOM


def test_no_bag_is_missing_and_a_clear_error(tmp_path: Path) -> None:
    (tmp_path / 'empty').mkdir()
    for path in (tmp_path / 'empty', tmp_path / 'nowhere'):
        assert bag_state(path) == 'missing'
        with pytest.raises(BagRecoveryError, match='no bag to reindex'):
            reindex(path)
    assert list((tmp_path / 'empty').iterdir()) == []


def test_a_file_cut_inside_its_header_has_nothing_to_recover(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    path.mkdir()
    (path / 'bag_0.mcap').write_bytes(MCAP0_MAGIC)
    assert bag_state(path) == 'damaged'
    with pytest.raises(BagRecoveryError, match='cut inside its MCAP header'):
        reindex(path)
    assert [p.name for p in path.iterdir()] == ['bag_0.mcap']


def test_a_recorder_killed_before_its_first_chunk_has_nothing_to_recover(tmp_path: Path) -> None:
    """The header and the custom_data record are on disk at once; the messages are not yet."""
    path = tmp_path / 'bag'
    bag = BagWriter(path, TOPICS, custom_data=CUSTOM)
    for topic, t, data in messages(10):
        bag.write(topic, t, data)
    assert bag_state(path) == 'damaged'
    with pytest.raises(BagRecoveryError, match='no complete chunk'):
        reindex(path)
    assert sorted(p.name for p in path.iterdir()) == ['bag_0.mcap']
    bag.close()


def test_a_file_cut_inside_a_chunk_drops_the_partial_record(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    written = _closed_bag(path, 9000)
    (path / 'metadata.yaml').unlink()
    data = (path / 'bag_0.mcap').read_bytes()
    (path / 'bag_0.mcap').write_bytes(data[: len(data) // 2])
    report = reindex(path)
    got = _read_all(path)
    assert got == written[:len(got)] and 0 < len(got) < len(written)
    assert report.cut and 0 < report.damaged_tail_bytes < len(data) // 2
    assert _metadata(path)['custom_data'] == CUSTOM


def test_a_complete_mcap_without_metadata_yaml_gets_only_a_new_metadata_yaml(tmp_path: Path) -> None:
    """What ``ros2 bag reindex`` itself is for; the MCAP stays as it is."""
    path = tmp_path / 'bag'
    written = _closed_bag(path)
    expected = _metadata(path)
    (path / 'metadata.yaml').unlink()
    mcap = (path / 'bag_0.mcap').read_bytes()
    assert bag_state(path) == 'damaged'
    report = reindex(path)
    assert not report.rewritten and not report.cut and report.damaged_tail_bytes == 0 and report.kept == ()
    assert report.messages == len(written)
    assert _metadata(path) == expected and (path / 'bag_0.mcap').read_bytes() == mcap
    assert bag_state(path) == 'ok'


def test_zeros_where_the_end_never_got_written_count_as_the_damaged_tail(tmp_path: Path) -> None:
    """Write-through: while the writer is open, every finished chunk is already in the file."""
    live = tmp_path / 'live'
    bag = BagWriter(live, TOPICS, custom_data=CUSTOM, chunk_size=4096)
    written = messages(2000)
    for topic, t, data in written:
        bag.write(topic, t, data)
    on_disk = (live / 'live_0.mcap').read_bytes()      # what a SIGKILL now would leave
    bag.close()
    path = tmp_path / 'bag'
    path.mkdir()
    (path / 'bag_0.mcap').write_bytes(on_disk + bytes(4096))
    report = reindex(path)
    assert report.cut and report.damaged_tail_bytes == 4096
    got = _read_all(path)
    assert got == written[:len(got)]
    assert sum(RECORD_OVERHEAD + len(d) for _, _, d in written[len(got):]) <= 4096
