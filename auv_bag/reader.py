"""Read a recorded run (a rosbag2 directory or a single .mcap file) into per-topic series,
with rosbags only — no ROS needed, and any ROS 2 system's bag with the contract's topics
works. Topics that are absent leave their series None; the analysis skips what needs them.

A bag whose end is missing (a recorder killed before it finalised: no summary, no end magic)
is read sequentially up to the last complete record, with a warning; a bag with a damaged chunk
(it will not decompress, fails its CRC, holds a malformed record) is read up to that chunk, with
a warning that names it (``auv_bag.recover.reindex`` recovers the chunks after it); a bag with
none of the contract's topics is not read at all, with a warning. A file that is not a bag at
all, or unreadable from the start, raises ``BagReadError``.
"""

from __future__ import annotations

import json
import struct
import sys
from collections.abc import Callable, Collection, Iterator
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from mcap.exceptions import McapError
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag2 import ReaderError
from rosbags.serde import SerdeError
from rosbags.typesys import Stores, TypesysError, get_typestore
from zstandard import ZstdError

from auv_bag.errors import BagReadError
from auv_bag.recover import damaged_chunks
from auv_bag.series import RecordSeries, Series
from auv_msgs_py import cdr, frames
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_msgs_py.joints import FIELDS, Quantity
from auv_msgs_py.records import codec
from auv_msgs_py.types import AdaptiveState, GuidanceOutput, SlidingState

if sys.version_info >= (3, 14):
    from compression.zstd import ZstdError as RosbagsZstdError
else:   # what rosbags decompresses with
    from backports.zstd import ZstdError as RosbagsZstdError

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
#: the topics the analysis decodes; everything else is only counted
DECODED = (tp.TRUTH_ODOM, tp.NAV_ODOM, tp.GUIDANCE_STATE, tp.MISSION_PATH, tp.MISSION_STATUS, tp.PLANT_STATUS,
           tp.LIMITER_STATUS, tp.ACTUATOR_STATE, tp.DEPTH_CONTROL_STATE, tp.SPEED_CONTROL_STATE,
           tp.HEADING_CONTROL_STATE, tp.WORLD_OBSTACLES)
#: what the closed-loop metrics (the launcher's end-of-run summary) need
CLOSED_LOOP = (tp.TRUTH_ODOM, tp.NAV_ODOM, tp.GUIDANCE_STATE, tp.MISSION_PATH, tp.MISSION_STATUS)
#: what decoding one message of a foreign or damaged bag can raise (it is then counted and skipped)
_DECODE_ERRORS = (SerdeError, TypesysError, AttributeError, IndexError, KeyError, TypeError, ValueError)
#: what rosbags raises for a path it cannot read as a whole (then the MCAP stream is read to the damage)
_BAG_ERRORS = (AnyReaderError, ReaderError, SerdeError, TypesysError, McapError, OSError, EOFError, KeyError,
               ValueError, struct.error)
#: what reading an opened bag's chunk can raise besides: it will not decompress (rosbags' zstd;
#: lz4 raises RuntimeError); a CRC mismatch or a malformed record is a ReaderError
_CHUNK_ERRORS = (*_BAG_ERRORS, RosbagsZstdError, RuntimeError)
#: what the sequential read of a bag without its summary can raise: mcap's errors, and a chunk that
#: fails its CRC (a ValueError) or will not decompress (zstandard; lz4: RuntimeError)
_STREAM_ERRORS = (McapError, EOFError, ValueError, OSError, struct.error, ZstdError, RuntimeError)
#: the topics that make a bag one of this system's
CONTRACT_NAMES = frozenset(t.name for t in tp.CONTRACT)
#: the diagnostics a controller plane's /control/<plane>/state may carry
DIAGNOSTICS = (SlidingState, AdaptiveState)


@dataclass(frozen=True)
class JointSeries:
    """JointState rows per joint, and what each joint's value is: its quantity
    (``auv_msgs_py.joints``), from the recorder's ``joints`` metadata, or — for a bag from another
    system — guessed from the one field that carries it (``position``: an angle, ``velocity``: a
    shaft speed, ``effort``: a force)."""

    names: tuple[str, ...]
    t: np.ndarray
    fields: dict[str, np.ndarray]      # position / velocity / effort → (n, joints)
    quantities: tuple[Quantity, ...]

    def values(self, name: str) -> np.ndarray:
        """The joint's values over time, in its quantity's unit."""
        j = self.names.index(name)
        return self.fields[self.quantities[j].field][:, j]

    def quantity(self, name: str) -> Quantity:
        """What the joint's value measures."""
        return self.quantities[self.names.index(name)]


@dataclass(frozen=True)
class BagRecord:
    """What a bag holds, decoded."""

    path: Path
    counts: dict[str, int]            # topic → messages
    warnings: tuple[str, ...]
    metadata: dict[str, str]          # rosbag2 custom_data (scenario, sea, seed, mode, ...) if any
    planes: dict[str, tuple[str, ...]]  # controller plane → the joints it drives (recorder metadata)
    truth: Series | None              # 12-state NED/FRD
    nav: Series | None                # 12-state NED/FRD, then the horizontal covariance P_NN, P_NE, P_EE (m²)
    guidance: RecordSeries[GuidanceOutput] | None   # /guidance/state
    route: tuple[tuple[float, float], ...] | None   # (N, E) waypoints of /mission/path
    actuators: JointSeries | None     # /actuators/state
    status: dict[str, dict[str, str]]  # last /mission/status, /sim/plant_status, /control/limiter_status
    diagnostics: dict[str, RecordSeries[Any]]   # plane → its law's sliding surface or adaptive state
    obstacles: dict[int, Series]      # obstacle id → [N, E, radius, v_N, v_E] of /world/obstacles

    @property
    def messages(self) -> int:
        return sum(self.counts.values())

    def plane_diagnostics(self, kind: type) -> dict[str, RecordSeries[Any]]:
        """The planes whose law published diagnostics of ``kind`` (SlidingState, AdaptiveState)."""
        return {plane: s for plane, s in self.diagnostics.items() if s.kind is kind}


def _raw_messages(path: Path, wanted: set[str], counts: dict[str, int],
                  warnings: list[str]) -> Iterator[tuple[str, str, bytes]]:
    """(topic, msgtype, raw CDR) of the ``wanted`` topics' messages, in log-time order where
    the bag is intact; ``counts`` gets every topic's message count."""
    try:
        reader = AnyReader([path], default_typestore=TYPESTORE)
        reader.open()
    except _BAG_ERRORS as exc:
        yield from _unindexed_messages(path, wanted, counts, warnings, exc)
        return
    try:
        yield from _indexed_messages(reader, path, wanted, counts, warnings)
    finally:
        reader.close()


def _indexed_messages(reader: AnyReader, path: Path, wanted: set[str], counts: dict[str, int],
                      warnings: list[str]) -> Iterator[tuple[str, str, bytes]]:
    """The ``wanted`` messages of a bag rosbags opened, up to a damaged chunk (then a warning)."""
    for conn in reader.connections:
        counts[conn.topic] = counts.get(conn.topic, 0) + conn.msgcount
    connections = [c for c in reader.connections if c.topic in wanted]
    if not connections:   # rosbags reads every connection when given none
        return
    yielded = 0
    try:
        for conn, _, raw in reader.messages(connections=connections):
            yielded += 1
            yield conn.topic, conn.msgtype, raw
    except _CHUNK_ERRORS as exc:
        warnings.append(_damage_warning(path, yielded, exc))


def _damage_warning(path: Path, read: int, exc: Exception) -> str:
    """One line: the first damaged chunk (or, if none is found, what rosbags said) and what was read."""
    files = [f for f in _files(path) if f.suffix == '.mcap']   # not a rosbag1 or sqlite3 file
    found = next(((f, chunk) for f in files for chunk in damaged_chunks(f)), None)
    where = f'{found[0].name} {found[1].describe()}' if found is not None else f'{path.name}: {exc}'
    return (f'damaged bag ({where}): analysed the {read} messages before the damage; '
            '`auv-sim bag reindex` recovers the intact chunks after it')


def _files(path: Path) -> list[Path]:
    """The MCAP files of a bag directory, or the one file given."""
    return sorted(path.glob('*.mcap')) if path.is_dir() else [path]


def _unindexed_messages(path: Path, wanted: set[str], counts: dict[str, int], warnings: list[str],
                        first_error: Exception) -> Iterator[tuple[str, str, bytes]]:
    """The ``wanted`` messages of a bag rosbags cannot open (no summary), read in file order."""
    files = _files(path)
    if not files or not files[0].is_file():
        raise BagReadError(f'{path}: not a rosbag2 directory or .mcap file ({first_error})')
    counts.clear()
    for topic, msgtype, raw in _stream_messages(files, path, first_error, warnings):
        counts[topic] = counts.get(topic, 0) + 1
        if topic in wanted:
            yield topic, msgtype, raw


def _stream_messages(files: list[Path], path: Path, first_error: Exception,
                     warnings: list[str]) -> Iterator[tuple[str, str, bytes]]:
    """Sequential read of MCAP records up to the first damaged one (a truncated bag)."""
    count = 0
    for file in files:
        schemas: dict[int, str] = {}
        channels: dict[int, tuple[str, str]] = {}
        with file.open('rb') as stream:
            try:
                for record in StreamReader(stream, skip_magic=False, validate_crcs=True).records:
                    if isinstance(record, Schema):
                        schemas[record.id] = record.name
                    elif isinstance(record, Channel):
                        channels[record.id] = (record.topic, schemas.get(record.schema_id, ''))
                    elif isinstance(record, Message) and record.channel_id in channels:
                        topic, msgtype = channels[record.channel_id]
                        count += 1
                        yield topic, msgtype, record.data
            except _STREAM_ERRORS as exc:
                if count == 0:
                    raise BagReadError(f'{path}: unreadable bag ({first_error}; {exc})') from exc
                warnings.append(f'{file.name} is cut short ({first_error}): analysed the {count} messages '
                                'before the damage')
                return


def _foreign(topics: list[str]) -> str:
    """The warning for a bag without any of the contract's topics, naming a few it has."""
    if not topics:
        return 'the bag holds no topics: nothing to analyse'
    named = ', '.join(topics[:3]) + (f' and {len(topics) - 3} more' if len(topics) > 3 else '')
    return f"the bag holds none of the contract's topics (auv_msgs_py.topics), only {named}: nothing to analyse"


def _metadata(path: Path) -> dict[str, str]:
    meta = path / 'metadata.yaml' if path.is_dir() else path.parent / 'metadata.yaml'
    if not meta.is_file():
        return {}
    try:
        info = yaml.safe_load(meta.read_text())['rosbag2_bagfile_information']
        return {str(k): str(v) for k, v in (info.get('custom_data') or {}).items()}
    except (yaml.YAMLError, KeyError, TypeError, AttributeError):
        return {}


def _stamp(msg: Any) -> float:
    return mp.to_ns(msg.header.stamp) / 1e9


# Each decoder reads the CDR directly (``auv_msgs_py.cdr``) and falls back to rosbags' general
# deserializer for anything else (another encoding, an unusual layout); times in seconds.
def _odometry(raw: bytes, msgtype: str) -> tuple[float, tuple[float, ...], tuple[float, ...]]:
    try:
        t, pose, twist = cdr.odometry(raw)
        return t / 1e9, pose, twist
    except (ValueError, struct.error):
        msg = TYPESTORE.deserialize_cdr(raw, msgtype)
        p, o = msg.pose.pose.position, msg.pose.pose.orientation
        lin, ang = msg.twist.twist.linear, msg.twist.twist.angular
        return _stamp(msg), (p.x, p.y, p.z, o.x, o.y, o.z, o.w), (lin.x, lin.y, lin.z, ang.x, ang.y, ang.z)


def _horizontal_covariance(raw: bytes, msgtype: str) -> list[float]:
    """(P_NN, P_NE, P_EE) of an Odometry's pose covariance, m² (all zero: none given)."""
    try:
        cov = cdr.odometry_covariance(raw)
    except (ValueError, struct.error):
        cov = tuple(TYPESTORE.deserialize_cdr(raw, msgtype).pose.covariance)
    ned = frames.pose_covariance_enu_to_ned(cov)
    return [ned[0], ned[1], ned[7]]


def _diagnostic_values(raw: bytes, msgtype: str) -> tuple[float, dict[str, str]]:
    try:
        t, kv = cdr.diagnostic_values(raw)
        return t / 1e9, kv
    except (ValueError, struct.error):
        msg = TYPESTORE.deserialize_cdr(raw, msgtype)
        return _stamp(msg), (mp.status_values(msg.status[0]) if msg.status else {})


def _joint_state(raw: bytes, msgtype: str) -> tuple[float, tuple[str, ...], tuple[tuple[float, ...], ...]]:
    """(t s, names, (positions, velocities, efforts))."""
    try:
        t, names, *arrays = cdr.joint_state(raw)
        return t / 1e9, names, tuple(arrays)
    except (ValueError, struct.error):
        msg = TYPESTORE.deserialize_cdr(raw, msgtype)
        return _stamp(msg), tuple(msg.name), tuple(tuple(getattr(msg, f)) for f in FIELDS)


def _series(rows: dict[float, Any]) -> Series | None:
    if not rows:
        return None
    t = np.array(sorted(rows))
    return Series(t, np.array([rows[k] for k in t], dtype=float))


#: the quantity a joint's field suggests when a bag does not say
_GUESS = {'position': Quantity.ANGLE, 'velocity': Quantity.SHAFT_SPEED, 'effort': Quantity.FORCE}


def _joints(rows: dict[float, tuple[float, ...]], names: tuple[str, ...] | None,
            metadata: dict[str, str]) -> JointSeries | None:
    series = _series(rows)
    if series is None or names is None:
        return None
    k = len(names)
    fields = {f: series.values[:, i * k:(i + 1) * k] for i, f in enumerate(FIELDS)}
    try:
        declared = {n: Quantity(q) for n, q in json.loads(metadata.get('joints', '{}')).items()}
    except (ValueError, TypeError, AttributeError):
        declared = {}
    quantities = tuple(declared.get(n) or _GUESS[next((f for f in FIELDS if np.any(fields[f][:, j])), 'position')]
                       for j, n in enumerate(names))
    return JointSeries(names, series.t, fields, quantities)


class _Decoded:
    """What the decoders of one bag have read so far; ``handlers`` maps each decoded topic to its
    decoder, which takes the raw CDR and its message type."""

    def __init__(self, counts: dict[str, int]) -> None:
        self.counts = counts
        self.odom: dict[str, dict[float, list[float]]] = {tp.TRUTH_ODOM.name: {}, tp.NAV_ODOM.name: {}}
        self.records: dict[str, RecordSeries[Any]] = {}   # topic → its records
        self.world: dict[int, dict[float, tuple[float, ...]]] = {}
        self.joints: dict[float, tuple[float, ...]] = {}
        self.names: tuple[str, ...] | None = None
        self.status: dict[str, dict[str, str]] = {}
        self.route: tuple[tuple[float, float], ...] | None = None
        self.handlers: dict[str, Callable[[bytes, str], None]] = {
            tp.TRUTH_ODOM.name: partial(self.odometry, tp.TRUTH_ODOM.name),
            tp.NAV_ODOM.name: partial(self.odometry, tp.NAV_ODOM.name),
            tp.GUIDANCE_STATE.name: self.guidance,
            **{topic.name: partial(self.plane, topic.name) for topic in tp.PLANE_STATE.values()},
            tp.ACTUATOR_STATE.name: self.actuators,
            tp.WORLD_OBSTACLES.name: self.obstacles,
            tp.MISSION_PATH.name: self.path,
            **{topic.name: partial(self.diagnostic_status, topic.name)
               for topic in (tp.MISSION_STATUS, tp.PLANT_STATUS, tp.LIMITER_STATUS)},
        }

    def _record(self, topic: str, t: float, record: Any) -> None:
        series = self.records.get(topic)
        if series is None:
            series = self.records[topic] = RecordSeries(type(record), self.counts.get(topic, 0))
        if series.kind is type(record):
            series.append(t, record)

    def odometry(self, topic: str, raw: bytes, msgtype: str) -> None:
        t, pose, twist = _odometry(raw, msgtype)
        x = mp.state_from_pose_twist(pose, twist)
        if x is not None:
            self.odom[topic][t] = x + _horizontal_covariance(raw, msgtype) if topic == tp.NAV_ODOM.name else x

    def guidance(self, raw: bytes, msgtype: str) -> None:
        """A /guidance/state; a key missing from an older bag reads as NaN."""
        t, kv = _diagnostic_values(raw, msgtype)
        g = codec(GuidanceOutput).decode(kv, complete=False)
        if g is not None:
            self._record(tp.GUIDANCE_STATE.name, t, g)

    def plane(self, topic: str, raw: bytes, msgtype: str) -> None:
        """A /control/<plane>/state: whichever diagnostics record it carries."""
        t, kv = _diagnostic_values(raw, msgtype)
        for kind in DIAGNOSTICS:
            got = codec(kind).decode(kv, finite=False)
            if got is not None:
                self._record(topic, t, got)
                return

    def actuators(self, raw: bytes, msgtype: str) -> None:
        t, key, arrays = _joint_state(raw, msgtype)
        self.names = self.names or key
        if key == self.names and all(len(a) == len(key) for a in arrays):
            self.joints[t] = tuple(v for a in arrays for v in a)

    def obstacles(self, raw: bytes, msgtype: str) -> None:
        got = mp.obstacles_from_markers(TYPESTORE.deserialize_cdr(raw, msgtype))
        if got is not None:
            for o in got[1]:
                self.world.setdefault(o.id, {})[got[0] / 1e9] = (o.north, o.east, o.radius, o.v_north, o.v_east)

    def path(self, raw: bytes, msgtype: str) -> None:
        msg = TYPESTORE.deserialize_cdr(raw, msgtype)
        self.route = tuple(frames.enu_to_ned((p.pose.position.x, p.pose.position.y, 0.0))[:2]
                           for p in msg.poses)

    def diagnostic_status(self, topic: str, raw: bytes, msgtype: str) -> None:
        msg = TYPESTORE.deserialize_cdr(raw, msgtype)
        self.status[topic] = {'message': msg.message, **mp.status_values(msg)}


def read_bag(path: Path, topics: Collection[tp.Topic] = DECODED) -> BagRecord:
    """Decode ``topics`` (default: all the analysis uses) of the bag at ``path`` (a directory
    or a .mcap file); the others are only counted."""
    path = Path(path)
    if not path.exists():
        raise BagReadError(f'{path}: no such bag')
    warnings: list[str] = []
    counts: dict[str, int] = {}
    wanted = {t.name for t in topics}
    decoded = _Decoded(counts)
    rejected = 0
    for topic, msgtype, raw in _raw_messages(path, wanted, counts, warnings):
        try:
            decoded.handlers[topic](raw, msgtype)
        except _DECODE_ERRORS:   # one message that will not decode: counted, skipped
            rejected += 1
    if rejected:
        warnings.append(f'{rejected} messages could not be decoded and were skipped')
    if not CONTRACT_NAMES & counts.keys():
        warnings.append(_foreign(sorted(counts)))
    metadata = _metadata(path)
    records = {topic: series.sorted() for topic, series in decoded.records.items()}
    return BagRecord(
        path=path,
        counts=counts,
        warnings=tuple(warnings),
        metadata=metadata,
        planes=_planes(metadata),
        truth=_series(decoded.odom[tp.TRUTH_ODOM.name]),
        nav=_series(decoded.odom[tp.NAV_ODOM.name]),
        guidance=records.get(tp.GUIDANCE_STATE.name),
        route=decoded.route,
        actuators=_joints(decoded.joints, decoded.names, metadata),
        status=decoded.status,
        diagnostics={plane: records[topic.name] for plane, topic in tp.PLANE_STATE.items() if topic.name in records},
        obstacles={i: _series(rows) for i, rows in sorted(decoded.world.items())},
    )


def _planes(metadata: dict[str, str]) -> dict[str, tuple[str, ...]]:
    try:
        raw = json.loads(metadata.get('planes', '{}'))
        return {str(plane): tuple(str(j) for j in joints) for plane, joints in raw.items()}
    except (ValueError, TypeError, AttributeError):
        return {}
