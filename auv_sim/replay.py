"""Read a recorded run back (rosbags) into the arrays ``auv_sim.metrics`` works on.

Only the recorded topics are used — /truth/odom, /nav/odom, /guidance/state and the
final /mission/status — so a bag from any machine, or from a real vehicle with a truth
source, gives the same metrics as the headless run that produced it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from auv_msgs_py import topics as tp
from auv_msgs_py.frames import enu_to_ned
from auv_sim.metrics import MODE_NAMES, RouteMetrics, route_metrics
from auv_sim.scenario import Scenario


@dataclass(frozen=True)
class RouteTrace:
    """Per control step: time, truth and estimate (N, E), active waypoint and mode code."""

    t: np.ndarray
    truth_ne: np.ndarray
    nav_ne: np.ndarray
    waypoint: np.ndarray
    mode: np.ndarray
    complete: bool


def _stamp(msg: object) -> int:
    st = msg.header.stamp  # type: ignore[attr-defined]
    return st.sec * 1_000_000_000 + st.nanosec


def read_route_trace(bag: Path) -> RouteTrace:
    """The guidance-step trace of a closed-loop bag (steps that have a /guidance/state)."""
    truth: dict[int, tuple[float, float]] = {}
    nav: dict[int, tuple[float, float]] = {}
    guidance: dict[int, tuple[int, int]] = {}
    complete = False
    topics = {tp.TRUTH_ODOM.name, tp.NAV_ODOM.name, tp.GUIDANCE_STATE.name, tp.MISSION_STATUS.name}
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        conns = [c for c in reader.connections if c.topic in topics]
        for conn, _, raw in reader.messages(connections=conns):
            msg = reader.deserialize(raw, conn.msgtype)
            if conn.topic == tp.MISSION_STATUS.name:
                complete = complete or msg.message == tp.COMPLETE
                continue
            t = _stamp(msg)
            if conn.topic == tp.GUIDANCE_STATE.name:
                kv = {v.key: v.value for v in msg.status[0].values}
                guidance[t] = (int(kv['waypoint']), MODE_NAMES.index(kv['mode']))
                continue
            p = msg.pose.pose.position
            n, e, _ = enu_to_ned((p.x, p.y, p.z))
            (truth if conn.topic == tp.TRUTH_ODOM.name else nav)[t] = (n, e)
    stamps = sorted(t for t in guidance if t in truth and t in nav)
    return RouteTrace(
        t=np.array(stamps, dtype=float) / 1e9,
        truth_ne=np.array([truth[t] for t in stamps]).reshape(-1, 2),
        nav_ne=np.array([nav[t] for t in stamps]).reshape(-1, 2),
        waypoint=np.array([guidance[t][0] for t in stamps], dtype=np.int32),
        mode=np.array([guidance[t][1] for t in stamps], dtype=np.int8),
        complete=complete,
    )


def bag_route_metrics(bag: Path, scenario: Scenario) -> RouteMetrics:
    """Route metrics of a closed-loop scenario's bag."""
    assert scenario.gnc is not None
    tr = read_route_trace(bag)
    return route_metrics(tr.t, tr.truth_ne, tr.nav_ne, tr.waypoint, tr.mode, scenario.gnc.guidance.route,
                         tr.complete)
