"""Datasheet error terms of a measured quantity, and the seeded process that applies them.

A sensor's datasheet gives, per quantity, the figures modelled here (IEEE Std 952-1997 and
Std 1431-2004 define them for gyros; El-Sheimy, Hou & Niu 2008, IEEE Trans. Instrum. Meas.
57(1), relate them to Allan-variance slopes; Gelb 1974, *Applied Optimal Estimation* §3.8,
gives the discrete Gauss–Markov and random-walk recursions). A measurement of the true value
x at sample k (period T) is

    y_k = Q( (1 + s) x_k + b_0 + b_k + w_k + σ n_k )

* σ n_k — white noise, n_k ~ N(0, 1) each sample (angle/velocity random walk at the sample rate);
* b_0 — constant bias: a fixed ``bias`` plus a turn-on bias drawn once per run, N(0, bias_sigma²)
  (the datasheet's "bias repeatability");
* b_k — first-order Gauss–Markov bias, b_{k+1} = e^{-T/τ} b_k + σ_b √(1 - e^{-2T/τ}) n'_k, with
  steady-state σ_b (``gm_sigma``) and correlation time τ (``gm_tau``): "bias instability"
  (Gelb eq. 3.8-16); it starts in its stationary distribution;
* w_k — random walk, w_{k+1} = w_k + q √T n''_k with q (``walk``) in unit/√s (rate random walk);
* s — scale-factor error: a fixed ``scale`` plus a draw N(0, scale_sigma²) once per run;
* Q — quantisation to the least significant bit ``quantum`` (none if 0).

Every draw comes from the sensor's own ``GaussianStream``: the per-run constants at
construction, the white, Gauss–Markov and walk terms at each sample, so the same seed gives
the same errors.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from auv_dynamics.noise import GaussianStream


@dataclass(frozen=True)
class ErrorModel:
    """The error terms of one measured quantity, in its SI unit (see the module docstring)."""

    sigma: float = 0.0
    bias: float = 0.0
    bias_sigma: float = 0.0
    gm_sigma: float = 0.0
    gm_tau: float = 1.0
    walk: float = 0.0
    scale: float = 0.0
    scale_sigma: float = 0.0
    quantum: float = 0.0

    def variance(self) -> float:
        """The total error variance a datasheet's accuracy figure quotes: white, constant and
        Gauss–Markov terms (the random walk, unbounded, and the scale factor are not in it)."""
        return self.sigma ** 2 + self.bias ** 2 + self.bias_sigma ** 2 + self.gm_sigma ** 2


class ErrorProcess:
    """The errors of an ``n``-axis quantity sampled every ``period`` s, each axis independent
    (``common_scale``: one scale factor for every axis, drawn once)."""

    __slots__ = ('_gain', '_gm', '_gm_q', '_n', '_noise', '_offset', '_phi', '_quantum', '_sigma',
                 '_walk', '_walk_q')

    def __init__(self, model: ErrorModel, n: int, period: float, noise: GaussianStream,
                 common_scale: bool = False) -> None:
        m = model
        self._n, self._noise, self._sigma, self._quantum = n, noise, m.sigma, m.quantum
        draws = noise.take(3 * n)
        self._offset = [m.bias + m.bias_sigma * d for d in draws[:n]]
        scales = draws[n:n + 1] * n if common_scale else draws[n:2 * n]
        self._gain = [1.0 + m.scale + m.scale_sigma * d for d in scales]
        self._gm = [m.gm_sigma * d for d in draws[2 * n:]]
        self._phi = math.exp(-period / m.gm_tau)
        self._gm_q = m.gm_sigma * math.sqrt(1.0 - self._phi ** 2)
        self._walk_q = m.walk * math.sqrt(period)
        self._walk = [0.0] * n

    def apply(self, values: tuple[float, ...] | list[float]) -> tuple[float, ...]:
        """The measurement of the true ``values``; then the slow terms advance one sample."""
        n, noise = self._n, self._noise
        gm, walk = self._gm, self._walk
        out = [v * g + o + b + w + self._sigma * e
               for v, g, o, b, w, e in zip(values, self._gain, self._offset, gm, walk, noise.take(n), strict=True)]
        if self._gm_q:
            phi, q = self._phi, self._gm_q
            self._gm = [phi * b + q * e for b, e in zip(gm, noise.take(n), strict=True)]
        if self._walk_q:
            q = self._walk_q
            self._walk = [w + q * e for w, e in zip(walk, noise.take(n), strict=True)]
        if self._quantum:
            lsb = self._quantum
            return tuple([lsb * round(y / lsb) for y in out])
        return tuple(out)


class ErrorGroup:
    """The error processes of several quantities of one sensor applied in one pass: the same
    arithmetic and the same draws, in the same order, as applying each in turn (per quantity its
    white draws, then its Gauss–Markov ones, then its random walk's), so a run's errors are the
    same either way. The draws come in one ``take`` per sample, so the group's stream must be the
    sole user of its generator (the IMU's; a DVL also draws its dropouts from its generator)."""

    __slots__ = ('_draws', '_gain', '_gm', '_gm_steps', '_noise', '_offset', '_quantised', '_sigma', '_walk',
                 '_walk_steps', '_white')

    def __init__(self, processes: Sequence[ErrorProcess], noise: GaussianStream) -> None:
        self._noise = noise
        self._gain: list[float] = []
        self._offset: list[float] = []
        self._gm: list[float] = []
        self._walk: list[float] = []
        self._sigma: list[float] = []
        self._white: list[int] = []                              # each axis's white draw
        self._gm_steps: list[tuple[int, float, float, int]] = []    # (axis, φ, q, draw)
        self._walk_steps: list[tuple[int, float, int]] = []         # (axis, q, draw)
        self._quantised: list[tuple[int, float]] = []               # (axis, LSB)
        draw = 0
        for p in processes:
            axes = range(len(self._gain), len(self._gain) + p._n)
            self._gain += p._gain
            self._offset += p._offset
            self._gm += p._gm
            self._walk += p._walk
            self._sigma += [p._sigma] * p._n
            self._white += [draw + i for i in range(p._n)]
            draw += p._n
            if p._gm_q:
                self._gm_steps += [(a, p._phi, p._gm_q, draw + i) for i, a in enumerate(axes)]
                draw += p._n
            if p._walk_q:
                self._walk_steps += [(a, p._walk_q, draw + i) for i, a in enumerate(axes)]
                draw += p._n
            if p._quantum:
                self._quantised += [(a, p._quantum) for a in axes]
        self._draws = draw

    def apply(self, values: Sequence[float]) -> list[float]:
        """The measurements of the true ``values`` (every quantity's axes in order); then the
        slow terms advance one sample."""
        e = self._noise.take(self._draws)
        out = [v * g + o + b + w + s * e[i] for v, g, o, b, w, s, i in
               zip(values, self._gain, self._offset, self._gm, self._walk, self._sigma, self._white, strict=True)]
        gm, walk = self._gm, self._walk
        for a, phi, q, i in self._gm_steps:
            gm[a] = phi * gm[a] + q * e[i]
        for a, q, i in self._walk_steps:
            walk[a] = walk[a] + q * e[i]
        for a, lsb in self._quantised:
            out[a] = lsb * round(out[a] / lsb)
        return out
