"""A prescribed external disturbance τ_e: a constant part plus a sine of one period, given in the
body frame or in NED and taken into the body by Jᵀ (Nguyen et al. 2020 eq. (1): [τ_eu τ_ew τ_eq]ᵀ
= Jᵀ τ_e, their "sine function with the magnitude of 2 N, −1 N and 2 N·m for E_x, E_z and E_y";
the constant surge force of the underactuated-vehicle scenarios). The plant adds it to the wave
load, per integration step at the step's midpoint.

    τ_e(t) = c + a sin(2π t / T + φ) ,  c, a ∈ ℝ⁶ = [X Y Z K M N] ,
    τ_body = [Rᵀ f ; Rᵀ m]  for ``frame = ned`` (R the body-to-NED rotation), τ_e itself for ``body``.

Evaluated by a compiled kernel (``auv_dynamics.jit``) on the flat array ``Disturbance.array``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from auv_dynamics.jit import njit
from auv_dynamics.kinematics import Matrix3, matrix3

#: the frames a disturbance can be given in
FRAMES = ('body', 'ned')
#: layout of ``Disturbance.array``: c (6), a (6), then 2π/T, φ and 1 for a load given in NED (0: body)
CONSTANT, AMPLITUDE, OMEGA, PHASE, IN_NED = 0, 6, 12, 13, 14
Load6 = tuple[float, float, float, float, float, float]


@dataclass(frozen=True)
class DisturbanceParams:
    """c and a (6-vectors, N and N·m, [X Y Z K M N] of ``frame``), the period T (s) and phase φ (rad)."""

    constant: tuple[float, ...]
    amplitude: tuple[float, ...]
    period: float
    phase: float
    frame: str

    def __post_init__(self) -> None:
        if len(self.constant) != 6 or len(self.amplitude) != 6:
            raise ValueError('a disturbance has six components [X Y Z K M N]')
        if not self.period > 0.0:
            raise ValueError(f'the disturbance period must be > 0 s, got {self.period}')
        if self.frame not in FRAMES:
            raise ValueError(f'the disturbance frame must be one of {FRAMES}, got {self.frame!r}')


@njit
def disturbance_at(t: float, params: np.ndarray) -> Load6:
    """τ_e(t) = c + a sin(2π t / T + φ) in the frame it is given in (``Disturbance.array``)."""
    s = math.sin(params[OMEGA] * t + params[PHASE])
    c, a = params[CONSTANT:AMPLITUDE], params[AMPLITUDE:OMEGA]
    return c[0] + a[0] * s, c[1] + a[1] * s, c[2] + a[2] * s, c[3] + a[3] * s, c[4] + a[4] * s, c[5] + a[5] * s


@njit
def disturbance_body(t: float, rot: Matrix3, params: np.ndarray) -> Load6:
    """τ_e(t) in the body frame (rot: body to NED): [Rᵀ f; Rᵀ m] for a load given in NED."""
    x, y, z, k, m, n = disturbance_at(t, params)
    if params[IN_NED] == 0.0:
        return x, y, z, k, m, n
    (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
    return (r00 * x + r10 * y + r20 * z, r01 * x + r11 * y + r21 * z, r02 * x + r12 * y + r22 * z,
            r00 * k + r10 * m + r20 * n, r01 * k + r11 * m + r21 * n, r02 * k + r12 * m + r22 * n)


class Disturbance:
    """τ_e of ``params`` in the body frame at time t and attitude ``rot``."""

    def __init__(self, params: DisturbanceParams) -> None:
        self.params = params
        #: the disturbance as the kernels read it (layout: ``CONSTANT`` …)
        self.array = np.array([*params.constant, *params.amplitude, 2.0 * math.pi / params.period, params.phase,
                               1.0 if params.frame == 'ned' else 0.0])

    def at(self, t: float) -> list[float]:
        """τ_e(t) in the frame it is given in."""
        return list(disturbance_at(float(t), self.array))

    def body(self, t: float, rot: Matrix3) -> list[float]:
        """τ_e(t) in the body frame (rot: body to NED)."""
        return list(disturbance_body(float(t), matrix3(rot), self.array))
