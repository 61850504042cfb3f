"""Recover a rosbag2 MCAP bag whose recorder died before ``BagWriter.close()`` (SIGKILL, the OOM
killer, a crash): no metadata.yaml, and an MCAP file without summary or footer that
``rosbags.highlevel.AnyReader`` will not open; or a bag with damaged chunks (flipped bits on a
disk or in a copy), which the readers give up on at the first of them.

Modelled on ``ros2 bag reindex`` (rosbag2), which rebuilds a bag's metadata.yaml from its storage
files. Here the storage file itself needs repair too: ``reindex`` reads the MCAP sequentially up
to its first incomplete or unreadable record, copies everything before it (schemas, channels with
their metadata, messages with their log/publish times and sequences, metadata records, attachments)
into a complete MCAP — summary, indexes, the ``rosbag2`` metadata record — and writes
metadata.yaml with the same functions ``BagWriter.close`` uses. The bag's custom_data comes back
from the ``auv_gnc`` metadata record ``BagWriter`` writes at the start.

A chunk whose record is whole but whose content is not — it will not decompress, fails its CRC,
or holds a malformed record — is dropped and the scan goes on past it (its length is outside the
compressed data), so every intact chunk before and after it is recovered; the messages it held
are counted from the message indexes that follow it. The schemas and channels of a complete file
come from its summary first, so a damaged first chunk (where the writer put them) loses no more
than its own messages. ``Reindexed.describe`` names each dropped chunk and why.

Nothing is deleted: the damaged MCAP is kept beside the new one as ``<name>.mcap.damaged`` (an
metadata.yaml that was there as ``metadata.yaml.damaged``). An intact bag (every chunk readable)
is refused with ``BagRecoveryError`` ("already intact"). A bag whose MCAP is complete but whose
metadata.yaml is missing or unreadable gets a new metadata.yaml only, as ``ros2 bag reindex``
does. Only one-file bags (what ``BagWriter`` writes) are handled. ``bag_state`` tells a killed
recorder's bag from a finished one without decompressing anything; ``damaged_chunks`` finds the
damaged chunks of a complete one.
"""

from __future__ import annotations

import os
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from io import BytesIO
from pathlib import Path
from typing import Any, BinaryIO, Literal

import yaml
from mcap.data_stream import ReadDataStream
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.reader import make_reader
from mcap.records import Attachment, Channel, Chunk, Header, McapRecord, Message, Metadata, Schema
from mcap.stream_reader import CRCValidationError, breakup_chunk
from mcap.summary import Summary
from mcap.writer import MCAP0_MAGIC, Writer
from zstandard import ZstdError

from auv_bag.errors import BagRecoveryError
from auv_bag.writer import CUSTOM_METADATA, ROSBAG2_METADATA, McapOutput, TopicInfo, bag_info, write_metadata_yaml

#: what a damaged record raises: a chunk that fails its CRC (a ValueError) or will not decompress
#: (zstd; lz4 raises RuntimeError), a record cut short or malformed
_DAMAGE = (McapError, ValueError, ZstdError, RuntimeError, struct.error, EOFError)

BagState = Literal['ok', 'damaged', 'missing']
_PREFIX = struct.Struct('<BQ')   # record opcode, body length
_OPCODES = frozenset(Opcode)
_USER_OPCODES = 0x80             # 0x80-0xff: user records, skipped; below: the spec's
_INDEX_HEAD = 2 + 4              # a message index record: channel id, entries' length, then the entries
_INDEX_ENTRY = 8 + 8             # one entry: log time, offset
#: the top-level records worth copying besides chunks; indexes, statistics and summary records are rebuilt
_READERS = {Opcode.HEADER: Header.read, Opcode.SCHEMA: Schema.read, Opcode.CHANNEL: Channel.read,
            Opcode.METADATA: Metadata.read, Opcode.ATTACHMENT: Attachment.read}


@dataclass(frozen=True)
class DamagedChunk:
    """A chunk record that is whole but whose content is not; ``reindex`` drops it."""

    number: int                  # its place among the file's chunk records, from 1
    offset: int                  # where its record starts in the file (bytes)
    reason: str                  # what is wrong with it, in words
    messages: int | None         # the messages its message indexes list (None: the file has no indexes)

    def describe(self) -> str:
        """``chunk N at byte B: why``."""
        return f'chunk {self.number} at byte {self.offset}: {self.reason}'


@dataclass(frozen=True)
class Reindexed:
    """What ``reindex`` recovered."""

    path: Path                   # the bag directory
    messages: int                # messages in the rebuilt bag
    counts: dict[str, int]       # topic → messages
    rewritten: bool              # the MCAP was rebuilt (else it was complete and only metadata.yaml was)
    cut: bool                    # the MCAP ended before its footer: what the recorder still held is lost
    damaged_tail_bytes: int      # bytes after the last complete record, not recoverable
    kept: tuple[Path, ...]       # the originals set aside (renamed): the damaged MCAP, an old metadata.yaml
    chunks: int                  # chunk records in the original MCAP
    dropped: tuple[DamagedChunk, ...]   # its damaged chunks, left out of the rebuilt one

    def describe(self) -> str:
        """One line for a command-line report."""
        rebuilt = 'MCAP and metadata.yaml rebuilt' if self.rewritten else 'metadata.yaml rebuilt'
        kept = f'; original kept as {", ".join(p.name for p in self.kept)}' if self.kept else ''
        return (f'{self.path}: {rebuilt}, {self.messages} messages on {len(self.counts)} topics, '
                f'{self.damaged_tail_bytes} damaged bytes dropped{kept}{self._dropped()}')

    def _dropped(self) -> str:
        """What the damaged chunks took with them (nothing if there were none)."""
        if not self.dropped:
            return ''
        held = [d.messages for d in self.dropped]
        lost = 'their messages (not indexed)' if None in held else f'{sum(m or 0 for m in held)} messages'
        return (f'; {len(self.dropped)} of {self.chunks} chunks damaged and dropped with {lost}: '
                + '; '.join(d.describe() for d in self.dropped))


def bag_state(path: Path) -> BagState:
    """'ok': ``path`` is a bag directory with a readable metadata.yaml and complete MCAP files
    (summary and footer); 'damaged': it holds an .mcap file but metadata.yaml is missing or
    unreadable, or an MCAP lacks its summary/footer (``reindex`` applies); 'missing': no
    .mcap file there (not a directory, or nothing to read). Nothing is decompressed: a damaged
    chunk inside a complete MCAP is for ``damaged_chunks`` to find."""
    files = _mcap_files(Path(path))
    if not files:
        return 'missing'
    if _metadata_readable(Path(path)) and all(map(_has_summary, files)):
        return 'ok'
    return 'damaged'


def reindex(path: Path) -> Reindexed:
    """Make the damaged bag directory ``path`` readable again, as ``ros2 bag reindex`` does for
    rosbag2 (see the module docstring);
    ``BagRecoveryError`` if there is no bag, it is intact, split, or nothing is recoverable —
    the directory is then left untouched."""
    path = Path(path)
    file = _single_mcap(path)
    copy, scan = _read(file, None)
    rewrite = not scan.complete or bool(scan.damaged) or not _has_summary(file)
    if not rewrite and _metadata_readable(path):
        raise BagRecoveryError(f'{path}: already intact (metadata.yaml, a complete MCAP, every chunk readable); '
                               'nothing to reindex')
    kept = []
    if rewrite:
        tmp = file.with_name(file.name + '.reindexing')
        copy, _ = _read(file, tmp)
        kept.append(_set_aside(file, replacement=tmp))
    if (path / 'metadata.yaml').exists():
        kept.append(_set_aside(path / 'metadata.yaml'))
    write_metadata_yaml(path, copy.info(file.name))
    return Reindexed(path, copy.messages, copy.counts(), rewrite, not scan.complete, scan.size - scan.good_end,
                     tuple(kept), scan.chunks, scan.damaged)


def damaged_chunks(file: Path) -> tuple[DamagedChunk, ...]:
    """The chunks of the MCAP ``file`` that will not decompress, fail their CRC or hold a
    malformed record, in file order, up to where the file ends or is cut
    (``BagRecoveryError`` if it is not an MCAP file)."""
    return _read(Path(file), None)[1].damaged


def _mcap_files(path: Path) -> list[Path]:
    return sorted(p for p in path.glob('*.mcap') if p.is_file()) if path.is_dir() else []


def _has_summary(file: Path) -> bool:
    """The MCAP ends with a footer that points at a readable summary."""
    return _summary(file) is not None


def _summary(file: Path) -> Summary | None:
    """The summary the MCAP's footer points at (None: no footer, or unreadable)."""
    try:
        with file.open('rb') as stream:
            return make_reader(stream).get_summary()
    except (McapError, EOFError, ValueError, OSError, struct.error):
        return None


def _metadata_readable(path: Path) -> bool:
    try:
        info = yaml.safe_load((path / 'metadata.yaml').read_text(encoding='utf-8'))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return False
    return isinstance(info, dict) and isinstance(info.get('rosbag2_bagfile_information'), dict)


def _single_mcap(path: Path) -> Path:
    """The one MCAP file of the bag ``reindex`` is to check and repair."""
    files = _mcap_files(path)
    if not files:
        raise BagRecoveryError(f'{path}: no bag to reindex (not a directory holding an .mcap file)')
    if len(files) > 1:
        raise BagRecoveryError(f'{path}: {len(files)} .mcap files; only one-file bags can be reindexed')
    return files[0]


def _set_aside(file: Path, replacement: Path | None = None) -> Path:
    """Keep ``file`` as ``<file>.damaged`` (or ``.damaged.N`` if taken), then move
    ``replacement`` (if any) into its place. With a hard link the original name never
    goes missing; where links are unsupported the file is renamed."""
    kept = file.with_name(file.name + '.damaged')
    n = 0
    while kept.exists():
        n += 1
        kept = file.with_name(f'{file.name}.damaged.{n}')
    if replacement is None:
        file.replace(kept)
        return kept
    try:
        os.link(file, kept)
    except OSError:
        file.replace(kept)
    replacement.replace(file)
    return kept


class _BadChunk(Exception):
    """A chunk whose content cannot be read; the message says why."""


class _Scan:
    """Sequential read of an MCAP file's top-level records, as ``StreamReader`` does, but
    stopping quietly at the first incomplete or unreadable record (where a killed recorder's
    file ends) and keeping the offset where the good data ends; a damaged chunk is noted and
    passed over."""

    def __init__(self, stream: BinaryIO, name: str) -> None:
        self._stream = stream
        self._name = name
        self.size = os.fstat(stream.fileno()).st_size
        self.good_end = 0        # bytes of magic and whole records (a damaged chunk's too)
        self.complete = False    # the footer and the closing magic were reached
        self.chunks = 0          # chunk records met
        self._damaged: list[tuple[int, int, str]] = []   # (chunk number, offset, reason)
        self._indexed: dict[int, int] = {}               # damaged chunk number → messages its indexes list

    @property
    def damaged(self) -> tuple[DamagedChunk, ...]:
        """The damaged chunks met so far."""
        return tuple(DamagedChunk(n, offset, reason, self._indexed.get(n)) for n, offset, reason in self._damaged)

    def records(self) -> Iterator[McapRecord]:
        """Header, schemas, channels, messages (out of their chunks), metadata, attachments."""
        self._magic()
        while (frame := self._frame()) is not None:
            opcode, body = frame
            try:
                records = self._contents(opcode, body)
            except _DAMAGE:
                return
            self.good_end += _PREFIX.size + len(body)
            yield from records
            if opcode == Opcode.FOOTER:
                if self._stream.read(len(MCAP0_MAGIC)) == MCAP0_MAGIC:
                    self.complete = True
                    self.good_end += len(MCAP0_MAGIC)
                return

    def _contents(self, opcode: int, body: bytes) -> list[McapRecord]:
        """The records one top-level record gives: none for a damaged chunk, which is noted,
        as are the messages the indexes after it list."""
        if opcode == Opcode.CHUNK:
            self.chunks += 1
            try:
                return _chunk_records(body)
            except _BadChunk as exc:
                self._damaged.append((self.chunks, self.good_end, str(exc)))
                return []
        if opcode == Opcode.MESSAGE_INDEX and self._damaged and self._damaged[-1][0] == self.chunks:
            self._indexed[self.chunks] = self._indexed.get(self.chunks, 0) + (len(body) - _INDEX_HEAD) // _INDEX_ENTRY
        return _decode(opcode, body)

    def _magic(self) -> None:
        magic = self._stream.read(len(MCAP0_MAGIC))
        if len(magic) < len(MCAP0_MAGIC):
            raise BagRecoveryError(f'{self._name}: cut inside the MCAP magic ({self.size} bytes); nothing to recover')
        if magic != MCAP0_MAGIC:
            raise BagRecoveryError(f'{self._name}: not an MCAP file')
        self.good_end = len(magic)

    def _frame(self) -> tuple[int, bytes] | None:
        """(opcode, body) of the next record, None if it is not all there."""
        prefix = self._stream.read(_PREFIX.size)
        if len(prefix) < _PREFIX.size:
            return None
        opcode, length = _PREFIX.unpack(prefix)
        if opcode not in _OPCODES and opcode < _USER_OPCODES:   # e.g. zeros where data never got written
            return None
        if length > self.size - self.good_end - _PREFIX.size:
            return None
        return opcode, self._stream.read(length)


def _decode(opcode: int, body: bytes) -> list[McapRecord]:
    stream = ReadDataStream(BytesIO(body))
    if opcode == Opcode.MESSAGE:
        return [Message.read(stream, len(body))]
    read = _READERS.get(opcode)
    return [] if read is None else [read(stream)]


def _chunk_records(body: bytes) -> list[McapRecord]:
    """The schemas, channels and messages of a chunk; ``_BadChunk`` if its header is malformed,
    it will not decompress, it fails its CRC or it holds a malformed record."""
    try:
        chunk = Chunk.read(ReadDataStream(BytesIO(body)))
    except _DAMAGE as exc:
        raise _BadChunk(f'malformed chunk header ({_text(exc)})') from exc
    try:
        return breakup_chunk(chunk, validate_crc=True)
    except CRCValidationError as exc:
        raise _BadChunk(f'CRC mismatch (stored {exc.expected:#010x}, computed {exc.actual:#010x})') from exc
    except (ZstdError, RuntimeError) as exc:
        raise _BadChunk(f'{chunk.compression} decompression failed ({_text(exc)})') from exc
    except _DAMAGE as exc:
        raise _BadChunk(f'malformed record inside ({_text(exc)})') from exc


def _text(exc: BaseException) -> str:
    """An exception in words: its message, or its type where it has none."""
    return str(exc) or type(exc).__name__


@dataclass
class _Topic:
    name: str
    type: str
    encoding: str
    metadata: dict[str, str]
    channel_id: int          # in the output
    count: int = 0


@dataclass
class _Copy:
    """What the scan recovers, copied into ``out`` as it is read (None: only counted).
    Repeated schemas and channels (summary sections, other writers' chunks) are copied once."""

    out: Writer | None
    schemas: dict[int, tuple[int, str]] = field(default_factory=lambda: {0: (0, '')})  # id → (output id, type)
    channels: dict[int, _Topic] = field(default_factory=dict)
    custom_data: dict[str, str] = field(default_factory=dict)
    start: int | None = None
    end: int = 0

    @property
    def messages(self) -> int:
        return sum(t.count for t in self.channels.values())

    def counts(self) -> dict[str, int]:
        counts: dict[str, int] = {}
        for t in self.channels.values():
            counts[t.name] = counts.get(t.name, 0) + t.count
        return counts

    def info(self, file_name: str) -> dict[str, Any]:
        """metadata.yaml's content for the copied file."""
        topics = [TopicInfo(t.name, t.type, t.metadata.get('offered_qos_profiles', ''),
                            t.metadata.get('topic_type_hash', ''), t.count, t.encoding)
                  for t in self.channels.values()]
        return bag_info(file_name, topics, self.start, self.end, self.custom_data)

    def add(self, record: McapRecord) -> None:
        if isinstance(record, Message):
            self._message(record)
        elif isinstance(record, Schema):
            self._schema(record)
        elif isinstance(record, Channel):
            self._channel(record)
        elif isinstance(record, Metadata):
            self._metadata(record)
        elif isinstance(record, Attachment) and self.out is not None:
            self.out.add_attachment(record.create_time, record.log_time, record.name, record.media_type,
                                    record.data)

    def _schema(self, s: Schema) -> None:
        if s.id not in self.schemas:
            sid = self.out.register_schema(s.name, s.encoding, s.data) if self.out is not None else s.id
            self.schemas[s.id] = (sid, s.name)

    def _channel(self, c: Channel) -> None:
        if c.id in self.channels:
            return
        sid, type_name = self.schemas.get(c.schema_id, (0, ''))
        cid = (self.out.register_channel(c.topic, c.message_encoding, sid, dict(c.metadata))
               if self.out is not None else c.id)
        self.channels[c.id] = _Topic(c.topic, type_name, c.message_encoding, dict(c.metadata), cid)

    def _message(self, m: Message) -> None:
        topic = self.channels.get(m.channel_id)
        if topic is None:   # no channel record before it: undecodable, dropped
            return
        if self.out is not None:
            self.out.add_message(topic.channel_id, log_time=m.log_time, data=m.data, publish_time=m.publish_time,
                                 sequence=m.sequence)
        topic.count += 1
        self.start = m.log_time if self.start is None else min(self.start, m.log_time)
        self.end = max(self.end, m.log_time)

    def _metadata(self, m: Metadata) -> None:
        if m.name == ROSBAG2_METADATA:   # describes the old file; the new one gets its own
            return
        if m.name == CUSTOM_METADATA:
            self.custom_data = dict(m.metadata)
        if self.out is not None:
            self.out.add_metadata(m.name, dict(m.metadata))


def _read(file: Path, tmp: Path | None) -> tuple[_Copy, _Scan]:
    """Scan ``file``; with ``tmp``, copy what it holds into a complete MCAP there (same profile
    and library), removed again if that fails or recovers no message."""
    with file.open('rb') as stream:
        scan = _Scan(stream, file.name)
        records = scan.records()
        header = next(records, None)
        if not isinstance(header, Header):
            raise BagRecoveryError(f'{file.name}: cut inside its MCAP header ({scan.size} bytes); nothing to recover')
        out = McapOutput(tmp, profile=header.profile, library=header.library) if tmp is not None else None
        copy = _Copy(out.writer if out is not None else None)
        try:
            for record in _definitions(file):
                copy.add(record)
            for record in records:
                copy.add(record)
            if out is not None:
                _finish(out, copy, scan, file.name)
        except BaseException:
            if out is not None:
                out.abandon()
                out.path.unlink(missing_ok=True)
            raise
    return copy, scan


def _definitions(file: Path) -> list[McapRecord]:
    """The schemas and channels a complete MCAP's summary lists (none without one): known before
    the first chunk, which holds them but may be damaged."""
    summary = _summary(file)
    return [] if summary is None else [*summary.schemas.values(), *summary.channels.values()]


def _finish(out: McapOutput, copy: _Copy, scan: _Scan, name: str) -> None:
    if copy.messages:
        out.finish(copy.info(name))
    elif scan.chunks and len(scan.damaged) == scan.chunks:
        raise BagRecoveryError(f'{name}: no intact chunk, {scan.chunks} damaged (the first: '
                               f'{scan.damaged[0].describe()}); nothing to recover')
    else:
        raise BagRecoveryError(f'{name}: no complete chunk before the damage at byte {scan.good_end} '
                               '(the recorder died before its first chunk); nothing to recover')
