"""The interface between a vehicle model class and the integrator.

A model's ẋ = f(x, δ, v_c, τ_ext) is split in two so that a fixed-step integrator pays
for what is constant over a step only once:

* ``forcing(delta, current_ned, tau_ext)`` folds the actuator positions, the water velocity
  and the external load — all held over one integration step — into a flat tuple;
* ``rhs(x, forcing)`` evaluates ẋ at a state, four times per RK4 step.

Either as plain scalar Python (for a small state several times faster than numpy, whose
per-call overhead dominates at this size), or as a compiled ``Kernel`` (``auv_dynamics.jit``):
the model's coefficients in one flat float64 array, its ẋ, and the whole RK4 step loop of
``auv_dynamics.plant.Plant.advance`` — environment, forcing, four stages, servos — in one call.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from auv_dynamics.jit import interpreted

Forcing = tuple[float, ...]


@dataclass(frozen=True)
class Kernel:
    """A model's compiled ẋ, for a model whose state is the 6-DOF view.

    ``derivatives(x, delta, environment, coefficients, out)`` writes ẋ at state x under actuator
    positions δ and the environment (``auv_dynamics.environment.Environment``: water velocity,
    external load, wetted fraction); ``advance(x, rate, delta, command, servos, coefficients,
    current, components, hull, disturbance, step0, h, steps)`` is ``Plant.advance``: it integrates
    x in place over ``steps`` RK4 steps of ``h`` from step number ``step0`` (the environment per
    step at its midpoint, predicted with ``rate``, the last step's final slope, which it updates),
    moving the servos ``delta`` (``auv_dynamics.actuators``) towards ``command`` within their
    hard limits, and returns the hull's wetted fraction at the first step's midpoint — below
    ``auv_dynamics.wave_loads.BROACH_WETTED`` it returns before integrating anything.
    """

    coefficients: np.ndarray
    derivatives: Callable[..., None]
    advance: Callable[..., float]

    @cached_property
    def _interpreted(self) -> tuple[Callable[..., None], list[float]]:
        return interpreted(self.derivatives), self.coefficients.tolist()

    def evaluate(self, x: Sequence[float], delta: Sequence[float], environment: Sequence[float]) -> tuple[float, ...]:
        """ẋ at state x, actuator positions δ and ``environment``: the kernel run by the
        interpreter on Python floats (``auv_dynamics.jit.interpreted``; the plant's own
        evaluations run compiled), so one-off evaluations never start numba."""
        derivatives, coefficients = self._interpreted
        out = [0.0] * len(x)
        derivatives([float(v) for v in x], [float(d) for d in delta], tuple(float(e) for e in environment),
                    coefficients, out)
        return tuple(out)


@dataclass(frozen=True)
class Dynamics:
    """ẋ of one vehicle: per-step forcing and per-stage right-hand side in Python, or a compiled kernel."""

    forcing: Callable[[Sequence[float], Sequence[float], Sequence[float]], Forcing] | None = None
    rhs: Callable[[Sequence[float], Forcing], tuple[float, ...]] | None = None
    kernel: Kernel | None = None

    def derivatives(
        self,
        x: Sequence[float],
        delta: Sequence[float],
        current_ned: Sequence[float],
        tau_ext: Sequence[float],
    ) -> tuple[float, ...]:
        """ẋ at state x under actuator positions δ, current v_c (NED) and load τ_ext (body)."""
        if self.kernel is not None:
            return self.kernel.evaluate(x, delta, (*current_ned, *tau_ext, 1.0))
        assert self.forcing is not None and self.rhs is not None
        return self.rhs(x, self.forcing(delta, current_ned, tau_ext))
