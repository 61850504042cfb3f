"""MkDocs hook: the node protocol page, generated from the code at build time.

``docs/protocol.md`` holds these markers, replaced here on every build:

* ``<!-- generated: kinds -->`` — a section per kind of ``auv_msgs_py.node_kinds.KINDS``: its
  lockstep rule (``NodeKind.answers``), then a table of its topics in and out with their ROS types
  and QoS (``auv_msgs_py.topics``) and whether a node of one's own must have them (``optional``);
* ``<!-- generated: joints -->`` — for every scenario under ``config/scenarios/``: its vehicle, the
  joints each plane's controller names (with the JointState field and unit each one's quantity
  goes in), the joints held fixed, the sensors and every how many steps each is sampled, and
  ``timing.step_timeout``;
* ``<!-- generated: settle -->`` — the settle time the plant gives the nodes of the user's own, announced
  or not (``auv_ros.graph.EXTERNAL_SETTLE_S``); ``<!-- generated: startup -->`` the launcher's
  start-up timeout (``auv_sim.launcher.RunOptions.startup_timeout``);
* ``<!-- generated: checks -->`` — the scenario and sets ``auv-sim check-node`` checks each kind
  on (``auv_sim.check_node.CHECKS``), and its duration and timeouts.

A topic, kind, scenario or joint added to the code appears without editing the page.
"""

from __future__ import annotations

import dataclasses
import logging
from typing import Any

from auv_config.scenario import Scenario, list_scenarios, load_scenario
from auv_dynamics.world import sensor_every
from auv_msgs_py import topics as tp
from auv_msgs_py.node_kinds import KINDS, RECORDER, NodeKind
from auv_ros.graph import EXTERNAL_SETTLE_S
from auv_sim import check_node
from auv_sim.launcher import RunOptions

LOG = logging.getLogger('mkdocs.hooks.protocol')
PAGE = 'protocol.md'
KINDS_MARK = '<!-- generated: kinds -->'
JOINTS_MARK = '<!-- generated: joints -->'
SETTLE_MARK = '<!-- generated: settle -->'
STARTUP_MARK = '<!-- generated: startup -->'
CHECKS_MARK = '<!-- generated: checks -->'


def _topic_row(direction: str, name: str, kind: NodeKind) -> str:
    topic = tp.BY_NAME[name]
    need = 'optional' if name in kind.optional else 'required'
    return f'| {direction} | `{name}` | `{topic.type}` | {topic.qos.words} | {need} |'


def kind_section(kind: NodeKind) -> str:
    """One kind's protocol: its lockstep rule and its topics."""
    head = f'### `{kind.name}`\n\n{kind.answers[0].upper()}{kind.answers[1:]}.'
    if kind.name == RECORDER:
        return head
    if kind.needs:
        head += f' Only in a scenario with `{kind.needs}`.'
    rows = ['| | topic | type | QoS | a node of your own |', '|---|---|---|---|---|']
    rows += [_topic_row('out', t, kind) for t in kind.publishes]
    rows += [_topic_row('in', t, kind) for t in kind.subscribes]
    return head + '\n\n' + '\n'.join(rows)


def kinds_sections() -> str:
    """Every kind's section, in the table's order."""
    return '\n\n'.join(kind_section(k) for k in KINDS.values())


def _joint(scenario: Scenario, name: str) -> str:
    quantity = scenario.vehicle.actuator(name).quantity
    return f'`{name}` ({quantity.field}, {quantity.unit})'


def _planes(scenario: Scenario) -> str:
    if scenario.gnc is None:   # open loop: one command names every joint
        return 'open loop: ' + ', '.join(_joint(scenario, j) for j in scenario.vehicle.actuator_names)
    return '<br>'.join(f'{plane}: ' + ', '.join(_joint(scenario, j) for j in joints)
                       for plane, joints in scenario.gnc.driven.items())


def _sampled(scenario: Scenario) -> str:
    every = sensor_every(scenario.sensors, scenario.timing.control_period)
    return ', '.join(f'{kind} every {n}' for kind, n in every.items())


def joints_table() -> str:
    """Per scenario: vehicle, joints per plane, fixed joints, sensor sampling, step timeout."""
    rows = ['| scenario | vehicle | joints each plane names | fixed | sensors (sampled every n steps) '
            '| step_timeout |', '|---|---|---|---|---|---|']
    for name in list_scenarios():
        s = load_scenario(name)
        fixed = ', '.join(f'`{j}`' for j in s.gnc.fixed) if s.gnc is not None else '—'
        rows.append(f'| `{name}` | {s.vehicle.name} | {_planes(s)} | {fixed or "—"} | {_sampled(s)} '
                    f'| {s.timing.step_timeout:g} s |')
    return '\n'.join(rows)


def checks_table() -> str:
    """Per kind: the scenario ``auv-sim check-node`` flies it on, its sets, and the check's times."""
    rows = ['| kind | scenario | sets |', '|---|---|---|']
    rows += [f'| `{kind}` | `{check.scenario}` | {", ".join(f"`{s}`" for s in check.sets) or "—"} |'
             for kind, check in check_node.CHECKS.items()]
    rows.append('')
    rows.append(f'It flies {check_node.DURATION_S:g} s of sim time (less if the scenario is shorter), each step '
                f'with a timeout of {check_node.STEP_TIMEOUT_S:g} s, and waits up to '
                f'{check_node.STARTUP_TIMEOUT_S:g} s for the graph to be ready.')
    return '\n'.join(rows)


def render(markdown: str) -> str:
    """The protocol page's markdown with its generated parts in place."""
    startup = next(f.default for f in dataclasses.fields(RunOptions) if f.name == 'startup_timeout')
    parts = {KINDS_MARK: kinds_sections(), JOINTS_MARK: joints_table(), SETTLE_MARK: f'{EXTERNAL_SETTLE_S:g} s',
             STARTUP_MARK: f'{startup:g} s', CHECKS_MARK: checks_table()}
    for mark, text in parts.items():
        if mark not in markdown:
            LOG.warning('protocol.md lacks the marker %s', mark)
        markdown = markdown.replace(mark, text)
    return markdown


def on_page_markdown(markdown: str, page: Any, **_: Any) -> str:
    """MkDocs event: fill in the protocol page."""
    return render(markdown) if page.file.src_uri == PAGE else markdown
