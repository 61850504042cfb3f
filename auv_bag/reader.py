"""Read a recorded run (a rosbag2 directory or a single .mcap file) into per-topic series,
with rosbags only — no ROS needed, and any ROS 2 system's bag with the contract's topics
works. Topics that are absent leave their series None; the analysis skips what needs them.

A bag whose end is missing (a recorder killed before it finalised: no summary, no end magic)
is read sequentially up to the last complete record, with a warning; a file that is not a
bag at all, or unreadable from the start, raises ``BagReadError``.
"""

from __future__ import annotations

import json
import math
import struct
from collections.abc import Collection, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from mcap.exceptions import McapError
from mcap.records import Channel, Message, Schema
from mcap.stream_reader import StreamReader
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from auv_bag.errors import BagReadError
from auv_msgs_py import cdr, frames
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_msgs_py.joints import FIELDS, Quantity
from auv_msgs_py.types import MODE_NAMES, AdaptiveState

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
#: the topics the analysis decodes; everything else is only counted
DECODED = (tp.TRUTH_ODOM, tp.NAV_ODOM, tp.GUIDANCE_STATE, tp.MISSION_PATH, tp.MISSION_STATUS, tp.PLANT_STATUS,
           tp.LIMITER_STATUS, tp.ACTUATOR_STATE, tp.DEPTH_CONTROL_STATE, tp.SPEED_CONTROL_STATE,
           tp.HEADING_CONTROL_STATE, tp.WORLD_OBSTACLES)
#: what the closed-loop metrics (the launcher's end-of-run summary) need
CLOSED_LOOP = (tp.TRUTH_ODOM, tp.NAV_ODOM, tp.GUIDANCE_STATE, tp.MISSION_PATH, tp.MISSION_STATUS)
GUIDANCE_COLUMNS = ('waypoint', 'mode', 'cross_track_error', 'heading_error', 'desired_heading_ned', 'along_track',
                    'depth_reference', 'desired_pitch', 'desired_speed', 'reference_north', 'reference_east')
#: the planes whose /control/<plane>/state may carry an adaptive law's errors and estimates
ADAPTIVE_PLANES = ('depth', 'speed')


@dataclass(frozen=True)
class Series:
    """Rows stamped t (s, from the header stamps), sorted by time."""

    t: np.ndarray
    values: np.ndarray  # (n, k)


@dataclass(frozen=True)
class AdaptiveSeries:
    """An adaptive law's errors (n, k) and parameter estimates (n, m) stamped t, and whether it
    adapted at each step."""

    t: np.ndarray
    errors: np.ndarray
    estimates: np.ndarray
    active: np.ndarray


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
    guidance: Series | None           # GUIDANCE_COLUMNS (mode as its code in MODE_NAMES)
    route: tuple[tuple[float, float], ...] | None   # (N, E) waypoints of /mission/path
    actuators: JointSeries | None     # /actuators/state
    depth_control: Series | None      # σ, φ, equivalent, feasible
    status: dict[str, dict[str, str]]  # last /mission/status, /sim/plant_status, /control/limiter_status
    adaptive: dict[str, AdaptiveSeries]  # plane → an adaptive law's errors and estimates
    obstacles: dict[int, Series]      # obstacle id → [N, E, radius, v_N, v_E] of /world/obstacles
    heading_modes: tuple[np.ndarray, tuple[str, ...]] | None   # stamps and the heading law's modes

    @property
    def messages(self) -> int:
        return sum(self.counts.values())


def _raw_messages(path: Path, wanted: set[str], counts: dict[str, int],
                  warnings: list[str]) -> Iterator[tuple[str, str, bytes]]:
    """(topic, msgtype, raw CDR) of the ``wanted`` topics' messages, in log-time order where
    the bag is intact; ``counts`` gets every topic's message count."""
    yielded = 0
    try:
        with AnyReader([path], default_typestore=TYPESTORE) as reader:
            for conn in reader.connections:
                counts[conn.topic] = counts.get(conn.topic, 0) + conn.msgcount
            for conn, _, raw in reader.messages(connections=[c for c in reader.connections if c.topic in wanted]):
                yielded += 1
                yield conn.topic, conn.msgtype, raw
        return
    except Exception as exc:  # rosbags raises several types for a damaged, foreign or non-bag path
        if yielded:
            warnings.append(f'reading stopped after {yielded} decoded messages: {exc}')
            return
        first_error = exc
    files = sorted(path.glob('*.mcap')) if path.is_dir() else [path]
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
                for record in StreamReader(stream, skip_magic=False).records:
                    if isinstance(record, Schema):
                        schemas[record.id] = record.name
                    elif isinstance(record, Channel):
                        channels[record.id] = (record.topic, schemas.get(record.schema_id, ''))
                    elif isinstance(record, Message) and record.channel_id in channels:
                        topic, msgtype = channels[record.channel_id]
                        count += 1
                        yield topic, msgtype, record.data
            except (McapError, EOFError, ValueError, OSError, struct.error) as exc:
                if count == 0:
                    raise BagReadError(f'{path}: unreadable bag ({first_error}; {exc})') from exc
                warnings.append(f'{file.name} is cut short ({first_error}): analysed the {count} messages '
                                'before the damage')
                return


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


def read_bag(path: Path, topics: Collection[tp.Topic] = DECODED) -> BagRecord:
    """Decode ``topics`` (default: all the analysis uses) of the bag at ``path`` (a directory
    or a .mcap file); the others are only counted."""
    path = Path(path)
    if not path.exists():
        raise BagReadError(f'{path}: no such bag')
    warnings: list[str] = []
    counts: dict[str, int] = {}
    wanted = {t.name for t in topics}
    odom: dict[str, dict[float, list[float]]] = {tp.TRUTH_ODOM.name: {}, tp.NAV_ODOM.name: {}}
    guidance: dict[float, tuple[float, ...]] = {}
    sliding: dict[float, tuple[float, ...]] = {}
    adaptive: dict[str, dict[float, AdaptiveState]] = {}
    plane_of = {tp.PLANE_STATE[p].name: p for p in (*ADAPTIVE_PLANES, 'heading')}
    modes: dict[float, str] = {}
    world: dict[int, dict[float, tuple[float, ...]]] = {}
    joints: dict[float, tuple[float, ...]] = {}
    names: tuple[str, ...] | None = None
    status: dict[str, dict[str, str]] = {}
    route = None
    rejected = 0
    for topic, msgtype, raw in _raw_messages(path, wanted, counts, warnings):
        try:
            if topic in odom:
                t, pose, twist = _odometry(raw, msgtype)
                x = mp.state_from_pose_twist(pose, twist)
                if x is not None:
                    odom[topic][t] = x + _horizontal_covariance(raw, msgtype) if topic == tp.NAV_ODOM.name else x
            elif topic == tp.GUIDANCE_STATE.name:
                t, kv = _diagnostic_values(raw, msgtype)
                row = _guidance_row(kv)
                if row is not None:
                    guidance[t] = row
            elif topic in plane_of:
                t, kv = _diagnostic_values(raw, msgtype)
                sl = mp.sliding_from_values(kv)
                ad = mp.adaptive_from_values(kv) if sl is None else None
                if sl is not None and topic == tp.DEPTH_CONTROL_STATE.name:
                    sliding[t] = (sl.sigma, sl.phi, sl.equivalent, float(sl.feasible))
                elif sl is not None and sl.mode and topic == tp.HEADING_CONTROL_STATE.name:
                    modes[t] = sl.mode
                elif ad is not None:
                    adaptive.setdefault(plane_of[topic], {})[t] = ad
            elif topic == tp.ACTUATOR_STATE.name:
                t, key, arrays = _joint_state(raw, msgtype)
                names = names or key
                if key == names and all(len(a) == len(key) for a in arrays):
                    joints[t] = tuple(v for a in arrays for v in a)
            elif topic == tp.WORLD_OBSTACLES.name:
                got = mp.obstacles_from_markers(TYPESTORE.deserialize_cdr(raw, msgtype))
                if got is not None:
                    for o in got[1]:
                        world.setdefault(o.id, {})[got[0] / 1e9] = (o.north, o.east, o.radius, o.v_north, o.v_east)
            elif topic == tp.MISSION_PATH.name:
                msg = TYPESTORE.deserialize_cdr(raw, msgtype)
                route = tuple(frames.enu_to_ned((p.pose.position.x, p.pose.position.y, 0.0))[:2] for p in msg.poses)
            else:
                msg = TYPESTORE.deserialize_cdr(raw, msgtype)
                status[topic] = {'message': msg.message, **mp.status_values(msg)}
        except Exception:  # one message that will not decode, whatever the cause: counted, skipped
            rejected += 1
    if rejected:
        warnings.append(f'{rejected} messages could not be decoded and were skipped')
    metadata = _metadata(path)
    return BagRecord(
        path=path,
        counts=counts,
        warnings=tuple(warnings),
        metadata=metadata,
        planes=_planes(metadata),
        truth=_series(odom[tp.TRUTH_ODOM.name]),
        nav=_series(odom[tp.NAV_ODOM.name]),
        guidance=_series(guidance),
        route=route,
        actuators=_joints(joints, names, metadata),
        depth_control=_series(sliding),
        status=status,
        adaptive={plane: _adaptive(rows) for plane, rows in adaptive.items()},
        obstacles={i: _series(rows) for i, rows in sorted(world.items())},
        heading_modes=(np.array(sorted(modes)), tuple(modes[k] for k in sorted(modes))) if modes else None,
    )


def _adaptive(rows: dict[float, AdaptiveState]) -> AdaptiveSeries:
    """The stamped states of one adaptive law (their first step's sizes throughout)."""
    t = np.array(sorted(rows))
    first = rows[t[0]]
    keep = [k for k in t if len(rows[k].errors) == len(first.errors) and len(rows[k].estimates) == len(first.estimates)]
    return AdaptiveSeries(np.array(keep), np.array([rows[k].errors for k in keep], dtype=float).reshape(len(keep), -1),
                          np.array([rows[k].estimates for k in keep], dtype=float).reshape(len(keep), -1),
                          np.array([rows[k].active for k in keep], dtype=bool))


def _planes(metadata: dict[str, str]) -> dict[str, tuple[str, ...]]:
    try:
        raw = json.loads(metadata.get('planes', '{}'))
        return {str(plane): tuple(str(j) for j in joints) for plane, joints in raw.items()}
    except (ValueError, TypeError, AttributeError):
        return {}


def _guidance_row(kv: dict[str, str]) -> tuple[float, ...] | None:
    """GUIDANCE_COLUMNS of one /guidance/state; the vertical ones (absent before the depth
    reference joined the contract) are NaN when missing."""
    try:
        row = (float(int(kv['waypoint'])), float(MODE_NAMES.index(kv['mode'])),
               *(float(kv[k]) for k in GUIDANCE_COLUMNS[2:5]),
               *(float(kv.get(k, 'nan')) for k in GUIDANCE_COLUMNS[5:]))
    except (KeyError, ValueError):
        return None
    return row if all(map(math.isfinite, row[:5])) else None
