"""Fault injection on multi-process runs, as a user (or `timeout`, systemd, a CI runner) causes them:
signals to the launcher, a killed launcher, a killed recorder, a stopped node, several graphs at once.
Each: the expected outcome, exit code, a readable bag, and no process left behind. The runs use
the default grouping (every node in one process) unless a fault needs a node in a process of its
own (``--compose none``) or the recorder apart from the loop (``--compose loop``)."""

from __future__ import annotations

import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from launch_helpers import Run, bag_truth, headless_truth, wait_until
from repo_paths import SCENARIOS
from rosbags.highlevel import AnyReader

from auv_bag.recover import bag_state
from auv_config.scenario import load_scenario

pytestmark = [pytest.mark.graph, pytest.mark.slow]


def _turning_circle(tmp_path: Path, duration: float, name: str = 'tc.yaml', **timing: float) -> Path:
    data = yaml.safe_load((SCENARIOS / 'turning_circle.yaml').read_text())
    data['command_source']['duration'] = duration
    data['time_limit'] = duration + 10.0
    data['command_source']['table'] = [r for r in data['command_source']['table'] if r['t'] < duration]
    data['timing'] = {**data.get('timing', {}), **timing}
    path = tmp_path / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(data))
    return path


@pytest.fixture
def run_factory(tmp_path: Path):
    runs: list[Run] = []

    def make(scenario: Path, bag: str = 'bag', *args: str) -> Run:
        run = Run(scenario, tmp_path / bag, *args)
        runs.append(run)
        return run

    yield make
    for run in runs:
        run.kill()


def _plant_steps(log: str) -> int:
    return int(re.search(r'stopped at t = [\d.]+ s \(.*\); (\d+) steps', log).group(1))


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM, signal.SIGHUP])
def test_a_signal_stops_the_graph_in_order_and_finalises_the_bag(tmp_path: Path, run_factory, sig: int) -> None:
    run = run_factory(_turning_circle(tmp_path, 1200.0))
    run.wait_stepping()
    run.wait_recorded(1 << 20)   # well under way: the launcher's monitor follows the plant by then
    run.signal(sig)
    assert run.finish() == 128 + sig, run.out
    assert run.leftovers() == []
    name = signal.Signals(sig).name
    assert f'result      : FAILED (stopped by {name})' in run.out
    steps = _plant_steps(run.log('plant'))
    assert f'plant steps : {steps}, timed out 0' in run.out               # the plant's own count
    assert f'sim time    : {steps * 0.05:.2f} s' in run.out
    assert f'bag         : {run.bag}\n' in run.out
    assert bag_state(run.bag) == 'ok'
    truth = bag_truth(run.bag)                                              # rosbags reads it
    assert truth[-1, 0] == pytest.approx(steps * 0.05)                     # the recorder, last, saw the last step
    for kind in ('plant', 'open_loop', 'limiter', 'recorder'):
        assert 'stopping: SIGINT' in run.log(kind)


def test_a_killed_launcher_takes_its_nodes_with_it(tmp_path: Path, run_factory) -> None:
    run = run_factory(_turning_circle(tmp_path, 1200.0))
    run.wait_stepping()
    run.signal(signal.SIGKILL)
    run.finish()
    wait_until(lambda: run.leftovers() == [], 10.0, 'every node to notice its launcher is gone')
    assert 'launcher' in run.log('plant') or 'SIGTERM' in run.log('plant')
    assert bag_state(run.bag) == 'ok'                                       # the recorder finalised it
    assert len(bag_truth(run.bag)) > 0


@pytest.mark.parametrize(('kind', 'compose', 'process'), [
    ('plant', 'none', 'plant'), ('open_loop', 'none', 'open_loop'), ('limiter', 'none', 'limiter'),
    ('limiter', 'loop', 'plant+open_loop+limiter'),   # the loop's process goes with it, the recorder stays
])
def test_a_killed_node_ends_the_run_naming_it(tmp_path: Path, run_factory, kind: str, compose: str,
                                               process: str) -> None:
    run = run_factory(_turning_circle(tmp_path, 1200.0), 'bag', '--compose', compose)
    run.wait_stepping()
    subprocess.run(['kill', '-9', str(run.node_pid(kind))], check=True)
    assert run.finish() == 1, run.out
    assert f"result      : FAILED (node '{process}' died (exit -9)" in run.out
    assert run.leftovers() == []
    assert bag_state(run.bag) == 'ok'                   # the recorder, stopped last, finalised it


@pytest.mark.parametrize(('compose', 'process'), [('loop', 'recorder'), ('all', 'plant+open_loop+limiter+recorder')])
def test_a_killed_recorder_leaves_a_recoverable_bag(tmp_path: Path, run_factory, compose: str, process: str) -> None:
    run = run_factory(_turning_circle(tmp_path, 1200.0), 'bag', '--compose', compose)
    run.wait_stepping()
    run.wait_recorded(3 << 20)
    recorder = run.node_pid('recorder')
    subprocess.run(['kill', '-9', str(recorder)], check=True)
    assert run.finish() == 1, run.out
    assert run.leftovers() == []
    assert f"node '{process}' died (exit -9)" in run.out
    assert f'DAMAGED: the recorder did not finalise it; recover with `auv-sim bag reindex {run.bag}`' in run.out
    with pytest.raises(Exception):   # noqa: B017 - rosbags raises its own error types
        AnyReader([run.bag]).open()
    fixed = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'bag', 'reindex', str(run.bag)],
                           capture_output=True, text=True, timeout=120, check=False)
    assert fixed.returncode == 0, fixed.stderr
    assert bag_state(run.bag) == 'ok'
    truth = bag_truth(run.bag)
    assert len(truth) > 100 and np.all(np.diff(truth[:, 0]) > 0)


def test_a_briefly_stopped_node_costs_timed_out_steps_only(tmp_path: Path, run_factory) -> None:
    run = run_factory(_turning_circle(tmp_path, 200.0, step_timeout=0.5), 'bag', '--compose', 'none')
    run.wait_stepping()
    limiter = run.node_pid('limiter')
    subprocess.run(['kill', '-STOP', str(limiter)], check=True)
    time.sleep(1.6)   # the fault: the limiter frozen for ~3 step timeouts (not a synchronisation)
    subprocess.run(['kill', '-CONT', str(limiter)], check=True)
    assert run.finish() == 0, run.out
    timeouts = int(re.search(r'timed out (\d+)', run.out).group(1))
    assert 1 <= timeouts < 10                             # fewer than a stall (timing.stall_steps)
    assert run.leftovers() == []


def test_a_frozen_node_is_a_stall_that_ends_the_run(tmp_path: Path, run_factory) -> None:
    run = run_factory(_turning_circle(tmp_path, 1200.0, step_timeout=0.2), 'bag', '--compose', 'none')
    run.wait_stepping()
    subprocess.run(['kill', '-STOP', str(run.node_pid('limiter'))], check=True)
    assert run.finish() == 1, run.out
    assert re.search(r'result      : FAILED \(plant stopped: stalled: no command for 10 steps in a row '
                     r'\(0\.2 s each\) at t = [\d.]+ s\)', run.out), run.out
    assert run.leftovers() == []                        # the stopped limiter was continued and stopped
    assert bag_state(run.bag) == 'ok'


def test_four_graphs_at_once_never_cross_talk(tmp_path: Path, run_factory) -> None:
    """Four runs started together: four domains, four bags, each the same as the run alone."""
    path = _turning_circle(tmp_path, 20.0)
    runs = [run_factory(path, f'bag{i}') for i in range(4)]
    codes = [run.finish(timeout=300) for run in runs]
    assert codes == [0, 0, 0, 0], [run.out for run in runs]
    domains = {int(re.search(r'ROS domain  : (\d+)', run.out).group(1)) for run in runs}
    assert len(domains) == 4
    expected = headless_truth(load_scenario(str(path)))
    for run in runs:
        assert 'timed out 0' in run.out
        np.testing.assert_allclose(bag_truth(run.bag), expected, rtol=0, atol=1e-9)
        assert run.leftovers() == []


def test_strings_reach_the_nodes_as_strings(tmp_path: Path, run_factory) -> None:
    """A scenario file named `42` in a directory `x #1`: YAML would read an int and a comment."""
    run = run_factory(_turning_circle(tmp_path, 2.0, name='x #1/42'))
    assert run.finish() == 0, run.out
    assert run.leftovers() == []
