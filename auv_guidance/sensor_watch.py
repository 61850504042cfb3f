"""Sensor staleness: which navigation sensor has been silent for longer than allowed.

The navigator cannot produce an estimate for step k until every sensor due at t_k has
reported; a sensor that falls silent therefore stops /nav/odom, and the mission must be
aborted with the cause named (Gao et al. 2012's vehicle measures its depth directly; without
it the depth loop is blind). Times are sim-time nanoseconds.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence


class SensorWatch:
    """Last report time of each named sensor; ``stale`` names the first one overdue: silent for
    longer than the timeout, or than two of its own periods for a sensor slower than that (a
    position fix every few seconds)."""

    def __init__(self, names: Sequence[str], timeout_ns: int, start_ns: int = 0,
                 periods_ns: Mapping[str, int] | None = None) -> None:
        self._last = dict.fromkeys(names, start_ns)
        periods = periods_ns or {}
        self._timeout = {name: max(timeout_ns, 2 * periods.get(name, 0)) for name in names}

    def seen(self, name: str, t_ns: int) -> None:
        """``name`` reported at ``t_ns``."""
        self._last[name] = max(self._last[name], t_ns)

    def stale(self, t_ns: int) -> str | None:
        """The reason if a sensor has been silent for longer than the timeout at ``t_ns``."""
        for name, last in self._last.items():
            if t_ns - last > self._timeout[name]:
                return f'{name} sensor stale: none for {(t_ns - last) / 1e9:.2f} s at t = {t_ns / 1e9:.2f} s'
        return None
