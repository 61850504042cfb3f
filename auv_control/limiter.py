"""Saturation-rate limiter: the last software barrier before the actuators, of any kind.

For each joint, a command c_k at time t_k is limited to its amplitude window
y_min ≤ y ≤ y_max and to its rate window ẏ_min Δt ≤ y_k - y_{k-1} ≤ ẏ_max Δt, Δt = t_k - t_{k-1},
relative to the previous *output* (a discrete rate limiter, e.g. Fossen 2021 §9.5 "actuator
saturation"); the windows may be asymmetric (a buoyancy engine that pumps out slower than in). It counts, per
joint, the time the output spent amplitude- or rate-limited. The plant enforces the
vehicle's hard limits again, so nothing exceeds them even if this stage is bypassed.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field

from auv_dynamics.vehicle import Limits


@dataclass
class SaturationStats:
    """Seconds one joint spent limited, and the seconds observed."""

    amplitude_time: float = 0.0
    rate_time: float = 0.0
    total_time: float = 0.0

    @property
    def amplitude_fraction(self) -> float:
        return self.amplitude_time / self.total_time if self.total_time > 0 else 0.0

    @property
    def rate_fraction(self) -> float:
        return self.rate_time / self.total_time if self.total_time > 0 else 0.0


@dataclass
class SaturationRateLimiter:
    """Limits a vector of joint commands; ``initial`` is the output before the first call."""

    limits: Sequence[Limits]
    initial: Sequence[float]
    stats: list[SaturationStats] = field(init=False)
    rejected: int = field(default=0, init=False)
    _last: list[float] = field(init=False)
    _last_t: float | None = field(default=None, init=False)

    def __post_init__(self) -> None:
        self.stats = [SaturationStats() for _ in self.limits]
        self._last = [max(lim.low, min(lim.high, x)) for x, lim in zip(self.initial, self.limits, strict=True)]
        #: per joint: its amplitude and rate windows and its statistics
        self._joints = [(lim.low, lim.high, lim.rate_low, lim.rate_high, st)
                        for lim, st in zip(self.limits, self.stats, strict=True)]

    @property
    def output(self) -> tuple[float, ...]:
        """The last limited command."""
        return tuple(self._last)

    def __call__(self, t: float, command: Sequence[float]) -> tuple[float, ...]:
        """Limit ``command`` issued at time t (s).

        A non-finite or malformed command is rejected and counted; the held output is then
        the output at t, so the rate bound holds between any two consecutive outputs.

        A non-finite t is rejected and counted too, and the clock stays at the last finite t:
        Δt = ∞ made rate·Δt = ∞ (0·∞ = NaN for a zero rate), which let every joint jump to
        its command, and a NaN or ±∞ clock then froze the limiter or unlimited it for good.
        For the same reason Δt is capped at the largest float when two finite stamps are so
        far apart that t − t_prev overflows (a zero rate then still allows no change).
        """
        if not math.isfinite(t):
            self.rejected += 1
            return self.output
        dt = 0.0 if self._last_t is None else min(max(0.0, t - self._last_t), sys.float_info.max)
        self._last_t = t
        if len(command) != len(self.limits) or not all(map(math.isfinite, command)):
            self.rejected += 1
            return self.output
        last = self._last
        for i, (c, (low, high, rate_low, rate_high, st)) in enumerate(zip(command, self._joints, strict=True)):
            y = c if c < high else high     # max(low, min(high, c)), without the calls
            if not y > low:
                y = low
            amp_sat = y != c
            prev = last[i]
            up, down = rate_high * dt, rate_low * dt
            rate_sat = True
            if y - prev > up:
                y = prev + up
            elif y - prev < down:
                y = prev + down
            else:
                rate_sat = False
            last[i] = y
            st.total_time += dt
            if amp_sat:
                st.amplitude_time += dt
            if rate_sat:
                st.rate_time += dt
        return tuple(last)
