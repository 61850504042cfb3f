"""The navigator of controller-only studies: the estimate is the ground truth.

It reads the plant's truth (``/truth/odom`` in the graph) and hands it on unchanged, so a
controller can be judged apart from navigation error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any


class TruthNavigator:
    """x̂ = x."""

    reads = ('truth',)

    def update(self, readings: Mapping[str, Any]) -> list[float]:
        """The truth 12-state of this step."""
        return list(readings['truth'])

    def status(self) -> dict[str, str]:
        """Nothing to report."""
        return {}

    def covariance(self) -> Sequence[float] | None:
        """None: no covariance."""
        return None

    def position_covariance(self) -> tuple[float, float, float] | None:
        """None: no covariance."""
        return None
