"""Our launcher (launch/launch_testing are not on PyPI): start a scenario's node graph,
watch it, stop it in order, summarise.

Multi-process (default): every node in its own process — ``ros2 run auv_gnc <node>`` when a
ROS 2 install provides the package, else ``python -c`` calling the kind's entry function
(``auv_msgs_py.node_kinds``) — with parameters from the scenario, a fresh ROS_DOMAIN_ID and
localhost-only discovery. In-process: the same node classes on one EventsExecutor in this
process. A monitor node follows /mission/status and /sim/plant_status (the plant's own steps
and sim time); the run ends on mission complete/aborted, the plant's time limit, a node dying,
or a stall. Nodes are stopped with SIGINT, the recorder
last so it sees everything; stragglers are killed so no orphan is left.
"""

from __future__ import annotations

import os
import random
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from auv_config.scenario import Scenario
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_msgs_py.node_kinds import KINDS, RECORDER
from auv_msgs_py.qos import to_rclpy
from auv_sim.errors import LaunchError

STOP_ORDER_LAST = RECORDER


@dataclass(frozen=True)
class RunOptions:
    """How to run a scenario."""

    scenario_ref: str            # name or path, passed to the nodes
    sea: str | None
    seed: int | None
    mode: str
    bag: Path
    in_process: bool = False
    startup_timeout: float = 60.0
    stall_timeout: float = 60.0
    quiet: bool = False


@dataclass
class RunResult:
    """What a run ended with."""

    ok: bool
    reason: str
    sim_time: float = 0.0
    wall_time: float = 0.0
    plant: dict[str, str] = field(default_factory=dict)
    limiter: dict[str, str] = field(default_factory=dict)
    mission: dict[str, str] = field(default_factory=dict)
    bag: Path | None = None

    @property
    def real_time_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else 0.0


def fresh_domain_id() -> int:
    """A ROS_DOMAIN_ID for this run (1..100; localhost discovery keeps runs apart too)."""
    return random.SystemRandom().randint(1, 100)


def isolated_env(domain_id: int) -> dict[str, str]:
    """The environment of a run: own domain, localhost-only discovery."""
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    return env


def node_parameters(kind: str, opts: RunOptions, scenario: Scenario) -> dict[str, Any]:
    """ROS parameters of one node of the run."""
    params: dict[str, Any] = {'scenario': opts.scenario_ref, 'mode': opts.mode, 'seed': scenario.seed,
                              'sea': scenario.sea.name}
    if kind == 'recorder':
        params['bag'] = str(opts.bag)
    return params


def _ros_arg(value: Any) -> str:
    if isinstance(value, bool):
        return 'true' if value else 'false'
    return str(value)


def node_command(kind: str, params: dict[str, Any]) -> list[str]:
    """The command line starting one node: `ros2 run` if available, else its entry function."""
    ros_args = ['--ros-args']
    for k, v in params.items():
        ros_args += ['-p', f'{k}:={_ros_arg(v)}']
    if shutil.which('ros2') and _ros2_has_package():
        return ['ros2', 'run', 'auv_gnc', kind, *ros_args]
    table = KINDS[kind]
    stub = f'import sys; from {table.module} import {table.main}; sys.exit({table.main}())'
    return [sys.executable, '-c', stub, *ros_args]


def _ros2_has_package() -> bool:
    try:
        out = subprocess.run(['ros2', 'pkg', 'prefix', 'auv_gnc'], capture_output=True, timeout=20, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return False
    return out.returncode == 0


class Monitor(Node):
    """Follows the run from the launcher's side."""

    def __init__(self, context: Context) -> None:
        super().__init__('auv_sim_monitor', context=context)
        self.sim_time = 0.0
        self.mission: dict[str, str] = {}
        self.plant: dict[str, str] = {}
        self.limiter: dict[str, str] = {}
        self.last_progress = time.monotonic()
        for topic, attr in ((tp.MISSION_STATUS, 'mission'), (tp.LIMITER_STATUS, 'limiter')):
            self.create_subscription(DiagnosticStatus, topic.name, self._setter(attr), to_rclpy(topic.qos))
        self.create_subscription(DiagnosticStatus, tp.PLANT_STATUS.name, self._on_plant, to_rclpy(tp.PLANT_STATUS.qos))

    def _setter(self, attr: str) -> Callable[[DiagnosticStatus], None]:
        def on_status(msg: DiagnosticStatus) -> None:
            setattr(self, attr, mp.status_values(msg))
        return on_status

    def _on_plant(self, msg: DiagnosticStatus) -> None:
        """The plant's own step count and sim time (every 20 steps and when it stops): progress
        without taking every /clock message."""
        values = mp.status_values(msg)
        if values.get('steps') != self.plant.get('steps'):
            self.last_progress = time.monotonic()
        self.plant = values
        self.sim_time = float(values.get('sim_time', self.sim_time))

    def outcome(self) -> tuple[str, bool] | None:
        """(why the run is over, whether the mission completed), or None while it runs.

        A plant stopped by the mission is not an outcome of its own: the (transient-local)
        mission status that stopped it decides, even when it reaches us after the plant's.
        """
        state = self.mission.get('state')
        if state in (tp.COMPLETE, tp.ABORTED):
            return f'mission {state}: {self.mission.get("reason", "")}', state == tp.COMPLETE
        if self.plant.get('state') == 'stopped' and self.plant.get('cause') != 'mission':
            return f'plant stopped: {self.plant.get("reason", "")}', False
        return None


class Progress:
    """Prints a line every 10 % of the scenario's sim time."""

    def __init__(self, horizon: float, out: TextIO, quiet: bool) -> None:
        self.horizon, self.out, self.quiet = horizon, out, quiet
        self.next_decile = 1
        self.start = time.monotonic()

    def update(self, sim_time: float) -> None:
        if self.quiet or self.horizon <= 0:
            return
        while sim_time >= self.next_decile * self.horizon / 10 and self.next_decile <= 10:
            wall = time.monotonic() - self.start
            print(f'  t = {sim_time:7.1f} s  ({self.next_decile * 10:3d} %)  '
                  f'{sim_time / wall if wall > 0 else 0:6.1f}x real time', file=self.out, flush=True)
            self.next_decile += 1


def _result(ok: bool, reason: str, monitor: Monitor, wall: float, bag: Path) -> RunResult:
    return RunResult(ok, reason, monitor.sim_time, wall, dict(monitor.plant), dict(monitor.limiter),
                     dict(monitor.mission), bag)


def _await_plant_stopped(executor: EventsExecutor, monitor: Monitor, timeout: float = 3.0) -> None:
    """Let the plant's final status (step and timeout counts) reach the monitor."""
    deadline = time.monotonic() + timeout
    while monitor.plant.get('state') != 'stopped' and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)


def run_in_process(scenario: Scenario, opts: RunOptions, out: TextIO = sys.stdout) -> RunResult:
    """All nodes and the monitor on one EventsExecutor in this process."""
    from auv_ros.registry import node_class

    context = Context()
    rclpy.init(context=context, domain_id=fresh_domain_id(), signal_handler_options=SignalHandlerOptions.NO)
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    executor = EventsExecutor(context=context)
    nodes = []
    try:
        for kind in scenario.nodes:
            node = node_class(kind)(context, node_parameters(kind, opts, scenario))
            nodes.append(node)
            executor.add_node(node)
        monitor = Monitor(context)
        executor.add_node(monitor)
        progress = Progress(scenario.duration, out, opts.quiet)
        start = time.monotonic()
        outcome = None
        while outcome is None:
            executor.spin_once(timeout_sec=0.1)
            progress.update(monitor.sim_time)
            outcome = monitor.outcome()
            if outcome is not None:
                _await_plant_stopped(executor, monitor)
            elif time.monotonic() - monitor.last_progress > opts.stall_timeout:
                outcome = f'stalled: no sim-time progress for {opts.stall_timeout:g} s', False
        wall = time.monotonic() - start
        for node in nodes:
            node.finish()
        # drain what is in flight to the recorder before closing it
        deadline = time.monotonic() + 0.5
        while time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        reason, ok = outcome
        return _result(ok, reason, monitor, wall, opts.bag)
    finally:
        for node in nodes:
            node.close()
        executor.shutdown()
        for node in nodes:
            node.destroy_node()
        rclpy.shutdown(context=context)


def run_multi_process(scenario: Scenario, opts: RunOptions, out: TextIO = sys.stdout) -> RunResult:
    """Every node in its own process, supervised."""
    domain = fresh_domain_id()
    env = isolated_env(domain)
    log_dir = opts.bag / 'logs'
    log_dir.mkdir(parents=True, exist_ok=True)
    procs: dict[str, subprocess.Popen[bytes]] = {}
    logs: list[Any] = []
    context = Context()
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    rclpy.init(context=context, domain_id=domain, signal_handler_options=SignalHandlerOptions.NO)
    executor = EventsExecutor(context=context)
    monitor = Monitor(context)
    executor.add_node(monitor)
    try:
        for kind in scenario.nodes:
            log = (log_dir / f'{kind}.log').open('wb')
            logs.append(log)
            procs[kind] = subprocess.Popen(
                node_command(kind, node_parameters(kind, opts, scenario)),
                env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True,
            )
        progress = Progress(scenario.duration, out, opts.quiet)
        start = time.monotonic()
        monitor.last_progress = start + opts.startup_timeout - opts.stall_timeout
        reason = None
        ok = False
        while reason is None:
            executor.spin_once(timeout_sec=0.1)
            progress.update(monitor.sim_time)
            for kind, proc in procs.items():
                if proc.poll() is not None:
                    tail = (log_dir / f'{kind}.log').read_text(errors='replace').strip().splitlines()[-5:]
                    reason = f'node {kind!r} died (exit {proc.returncode}): ' + ' | '.join(tail)
                    break
            if reason is not None:
                break
            outcome = monitor.outcome()
            if outcome is not None:
                reason, ok = outcome
                _await_plant_stopped(executor, monitor)
            elif time.monotonic() - monitor.last_progress > opts.stall_timeout:
                reason = f'stalled: no sim-time progress for {opts.stall_timeout:g} s (see {log_dir})'
        wall = time.monotonic() - start
        return _result(ok, reason, monitor, wall, opts.bag)
    finally:
        stop_processes(procs)
        for log in logs:
            log.close()
        executor.shutdown()
        monitor.destroy_node()
        rclpy.shutdown(context=context)


def stop_processes(procs: dict[str, subprocess.Popen[bytes]], timeout: float = 15.0) -> None:
    """SIGINT every node, the recorder last; kill what does not exit in time."""
    order = [k for k in procs if k != STOP_ORDER_LAST] + [k for k in procs if k == STOP_ORDER_LAST]
    groups = (order[:-1], order[-1:]) if order and order[-1] == STOP_ORDER_LAST else (order, [])
    for group in groups:
        for kind in group:
            if procs[kind].poll() is None:
                os.killpg(procs[kind].pid, signal.SIGINT)
        for kind in group:
            try:
                procs[kind].wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(procs[kind].pid, signal.SIGKILL)
                procs[kind].wait()


def check_bag_target(bag: Path) -> None:
    """Refuse to start over an existing bag."""
    if (bag / 'metadata.yaml').exists() or any(bag.glob('*.mcap')):
        raise LaunchError(f'--bag {bag}: already holds a bag; choose a new directory')
