"""The standalone example nodes of examples/: they import nothing but rclpy, the standard library
and standard ROS messages, and one in place of the project's node flies its scenario to the end,
scored like a built-in run."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest
from repo_paths import ROOT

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


def test_the_pd_heading_example_flies_the_s_route(tmp_path: Path) -> None:
    bag = tmp_path / 'bag'
    command = f'{sys.executable} {EXAMPLES / "pd_heading_controller.py"}'
    run = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'run', 'gao2012_s_route', '--bag', str(bag),
                          '--quiet', '--external', f'heading_controller={command}'],
                         capture_output=True, text=True, timeout=900, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    assert 'result      : complete (mission complete: last waypoint reached' in run.stdout
    metrics = analyze_bag(bag).analysis.metrics
    route = metrics['route']
    assert route['waypoints_reached'] == [1, 2, 3, 4, 5, 6, 7]
    legs = {leg['leg']: leg for leg in route['legs']}
    assert legs[1]['cte_rms_m'] < 0.5                       # the first, long leg: held on the line
    assert all(legs[k]['cte_rms_m'] < 2.0 for k in (3, 5, 7))  # the other long legs after their turns
    assert "Nodes of the user's own: heading_controller" in (bag / 'analysis' / 'report.md').read_text()
