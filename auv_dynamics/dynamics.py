"""The interface between a vehicle model class and the integrator.

A model's ẋ = f(x, δ, v_c, τ_ext) is split in two so that a fixed-step integrator pays
for what is constant over a step only once:

* ``forcing(delta, current_ned, tau_ext)`` folds the actuator positions, the water velocity
  and the external load — all held over one integration step — into a flat tuple;
* ``rhs(x, forcing)`` evaluates ẋ at a state, four times per RK4 step.

Both are plain scalar Python: for a 12-state model that is several times faster than numpy
on 6-vectors, whose per-call overhead dominates at this size.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

Forcing = tuple[float, ...]


@dataclass(frozen=True)
class Dynamics:
    """ẋ of one vehicle, split into per-step forcing and per-stage right-hand side."""

    forcing: Callable[[Sequence[float], Sequence[float], Sequence[float]], Forcing]
    rhs: Callable[[Sequence[float], Forcing], tuple[float, ...]]

    def derivatives(
        self,
        x: Sequence[float],
        delta: Sequence[float],
        current_ned: Sequence[float],
        tau_ext: Sequence[float],
    ) -> tuple[float, ...]:
        """ẋ at state x under actuator positions δ, current v_c (NED) and load τ_ext (body)."""
        return self.rhs(x, self.forcing(delta, current_ned, tau_ext))
