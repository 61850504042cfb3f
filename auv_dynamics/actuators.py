"""Actuator servo model: first-order lag under the vehicle's hard amplitude and rate limits.

Each joint follows τ ẋ + x = x_c (Fossen 2021, §9.5: first-order actuator dynamics),
discretised exactly over one integration step, then clipped so that neither the step's
rate |Δx|/Δt nor the amplitude |x| exceeds the *hard* limits of the vehicle config. The
limiter node enforces the command limits first; this is the second, physical, barrier.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from auv_dynamics.vehicle import ActuatorSpec


class ActuatorBank:
    """Positions of all actuators of one vehicle, in the vehicle's joint order."""

    __slots__ = ('_alpha', '_max', '_max_step', 'positions')

    def __init__(self, specs: Sequence[ActuatorSpec], dt: float) -> None:
        self._alpha = [math.exp(-dt / s.time_constant) for s in specs]
        self._max = [s.hard_limits.amplitude for s in specs]
        self._max_step = [s.hard_limits.rate * dt for s in specs]
        self.positions: list[float] = [0.0] * len(specs)

    def reset(self, positions: Sequence[float]) -> None:
        """Set positions, clipped to the hard amplitude limits."""
        self.positions = [max(-lim, min(lim, x)) for x, lim in zip(positions, self._max, strict=True)]

    def step(self, command: Sequence[float]) -> None:
        """Advance one integration step towards ``command``."""
        out = self.positions
        for i, (c, x, a, lim, dmax) in enumerate(
            zip(command, out, self._alpha, self._max, self._max_step, strict=True)
        ):
            c = max(-lim, min(lim, c))
            dx = (c - x) * (1.0 - a)
            dx = max(-dmax, min(dmax, dx))
            out[i] = max(-lim, min(lim, x + dx))
