"""``auv-sim check-node``: each example (heading, depth, navigator) conforms; each deliberate fault of
``faulty_heading.py`` (and a wrong joint by parameter) gets its own line and exit 1; a kind that
cannot be checked is one line and exit 2."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
from repo_paths import ROOT

pytestmark = pytest.mark.graph

EXAMPLE = f'{sys.executable} {ROOT / "examples" / "pd_heading_controller.py"}'
FAULTY = f'{sys.executable} {Path(__file__).with_name("faulty_heading.py")}'
HEAD = 'check-node heading_controller on gao2012_s_route: '


def _check(kind: str, command: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'check-node', kind, command],
                          capture_output=True, text=True, timeout=600, check=False)


@pytest.mark.parametrize(('kind', 'example', 'scenario'), [
    ('heading_controller', 'pd_heading_controller.py', 'gao2012_s_route'),
    ('depth_controller', 'pd_depth_controller.py', 'gao2012_z_depth'),
    ('navigator', 'complementary_navigator.py', 'gao2012_s_route'),
], ids=['heading', 'depth', 'navigator'])
def test_each_example_conforms(kind: str, example: str, scenario: str) -> None:
    run = _check(kind, f'{sys.executable} {ROOT / "examples" / example}')
    assert (run.returncode, run.stdout) == (
        0, f'check-node {kind} on {scenario}: conforms (400 steps, 20.00 s of sim time)\n'), run.stderr


@pytest.mark.parametrize(('command', 'first'), [
    (f'{FAULTY} stamp', '  FAIL wrong stamp: 30 of 30 /control/command messages stamped at no plant step (first '
                        "0.001000000 s, the step 0.000000000 s): copy the inputs' stamp to the nanosecond"),
    (f'{EXAMPLE} --ros-args -p joint:=bow_plane',
     '  FAIL wrong joint: 30 of 30 /control/command messages; the first names bow_plane; the heading plane drives '
     'rudder'),
    (f'{FAULTY} qos', '  FAIL wrong QoS: your publisher on /control/command is best effort, volatile; the protocol '
                      'has reliable, volatile'),
    (f'{FAULTY} missing', '  FAIL not ready: your node has no subscription on /guidance/state '
                          '(diagnostic_msgs/msg/DiagnosticArray)'),
], ids=['stamp', 'joint', 'qos', 'missing'])
def test_each_fault_is_named_on_a_line_of_its_own(command: str, first: str) -> None:
    run = _check('heading_controller', command)
    lines = run.stdout.splitlines()
    assert run.returncode == 1, run.stdout + run.stderr
    assert lines[0].startswith(HEAD + 'FAILS (')
    assert first in lines[1:]   # (under load the bag may also lack an answer the recorder was not yet matched for)


def test_a_stalled_lockstep_is_blamed_on_the_steps_that_timed_out() -> None:
    lines = _check('heading_controller', f'{FAULTY} stamp').stdout.splitlines()
    assert '  FAIL no answer within step_timeout: 30 steps timed out (1 s each; the plant flew them on the last ' \
           'command)' in lines


def test_a_node_that_dies_is_one_line() -> None:
    run = _check('heading_controller', f'{sys.executable} -c "raise SystemExit(3)"')
    assert run.returncode == 1
    assert run.stdout.splitlines()[1:] == [
        "  FAIL died: node 'external-heading_controller' died (exit 3), its log empty"]


@pytest.mark.parametrize(('kind', 'message'), [
    ('plant', 'auv-sim: check-node: the plant cannot be external: it owns the simulation\n'),
    ('rudder', 'auv-sim: check-node: KIND must be one of open_loop, navigator, waypoint_switcher, guidance, '
               "heading_controller, depth_controller, speed_controller, obstacles, limiter, recorder; got 'rudder'\n"),
])
def test_a_kind_that_cannot_be_checked_is_one_line(kind: str, message: str) -> None:
    run = _check(kind, EXAMPLE)
    assert (run.returncode, run.stdout, run.stderr) == (2, '', message)
