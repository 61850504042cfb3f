"""Ocean current: 3-D current of speed V_c and flow angles α_c (vertical), β_c (horizontal).

Fossen (2021) §8.3: the current is irrotational and constant in NED over a step and enters
the dynamics only through the relative velocity ν_r = ν - ν_c (see ``nps_auv2``). Its NED
velocity follows from the flow-axes rotation, Fossen (2021) §8.3.1:

    v_c^n = V_c [cos α_c cos β_c,  sin β_c,  sin α_c cos β_c]ᵀ .

With ``random`` set, V_c, α_c and β_c each follow a first-order Gauss-Markov process
(Fossen 2021 §8.3.1: ẋ + μ x = w), discretised exactly for the step Δt:

    x_{k+1} = x̄ + a (x_k - x̄) + σ √(1 - a²) n_k ,   a = e^{-Δt/T},  n_k ~ N(0, 1),

so the stationary standard deviation is σ whatever the step; V_c is then clipped to
[V_min, V_max] as Fossen recommends.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from auv_dynamics.noise import GaussianStream


@dataclass(frozen=True)
class CurrentParams:
    """Mean current and, for a random current, its Gauss-Markov statistics (SI, rad)."""

    speed: float
    alpha: float
    beta: float
    random: bool = False
    speed_sigma: float = 0.0
    angle_sigma: float = 0.0
    time_constant: float = 300.0
    speed_min: float = 0.0
    speed_max: float = 2.0


class Current:
    """A current whose state advances in steps of ``dt`` (the plant's control period)."""

    __slots__ = ('_a', '_gain_angle', '_gain_speed', '_noise', 'alpha', 'beta', 'params', 'speed',
                 'velocity_ned')

    def __init__(self, params: CurrentParams, dt: float, rng: np.random.Generator) -> None:
        self.params = params
        self._noise = GaussianStream(rng)
        self._a = math.exp(-dt / params.time_constant)
        root = math.sqrt(1.0 - self._a * self._a)
        self._gain_speed = params.speed_sigma * root
        self._gain_angle = params.angle_sigma * root
        self.speed, self.alpha, self.beta = params.speed, params.alpha, params.beta
        self.velocity_ned: tuple[float, float, float] = self._velocity()

    def _velocity(self) -> tuple[float, float, float]:
        ca, cb = math.cos(self.alpha), math.cos(self.beta)
        return (
            self.speed * ca * cb,
            self.speed * math.sin(self.beta),
            self.speed * math.sin(self.alpha) * cb,
        )

    def step(self) -> None:
        """Advance the Gauss-Markov states by one step (no-op for a constant current)."""
        p = self.params
        if not p.random:
            return
        n0, n1, n2 = self._noise.take(3)
        a = self._a
        speed = p.speed + a * (self.speed - p.speed) + self._gain_speed * n0
        self.speed = min(p.speed_max, max(p.speed_min, speed))
        self.alpha = p.alpha + a * (self.alpha - p.alpha) + self._gain_angle * n1
        self.beta = p.beta + a * (self.beta - p.beta) + self._gain_angle * n2
        self.velocity_ned = self._velocity()
