"""``--set KEY=VALUE``: change one field of a scenario for one run, validated exactly as if the
file said it.

KEY is a dotted path into the scenario mapping (``timing.control_period``,
``command_source.controllers.heading.g_u``); a path that starts with a key of the command
source (``controllers``, ``guidance``, ``route``, …) may leave out ``command_source``. VALUE is
read as YAML (``12``, ``true``, ``[0, 5]``, ``{type: depth_pd}``, ``1e3``) by the reader of the
configuration files (``auv_config.files.parse_yaml``: no duplicate key, no deep nesting or alias
bomb, no integer past Python's digit limit), at most ``MAX_VALUE_BYTES`` long, and all of a
run's ``KEY=VALUE`` at most ``MAX_TOTAL_BYTES``; a missing intermediate mapping is created. The
changed mapping then goes through the same validation as the file, so a bad value gets the
field's own error.

The node processes of a run read its sets from a file (``write_set_file``, ``read_set_file``):
one argument of a command line holds at most 128 KiB (Linux), less than a run's sets may have.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from auv_config.errors import ConfigError
from auv_config.fields import shown
from auv_config.files import parse_yaml, read_bounded

#: the keys of a scenario's top level (all it may have), and of its command source, that a path may start with
TOP_KEYS = ('name', 'description', 'vehicle', 'sea', 'seed', 'time_limit', 'timing', 'initial', 'sensors',
            'nodes', 'command_source', 'disturbance', 'obstacles', 'model_error', 'water_depth', 'external')
SOURCE_KEYS = ('type', 'duration', 'table', 'navigation', 'route', 'guidance', 'controllers', 'fixed', 'safe')
#: the longest VALUE of one ``--set``, UTF-8 bytes (a route of a thousand waypoints is ~20 kB)
MAX_VALUE_BYTES = 64 * 1024
#: the most UTF-8 bytes all of a run's ``KEY=VALUE`` may have together
MAX_TOTAL_BYTES = 256 * 1024
#: the largest set file read: JSON writes a byte of KEY=VALUE as at most six (``\u0001``), and the
#: quotes and comma of each (five bytes at least, ``seed=``) as fewer than it has bytes
MAX_FILE_BYTES = 7 * MAX_TOTAL_BYTES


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
    size = _size(value)
    if size > MAX_VALUE_BYTES:
        raise ConfigError(f'--set {shown(text)}: the value must be at most {MAX_VALUE_BYTES // 1024} KiB '
                          f'({MAX_VALUE_BYTES} bytes), got {size} bytes')
    return path, parse_yaml(value, f'--set {shown(text)}: invalid YAML value')


def apply_sets(raw: Any, sets: Sequence[str]) -> Any:
    """``raw`` (the scenario file's mapping) with every ``KEY=VALUE`` of ``sets`` applied, in order."""
    if not sets:
        return raw
    total = sum(_size(text) for text in sets)
    if total > MAX_TOTAL_BYTES:
        raise ConfigError(f'--set: the {len(sets)} KEY=VALUE together must be at most {MAX_TOTAL_BYTES // 1024} '
                          f'KiB ({MAX_TOTAL_BYTES} bytes), got {total} bytes')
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


def _size(text: str) -> int:
    """UTF-8 bytes of ``text`` (a command line's undecodable bytes, surrogates here, count 3)."""
    return len(text.encode('utf-8', 'surrogatepass'))


def write_set_file(path: Path, sets: Sequence[str]) -> None:
    """Write ``sets`` (``KEY=VALUE`` texts) to ``path`` as a JSON list, for ``read_set_file``."""
    try:
        path.write_text(json.dumps(list(sets)), encoding='ascii')
    except OSError as exc:
        raise ConfigError(f'--set: cannot write the set file {path}: {exc.strerror or exc}') from exc


def read_set_file(path: Path) -> tuple[str, ...]:
    """The ``KEY=VALUE`` texts of the set file at ``path`` (``write_set_file``); a ConfigError if
    it cannot be read, is larger than ``MAX_FILE_BYTES`` or is not a JSON list of strings."""
    data = read_bounded(path, MAX_FILE_BYTES, 'set_file')
    try:
        sets = json.loads(data)
    except (ValueError, RecursionError) as exc:
        raise ConfigError(f'set_file {path}: must be a JSON list of KEY=VALUE strings ({exc})') from exc
    if not isinstance(sets, list) or not all(isinstance(s, str) for s in sets):
        raise ConfigError(f'set_file {path}: must be a JSON list of KEY=VALUE strings, got {shown(sets)}')
    return tuple(sets)
