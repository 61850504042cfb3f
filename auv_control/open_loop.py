"""Open-loop command source: a piecewise-constant time table of actuator commands.

Used before closed-loop controllers exist and for identification manoeuvres (turning
circle, drift). Row i holds from its time t_i until the next row's; a joint a row does not
mention keeps its previous value (0 before the first mention).
"""

from __future__ import annotations

import bisect
from collections.abc import Mapping, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class OpenLoopTable:
    """Times (s, strictly increasing, first 0) and full command rows in joint order."""

    joints: tuple[str, ...]
    times: tuple[float, ...]
    rows: tuple[tuple[float, ...], ...]
    duration: float

    @classmethod
    def from_rows(
        cls, joints: Sequence[str], rows: Sequence[tuple[float, Mapping[str, float]]], duration: float
    ) -> OpenLoopTable:
        """Build from ``(t, {joint: value})`` rows, filling unmentioned joints forward."""
        held = dict.fromkeys(joints, 0.0)
        times, full = [], []
        for t, values in rows:
            held.update(values)
            times.append(t)
            full.append(tuple(held[j] for j in joints))
        return cls(tuple(joints), tuple(times), tuple(full), duration)

    def command_at(self, t: float) -> tuple[float, ...]:
        """The command in force at time t."""
        i = bisect.bisect_right(self.times, t) - 1
        return self.rows[max(i, 0)]

    def complete(self, t: float) -> bool:
        """Whether the table has run its duration at time t."""
        return t >= self.duration - 1e-9
