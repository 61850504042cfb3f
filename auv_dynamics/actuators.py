"""Actuator servo model: first-order lag under the vehicle's hard amplitude and rate limits.

Each joint follows τ ẋ + x = x_c (Fossen 2021, §9.5: first-order actuator dynamics),
discretised exactly over one integration step, then clipped so that neither the step's
rate Δx/Δt nor the amplitude x leaves the *hard* limits of the vehicle config (asymmetric
[low, high] windows, whatever the kind: a fin, a thruster, a buoyancy engine or a moving
mass). The limiter node enforces the command limits first; this is the second, physical,
barrier.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from auv_dynamics.vehicle import ActuatorSpec


class ActuatorBank:
    """Positions of all actuators of one vehicle, in the vehicle's joint order."""

    __slots__ = ('_high', '_joints', '_low', 'positions')

    def __init__(self, specs: Sequence[ActuatorSpec], dt: float) -> None:
        self._low = [s.hard_limits.low for s in specs]
        self._high = [s.hard_limits.high for s in specs]
        #: per joint: the exact first-order gain 1 - e^{-dt/τ} and the step window Δx ∈ [ẋ_min dt, ẋ_max dt]
        self._joints = [(1.0 - math.exp(-dt / s.time_constant), s.hard_limits.rate_low * dt,
                         s.hard_limits.rate_high * dt) for s in specs]
        self.positions: list[float] = [0.0] * len(specs)

    def reset(self, positions: Sequence[float]) -> None:
        """Set positions, clipped to the hard amplitude limits."""
        self.positions = self.clip(positions)

    def clip(self, command: Sequence[float]) -> list[float]:
        """``command`` clipped to the hard amplitude limits (hold it over several ``step`` calls)."""
        return [max(lo, min(hi, c)) for c, lo, hi in zip(command, self._low, self._high, strict=True)]

    def step(self, target: Sequence[float]) -> None:
        """Advance one integration step towards ``target``, a command already ``clip``-ped.

        With target and x within the amplitude window, x + Δx lies between them, so only
        the rate needs clipping here.
        """
        out = []
        for c, x, (gain, dmin, dmax) in zip(target, self.positions, self._joints, strict=True):
            dx = (c - x) * gain
            if dx > dmax:
                dx = dmax
            elif dx < dmin:
                dx = dmin
            out.append(x + dx)
        self.positions = out
