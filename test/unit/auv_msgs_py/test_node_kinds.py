"""The node-kind table is the one list of node kinds: every kind's module has its entry function
and node class, setup.py's console scripts are derived from it, the README names every kind, and
the scenario's default node set and the graph's endpoints come from it."""

from __future__ import annotations

import importlib
import re

from repo_paths import ROOT

from auv_config.scenario import load_scenario
from auv_msgs_py.node_kinds import KINDS, console_scripts
from auv_ros.graph import GraphSpec, endpoints
from auv_ros.registry import node_class


def test_every_kind_has_its_entry_function_and_node_class() -> None:
    for kind in KINDS.values():
        module = importlib.import_module(kind.module)
        assert callable(getattr(module, kind.main))
        assert node_class(kind.name).kind == kind.name


def test_installed_console_scripts_are_the_table() -> None:
    from importlib.metadata import entry_points

    installed = {e.name: e.value for e in entry_points(group='console_scripts') if e.name in KINDS}
    assert installed == dict(line.split(' = ') for line in console_scripts())


def test_the_readme_names_every_node_kind() -> None:
    readme = (ROOT / 'README.md').read_text()
    named = set(re.findall(r'`([a-z_]+)`', readme.split('Nodes:')[1].split('\n\n')[0]))
    assert named == set(KINDS)


def test_default_node_sets_and_endpoints_come_from_the_table() -> None:
    gnc = load_scenario('gao2012_3d')
    assert gnc.nodes == ('plant', 'navigator', 'waypoint_switcher', 'guidance', 'heading_controller',
                         'depth_controller', 'limiter', 'recorder')
    assert load_scenario('turning_circle').nodes == ('plant', 'open_loop', 'limiter', 'recorder')
    spec = GraphSpec(('truth',), (), ())
    assert endpoints('navigator', spec).subscribes == ('/truth/odom',)
    assert not {'/sensors/imu', '/sensors/dvl', '/sensors/depth'} & set(endpoints('plant', spec).publishes)
    assert endpoints('guidance', spec).subscribes == ('/nav/odom', '/guidance/leg')
