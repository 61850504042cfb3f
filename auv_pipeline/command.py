"""Command stage: the per-plane controllers' parts of one step merged into the vehicle's full
command, the failsafe, and the saturation-rate limiter.

Joints no controller drives take the scenario's ``fixed`` values. Once the mission is aborted
the failsafe command (``safe``) replaces every command; the rate limits still apply, so the
actuators ramp to it. A non-finite part makes the step's command invalid: the limiter rejects
it, counts it, and holds its output.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

from auv_control.limiter import SaturationRateLimiter


class CommandStage:
    """Merge, failsafe and limit."""

    def __init__(self, limiter: SaturationRateLimiter, joints: Sequence[str], driven: Sequence[str],
                 fixed: Mapping[str, float], safe: Sequence[float] | None) -> None:
        self.limiter = limiter
        self.joints = tuple(joints)
        self.driven = tuple(driven)
        self._index = {name: i for i, name in enumerate(self.joints)}
        self._base = [fixed.get(n, 0.0) for n in self.joints]
        self.safe = tuple(safe) if safe is not None else None
        self.failsafe = False

    def merge(self, parts: Mapping[str, float]) -> list[float] | None:
        """The full command from the driven joints' values (None if one is not finite)."""
        merged = list(self._base)
        for name, value in parts.items():
            merged[self._index[name]] = value
        return merged if all(map(math.isfinite, merged)) else None

    def engage_failsafe(self) -> bool:
        """Switch to the failsafe command (once); whether there is one to send."""
        self.failsafe = True
        return self.safe is not None

    def __call__(self, t: float, command: Sequence[float] | None) -> tuple[float, ...]:
        """The limited command at time ``t`` (s) for ``command`` (None: invalid, rejected)."""
        if self.failsafe and self.safe is not None:
            command = self.safe
        return self.limiter(t, command if command is not None else (math.nan,))
