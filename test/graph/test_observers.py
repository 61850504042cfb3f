"""Observers never perturb: a node outside the graph, in the run's domain, subscribed to every
topic the graph publishes (a reliable keep-all subscription and one with the topic's own QoS, as
``ros2 topic echo`` or a user's own recorder would be), leaves the flown trajectory bit for bit as
it is without it."""

from __future__ import annotations

import threading
import time
from collections import Counter
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

import numpy as np
import pytest
import rclpy
import yaml
from rclpy.clock import Clock, ClockType
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy, qos_profile_parameter_events
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import Subscription
from repo_paths import SCENARIOS
from rosbags.highlevel import AnyReader

from auv_bag.reader import TYPESTORE, read_bag
from auv_config.scenario import load_scenario
from auv_msgs_py import topics as tp
from auv_ros.domains import DomainLease
from auv_ros.qos import to_rclpy
from auv_ros.runtime import ros_type
from auv_sim import launcher
from auv_sim.launcher import RunOptions, RunResult, run_in_process

pytestmark = pytest.mark.graph
OBSERVER = 'auv_test_observer'
DURATION = 8.0   # s of sim time: the mission's budget
STEPS = round(DURATION / 0.05)
#: what every ROS node publishes besides its own topics, with the QoS rcl gives them
ROS_TOPICS = {'/rosout': ('rcl_interfaces/msg/Log', QoSProfile(
                  history=HistoryPolicy.KEEP_LAST, depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                  durability=DurabilityPolicy.TRANSIENT_LOCAL)),
              '/parameter_events': ('rcl_interfaces/msg/ParameterEvent', qos_profile_parameter_events)}
#: the S-route's lockstep streams: published once a step (/control/command once by each of its two
#: planes, the sensors at their own rates, the plane diagnostics never: ``SILENT``), nothing of them
#: before the plant's first step
STREAMS = (tp.CLOCK, tp.TRUTH_ODOM, tp.IMU, tp.DVL, tp.DEPTH, tp.USBL, tp.CURRENT, tp.WAVE_ELEVATION,
           tp.ACTUATOR_STATE, tp.NAV_ODOM, tp.GUIDANCE_LEG, tp.GUIDANCE_STATE, tp.GUIDANCE_REFERENCE,
           tp.HEADING_CONTROL_STATE, tp.DEPTH_CONTROL_STATE, tp.CONTROL_COMMAND, tp.ACTUATOR_COMMAND)
#: the plane diagnostics topics: published by their controllers, but the S-route's laws (the
#: cross-track SMC and the depth PD) have no diagnostics to publish
SILENT = frozenset({tp.HEADING_CONTROL_STATE.name, tp.DEPTH_CONTROL_STATE.name})
#: every topic the S-route's graph publishes: its streams, the latched status and mission topics,
#: the start-up barrier's and ROS's own
GRAPH_TOPICS = frozenset({*(t.name for t in STREAMS), tp.MISSION_PATH.name, tp.MISSION_STATUS.name,
                          tp.NAV_STATUS.name, tp.PLANT_STATUS.name, tp.LIMITER_STATUS.name, tp.GRAPH_READY.name,
                          *ROS_TOPICS})
FLAVOURS = ('reliable', 'own')
HOLD = 20.0   # s the plant is held back for the observer at most


def _short_route(tmp_path: Path) -> Path:
    """The S-route's whole closed loop (four sensors, navigator, waypoint switcher, guidance, two
    controller planes, limiter, recorder), its budget cut to ``DURATION``."""
    data = yaml.safe_load((SCENARIOS / 'gao2012_s_route.yaml').read_text())
    data['command_source']['duration'] = DURATION
    path = tmp_path / 'route.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


def _qos(name: str, durability: DurabilityPolicy, reliability: ReliabilityPolicy) -> dict[str, QoSProfile]:
    """The observer's two subscriptions of a topic: reliable keeping all it is sent (as durable as
    the topic is: a latched topic's late joiner gets its last value), and the topic's own QoS
    (the contract's, rcl's for ROS's own topics, else the publisher's reliability and durability)."""
    if name in tp.BY_NAME:
        own = to_rclpy(tp.BY_NAME[name].qos)
    elif name in ROS_TOPICS:
        own = ROS_TOPICS[name][1]
    else:
        own = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=reliability, durability=durability)
    reliable = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                          durability=own.durability)
    return {'reliable': reliable, 'own': own}


class Observer:
    """A node of a Context of its own in ``domain``, spun on a thread of its own, that only counts.

    It subscribes at once to every topic of ``GRAPH_TOPICS`` (before any node of the run exists:
    it misses nothing they send), and every 20 ms asks the graph which topics exist
    (``get_topic_names_and_types``) and subscribes as well to any other that a node of the graph
    publishes. Every message is counted by topic and subscription; /truth/odom's are kept."""

    def __init__(self, domain: int) -> None:
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node(OBSERVER, context=self.context, start_parameter_services=False,
                                    enable_rosout=False)
        self.executor = EventsExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.counts: Counter[tuple[str, str]] = Counter()
        self.subscriptions: dict[tuple[str, str], Subscription] = {}
        self.published: set[str] = set()   # the topics some node other than this one publishes
        self.truth: list[bytes] = []       # /truth/odom as the topic-QoS subscription took it
        self.errors: list[BaseException] = []
        self.lock = threading.Lock()   # the counts and topics are read from the test's thread
        self._stop = threading.Event()
        for name in sorted(GRAPH_TOPICS):
            msgtype = tp.BY_NAME[name].type if name in tp.BY_NAME else ROS_TOPICS[name][0]
            self._subscribe(name, msgtype, DurabilityPolicy.VOLATILE, ReliabilityPolicy.RELIABLE)
        self.node.create_timer(0.02, self._discover, clock=Clock(clock_type=ClockType.STEADY_TIME))
        self._thread = threading.Thread(target=self._spin, name=OBSERVER, daemon=True)
        self._thread.start()

    def _spin(self) -> None:
        try:
            while not self._stop.is_set():
                self.executor.spin_once(timeout_sec=0.05)
        except BaseException as exc:   # reported by stop(): a thread's exception would go unseen
            self.errors.append(exc)

    def _subscribe(self, name: str, msgtype: str, durability: DurabilityPolicy,
                   reliability: ReliabilityPolicy) -> None:
        for flavour, qos in _qos(name, durability, reliability).items():
            sub = self.node.create_subscription(ros_type(tp.Topic(name, msgtype)), name,
                                                self._counter(name, flavour), qos, raw=True)
            with self.lock:
                self.subscriptions[name, flavour] = sub

    def _discover(self) -> None:
        for name, types in self.node.get_topic_names_and_types():
            publishers = [p for p in self.node.get_publishers_info_by_topic(name) if p.node_name != OBSERVER]
            if not publishers:
                continue
            with self.lock:
                self.published.add(name)
            if (name, FLAVOURS[0]) not in self.subscriptions:
                (msgtype,) = types
                offered = publishers[0].qos_profile
                self._subscribe(name, msgtype, offered.durability, offered.reliability)

    def _counter(self, topic: str, flavour: str) -> Callable[[bytes], None]:
        key = (topic, flavour)
        keep = key == (tp.TRUTH_ODOM.name, 'own')

        def take(raw: bytes) -> None:
            with self.lock:
                self.counts[key] += 1
                if keep:
                    self.truth.append(raw)
        return take

    def matched(self) -> bool:
        """Whether each subscription has found the publishers of its topic."""
        with self.lock:
            published, subscriptions = set(self.published), list(self.subscriptions.values())
        return published >= GRAPH_TOPICS and all(s.get_publisher_count() > 0 for s in subscriptions)

    def snapshot(self) -> tuple[dict[tuple[str, str], int], set[str], set[tuple[str, str]], list[bytes]]:
        """The counts, the topics the graph publishes, the subscriptions and the truth taken so far."""
        with self.lock:
            return dict(self.counts), set(self.published), set(self.subscriptions), list(self.truth)

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=10.0)
        assert not self._thread.is_alive(), 'the observer thread did not stop'
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)
        assert not self.errors, self.errors


def _seen_by_graph(node: Node) -> bool:
    """Whether the graph's side (``node`` is in its Context) has found both of the observer's
    subscriptions of every topic, so that its publishers send to them from the first step on."""
    return all(sum(s.node_name == OBSERVER for s in node.get_subscriptions_info_by_topic(name)) == len(FLAVOURS)
               for name in GRAPH_TOPICS)


@contextmanager
def observing(monkeypatch: pytest.MonkeyPatch) -> Iterator[tuple[list[Observer], list[str]]]:
    """The next in-process run, observed. The observer starts in the domain the launcher leases
    for the run as soon as it is leased, before any node of the run exists (``lease_domain`` as
    the launcher module calls it, wrapped), and the plant's first step waits for it to be matched
    both ways on every topic: the launcher's monitor, whose announcement on /sim/ready the plant
    waits for, holds it back until then (``Monitor._announce``, wrapped), for ``HOLD`` s at
    most. Yields the observers started and why the monitor let the plant go ('matched', or
    'timed out'). The observer stops when the run is over."""
    started: list[Observer] = []
    gate: list[str] = []
    lease = launcher.lease_domain

    def lease_and_observe(*, asked: int | None = None) -> DomainLease:
        held = lease(asked=asked)
        started.append(Observer(held.domain_id))
        return held

    class HeldMonitor(launcher.Monitor):
        def __init__(self, context: Context) -> None:
            super().__init__(context)
            self.hold_until = time.monotonic() + HOLD

        def _announce(self) -> None:
            if not gate:
                if started and all(o.matched() for o in started) and _seen_by_graph(self):
                    gate.append('matched')
                elif time.monotonic() > self.hold_until:
                    gate.append('timed out')
                else:
                    return
            super()._announce()

    monkeypatch.setattr(launcher, 'lease_domain', lease_and_observe)
    monkeypatch.setattr(launcher, 'Monitor', HeldMonitor)
    try:
        yield started, gate
    finally:
        monkeypatch.undo()
        for observer in started:
            observer.stop()


def _fly(path: Path, bag: Path) -> RunResult:
    result = run_in_process(load_scenario(str(path)), RunOptions(str(path), None, None, 'lockstep', bag, True,
                                                                  quiet=True))
    assert result.reason == f'mission aborted: duration {DURATION:g} s spent with 0 of 7 waypoints reached'
    assert result.plant['steps'] == str(STEPS)
    assert result.plant['timeouts'] == '0' and result.plant['rejected'] == '0'
    return result


def _raw(bag: Path, topic: tp.Topic) -> list[bytes]:
    with AnyReader([bag], default_typestore=TYPESTORE) as reader:
        return [bytes(raw) for _, _, raw in reader.messages(
            connections=[c for c in reader.connections if c.topic == topic.name])]


def _wait(predicate: Callable[[], bool], timeout: float, what: str) -> None:
    """Until ``predicate()`` holds (the observer's thread takes the messages meanwhile)."""
    deadline = time.monotonic() + timeout
    pause = threading.Event()
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f'timed out after {timeout:g} s waiting for {what}')
        pause.wait(0.02)   # a poll period: the predicate decides


def test_an_observer_of_every_topic_leaves_the_trajectory_bit_for_bit(tmp_path: Path,
                                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    path = _short_route(tmp_path)
    _fly(path, tmp_path / 'plain')
    recorded = read_bag(tmp_path / 'plain', []).counts
    with observing(monkeypatch) as (observers, gate):
        _fly(path, tmp_path / 'observed')
        (observer,) = observers
        assert gate == ['matched']
        # a stream's last messages may still be on their way to the observer
        _wait(lambda: all(observer.snapshot()[0].get((t.name, f), 0) >= recorded[t.name]
                          for t in STREAMS for f in FLAVOURS), 10.0, 'every stream message to reach the observer')
        counts, published, subscribed, truth = observer.snapshot()

    # the observer took part: it found the graph's topics, no other, and took messages on each
    assert published == GRAPH_TOPICS
    assert subscribed == {(name, f) for name in GRAPH_TOPICS for f in FLAVOURS}
    assert sorted(key for key in subscribed if counts.get(key, 0) == 0) == sorted(
        (name, f) for name in SILENT for f in FLAVOURS)
    assert {name: recorded[name] for name in SILENT} == dict.fromkeys(SILENT, 0)
    # every step's stream messages, as many as the recorder took, on both subscriptions
    assert {(t.name, f): counts.get((t.name, f), 0) for t in STREAMS for f in FLAVOURS} == \
        {(t.name, f): recorded[t.name] for t in STREAMS for f in FLAVOURS}
    assert recorded[tp.TRUTH_ODOM.name] == recorded[tp.CLOCK.name] == STEPS + 1
    assert truth == _raw(tmp_path / 'observed', tp.TRUTH_ODOM)

    # and perturbed nothing: the plant's state series is the same, every sample bit for bit
    plain, seen = read_bag(tmp_path / 'plain', [tp.TRUTH_ODOM]), read_bag(tmp_path / 'observed', [tp.TRUTH_ODOM])
    assert plain.counts[tp.TRUTH_ODOM.name] == seen.counts[tp.TRUTH_ODOM.name] == STEPS + 1
    assert plain.truth is not None and seen.truth is not None
    assert plain.truth.values.shape == seen.truth.values.shape == (STEPS + 1, 12)
    assert np.array_equal(plain.truth.t, seen.truth.t)
    assert np.array_equal(plain.truth.values, seen.truth.values)
    assert plain.truth.values.tobytes() == seen.truth.values.tobytes()   # -0.0 and NaN payloads too
    assert _raw(tmp_path / 'plain', tp.TRUTH_ODOM) == _raw(tmp_path / 'observed', tp.TRUTH_ODOM)
