"""The parts the adaptive sliding-mode laws of Nguyen et al. 2020 share (``backstepping_pitch``, eqs.
(12)-(22), and ``adaptive_speed``, eqs. (23)-(36)): the robust adaptive effort, the adaptation law
with parameter projection, the gain condition, a command filter for the reference and its
derivatives, and the filtered differences that stand in for measured accelerations. The
stability arguments (the boundary layer's ultimate bound, the projection's property):
docs/papers/nguyen2020.md.

Both laws have the form (with e the tracking error, Y the regressor, â the estimates)

    τ = Y â - τ̂_e - c - k e - k_Δ sat(e/Δ)                 (eqs. (20), (32)),   â̇ = -P Yᵀ e,

c the backstepping coupling term (e₁ in (20), none in (32)). Gain condition (22), (35): k_Δ > F ≥
|τ_e - τ̂_e|; inside the layer |e| < Δ, e is uniformly ultimately bounded by FΔ/(k Δ + k_Δ).

sat(s) = min(1, max(-1, s)) (Slotine & Li 1991 §7.2).

Projection (Ioannou & Sun 1996 §8.5, parameter projection as a robust modification; Krstić,
Kanellakopoulos & Kokotović 1995 App. E): the estimates are kept in a box around their initial (nominal) values,
half-width ``relative`` |â(0)| + ``absolute`` per component (each in that component's SI unit).
The adaptation is integrated by Euler over the control period and the result clipped to the
box (with P diagonal: the orthogonal projection in the P⁻¹-weighted norm).

Command filter (Farrell, Polycarpou, Sharma & Dong 2009, "Command filtered backstepping", IEEE
TAC 54(6) 1391-1395, §II): a second-order filter of natural frequency ω_n and damping ζ whose
states are the reference and its derivative, with an optional rate limit S_R on the derivative,

    ẋ₁ = x₂,   ẋ₂ = 2ζω_n [S_R((ω_n/2ζ)(x_c - x₁)) - x₂],

so x₁, ẋ₁ = x₂ and ẍ₁ = ẋ₂ are smooth and exact (no numerical differentiation of the command):
what backstepping needs of θ_d (θ̇_d, θ̈_d in (13), (15)) and of u_d (u̇_d in (27)). Discretised
by semi-implicit Euler (x₂ first, then x₁ with the new x₂), stable and accurate for ω_n Δt ≤ 0.5.

Accelerations (u̇, ẇ in Y₂, q̇ in Y₃) are not measured: a filtered difference of the estimate,
the backward-Euler discretisation of s/(τs + 1), d_k = (τ d_{k-1} + y_k - y_{k-1})/(τ + Δt)
(the first sample gives 0); τ trades the noise of the difference (its gain 1/(τ + Δt)) against
lag.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

#: the largest ω_n Δt the command filter's discretisation accepts
FILTER_STEP_MAX = 0.5


def sat(s: float) -> float:
    """The saturation of the boundary layer: s clipped to [-1, 1]."""
    return min(1.0, max(-1.0, s))


def robust_effort(regressor: np.ndarray, estimates: np.ndarray, error: float, gain: float, switching_gain: float,
                  layer: float, disturbance_estimate: float, coupling: float = 0.0) -> float:
    """τ = Y â - τ̂_e - c - k e - k_Δ sat(e/Δ), eqs. (20) (c = e₁) and (32) (c = 0)."""
    return (float(regressor @ estimates) - disturbance_estimate - coupling - gain * error
            - switching_gain * sat(error / layer))


def adaptation_rate(rates: np.ndarray, regressor: np.ndarray, error: float) -> np.ndarray:
    """â̇ = -P Yᵀ e, P = diag(rates) (the adaptation laws below (21) and (33))."""
    rate: np.ndarray = -rates * regressor * error
    return rate


def switching_gain_holds(switching_gain: float, disturbance_bound: float) -> bool:
    """The gain condition (22), (35): k_Δ > F ≥ 0, F the bound on |τ_e - τ̂_e|."""
    return switching_gain > disturbance_bound >= 0.0


def check_adaptive(name: str, equation: str, size: int, *, gain: float, switching_gain: float, layer: float,
                   disturbance_bound: float, rates: Sequence[float], nominal: Sequence[float],
                   box_relative: float, box_absolute: float) -> None:
    """ValueError unless the gains, layer, adaptation rates, nominal estimates and box fit a law
    with ``size`` parameters and the gain condition ``equation`` holds."""
    if len(nominal) != size or len(rates) != size:
        raise ValueError(f'{name}: need {size} nominal estimates and {size} adaptation rates, got '
                         f'{len(nominal)} and {len(rates)}')
    if not all(map(math.isfinite, nominal)):
        raise ValueError(f'{name}: the nominal estimates must be finite, got {list(nominal)}')
    if not all(r > 0.0 and math.isfinite(r) for r in rates):
        raise ValueError(f'{name}: the adaptation rates (P diagonal) must be > 0 and finite, got {list(rates)}')
    if not (gain > 0.0 and layer > 0.0):
        raise ValueError(f'{name}: the gain and the boundary layer must be > 0, got {gain} and {layer}')
    if not switching_gain_holds(switching_gain, disturbance_bound):
        raise ValueError(f'{name}: the gain condition {equation} needs k_Δ > F ≥ 0, got k_Δ = {switching_gain}, '
                         f'F = {disturbance_bound}')
    if not (box_relative >= 0.0 and box_absolute >= 0.0 and box_relative + box_absolute > 0.0):
        raise ValueError(f'{name}: the projection box needs relative, absolute ≥ 0, not both 0; got '
                         f'{box_relative}, {box_absolute}')


@dataclass(frozen=True, eq=False)
class ParameterBox:
    """low ≤ â ≤ high, componentwise."""

    low: np.ndarray
    high: np.ndarray

    @classmethod
    def around(cls, nominal: Sequence[float], relative: float, absolute: float) -> ParameterBox:
        """The box of half-width relative |a₀| + absolute around a₀."""
        a0 = np.asarray(nominal, dtype=float)
        half = relative * np.abs(a0) + absolute
        return cls(a0 - half, a0 + half)

    def contains(self, a: np.ndarray) -> bool:
        return bool(np.all(a >= self.low) and np.all(a <= self.high))


class ProjectedEstimator:
    """The estimates â (``estimates``, a numpy array): â ← Proj(â + Δt (-P Yᵀ e)) each period."""

    def __init__(self, nominal: Sequence[float], rates: Sequence[float], box: ParameterBox, period: float) -> None:
        self.estimates = np.array(nominal, dtype=float)
        self.rates = np.array(rates, dtype=float)
        self.box = box
        self.period = period

    def update(self, regressor: np.ndarray, error: float) -> bool:
        """One adaptation step; whether the projection clipped a component."""
        raw = self.estimates + self.period * adaptation_rate(self.rates, regressor, error)
        np.clip(raw, self.box.low, self.box.high, out=self.estimates)
        return not np.array_equal(raw, self.estimates)


@dataclass(frozen=True)
class CommandFilterParams:
    """ω_n (rad/s), ζ, and the limit on the filtered reference's rate (its unit per s; inf: none)."""

    frequency: float
    damping: float = 1.0
    rate_limit: float = math.inf

    def __post_init__(self) -> None:
        if not (self.frequency > 0.0 and self.damping > 0.0 and self.rate_limit > 0.0):
            raise ValueError(f'command filter: frequency, damping and rate limit must be > 0, got '
                             f'{self.frequency}, {self.damping}, {self.rate_limit}')


@dataclass(frozen=True)
class FilteredCommand:
    """The filtered reference x_d, ẋ_d and ẍ_d at one step."""

    value: float
    rate: float
    accel: float


class CommandFilter:
    """The second-order command filter (Farrell et al. 2009); ``start`` sets its state,
    each call returns x_d, ẋ_d, ẍ_d now and advances one period. A non-finite command holds the
    last finite one (after ``start``: the start value)."""

    def __init__(self, params: CommandFilterParams, period: float) -> None:
        if not params.frequency * period <= FILTER_STEP_MAX:
            raise ValueError(f'command filter: ω_n Δt = {params.frequency * period:.3g} exceeds '
                             f'{FILTER_STEP_MAX} (lower the frequency)')
        self.params = params
        self.period = period
        self.started = False
        self._x = self._rate = self._command = 0.0

    def start(self, value: float, rate: float = 0.0) -> None:
        self._x, self._rate, self._command = value, rate, value
        self.started = True

    def stop(self) -> None:
        self.started = False

    def __call__(self, command: float) -> FilteredCommand:
        p = self.params
        if math.isfinite(command):
            self._command = command
        wanted = p.frequency / (2.0 * p.damping) * (self._command - self._x)
        accel = 2.0 * p.damping * p.frequency * (min(p.rate_limit, max(-p.rate_limit, wanted)) - self._rate)
        out = FilteredCommand(self._x, self._rate, accel)
        self._rate += accel * self.period
        self._x += self._rate * self.period
        return out


class FilteredDerivative:
    """d/dt of a vector of signals by the filtered difference d_k = (τ d_{k-1} + y_k - y_{k-1})/(τ + Δt)."""

    def __init__(self, time_constant: float, period: float, size: int) -> None:
        if not time_constant >= 0.0:
            raise ValueError(f'derivative filter: the time constant must be ≥ 0, got {time_constant}')
        self.time_constant = time_constant
        self.period = period
        self._last = np.zeros(size)
        self._rate = np.zeros(size)
        self._started = False

    def __call__(self, y: np.ndarray) -> np.ndarray:
        if self._started:
            self._rate = (self.time_constant * self._rate + (y - self._last)) / (self.time_constant + self.period)
        self._last = np.array(y, dtype=float)
        self._started = True
        return self._rate
