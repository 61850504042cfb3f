"""Navigation stage: which inputs a step needs, sensor staleness, and the navigator core.

A navigator (dead reckoning, truth, …) declares what it ``reads``; the stage knows each
sensor's schedule (the scenario's sensor rates), so for stamp t_k it can say which readings
must be in before the estimate of step k is computed. A sensor silent for longer than the
stale timeout is a fault, reported once: the mission is aborted on it (Gao et al. 2012's
vehicle measures its depth directly; without it the depth loop is blind). Times are sim-time
nanoseconds.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

from auv_guidance.sensor_watch import SensorWatch


class Navigator(Protocol):
    """A navigation core: ``update`` folds in one step's inputs and returns x̂_k (12-state);
    ``covariance`` the 6×6 pose covariance, row-major in NED/FRD order [N E D φ θ ψ], or None;
    ``position_covariance`` its horizontal block (P_NN, P_NE, P_EE), or None."""

    @property
    def reads(self) -> tuple[str, ...]: ...

    def update(self, readings: Mapping[str, Any]) -> list[float]: ...

    def status(self) -> dict[str, str]: ...

    def covariance(self) -> Sequence[float] | None: ...

    def position_covariance(self) -> tuple[float, float, float] | None: ...


class NavigationStage:
    """A navigator with its input schedule and sensor watch."""

    def __init__(self, navigator: Navigator, every: Mapping[str, int], period_ns: int, stale_timeout_ns: int) -> None:
        self.navigator = navigator
        self.reads = navigator.reads
        self.sensors = tuple(name for name in self.reads if name in every)
        self._every = {name: every.get(name, 1) for name in self.reads}
        self._period_ns = period_ns
        self._watch = SensorWatch(self.sensors, stale_timeout_ns,
                                  periods_ns={name: every[name] * period_ns for name in self.sensors})
        self.fault: str | None = None

    def due(self, t_ns: int) -> list[str]:
        """The inputs of stamp ``t_ns`` the estimate waits for."""
        k = t_ns // self._period_ns
        return [name for name in self.reads if k % self._every[name] == 0]

    def seen(self, name: str, t_ns: int) -> None:
        """Sensor ``name`` reported at ``t_ns``."""
        if name in self.sensors:
            self._watch.seen(name, t_ns)

    def check(self, t_ns: int) -> str | None:
        """The fault, newly found at ``t_ns`` (a sensor silent too long), else None."""
        if self.fault is None and self.sensors:
            self.fault = self._watch.stale(t_ns)
            return self.fault
        return None

    def estimate(self, readings: Mapping[str, Any]) -> list[float]:
        """x̂ of one step from its inputs."""
        return self.navigator.update(readings)
