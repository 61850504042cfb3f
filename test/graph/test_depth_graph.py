"""One depth step through the node graph in-process: the stern-plane SMC settles within the
plane limits, and the bag carries the same trajectory, σ and φ as the headless run."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from repo_paths import SCENARIOS
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from auv_analysis.analysis import analyze, record_trace
from auv_bag.reader import read_bag
from auv_config.scenario import load_scenario
from auv_msgs_py import topics as tp
from auv_sim.headless import headless_metrics, run_headless
from auv_sim.launcher import RunOptions, run_in_process

pytestmark = pytest.mark.graph
Z_DEPTH = SCENARIOS / 'gao2012_z_depth.yaml'


def _one_step(tmp_path: Path) -> Path:
    data = yaml.safe_load(Z_DEPTH.read_text())
    data['name'] = 'depth_step'
    data['initial']['position'] = [0.0, 0.0, 40.0]
    data['time_limit'] = 150.0
    gnc = data['command_source']
    gnc['duration'] = 120.0
    gnc['route']['waypoints'] = [[0, 0], [200, 0]]
    gnc['guidance']['depth_profile'] = [[0, 40], [20, 40], [20, 30]]   # 10 m up after 20 m
    path = tmp_path / 'depth_step.yaml'
    path.write_text(yaml.safe_dump(data))
    return path


def test_depth_step_in_process_settles_within_limits_and_equals_headless(tmp_path: Path) -> None:
    path = _one_step(tmp_path)
    scenario = load_scenario(str(path))
    bag = tmp_path / 'bag'
    result = run_in_process(scenario, RunOptions(str(path), None, None, 'lockstep', bag, True, quiet=True))
    assert result.ok, result.reason
    assert result.plant['timeouts'] == '0'
    assert float(result.limiter['stern_plane.amplitude_fraction']) == 0.0
    res = run_headless(scenario)
    trace = record_trace(read_bag(bag))
    m = len(trace.t)
    assert m == len(res.loop.guidance)
    np.testing.assert_allclose(trace.depth, res.x[:m, 8], rtol=0, atol=1e-6)
    (step,) = analyze(read_bag(bag)).run.depth.steps
    (same,) = headless_metrics(res, scenario).depth.steps
    assert step.settling_time == pytest.approx(same.settling_time, abs=0.06)
    assert 10.0 < step.settling_time < 60.0 and step.overshoot < 0.1
    # /control/depth/state: one per step, σ and φ exactly the headless ones
    sliding = []
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        conns = [c for c in reader.connections if c.topic == tp.DEPTH_CONTROL_STATE.name]
        for conn, _, raw in reader.messages(connections=conns):
            kv = {v.key: v.value for v in reader.deserialize(raw, conn.msgtype).status[0].values}
            sliding.append((float(kv['sigma']), float(kv['phi'])))
    assert len(sliding) == m
    depth = res.loop.diagnostics['depth']
    np.testing.assert_allclose(np.array(sliding), np.column_stack([depth['sigma'], depth['phi']])[:m], rtol=0,
                               atol=1e-6)
    stern = np.array(res.actuators[:m, 1])
    assert np.all(np.abs(stern) <= math.radians(60.0))
    assert np.all(np.abs(np.diff(stern)) <= math.radians(20.0) * 0.05 + 1e-9)


def test_silent_depth_sensor_aborts_and_puts_the_planes_to_rise(tmp_path: Path) -> None:
    """The pressure sensor stops at t = 3 s: the navigator reports it, the guidance aborts the
    mission naming it, the limiter drives the stern plane towards the safe -15° (nose up)."""
    path = _one_step(tmp_path)
    data = yaml.safe_load(path.read_text())
    data['sensors'] = {'depth': {'until': 3.0}}
    data['timing']['step_timeout'] = 0.2
    data['command_source']['navigation']['stale_timeout'] = 0.5
    path.write_text(yaml.safe_dump(data))
    scenario = load_scenario(str(path))
    bag = tmp_path / 'bag'
    result = run_in_process(scenario, RunOptions(str(path), None, None, 'lockstep', bag, True, quiet=True))
    assert not result.ok
    assert result.mission['state'] == tp.ABORTED
    assert result.mission['reason'].startswith('navigator: depth sensor stale: none for 0.55 s at t = 3.55 s')
    commands, status = [], []
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        topics = {tp.ACTUATOR_COMMAND.name, tp.NAV_STATUS.name}
        for conn, _, raw in reader.messages(connections=[c for c in reader.connections if c.topic in topics]):
            msg = reader.deserialize(raw, conn.msgtype)
            (commands if conn.topic == tp.ACTUATOR_COMMAND.name else status).append(msg)
    assert status[-1].message == 'fault' and status[-1].level == 2  # ERROR
    stern = [m.position[list(m.name).index('stern_plane')] for m in commands]
    t = [m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in commands]
    assert t[-1] > 3.5
    assert stern[-1] == pytest.approx(max(math.radians(-15.0), stern[-2] - math.radians(20.0) * (t[-1] - t[-2])))
    headless = run_headless(scenario)
    assert not headless.complete and headless.aborted == result.mission['reason']   # the same reason, prefix and all


def test_run_with_analyze_writes_the_analysis_beside_the_bag(tmp_path: Path) -> None:
    """`auv-sim run SCENARIO --in-process --analyze`: summary printed, then the bag analysed."""
    path = _one_step(tmp_path)
    bag = tmp_path / 'run'
    out = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'run', str(path), '--in-process', '--analyze',
                          '--bag', str(bag), '--quiet'], capture_output=True, text=True, timeout=300, check=False)
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'step at s = 20 m (40 -> 30 m' in out.stdout
    metrics = json.loads((bag / 'analysis' / 'metrics.json').read_text())
    (step,) = metrics['depth']['steps']
    assert f'settling (2% band) {step["settling_time_s"]:.1f} s' in out.stdout
    assert {p.name for p in (bag / 'analysis').glob('*.png')} >= {'depth.png', 'sliding_surface.png',
                                                                    'depth_actuators.png'}
