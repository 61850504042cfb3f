"""Node kind → node class, derived from the node-kind table (``auv_msgs_py.node_kinds``): each
kind's module exposes its class under the table's ``cls`` name. For the in-process launcher, the
graph tests and the processes that co-host several nodes (``run_kinds``)."""

from __future__ import annotations

import importlib
from collections.abc import Sequence

from auv_msgs_py.node_kinds import KINDS
from auv_ros.runtime import ScenarioNode, run_nodes


def node_class(kind: str) -> type[ScenarioNode]:
    """The class of node ``kind``."""
    table = KINDS[kind]
    return getattr(importlib.import_module(table.module), table.cls)


def run_kinds(kinds: Sequence[str], args: Sequence[str] | None = None) -> int:
    """Run one node of each of ``kinds`` in this process on one executor (``runtime.run_nodes``):
    the process of a composed group of the launcher (``--compose``)."""
    return run_nodes([node_class(k) for k in kinds], args)
