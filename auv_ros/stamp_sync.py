"""Gather the inputs of one lockstep step: messages on several topics with the same stamp.

A node whose computation needs several inputs of step k (the navigator: the sensors due at
t_k; a controller: /nav/odom and /guidance/state) adds them as they arrive, in any order and
from any process; ``add`` returns the complete set once the last one for that stamp is in (the
limiter's parts: ``auv_pipeline.command_parts``, which counts their faults too). Older
incomplete stamps are dropped (counted), so a lost message never blocks later steps.
"""

from __future__ import annotations

from collections.abc import Callable, Collection
from typing import Any


class StampSync:
    """Per-stamp collector of named inputs."""

    def __init__(self, required: Callable[[int], Collection[str]]) -> None:
        self._required = required
        self._pending: dict[int, dict[str, Any]] = {}
        self.dropped = 0

    def add(self, t_ns: int, key: str, value: Any) -> dict[str, Any] | None:
        """Add one input of stamp ``t_ns``; the full set when it is complete, else None."""
        got = self._pending.setdefault(t_ns, {})
        got[key] = value
        if not all(k in got for k in self._required(t_ns)):
            return None
        del self._pending[t_ns]
        stale = [t for t in self._pending if t < t_ns]
        for t in stale:
            del self._pending[t]
        self.dropped += len(stale)
        return got
