"""Node kind → node class, derived from the node-kind table (``auv_msgs_py.node_kinds``): each
kind's module exposes its class under the table's ``cls`` name. For the in-process launcher and graph tests."""

from __future__ import annotations

import importlib

from auv_msgs_py.node_kinds import KINDS
from auv_ros.runtime import ScenarioNode


def node_class(kind: str) -> type[ScenarioNode]:
    """The class of node ``kind``."""
    table = KINDS[kind]
    return getattr(importlib.import_module(table.module), table.cls)
