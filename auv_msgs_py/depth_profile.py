"""Vertical guidance: the depth reference as a function of along-track distance.

Gao et al. 2012 §4.2 gives the depth command as a polyline of (along-track distance, depth)
points, e.g. (0, 80) → (250, 80) → (250, 40) → …: consecutive points at the same distance
are a step (the Z-shaped profile), points at increasing distances a ramp or a level leg.
The reference is right-continuous (at a step's distance it already has the new depth), flat
before the first point and after the last. Its rate of change follows from the along-track
speed ṡ: Ḋ_d = (dD_d/ds) ṡ, zero on level legs and at steps (a step is not differentiated;
the depth controller sees it as a jump in the error).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class DepthLeg:
    """A constant-depth stretch of the profile, [start, end) in along-track metres."""

    start: float
    end: float
    depth: float


@dataclass(frozen=True)
class DepthProfile:
    """Validated (distance, depth) points: distances non-decreasing (at most two equal, a
    step), depths finite and ≥ 0 (down, m)."""

    distances: tuple[float, ...]
    depths: tuple[float, ...]

    @classmethod
    def from_points(cls, points: Sequence[Sequence[float]]) -> DepthProfile:
        """Build a profile; raises ValueError naming the offending point."""
        if len(points) < 1:
            msg = 'a depth profile needs at least one (distance, depth) point'
            raise ValueError(msg)
        s = tuple(float(p[0]) for p in points)
        d = tuple(float(p[1]) for p in points)
        for i, (si, di) in enumerate(zip(s, d, strict=True)):
            if not (math.isfinite(si) and math.isfinite(di)):
                msg = f'point {i} is not finite: ({si}, {di})'
                raise ValueError(msg)
            if di < 0.0:
                msg = f'point {i} has a negative depth {di:g} m (depth is positive down, >= 0)'
                raise ValueError(msg)
            if i and si < s[i - 1]:
                msg = f'point {i}: distance {si:g} m is less than the previous {s[i - 1]:g} m (must not decrease)'
                raise ValueError(msg)
            if i > 1 and si == s[i - 2]:
                msg = f'point {i}: three points at distance {si:g} m (a step has two)'
                raise ValueError(msg)
        return cls(s, d)

    @classmethod
    def constant(cls, depth: float) -> DepthProfile:
        """A single level at ``depth``."""
        return cls.from_points([(0.0, depth)])

    def reference(self, along: float) -> tuple[float, float]:
        """(D_d, dD_d/ds) at along-track distance ``along``."""
        s, d = self.distances, self.depths
        i = bisect.bisect_right(s, along)  # s[i-1] <= along < s[i]
        if i == 0:
            return d[0], 0.0
        if i == len(s):
            return d[-1], 0.0
        slope = (d[i] - d[i - 1]) / (s[i] - s[i - 1])  # s[i] > s[i-1] here
        return d[i - 1] + slope * (along - s[i - 1]), slope

    def steps(self) -> tuple[tuple[float, float, float], ...]:
        """(distance, depth before, depth after) of each step."""
        s, d = self.distances, self.depths
        return tuple((s[i], d[i - 1], d[i]) for i in range(1, len(s)) if s[i] == s[i - 1] and d[i] != d[i - 1])

    def levels(self) -> tuple[DepthLeg, ...]:
        """The constant-depth legs, adjacent equal levels merged; the profile is flat before
        its first point and after its last, so the first leg starts at -∞ and the last ends at +∞."""
        s, d = self.distances, self.depths
        legs = [DepthLeg(-math.inf, s[0], d[0])]
        legs += [DepthLeg(s[i - 1], s[i], d[i]) for i in range(1, len(s)) if s[i] > s[i - 1] and d[i] == d[i - 1]]
        legs.append(DepthLeg(s[-1], math.inf, d[-1]))
        return tuple(_merge(legs))


def _merge(legs: list[DepthLeg]) -> list[DepthLeg]:
    out: list[DepthLeg] = []
    for leg in legs:
        if out and out[-1].end == leg.start and out[-1].depth == leg.depth:
            out[-1] = DepthLeg(out[-1].start, leg.end, leg.depth)
        else:
            out.append(leg)
    return out
