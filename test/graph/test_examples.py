"""The standalone example nodes of examples/: they import nothing but rclpy, the standard library
and standard ROS messages, and one in place of the project's node flies its scenario to the end,
scored like a built-in run."""

from __future__ import annotations

import ast
import importlib.util
import math
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from types import ModuleType

import pytest
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticStatus
from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from repo_paths import ROOT
from sensor_msgs.msg import FluidPressure, Imu

from auv_analysis.analysis import Analysis
from auv_analysis.report import analyze_bag

pytestmark = pytest.mark.graph

EXAMPLES = ROOT / 'examples'
#: what an example may import: the standard library's modules it uses, rclpy and message packages
ALLOWED = {'__future__', 'math', 'rclpy', 'std_msgs', 'nav_msgs', 'sensor_msgs', 'diagnostic_msgs',
           'geometry_msgs'}


@pytest.mark.parametrize('example', sorted(EXAMPLES.glob('*.py')), ids=lambda p: p.stem)
def test_an_example_imports_only_rclpy_and_standard_messages(example: Path) -> None:
    tree = ast.parse(example.read_text())
    imported = {alias.name.split('.')[0] for node in ast.walk(tree) if isinstance(node, ast.Import)
                for alias in node.names}
    imported |= {node.module.split('.')[0] for node in ast.walk(tree)
                 if isinstance(node, ast.ImportFrom) and node.module}
    assert imported <= ALLOWED, imported - ALLOWED


def _run_with(tmp_path: Path, kind: str, example: str, scenario: str, *sets: str) -> tuple[Analysis, str]:
    """``auv-sim run SCENARIO --set SETS`` with ``examples/EXAMPLE`` as the node of ``kind``, analysed
    (the report names the node): the analysis and the run's output."""
    bag = tmp_path / 'bag'
    command = f'{sys.executable} {EXAMPLES / example}'
    run = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'run', scenario, '--bag', str(bag), '--quiet',
                          *(a for s in sets for a in ('--set', s)), '--external', f'{kind}={command}'],
                         capture_output=True, text=True, timeout=900, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    analysis = analyze_bag(bag).analysis
    assert f"Nodes of the user's own: {kind}" in (bag / 'analysis' / 'report.md').read_text()
    return analysis, run.stdout


def test_the_pd_heading_example_flies_the_s_route(tmp_path: Path) -> None:
    analysis, out = _run_with(tmp_path, 'heading_controller', 'pd_heading_controller.py', 'gao2012_s_route')
    assert 'result      : complete (mission complete: last waypoint reached' in out
    route = analysis.metrics['route']
    assert route['waypoints_reached'] == [1, 2, 3, 4, 5, 6, 7]
    legs = {leg['leg']: leg for leg in route['legs']}
    assert legs[1]['cte_rms_m'] < 0.5                       # the first, long leg: held on the line
    assert all(legs[k]['cte_rms_m'] < 2.0 for k in (3, 5, 7))  # the other long legs after their turns


def test_the_pd_depth_example_flies_the_z_profile(tmp_path: Path) -> None:
    analysis, out = _run_with(tmp_path, 'depth_controller', 'pd_depth_controller.py', 'gao2012_z_depth')
    assert 'result      : complete (mission complete: last waypoint reached' in out
    depth = analysis.metrics['depth']
    assert [s['distance_m'] for s in depth['steps']] == [250.0, 500.0, 750.0]
    for step in depth['steps']:   # each 40 m step: into the 2 % band, and little past it
        assert step['settling_time_s'] is not None and step['settling_time_s'] < 90.0
        assert step['overshoot_m'] < 1.0
    assert len(depth['levels']) == 4
    assert all(level['samples'] > 1000 and level['error_rms_m'] < 0.1 for level in depth['levels'])


def test_the_complementary_navigator_example_navigates_the_s_route(tmp_path: Path) -> None:
    analysis, out = _run_with(tmp_path, 'navigator', 'complementary_navigator.py', 'gao2012_s_route',
                              'command_source.navigation={type: dead_reckoning}')
    assert 'result      : complete (mission complete: last waypoint reached' in out
    assert analysis.metrics['route']['waypoints_reached'] == [1, 2, 3, 4, 5, 6, 7]
    nav = analysis.metrics['navigation']
    assert nav['distance_m'] > 1200.0
    assert nav['horizontal_error_max_m'] < 6.0         # dead reckoning's drift over the route
    assert nav['depth_error_rms_m'] < 0.05             # the pressure depth, filtered
    assert analysis.run is not None
    assert analysis.run.navigation.nees_within_95 > 0.95   # its covariance covers its error


def _load(example: str) -> ModuleType:
    """An example as a module, as ``python3 examples/EXAMPLE`` would run it."""
    spec = importlib.util.spec_from_file_location(Path(example).stem, EXAMPLES / example)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_complementary_navigator_answers_each_step_and_reports_a_silent_sensor(ros_domain: int) -> None:
    """Fed the NPS AUV II's schedule (IMU every 50 ms step, depth every 2nd, DVL every 4th): heading
    north at 1 m/s and 10 m deep, it answers each step with its stamp and dead-reckons; once the DVL
    falls silent it answers only the steps without a ping, and reports the fault on /nav/status."""
    example = _load('complementary_navigator.py')
    rclpy.init(domain_id=ros_domain)
    executor = SingleThreadedExecutor()
    navigator, probe = example.ComplementaryNavigator(), rclpy.create_node('probe')
    qos = QoSProfile(depth=2000, reliability=ReliabilityPolicy.RELIABLE)
    imu = probe.create_publisher(Imu, '/sensors/imu', qos)
    dvl = probe.create_publisher(TwistWithCovarianceStamped, '/sensors/dvl', qos)
    depth = probe.create_publisher(FluidPressure, '/sensors/depth', qos)
    odom: dict[int, Odometry] = {}
    status: list[DiagnosticStatus] = []
    probe.create_subscription(Odometry, '/nav/odom', lambda m: odom.setdefault(_ns(m.header.stamp), m), qos)
    probe.create_subscription(DiagnosticStatus, '/nav/status', status.append,
                              QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                         durability=DurabilityPolicy.TRANSIENT_LOCAL))

    def spin_until(done: Callable[[], bool]) -> None:
        deadline = time.monotonic() + 20.0
        while not done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert done()

    def step(k: int, ping: bool) -> int:
        t_ns = k * 50_000_000
        stamp = Time(sec=t_ns // 1_000_000_000, nanosec=t_ns % 1_000_000_000)
        north = Imu()   # ENU yaw π/2: heading north; level, no rates
        north.header.stamp = stamp
        north.orientation.z = north.orientation.w = math.sqrt(0.5)
        imu.publish(north)
        if k % 2 == 0:
            pressure = FluidPressure(fluid_pressure=101325.0 + 1025.0 * 9.81 * 10.0)
            pressure.header.stamp = stamp
            depth.publish(pressure)
        if k % 4 == 0 and ping:
            forward = TwistWithCovarianceStamped()
            forward.header.stamp = stamp
            forward.twist.twist.linear.x = 1.0
            forward.twist.covariance[0] = forward.twist.covariance[7] = forward.twist.covariance[14] = 1e-4
            dvl.publish(forward)
        return t_ns

    try:
        executor.add_node(navigator)
        executor.add_node(probe)
        links = (imu, dvl, depth, navigator.odom, navigator.status)   # every publisher matched
        spin_until(lambda: min(pub.get_subscription_count() for pub in links) > 0)
        for k in range(40):   # 2 s of sensors
            t_ns = step(k, ping=True)
            spin_until(lambda t_ns=t_ns: t_ns in odom)
            p = odom[t_ns].pose.pose.position
            assert (p.x, p.y, p.z) == pytest.approx((0.0, 0.05 * k, -10.0), abs=1e-9)
        assert all(s.level == DiagnosticStatus.OK for s in status)
        for k in range(40, 80):   # the DVL silent from 2 s on
            t_ns = step(k, ping=False)
            if k % 4:
                spin_until(lambda t_ns=t_ns: t_ns in odom)
        spin_until(lambda: bool(status) and status[-1].level == DiagnosticStatus.ERROR)
        assert not any(k * 50_000_000 in odom for k in range(40, 80, 4))   # the steps of a missing ping
        reason = {kv.key: kv.value for kv in status[-1].values}['reason']
        assert reason.startswith('dvl sensor stale'), reason
    finally:
        executor.shutdown()
        navigator.destroy_node()
        probe.destroy_node()
        rclpy.shutdown()


def _ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec
