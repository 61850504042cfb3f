"""MkDocs hook: the message-contract page's tables, generated from the code at build time.

``docs/contract.md`` holds two markers, replaced here on every build:

* ``<!-- generated: topics -->`` — every ``Topic`` defined in ``auv_msgs_py.topics`` (name, ROS
  type, QoS, the node kinds that publish and subscribe it, whether the recorder takes it);
* ``<!-- generated: node-kinds -->`` — every kind of ``auv_msgs_py.node_kinds.KINDS`` (module,
  entry function and node class, command source, plane, what it needs, topics).

A topic added to ``topics.py`` or a kind added to the table appears without editing the docs. The
hand-written part of the page describes each topic's content under a heading ``### `/name```; a
heading that names no topic of the code is a warning, so ``mkdocs build --strict`` fails on prose
that has drifted from the contract.
"""

from __future__ import annotations

import logging
import re
from typing import Any

from auv_msgs_py import topics as tp
from auv_msgs_py.node_kinds import KINDS, RECORDER, NodeKind

LOG = logging.getLogger('mkdocs.hooks.contract')
PAGE = 'contract.md'
TOPICS_MARK = '<!-- generated: topics -->'
KINDS_MARK = '<!-- generated: node-kinds -->'
#: a hand-written content heading: ### `/topic/name` {#anchor}
_PROSE = re.compile(r'^### `(/[^`]+)`(?:\s*\{#([a-z0-9-]+)\})?\s*$', re.MULTILINE)


def all_topics() -> list[tp.Topic]:
    """Every topic the contract module defines, in the order it defines them."""
    seen: dict[str, tp.Topic] = {}
    for value in vars(tp).values():
        if isinstance(value, tp.Topic) and value.name not in seen:
            seen[value.name] = value
    return list(seen.values())


def anchor(name: str) -> str:
    """The page anchor of a topic's content section: ``/sensors/imu`` → ``sensors-imu``."""
    return name.strip('/').replace('/', '-').replace('_', '-')


def _kinds_that(topic: str, role: str) -> list[str]:
    return [k.name for k in KINDS.values() if topic in getattr(k, role)]


def _code(names: list[str] | tuple[str, ...]) -> str:
    return ', '.join(f'`{n}`' for n in names) or '—'


def topics_table(described: set[str]) -> str:
    """The generated topic table; a topic whose content is described on the page links to it."""
    recorded = {t.name for t in tp.CONTRACT}
    rows = ['| topic | type | QoS | published by | subscribed by | recorded |', '|---|---|---|---|---|---|']
    for t in all_topics():
        name = f'[`{t.name}`](#{anchor(t.name)})' if t.name in described else f'`{t.name}`'
        subscribers = _kinds_that(t.name, 'subscribes') + ([RECORDER] if t.name in recorded else [])
        rows.append(f'| {name} | {t.type} | {t.qos.words} | {_code(_kinds_that(t.name, "publishes"))} '
                    f'| {_code(subscribers)} | {"yes" if t.name in recorded else "no"} |')
    return '\n'.join(rows)


def _kind_row(k: NodeKind) -> str:
    if k.name == RECORDER:
        publishes, subscribes = '—', 'every recorded topic (`auv_msgs_py.topics.CONTRACT`)'
    else:
        publishes, subscribes = _code(k.publishes), _code(k.subscribes)
    scope = k.source or 'every graph'
    if k.needs:
        scope += f'; only with `{k.needs}`'
    return (f'| `{k.name}` | `{k.module}` (`{k.main}`, `{k.cls}`) | {scope} | {k.plane or "—"} '
            f'| {publishes} | {subscribes} |')


def kinds_table() -> str:
    """The generated node-kind table."""
    rows = ['| kind | module (entry, class) | command source | plane | publishes | subscribes |',
            '|---|---|---|---|---|---|']
    return '\n'.join(rows + [_kind_row(k) for k in KINDS.values()])


def render(markdown: str) -> str:
    """The contract page's markdown with both generated tables in place."""
    names = {t.name for t in all_topics()}
    described = set()
    for m in _PROSE.finditer(markdown):
        if m.group(1) not in names:
            LOG.warning('contract.md describes %s, which auv_msgs_py.topics does not define', m.group(1))
        elif m.group(2) != anchor(m.group(1)):
            LOG.warning('contract.md: the heading of %s needs the anchor {#%s}', m.group(1), anchor(m.group(1)))
        else:
            described.add(m.group(1))
    for mark in (TOPICS_MARK, KINDS_MARK):
        if mark not in markdown:
            LOG.warning('contract.md lacks the marker %s', mark)
    return markdown.replace(TOPICS_MARK, topics_table(described)).replace(KINDS_MARK, kinds_table())


def on_page_markdown(markdown: str, page: Any, **_: Any) -> str:
    """MkDocs event: fill in the contract page."""
    return render(markdown) if page.file.src_uri == PAGE else markdown
