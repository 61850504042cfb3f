"""Walking a YAML document's tree, for the fuzz suites that mutate configuration files."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

#: the keys and indices from a document's root to one of its nodes
Path_ = tuple[Any, ...]


def nested(depth: int) -> list[Any]:
    """``[[...[0]...]]``, ``depth`` lists deep."""
    value: Any = 0
    for _ in range(depth):
        value = [value]
    return value


def walk(node: Any, path: Path_ = ()) -> Iterator[Path_]:
    """Every path into ``node`` (the root's is ``()``), parents before children."""
    yield path
    if isinstance(node, dict):
        for key, value in node.items():
            yield from walk(value, (*path, key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from walk(value, (*path, i))
