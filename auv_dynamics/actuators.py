"""Actuator servo model: first-order lag under the vehicle's hard amplitude and rate limits.

Each joint follows τ ẋ + x = x_c (Fossen 2021, §9.5: first-order actuator dynamics),
discretised exactly over one integration step, then clipped so that neither the step's
rate Δx/Δt nor the amplitude x leaves the *hard* limits of the vehicle config (asymmetric
[low, high] windows, whatever the kind: a fin, a thruster, a buoyancy engine or a moving
mass). The limiter node enforces the command limits first; this is the second, physical,
barrier. The step is a compiled kernel (``auv_dynamics.jit``): the plant's compiled step loops
call it once per integration step.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from auv_dynamics.jit import njit
from auv_dynamics.vehicle import ActuatorSpec

#: columns of ``ActuatorBank.servos``: the hard amplitude window [low, high], the exact first-order
#: gain 1 - e^{-dt/τ} and the step's window Δx ∈ [ẋ_min dt, ẋ_max dt]
LOW, HIGH, GAIN, STEP_MIN, STEP_MAX = range(5)


@njit
def clip_command(command: np.ndarray, servos: np.ndarray, target: np.ndarray) -> None:
    """``target`` = ``command`` clipped to the hard amplitude windows: max(low, min(high, c)),
    with Python's semantics of ``max`` and ``min``."""
    for i in range(command.size):
        c = command[i]
        y = c if c < servos[i, HIGH] else servos[i, HIGH]
        target[i] = y if y > servos[i, LOW] else servos[i, LOW]


@njit
def servo_step(positions: np.ndarray, target: np.ndarray, servos: np.ndarray) -> None:
    """Advance ``positions`` (in place) one integration step towards ``target``, a command within
    the amplitude windows (``clip_command``).

    With target and x within the amplitude window, x + Δx lies between them, so only the rate
    needs clipping here.
    """
    for i in range(positions.size):
        x = positions[i]
        dx = (target[i] - x) * servos[i, GAIN]
        if dx > servos[i, STEP_MAX]:
            dx = servos[i, STEP_MAX]
        elif dx < servos[i, STEP_MIN]:
            dx = servos[i, STEP_MIN]
        positions[i] = x + dx


class ActuatorBank:
    """Positions of all actuators of one vehicle, in the vehicle's joint order."""

    __slots__ = ('servos', 'values')

    def __init__(self, specs: Sequence[ActuatorSpec], dt: float) -> None:
        #: per joint its windows and gain (columns ``LOW`` … ``STEP_MAX``)
        self.servos = np.array([(s.hard_limits.low, s.hard_limits.high, 1.0 - math.exp(-dt / s.time_constant),
                                 s.hard_limits.rate_low * dt, s.hard_limits.rate_high * dt) for s in specs],
                               dtype=float).reshape(len(specs), 5)
        #: the positions, updated in place by ``step`` (and by the plant's compiled step loops)
        self.values = np.zeros(len(specs))

    @property
    def positions(self) -> list[float]:
        """The positions, in joint order."""
        return self.values.tolist()

    def reset(self, positions: Sequence[float]) -> None:
        """Set positions, clipped to the hard amplitude limits."""
        self.values[:] = self.clip(positions)

    def command(self, command: Sequence[float]) -> np.ndarray:
        """``command`` as the kernels take it: a float array of one value per joint."""
        array = np.asarray(command, dtype=float)
        if array.shape != self.values.shape:
            raise ValueError(f'a command of {array.shape} for {self.values.size} joints')
        return array

    def clip(self, command: Sequence[float]) -> np.ndarray:
        """``command`` clipped to the hard amplitude limits (hold it over several ``step`` calls)."""
        target = np.empty(self.values.size)
        clip_command(self.command(command), self.servos, target)
        return target

    def step(self, target: np.ndarray) -> None:
        """Advance one integration step towards ``target``, a command already ``clip``-ped."""
        servo_step(self.values, target, self.servos)
