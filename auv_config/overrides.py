"""``--set KEY=VALUE``: change one field of a scenario for one run, validated exactly as if the
file said it.

KEY is a dotted path into the scenario mapping (``timing.control_period``,
``command_source.controllers.heading.g_u``); a path that starts with a key of the command
source (``controllers``, ``guidance``, ``route``, …) may leave out ``command_source``. VALUE is
read as YAML (``12``, ``true``, ``[0, 5]``, ``{type: depth_pd}``); a missing intermediate mapping
is created. The changed mapping then goes through the same validation as the file, so a bad
value gets the field's own error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import yaml

from auv_config.errors import ConfigError
from auv_config.fields import shown

#: the keys of a scenario's top level (all it may have), and of its command source, that a path may start with
TOP_KEYS = ('name', 'description', 'vehicle', 'sea', 'seed', 'time_limit', 'timing', 'initial', 'sensors',
            'nodes', 'command_source', 'disturbance', 'obstacles', 'model_error', 'water_depth')
SOURCE_KEYS = ('type', 'duration', 'table', 'navigation', 'route', 'guidance', 'controllers', 'fixed', 'safe')


def parse_set(text: str) -> tuple[tuple[str, ...], Any]:
    """(path, value) of one ``KEY=VALUE``."""
    key, sep, value = text.partition('=')
    path = tuple(key.strip().split('.'))
    if not sep or not all(path):
        raise ConfigError(f'--set {shown(text)}: must be KEY=VALUE with KEY a dotted path such as '
                          'controllers.heading.g_u')
    if path[0] not in TOP_KEYS:
        if path[0] not in SOURCE_KEYS:
            raise ConfigError(f'--set {shown(text)}: {shown(path[0])} is not a scenario field; known: '
                              f'{", ".join(TOP_KEYS)} and, under command_source, {", ".join(SOURCE_KEYS)}')
        path = ('command_source', *path)
    try:
        parsed = yaml.safe_load(value)
    except yaml.YAMLError as exc:
        problem = getattr(exc, 'problem', None) or str(exc).splitlines()[0]
        raise ConfigError(f'--set {shown(text)}: the value is not YAML ({problem})') from exc
    return path, parsed


def apply_sets(raw: Any, sets: Sequence[str]) -> Any:
    """``raw`` (the scenario file's mapping) with every ``KEY=VALUE`` of ``sets`` applied, in order."""
    if not sets:
        return raw
    if not isinstance(raw, Mapping):
        return raw                                   # the scenario's own validation says what is wrong
    out: dict[str, Any] = _copy(raw)
    for text in sets:
        path, value = parse_set(text)
        node = out
        for i, key in enumerate(path[:-1]):
            child = node.get(key)
            if child is None:
                child = node[key] = {}
            elif isinstance(child, Mapping):
                child = node[key] = _copy(child)
            else:
                raise ConfigError(f'--set {shown(text)}: scenario.{".".join(path[:i + 1])} is '
                                  f'{shown(child)}, not a mapping')
            node = child
        node[path[-1]] = value
    return out


def _copy(mapping: Mapping[str, Any]) -> dict[str, Any]:
    return dict(mapping.items())
