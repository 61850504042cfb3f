"""Nodes of one's own in the graph (``external:``): the launcher starts the command in place of its
own node and the run is the same; a node started by hand is told where and how to join; what
cannot be external is refused before anything starts."""

from __future__ import annotations

import json
import os
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from launch_helpers import bag_truth
from repo_paths import ROOT

from auv_analysis.report import analyze_bag, compare_bags
from auv_ros.graph import UNNAMED

pytestmark = pytest.mark.graph

#: the project's own heading controller, started as if it were someone else's process
OWN_HEADING = f'{sys.executable} -c "import sys; from auv_ros.nodes.controller_node import heading_main; ' \
              'sys.exit(heading_main())"'
OWN_NAVIGATOR = f'{sys.executable} -c "import sys; from auv_ros.nodes.navigator_node import main; sys.exit(main())"'
CLI = [sys.executable, '-m', 'auv_sim.cli', 'run', 'gao2012_s_route', '--set', 'duration=6', '--quiet']
EXAMPLES = ROOT / 'examples'


def _run(bag: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, '--bag', str(bag), *extra], capture_output=True, text=True, timeout=300, check=False)


def test_an_external_node_flies_the_run_its_builtin_would(tmp_path: Path) -> None:
    builtin = _run(tmp_path / 'builtin')
    external = _run(tmp_path / 'external', '--external', f'heading_controller={OWN_HEADING}')
    assert builtin.returncode == external.returncode == 1, external.stdout + external.stderr   # the 6 s budget
    assert 'mission aborted: duration 6 s spent' in external.stdout
    assert (tmp_path / 'external' / 'logs' / 'external-heading_controller.log').exists()
    assert not (tmp_path / 'builtin' / 'logs' / 'external-heading_controller.log').exists()
    a, b = bag_truth(tmp_path / 'builtin'), bag_truth(tmp_path / 'external')
    assert len(a) == len(b) == 121 and np.array_equal(a, b)
    # the bag says whose the node was, and keeps no design of the project's for its plane
    meta = yaml.safe_load((tmp_path / 'external' / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert json.loads(meta['custom_data']['external']) == {'heading_controller': shlex.split(OWN_HEADING)}
    assert 'heading' not in json.loads(meta['custom_data'].get('designs', '{}'))
    report = analyze_bag(tmp_path / 'external').out / 'report.md'
    assert f"Nodes of the user's own: heading_controller (`{shlex.join(shlex.split(OWN_HEADING))}`)." in \
        report.read_text()
    table = compare_bags([tmp_path / 'builtin', tmp_path / 'external'], tmp_path / 'cmp').out / 'comparison.md'
    rows = [r.split(' | ')[0] for r in table.read_text().splitlines() if r.startswith('| gao2012')]
    assert rows == ['| gao2012_s_route (calm, seed 1)', '| gao2012_s_route [own heading_controller] (calm, seed 1)']


def _join_line(run: subprocess.Popen[str]) -> tuple[dict[str, str], str]:
    """What a launcher waiting for a node started by hand says to start it with: (the environment,
    the parameters after ``<your command>``)."""
    assert run.stdout is not None
    lines = []
    for line in run.stdout:
        lines.append(line)
        if line.startswith('  ROS_DOMAIN_ID='):
            break
    kind = run.args[run.args.index('--external') + 1]
    assert lines[-2].startswith(f'waiting for : your {kind} node, within 60 s; start it in the run\'s '
                                'domain, e.g.'), lines
    env_part, _, params = lines[-1].strip().partition(' <your command> ')
    return dict(os.environ, **dict(kv.split('=', 1) for kv in env_part.split())), params


def test_a_node_started_by_hand_is_told_how_to_join(tmp_path: Path) -> None:
    run = subprocess.Popen([*CLI, '--bag', str(tmp_path / 'b'), '--external', 'heading_controller'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    env, params = _join_line(run)
    node = subprocess.Popen([*shlex.split(OWN_HEADING), *shlex.split(params)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        rest, _ = run.communicate(timeout=300)
    finally:
        node.wait(timeout=30)
    assert run.returncode == 1 and 'mission aborted: duration 6 s spent' in rest, rest
    assert len(bag_truth(tmp_path / 'b')) == 121


@pytest.mark.parametrize(('extra', 'message'), [
    (['--external', 'plant=x'], 'auv-sim: scenario.external.plant: cannot be external: it owns the simulation and '
                                '/clock\n'),
    (['--headless', '--external', 'guidance=x'], 'auv-sim: --external: a headless run has no nodes to replace; run '
                                                 'the node graph\n'),
    (['--in-process', '--external', 'guidance=x'], 'auv-sim: external: a node started from its command needs a '
                                                   'multi-process run (drop --in-process); one started by hand '
                                                   '(null) can join an in-process run\n'),
])
def test_what_cannot_run_is_refused_before_it_starts(tmp_path: Path, extra: list[str], message: str) -> None:
    bag = tmp_path / 'bag'
    out = subprocess.run([*CLI[:-1], *(['--bag', str(bag)] if '--headless' not in extra else []), *extra],
                         capture_output=True, text=True, timeout=120, check=False)
    assert out.returncode == 2 and out.stderr == message
    assert not bag.exists()


def test_a_node_of_ones_own_needs_no_announcement_nor_diagnostics(tmp_path: Path) -> None:
    """The example heading node with no announcement on /sim/ready and no /control/heading/state:
    the plant starts a settle time after its peers see it, and the run is the announced one's."""
    example = f'{sys.executable} {EXAMPLES / "pd_heading_controller.py"}'
    runs = {name: _run(tmp_path / name, '--external', f'heading_controller={example}{extra}')
            for name, extra in (('announced', ''), ('silent', ' --ros-args -p announce:=false'))}
    for run in runs.values():
        assert run.returncode == 1 and 'mission aborted: duration 6 s spent' in run.stdout, run.stdout + run.stderr
    a, b = bag_truth(tmp_path / 'announced'), bag_truth(tmp_path / 'silent')
    assert len(a) == len(b) == 121 and np.array_equal(a, b)
    meta = yaml.safe_load((tmp_path / 'silent' / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    counts = {t['topic_metadata']['name']: t['message_count'] for t in meta['topics_with_message_count']}
    assert counts['/control/command'] >= 121 and counts.get('/control/heading/state', 0) == 0
    assert counts['/truth/odom'] == 121


def test_the_projects_node_beside_ones_own_of_its_kind_is_refused(tmp_path: Path) -> None:
    """A heading controller started by hand beside the project's (no --external heading_controller):
    two publishers on /control/command where the graph has one; the plant refuses to start."""
    run = subprocess.Popen([*CLI, '--bag', str(tmp_path / 'b'), '--external', 'navigator'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    env, params = _join_line(run)
    extra = subprocess.Popen([*shlex.split(OWN_HEADING), *shlex.split(params), '-p', 'wait_report:=0.1'], env=env,
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    navigator = None
    try:
        assert extra.stderr is not None and 'endpoints not matched yet' in extra.stderr.readline()  # it is up
        navigator = subprocess.Popen([*shlex.split(OWN_NAVIGATOR), *shlex.split(params)], env=env,
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        rest, _ = run.communicate(timeout=300)
    finally:
        for proc in (extra, navigator):
            if proc is not None:
                proc.terminate()
                proc.wait(timeout=30)
    assert run.returncode == 1, rest
    # the outside node's name, if discovery has not told it yet when the plant looks: UNNAMED
    assert any(('result      : FAILED (plant stopped: refused to start, a node kind started twice? /control/command: '
                f'3 publishers ({", ".join(sorted(["depth_controller", "heading_controller", own]))}), the graph has '
                f'2; /control/heading/state: 2 publishers ({", ".join(sorted(["heading_controller", own]))}), the '
                "graph has 1 (a node of your own takes the place of the project's with external: KIND, or --external "
                'KIND))\n') in rest for own in ('heading_controller', UNNAMED)), rest
