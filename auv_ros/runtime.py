"""What every auv_gnc node shares: scenario parameters, the start-up barrier, the run loop.

A node is built with ``(context, overrides)`` so that the launcher can put all of them in
its own process on one executor (``--in-process``), several in a node process of their own
(``--compose``: ``run_nodes``) or each in its own (``ros2 run``: ``main_for``). Signals are
ours (rclpy's handler is off) so that a node can flush its publishers and the recorder can
finalise its bag before the context goes down; co-hosted nodes stop together, the recorder
closing last.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import ParameterDescriptor
from rclpy._rclpy_pybind11 import InvalidHandle, RCLError
from rclpy.clock import Clock, ClockType
from rclpy.context import Context
from rclpy.duration import Duration
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.publisher import Publisher
from rclpy.signals import SignalHandlerOptions
from rclpy.subscription import Subscription
from rclpy.task import Future
from std_msgs.msg import String

from auv_config.errors import ConfigError
from auv_config.fields import shown
from auv_config.gnc import GncConfig
from auv_config.overrides import read_set_file
from auv_config.scenario import Scenario, load_scenario
from auv_msgs_py import topics as tp
from auv_msgs_py.node_kinds import RECORDER
from auv_msgs_py.topics import Topic
from auv_ros import graph
from auv_ros.law_parameters import declare_law_parameters
from auv_ros.process import LauncherWatch, StopSignals
from auv_ros.qos import to_rclpy

STEADY = ClockType.STEADY_TIME
#: wall seconds between a waiting node's reports of what it waits for (parameter ``wait_report``)
WAIT_REPORT_S = 5.0
#: environment variable naming the launcher process a node watches (set by ``auv_sim.launcher``)
LAUNCHER_PID = 'AUV_SIM_LAUNCHER_PID'


def graph_view(node: Node, topics: Sequence[str]) -> graph.GraphView:
    """What ``node`` sees of the ROS graph: its nodes' names and who publishes and subscribes ``topics``."""
    return graph.GraphView(
        frozenset(node.get_node_names()),
        {t: tuple(i.node_name for i in node.get_publishers_info_by_topic(t)) for t in topics},
        {t: tuple(i.node_name for i in node.get_subscriptions_info_by_topic(t)) for t in topics})


def ros_type(topic: Topic) -> type:
    """The rclpy message class of a contract topic."""
    pkg, _, name = topic.type.split('/')
    module = __import__(f'{pkg}.msg', fromlist=[name])
    return getattr(module, name)


def graph_spec(scenario: Scenario) -> graph.GraphSpec:
    """What the scenario's graph looks like (the recorder's topics not yet chosen)."""
    gnc = scenario.gnc
    sensors = tuple(s.kind for s in scenario.sensors) + (('obstacles',) if scenario.obstacles is not None else ())
    reads = {} if gnc is None else {
        f'{plane}_controller': tuple(tp.READ_TOPICS[k].name for k in inputs if k in tp.READ_TOPICS)
        for plane, inputs in gnc.controller_inputs.items()}
    return graph.GraphSpec(gnc.nav_inputs if gnc is not None else (), sensors, reads=reads,
                           external=frozenset(scenario.external))


def sets_parameter(value: object) -> tuple[str, ...]:
    """The ``KEY=VALUE`` texts of the ``set`` parameter's value: a JSON list of strings in a string
    (what the launcher passes), or a string array (``-p set:="['a=1','b=2']"``); no sets for an
    empty array (``-p set:=[]``: ROS leaves the parameter unset) or an empty string. A ConfigError
    for anything else."""
    if value is None or value == '':
        return ()
    if isinstance(value, str):
        try:
            value = json.loads(value)
        except (ValueError, RecursionError) as exc:
            msg = f'parameter set: must be a string array or a JSON list of KEY=VALUE strings ({exc})'
            raise ConfigError(msg) from exc
    if not isinstance(value, list) or not all(isinstance(s, str) for s in value):
        msg = f'parameter set: must be a string array or a JSON list of KEY=VALUE strings, got {shown(value)}'
        raise ConfigError(msg)
    return tuple(value)


#: the parameters every scenario node declares, read-only: name → (default, description)
SCENARIO_PARAMETERS: dict[str, tuple[Any, str]] = {
    'scenario': ('turning_circle', 'the scenario: a name under config/scenarios or a YAML file'),
    'sea': ('', 'the sea: a named one (a+b combines them) or a YAML file; empty: the scenario\'s'),
    'seed': (-1, 'the seed of every random draw; -1: the scenario\'s'),
    'mode': ('lockstep', 'lockstep (as fast as the nodes answer) or realtime (paced to the wall clock)'),
    'set': ('[]', 'the run\'s --set KEY=VALUE: a string array, or a JSON list of strings in a string'),
    'set_file': ('', 'a file with the run\'s --set (a JSON list; the launcher\'s, a command line is bounded); '
                     'empty: the set parameter\'s'),
    'record_topics': ([t.name for t in tp.CONTRACT],
                      'the topics the recorder writes (those some node of the graph publishes)'),
    'wait_report': (WAIT_REPORT_S, 'wall seconds between the logs of what a waiting node lacks; 0: none'),
}


class ScenarioNode(Node):
    """A node of a scenario graph: loads the scenario and takes part in the barrier.

    Its parameters are read-only, all read at start-up: the scenario's (``SCENARIO_PARAMETERS``)
    and its law's (``auv_config.law_parameters``: ``controllers.heading.lam`` …, the scenario's
    values). A law parameter changes before start as a set (``-p set:="['NAME=VALUE']"``, or
    ``auv-sim run --set NAME=VALUE``); none changes once the node runs."""

    kind = ''

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        params = [Parameter(k, value=v) for k, v in (overrides or {}).items()]
        super().__init__(self.kind, context=context, parameter_overrides=params)
        self.declare_parameters('', [
            (name, default, ParameterDescriptor(description=text, read_only=True, dynamic_typing=name == 'set'))
            for name, (default, text) in SCENARIO_PARAMETERS.items()])
        sea = self.get_parameter('sea').value or None
        seed = self.get_parameter('seed').value
        self.scenario: Scenario = load_scenario(
            self.get_parameter('scenario').value,
            sea=sea,
            seed=None if seed < 0 else seed,
            mode=self.get_parameter('mode').value,
            sets=self._sets(),
        )
        declare_law_parameters(self, self.kind, self.scenario)
        sc = self.scenario
        self.joint_names = sc.vehicle.actuator_names
        self.joint_fields = sc.vehicle.joint_fields
        spec = graph_spec(sc)
        self.record_topics = graph.recordable(sc.nodes, self.get_parameter('record_topics').value, spec)
        self.graph_spec = replace(spec, record_topics=self.record_topics)
        self._want_subs, self._want_pubs = graph.expected_peers(sc.nodes, self.kind, self.graph_spec)
        self._contract_pubs: dict[str, Publisher] = {}
        self._contract_subs: dict[str, Subscription] = {}
        self.ready = False
        self.done = False
        self.steady = Clock(clock_type=STEADY)
        self._ready_pub = self.create_publisher(String, tp.GRAPH_READY.name, to_rclpy(tp.GRAPH_READY.qos))
        self.plant_started = False
        if self.kind != 'plant':
            self.create_subscription(DiagnosticStatus, tp.PLANT_STATUS.name, self._on_plant_status,
                                     to_rclpy(tp.PLANT_STATUS.qos))
        self._ready_timer = self.create_timer(0.02, self._check_ready, clock=self.steady)
        period = self.get_parameter('wait_report').value
        self._report_timer = self.create_timer(period, self._report_waiting, clock=self.steady) if period > 0 else None

    def _sets(self) -> tuple[str, ...]:
        """The run's ``--set KEY=VALUE``: the set file's (``set_file``, as the launcher passes them
        to node processes: a command line is bounded) or else the ``set`` parameter's."""
        path = self.get_parameter('set_file').value
        return read_set_file(Path(path)) if path else sets_parameter(self.get_parameter('set').value)

    def require_gnc(self) -> GncConfig:
        """The scenario's closed-loop configuration; a ConfigError if it has none."""
        if self.scenario.gnc is None:
            msg = f'scenario.command_source: node {self.kind!r} needs type gnc'
            raise ConfigError(msg)
        return self.scenario.gnc

    def publisher(self, topic: Topic) -> Publisher:
        """Create the publisher of a contract topic with its contract QoS."""
        pub = self.create_publisher(ros_type(topic), topic.name, to_rclpy(topic.qos))
        self._contract_pubs[topic.name] = pub
        return pub

    def subscription(self, topic: Topic, callback: Callable[[Any], None], raw: bool = False) -> Subscription:
        """Create the subscription of a contract topic with its contract QoS."""
        sub = self.create_subscription(ros_type(topic), topic.name, callback, to_rclpy(topic.qos), raw=raw)
        self._contract_subs[topic.name] = sub
        return sub

    def unmatched(self) -> tuple[str, ...]:
        """The endpoints matched to fewer peers than the graph predicts (``graph.unmatched``)."""
        return graph.unmatched(
            self._want_subs, {t: self._contract_pubs[t].get_subscription_count() for t in self._want_subs},
            self._want_pubs, {t: self._contract_subs[t].get_publisher_count() for t in self._want_pubs})

    def matched(self) -> bool:
        """Whether every endpoint sees at least the peers the graph predicts."""
        return not self.unmatched()

    def waiting(self) -> tuple[str, ...]:
        """What the node still waits for at start-up, one line each; none once it is ready."""
        return () if self.ready else ('endpoints not matched yet: ' + '; '.join(self.unmatched()),)

    def _report_waiting(self) -> None:
        lines = self.waiting()
        if not lines and self._report_timer is not None:
            self._report_timer.cancel()
        for line in lines:
            self.get_logger().info(line)

    def _check_ready(self) -> None:
        if not self.ready:
            if not self.matched():
                return
            self.ready = True
            self.on_ready()
        if self.plant_started or self.kind == 'plant':
            self._ready_timer.cancel()
            return
        # Announced again every tick until the plant runs: a single transient-local sample
        # is not reliably delivered as an event to an EventsExecutor that matched it late.
        self._ready_pub.publish(String(data=self.get_name()))

    def _on_plant_status(self, msg: DiagnosticStatus) -> None:
        if msg.message != 'waiting':
            self.plant_started = True

    def on_ready(self) -> None:
        """Called once when the node's endpoints are matched."""

    def on_stop(self, reason: str) -> None:
        """Called once when the node is told to stop (a signal, its launcher gone) before ``finish``."""

    def close(self) -> None:
        """Release what the node holds (files); called once after spinning stops."""

    def taken(self) -> int:
        """How many messages the node has taken so far, for a node that must take everything in
        flight before it closes (the recorder); 0 for the others."""
        return 0

    def finish(self, deadline: float) -> None:
        """Before exit: wait until reliable subscribers have acknowledged what we sent, until the
        ``time.monotonic()`` deadline at most (a subscriber killed outright never acknowledges)."""
        for pub in self._contract_pubs.values():
            left = deadline - time.monotonic()
            if left <= 0:
                break
            try:
                pub.wait_for_all_acked(Duration(seconds=left))
            except (RCLError, InvalidHandle):   # the context is already down
                break


def spin_until(executor: EventsExecutor, node: Node, until: Callable[[], bool], period_s: float = 0.1) -> None:
    """Spin until ``until()`` holds, checked every ``period_s`` (between callbacks, never inside
    one): in between, the executor runs one callback after the other without coming back to
    Python (a ``spin_once`` per message and a check after each cost a tenth of a co-hosted
    graph's time). A wall-clock timer of ``node`` ends each round: the timeout of
    ``spin_until_future_complete`` is only looked at while no event is pending, so it alone
    would never end a round of a busy lockstep loop."""
    current = [Future()]

    def tick() -> None:
        if not current[0].done():
            current[0].set_result(True)

    timer = node.create_timer(period_s, tick, clock=Clock(clock_type=STEADY))
    try:
        while not until():
            current[0] = Future()
            executor.spin_until_future_complete(current[0], timeout_sec=period_s)
    finally:
        node.destroy_timer(timer)


def spin_nodes(executor: EventsExecutor, nodes: Sequence[ScenarioNode], until: Callable[[], bool]) -> None:
    """Spin until ``until()`` holds (``spin_until``) or the context shuts down."""
    try:
        spin_until(executor, nodes[0], until)
    except ExternalShutdownException:
        pass


def drain(executor: EventsExecutor, count: Callable[[], int], quiet_s: float = 0.1, limit_s: float = 2.0) -> None:
    """Spin until ``count()`` (messages a node has taken) has not grown for ``quiet_s``: what was
    in flight to it is in; at most ``limit_s``."""
    deadline = time.monotonic() + limit_s
    settled, last = time.monotonic() + quiet_s, count()
    while time.monotonic() < min(deadline, settled):
        executor.spin_once(timeout_sec=0.02)
        if count() != last:
            last, settled = count(), time.monotonic() + quiet_s


def stop_nodes(nodes: Sequence[ScenarioNode], reason: str | None, timeout_s: float = 2.0) -> None:
    """Stop co-hosted nodes: each told why (``on_stop``, when there is a reason), then each
    waiting until reliable subscribers have acknowledged what it sent (``finish``), all of them
    within ``timeout_s``."""
    for node in nodes:
        if reason:
            node.on_stop(reason)
    deadline = time.monotonic() + timeout_s
    for node in nodes:
        node.finish(deadline)


def close_nodes(executor: EventsExecutor, nodes: Sequence[ScenarioNode]) -> None:
    """Close co-hosted nodes, the recorder last: it first takes what is still in flight to it (its
    own process's last messages, or those it had not taken yet when its signal came)."""
    for node in nodes:
        if node.kind != RECORDER:
            node.close()
    for node in nodes:
        if node.kind == RECORDER:
            try:
                drain(executor, node.taken)
            finally:   # a callback of another node that raises again must not leave the bag open
                node.close()


def run_nodes(factories: Sequence[type[ScenarioNode]], args: Sequence[str] | None = None) -> int:
    """Run one node of each of ``factories`` in this process on one EventsExecutor until a signal
    comes or its launcher is gone, then stop and close them in order (``stop_nodes``,
    ``close_nodes``). Co-hosted nodes share one Context, so the messages between them never leave
    the process (Fast DDS delivers them within the participant: no transport, no other thread).
    Exit status: 0, or 2 for a scenario a node refuses (a ConfigError)."""
    argv = list(sys.argv if args is None else args)
    context = Context()
    rclpy.init(args=argv, context=context, signal_handler_options=SignalHandlerOptions.NO)
    nodes: list[ScenarioNode] = []
    with StopSignals() as signals:
        launcher = LauncherWatch(os.environ.get(LAUNCHER_PID, ''))
        executor = EventsExecutor(context=context)
        try:
            for factory in factories:
                try:
                    nodes.append(factory(context))
                except ConfigError as exc:
                    print(f'{factory.kind}: {exc}', file=sys.stderr)
                    return 2
                executor.add_node(nodes[-1])
            spin_nodes(executor, nodes, lambda: signals.received is not None or launcher.gone()
                       or any(n.done for n in nodes))
            reason = signals.name or launcher.reason
            for node in nodes if reason else ():
                node.get_logger().info(f'stopping: {reason}')
            stop_nodes(nodes, reason)
        finally:
            close_nodes(executor, nodes)
            executor.shutdown()
            for node in nodes:
                node.destroy_node()
            if context.ok():
                rclpy.shutdown(context=context)
    return 0


def main_for(factory: type[ScenarioNode]) -> Callable[[Sequence[str] | None], int]:
    """A console-script ``main`` running one node of ``factory`` in its own process."""

    def main(args: Sequence[str] | None = None) -> int:
        return run_nodes((factory,), args)

    return main
