"""The node-kind table is the one list of node kinds: every kind's module has its entry function
and node class, setup.py's console scripts are derived from it, the docs' contract page lists every
kind and every topic (generated from the table and the topics module at build time), the
protocol page gives every kind its rule and every scenario its joints, and the scenario's default
node set and the graph's endpoints come from it."""

from __future__ import annotations

import importlib.util
import logging
import re
from types import ModuleType

from repo_paths import ROOT

from auv_config.scenario import load_scenario
from auv_msgs_py import topics as tp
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


def _hook(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(f'docs_{name}_hook', ROOT / 'docs' / 'hooks' / f'{name}.py')
    assert spec is not None and spec.loader is not None
    hook = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hook)
    return hook


def _rows(page: str) -> set[str]:
    return set(re.findall(r'^\| (?:\[)?`([a-z_/]+)`', page, re.MULTILINE))


def test_the_contract_page_lists_every_node_kind_and_topic() -> None:
    page = _hook('contract').render((ROOT / 'docs' / 'contract.md').read_text(encoding='utf-8'))
    assert set(KINDS) <= _rows(page)
    assert {t.name for t in tp.BY_NAME.values()} <= _rows(page)
    assert '<!-- generated' not in page


def test_a_topic_added_to_the_topics_module_shows_up_and_stale_prose_warns(monkeypatch, caplog) -> None:
    hook = _hook('contract')
    monkeypatch.setattr(tp, 'NEW_TOPIC', tp.Topic('/new/topic', 'std_msgs/msg/String'), raising=False)
    with caplog.at_level(logging.WARNING):
        page = hook.render('<!-- generated: topics -->\n<!-- generated: node-kinds -->\n\n### `/gone` {#gone}\n')
    assert '/new/topic' in _rows(page)
    assert any('/gone' in r.getMessage() for r in caplog.records)


def test_the_protocol_page_gives_every_kind_its_rule_and_topics_and_every_scenario_its_joints() -> None:
    page = _hook('protocol').render((ROOT / 'docs' / 'protocol.md').read_text(encoding='utf-8'))
    assert '<!-- generated' not in page
    for kind in KINDS.values():
        section = page.split(f'### `{kind.name}`\n\n', 1)[1].split('\n### ', 1)[0]
        assert section.startswith(kind.answers[0].upper() + kind.answers[1:])
        for topic in kind.optional:
            assert f'| `{topic}` | `{tp.BY_NAME[topic].type}` |' in section
            assert re.search(rf'`{re.escape(topic)}` \|[^\n]*\| optional \|', section)
    assert ('| `gao2012_s_route` | nps_auv2 | heading: `rudder` (position, rad)<br>depth: `stern_plane` '
            '(position, rad) | `bow_plane`, `propeller` |') in page
    assert ('| `guo2003_square` | auv_hm1 | heading: `thruster_port` (effort, N), `thruster_starboard` '
            '(effort, N) | — |') in page
    assert ('| `navigator` | `gao2012_s_route` | `command_source.navigation={type: dead_reckoning}` |\n'
            '| `waypoint_switcher` | `gao2012_s_route` | — |') in page   # what check-node flies


def test_default_node_sets_and_endpoints_come_from_the_table() -> None:
    gnc = load_scenario('gao2012_3d')
    assert gnc.nodes == ('plant', 'navigator', 'waypoint_switcher', 'guidance', 'heading_controller',
                         'depth_controller', 'limiter', 'recorder')
    assert load_scenario('turning_circle').nodes == ('plant', 'open_loop', 'limiter', 'recorder')
    spec = GraphSpec(('truth',), (), ())
    assert endpoints('navigator', spec).subscribes == ('/truth/odom',)
    assert not {'/sensors/imu', '/sensors/dvl', '/sensors/depth'} & set(endpoints('plant', spec).publishes)
    assert endpoints('guidance', spec).subscribes == ('/nav/odom', '/guidance/leg')
