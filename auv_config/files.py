"""Where the configuration lives and how a YAML file is read.

``read_yaml`` is the one door every configuration file comes through, and it refuses, with one
line naming the file, whatever is not a sane configuration document: a file larger than
``MAX_BYTES``, bytes that are not UTF-8 text, and whatever ``parse_yaml`` refuses. That is the
one reader of YAML text (a file's, a ``--set`` value's): it refuses invalid YAML, a mapping that
repeats a key (YAML would silently keep the last one), nesting deeper than ``MAX_DEPTH``,
documents whose aliases expand to more than ``MAX_NODES`` nodes (the "billion laughs") or that
refer to themselves, and a scalar its tag cannot hold (an integer past Python's digit limit).
Numbers are read as YAML 1.1 reads them and also in YAML 1.2's exponent forms (``1e300``).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import ComposerError
from yaml.constructor import ConstructorError
from yaml.nodes import MappingNode, Node, ScalarNode

from auv_config.errors import ConfigError
from auv_config.fields import shown

#: the largest configuration file read, bytes (the shipped ones are a few kB)
MAX_BYTES = 10 * 1024 * 1024
#: the deepest nesting of mappings and lists (the shipped files nest 5 deep)
MAX_DEPTH = 32
#: the most nodes a document may expand to through its aliases
MAX_NODES = 1_000_000
_MERGE = 'tag:yaml.org,2002:merge'
_FLOAT = 'tag:yaml.org,2002:float'
#: the floats of the YAML 1.2 core schema (YAML 1.2.2, 10.3.2 "Tag Resolution",
#: https://yaml.org/spec/1.2.2/#1032-tag-resolution) but the plain integers, which the int
#: resolver reads: a mantissa with a dot, or with an exponent whose sign may be left out; the
#: infinities and NaN
_FLOAT_1_2 = re.compile(r'''^(?:[-+]?(?:\.[0-9]+|[0-9]+\.[0-9]*)(?:[eE][-+]?[0-9]+)?
                        |[-+]?[0-9]+[eE][-+]?[0-9]+
                        |[-+]?\.(?:inf|Inf|INF)
                        |\.(?:nan|NaN|NAN))$''', re.VERBOSE)


def config_dir() -> Path:
    """The config/ folder: $AUV_GNC_CONFIG, the source checkout, or the ament share dir."""
    env = os.environ.get('AUV_GNC_CONFIG')
    if env:
        return Path(env)
    here = Path(__file__).resolve().parents[1] / 'config'
    if here.is_dir():
        return here
    try:
        from ament_index_python.packages import get_package_share_directory
    except ImportError as exc:
        raise ConfigError('cannot find config/: set AUV_GNC_CONFIG') from exc
    return Path(get_package_share_directory('auv_gnc')) / 'config'


def is_file(path: Path) -> bool:
    """Whether ``path`` is a regular file; False, not an exception, for a name the system refuses
    (too long, an embedded NUL byte, a component that is not a directory...)."""
    try:
        return path.is_file()
    except (OSError, ValueError):
        return False


class _Loader(yaml.SafeLoader):
    """The safe loader, refusing duplicate keys, deep nesting and alias bombs, and reading the
    floats of YAML 1.2 besides those of YAML 1.1.

    PyYAML resolves plain scalars by YAML 1.1, whose floats need a dot and a signed exponent:
    ``1e300``, ``1E-3`` and ``1.0e300`` would be strings. ``_FLOAT_1_2`` (the YAML 1.2 core
    schema's floats) is tried after YAML 1.1's resolvers, so whatever those read (``12`` an int,
    ``1_000.5`` a float) reads as before."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0
        self._aliased = False
        self._checked: set[Node] = set()

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        """Compose one node, at most ``MAX_DEPTH`` collections deep."""
        if self.check_event(yaml.AliasEvent):
            self._aliased = True
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise ComposerError(None, None, f'nested too deeply (more than {MAX_DEPTH} levels)',
                                    self.peek_event().start_mark)  # type: ignore[no-untyped-call]  # untyped in the stubs
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def compose_document(self) -> Node | None:
        """Compose the document and, if it has aliases, bound what they expand to."""
        node = super().compose_document()
        if self._aliased and node is not None:
            _expanded(node, 1, {})
        return node

    def flatten_mapping(self, node: MappingNode) -> None:
        """Refuse a key the mapping repeats, then merge ``<<`` keys as the safe loader does.

        The first call for a node sees its own keys only (merging rewrites ``node.value``)."""
        if node not in self._checked:
            self._checked.add(node)
            seen: dict[Any, Node] = {}
            for key_node, _ in node.value:
                if key_node.tag == _MERGE:
                    continue
                key = self.construct_object(key_node, deep=True)
                try:
                    first = seen.setdefault(key, key_node)
                except TypeError:   # unhashable: the safe constructor says so
                    continue
                if first is not key_node:
                    raise ConstructorError(None, None, f'duplicate key {shown(key)} (first at line '
                                                       f'{first.start_mark.line + 1})', key_node.start_mark)
        super().flatten_mapping(node)

    def construct_object(self, node: Node, deep: bool = False) -> Any:
        """Construct a node; a scalar its tag cannot hold (``!!int x``, ``!!float``,
        ``!!timestamp``, an integer past Python's digit limit) is a YAML error, not a crash."""
        try:
            return super().construct_object(node, deep)
        except yaml.YAMLError:
            raise
        except (ValueError, TypeError, KeyError, AttributeError, OverflowError) as exc:
            value = shown(node.value) if isinstance(node, ScalarNode) else 'this node'
            raise ConstructorError(None, None, f'cannot read {value} as {node.tag}', node.start_mark) from exc


_Loader.add_implicit_resolver(_FLOAT, _FLOAT_1_2, list('-+.0123456789'))


def _expanded(node: Node, depth: int, sizes: dict[Node, tuple[int, int]]) -> tuple[int, int]:
    """(nodes, levels) ``node`` expands to through aliases, ``depth`` levels down; a ComposerError
    past ``MAX_DEPTH`` levels (a document that contains itself never ends) or ``MAX_NODES`` nodes."""
    if node in sizes:
        count, levels = sizes[node]
        if depth + levels - 1 <= MAX_DEPTH:
            return count, levels
    if depth > MAX_DEPTH:
        raise ComposerError(None, None, f'nested too deeply through aliases (more than {MAX_DEPTH} levels)',
                            node.start_mark)
    count, levels = 1, 1
    if not isinstance(node, ScalarNode):
        children = [n for pair in node.value for n in pair] if isinstance(node, MappingNode) else node.value
        for child in children:
            c, lv = _expanded(child, depth + 1, sizes)
            count += c
            levels = max(levels, lv + 1)
            if count > MAX_NODES:
                raise ComposerError(None, None, f'aliases expand the document to more than {MAX_NODES} nodes',
                                    node.start_mark)
    sizes[node] = (count, levels)
    return count, levels


def _one_line(exc: yaml.YAMLError) -> str:
    """A YAML error as one line: what went wrong and where (line, column)."""
    if isinstance(exc, yaml.MarkedYAMLError):
        mark = exc.problem_mark or exc.context_mark
        where = [f'line {mark.line + 1}, column {mark.column + 1}'] if mark is not None else []
        text = ': '.join(p for p in (*where, exc.context, exc.problem) if p)
    else:
        text = str(exc)
    return ' '.join(text.split())


def parse_yaml(text: str, where: str) -> Any:
    """The YAML document ``text``, read by the hardened loader; a ConfigError ``<where>: <what
    is wrong, at which line and column>`` if it is not a sane document (module docstring)."""
    try:
        loader = _Loader(text)
        try:
            return loader.get_single_data()
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        raise ConfigError(f'{where}: {_one_line(exc)}') from exc


def read_bounded(path: Path, limit: int, what: str) -> bytes:
    """The bytes of ``path``, at most ``limit`` of them; a ConfigError naming ``what`` if the file
    cannot be read or is larger (read no further than that)."""
    try:
        with path.open('rb') as stream:
            data = stream.read(limit + 1)
    except OSError as exc:
        raise ConfigError(f'{what}: cannot read {path}: {exc.strerror or exc}') from exc
    if len(data) > limit:
        size = f'{limit // 2**20} MB' if limit % 2**20 == 0 else f'{limit} bytes'
        raise ConfigError(f'{what}: {path} is larger than {size}')
    return data


def read_yaml(path: Path, what: str) -> Any:
    """The YAML document at ``path``; ``what`` names it in errors."""
    data = read_bounded(path, MAX_BYTES, what)
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError as exc:
        raise ConfigError(f'{what}: {path} is not UTF-8 text (byte {exc.start}: {data[exc.start]:#04x})') from exc
    return parse_yaml(text, f'{what}: invalid YAML in {path}')
