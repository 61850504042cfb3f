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

from auv_analysis.report import analyze_bag, compare_bags

pytestmark = pytest.mark.graph

#: the project's own heading controller, started as if it were someone else's process
OWN_HEADING = f'{sys.executable} -c "import sys; from auv_ros.nodes.controller_node import heading_main; ' \
              'sys.exit(heading_main())"'
CLI = [sys.executable, '-m', 'auv_sim.cli', 'run', 'gao2012_s_route', '--set', 'duration=6', '--quiet']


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


def test_a_node_started_by_hand_is_told_how_to_join(tmp_path: Path) -> None:
    run = subprocess.Popen([*CLI, '--bag', str(tmp_path / 'b'), '--external', 'heading_controller'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert run.stdout is not None
    lines = []
    for line in run.stdout:
        lines.append(line)
        if line.startswith('  ROS_DOMAIN_ID='):
            break
    assert lines[-2].startswith('waiting for : your heading_controller node, within 60 s; start it in the run\'s '
                                'domain, e.g.'), lines
    env_part, _, params = lines[-1].strip().partition(' <your command> ')
    env = dict(os.environ, **dict(kv.split('=', 1) for kv in env_part.split()))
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
