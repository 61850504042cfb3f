"""A bag with a damaged chunk — bytes flipped inside its compressed data, a CRC that no longer
matches, a malformed record inside — is reindexed with every intact chunk before and after the
damage, exactly (counted here chunk by chunk with mcap's own stream reader); the damaged file is
kept and the report says what was dropped and why. Read as it is, such a bag gives what comes
before the damage, with one warning naming it."""

from __future__ import annotations

import re
import struct
from pathlib import Path

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader
from mcap.records import Chunk, ChunkIndex, Message
from mcap.stream_reader import StreamReader, breakup_chunk
from mcap.writer import CompressionType, Writer
from rosbags.highlevel import AnyReader
from test_bag_recovery import CUSTOM, STORE, TOPICS, messages

from auv_bag.errors import BagRecoveryError
from auv_bag.reader import DECODED, read_bag
from auv_bag.recover import DamagedChunk, bag_state, damaged_chunks, reindex
from auv_bag.writer import BagWriter
from auv_msgs_py import topics as tp

Row = tuple[str, int, bytes]   # topic, log time, CDR
#: a chunk record's header before its compressed records: opcode, length, start and end times,
#: uncompressed size, CRC, then the compression's name (length-prefixed) and the records' length
CRC_AT = 1 + 8 + 8 + 8 + 8
ZSTD_RECORDS_AT = CRC_AT + 4 + 4 + len('zstd') + 8
PLAIN_RECORDS_AT = CRC_AT + 4 + 4 + 8


def _deterministic(n: int) -> list[Row]:
    """``messages(n)`` re-serialized by rosbags: rclpy leaves alignment padding uninitialised, so
    the compressed bytes — and what flipping a few of them does — would change from run to run."""
    types = {t.name: t.type for t in TOPICS}
    return [(topic, t, bytes(STORE.serialize_cdr(STORE.deserialize_cdr(raw, types[topic]), types[topic])))
            for topic, t, raw in messages(n)]


def _bag(path: Path, n: int = 3000) -> Path:
    """A closed bag of ``n`` messages in 64 KiB zstd chunks; its MCAP file."""
    bag = BagWriter(path, TOPICS, custom_data=CUSTOM, chunk_size=1 << 16)
    for topic, t, data in _deterministic(n):
        bag.write(topic, t, data)
    bag.close()
    return bag.mcap_path


def _plain_bag(path: Path, n: int = 3000) -> Path:
    """The messages in uncompressed chunks without CRCs, as other MCAP writers can make them."""
    path.mkdir()
    file = path / 'bag_0.mcap'
    with file.open('wb') as stream:
        writer = Writer(stream, chunk_size=1 << 16, compression=CompressionType.NONE, enable_crcs=False)
        writer.start(profile='ros2', library='another writer')
        channels = {}
        for topic in TOPICS:
            schema = writer.register_schema(topic.type, 'ros2msg', STORE.generate_msgdef(topic.type)[0].encode())
            channels[topic.name] = writer.register_channel(topic.name, 'cdr', schema)
        for topic_name, t, data in messages(n):
            writer.add_message(channels[topic_name], log_time=t, data=data, publish_time=t)
        writer.finish()
    return file


def _chunks(file: Path) -> list[ChunkIndex]:
    with file.open('rb') as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None
    return sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset)


def _chunk_messages(file: Path) -> list[list[Row]]:
    """Each chunk's messages in file order, by mcap's stream reader."""
    with file.open('rb') as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None
    topics = {c.id: c.topic for c in summary.channels.values()}
    with file.open('rb') as stream:
        return [[(topics[m.channel_id], m.log_time, m.data) for m in breakup_chunk(r) if isinstance(m, Message)]
                for r in StreamReader(stream, emit_chunks=True).records if isinstance(r, Chunk)]


def _except(chunks: list[list[Row]], *dropped: int) -> list[Row]:
    return [row for k, rows in enumerate(chunks) if k not in dropped for row in rows]


def _flip(file: Path, offset: int, count: int = 4) -> None:
    data = bytearray(file.read_bytes())
    for k in range(offset, offset + count):
        data[k] ^= 0xFF
    file.write_bytes(bytes(data))


def _read_all(path: Path) -> list[Row]:
    with AnyReader([path], default_typestore=STORE) as reader:
        return [(c.topic, t, bytes(raw)) for c, t, raw in reader.messages()]


def _metadata_counts(path: Path) -> dict[str, int]:
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    return {t['topic_metadata']['name']: t['message_count'] for t in info['topics_with_message_count']}


def _topic_counts(rows: list[Row]) -> dict[str, int]:
    return {t.name: sum(1 for topic, _, _ in rows if topic == t.name) for t in TOPICS}


def test_flipped_bytes_that_break_decompression_drop_that_chunk_and_nothing_else(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    file = _bag(path)
    chunks, per_chunk = _chunks(file), _chunk_messages(file)
    assert len(chunks) == len(per_chunk) == 14 and damaged_chunks(file) == ()
    bad = chunks[5]
    _flip(file, bad.chunk_start_offset + ZSTD_RECORDS_AT + 12)     # just past the zstd frame's header
    damaged = file.read_bytes()
    assert bag_state(path) == 'ok'          # nothing decompressed there: only a scan of the chunks shows it
    reason = 'zstd decompression failed (decompression error: Data corruption detected)'
    assert damaged_chunks(file) == (DamagedChunk(6, bad.chunk_start_offset, reason, len(per_chunk[5])),)

    report = reindex(path)

    expected = _except(per_chunk, 5)
    assert _read_all(path) == expected
    assert report.messages == len(expected) and report.counts == _topic_counts(expected)
    assert report.rewritten and not report.cut and report.damaged_tail_bytes == 0
    assert report.chunks == 14 and report.dropped == damaged_chunks(path / 'bag_0.mcap.damaged')
    assert report.describe() == (
        f'{path}: MCAP and metadata.yaml rebuilt, {len(expected)} messages on 4 topics, 0 damaged bytes dropped; '
        'original kept as bag_0.mcap.damaged, metadata.yaml.damaged; 1 of 14 chunks damaged and dropped with '
        f'{len(per_chunk[5])} messages: chunk 6 at byte {bad.chunk_start_offset}: {reason}')
    assert (path / 'bag_0.mcap.damaged').read_bytes() == damaged
    assert _metadata_counts(path) == _topic_counts(expected)
    assert bag_state(path) == 'ok' and damaged_chunks(path / 'bag_0.mcap') == ()
    with pytest.raises(BagRecoveryError, match='already intact'):
        reindex(path)


def test_flipped_bytes_that_still_decompress_fail_the_crc_and_a_first_chunk_loses_only_its_messages(
        tmp_path: Path) -> None:
    """The first chunk holds every schema and channel; the summary has them too."""
    path = tmp_path / 'bag'
    file = _bag(path)
    first, per_chunk = _chunks(file)[0], _chunk_messages(file)
    (crc,) = struct.unpack_from('<I', file.read_bytes(), first.chunk_start_offset + CRC_AT)
    _flip(file, first.chunk_start_offset + first.chunk_length // 2)

    report = reindex(path)

    expected = _except(per_chunk, 0)
    assert _read_all(path) == expected and report.messages == len(expected)
    (dropped,) = report.dropped
    assert (dropped.number, dropped.offset, dropped.messages) == (1, first.chunk_start_offset, len(per_chunk[0]))
    assert re.fullmatch(rf'CRC mismatch \(stored {crc:#010x}, computed 0x[0-9a-f]{{8}}\)', dropped.reason)
    assert not dropped.reason.endswith(f'{crc:#010x})')


def test_a_malformed_record_inside_an_unchecked_chunk_drops_that_chunk(tmp_path: Path) -> None:
    """No compression and no CRC: the next-to-last record's length swallows most of the last one,
    whose 5 remaining bytes are no record header."""
    path = tmp_path / 'bag'
    file = _plain_bag(path)
    bad, per_chunk = _chunks(file)[3], _chunk_messages(file)
    data = bytearray(file.read_bytes())
    starts, at = [], bad.chunk_start_offset + PLAIN_RECORDS_AT
    while at < bad.chunk_start_offset + bad.chunk_length:
        starts.append(at)
        at += 9 + struct.unpack_from('<Q', data, at + 1)[0]
    (length,) = struct.unpack_from('<Q', data, starts[-2] + 1)
    struct.pack_into('<Q', data, starts[-2] + 1, length + at - starts[-1] - 5)
    file.write_bytes(bytes(data))

    report = reindex(path)

    expected = _except(per_chunk, 3)
    assert _read_all(path) == expected and report.messages == len(expected)
    reason = 'malformed record inside (unpack requires a buffer of 8 bytes)'
    assert report.dropped == (DamagedChunk(4, bad.chunk_start_offset, reason, len(per_chunk[3])),)
    assert report.rewritten and report.kept == (path / 'bag_0.mcap.damaged',)   # there was no metadata.yaml


def test_a_cut_bag_with_a_damaged_chunk_keeps_the_chunks_around_it(tmp_path: Path) -> None:
    """A recorder killed mid-run, and a chunk damaged before: both losses, and both reported."""
    path = tmp_path / 'bag'
    file = _bag(path)
    chunks, per_chunk = _chunks(file), _chunk_messages(file)
    (path / 'metadata.yaml').unlink()
    _flip(file, chunks[2].chunk_start_offset + ZSTD_RECORDS_AT + 100)
    cut = chunks[9].chunk_length // 2
    file.write_bytes(file.read_bytes()[:chunks[9].chunk_start_offset + cut])    # cut inside chunk 10

    report = reindex(path)

    expected = _except(per_chunk[:9], 2)
    assert _read_all(path) == expected and report.messages == len(expected)
    assert report.cut and report.chunks == 9 and [d.number for d in report.dropped] == [3]
    assert report.damaged_tail_bytes == cut and report.kept == (path / 'bag_0.mcap.damaged',)


def test_a_bag_whose_every_chunk_is_damaged_has_nothing_to_recover(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    file = _bag(path, 100)
    (chunk,) = _chunks(file)
    (crc,) = struct.unpack_from('<I', file.read_bytes(), chunk.chunk_start_offset + CRC_AT)
    _flip(file, chunk.chunk_start_offset + CRC_AT)    # the stored CRC itself
    before = {p.name: p.read_bytes() for p in path.iterdir()}
    with pytest.raises(BagRecoveryError) as raised:
        reindex(path)
    assert str(raised.value) == (
        f'bag_0.mcap: no intact chunk, 1 damaged (the first: chunk 1 at byte {chunk.chunk_start_offset}: '
        f'CRC mismatch (stored {crc ^ 0xFFFFFFFF:#010x}, computed {crc:#010x})); nothing to recover')
    assert {p.name: p.read_bytes() for p in path.iterdir()} == before


def _warning(chunk: ChunkIndex, number: int, reason: str, read: int) -> str:
    return (f'damaged bag (bag_0.mcap chunk {number} at byte {chunk.chunk_start_offset}: {reason}): analysed the '
            f'{read} messages before the damage; `auv-sim bag reindex` recovers the intact chunks after it')


def test_a_bag_read_as_it_is_gives_what_comes_before_a_damaged_chunk_and_one_warning(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    file = _bag(path)
    chunks, per_chunk = _chunks(file), _chunk_messages(file)
    _flip(file, chunks[5].chunk_start_offset + ZSTD_RECORDS_AT + 12)

    record = read_bag(path)

    before = _except(per_chunk[:5])      # one message a stamp: no chunk shares one with the next
    decoded = {t.name for t in DECODED}
    reason = 'zstd decompression failed (decompression error: Data corruption detected)'
    assert record.warnings == (_warning(chunks[5], 6, reason, sum(1 for r in before if r[0] in decoded)),)
    assert record.truth is not None
    np.testing.assert_array_equal(record.truth.t, [t / 1e9 for topic, t, _ in before if topic == tp.TRUTH_ODOM.name])
    assert record.counts == _topic_counts(_except(per_chunk))      # what the bag's summary says it holds


def test_a_damaged_first_chunk_leaves_nothing_read_and_says_so(tmp_path: Path) -> None:
    """rosbags finds the CRC mismatch itself (a ReaderError); the warning names it as the scan does."""
    path = tmp_path / 'bag'
    file = _bag(path)
    first = _chunks(file)[0]
    _flip(file, first.chunk_start_offset + first.chunk_length // 2)
    (damage,) = damaged_chunks(file)

    record = read_bag(path)

    assert record.warnings == (_warning(first, 1, damage.reason, 0),)
    assert record.truth is None and record.actuators is None and record.status == {}
