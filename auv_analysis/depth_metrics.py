"""Depth-tracking metrics of a run (Gao et al. 2012 §4.2, Figs 13-18), from per-step arrays.

* each step of the profile (a jump of the reference at along-track distance s): the time it
  takes effect, the overshoot past the new depth (m and % of the step) and the settling
  time — from the step until the depth stays within ``band`` (2 %) of the step size of the
  new depth for the rest of that level leg (NaN when it never does);
* each level leg of the profile: the depth error |D - D_d| RMS and max over its steady part
  — the whole leg for the first one; otherwise from when the step that starts it has settled
  into ``hold`` (0.5 %) of the step size for the rest of the leg (none if it never does);
* the pitch range and the shallowest depth reached (the vehicle must stay submerged).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from auv_msgs_py.depth_profile import DepthProfile


@dataclass(frozen=True)
class StepStats:
    distance: float          # along-track m of the step
    before: float            # depth, m
    after: float             # depth, m
    time: float              # s at which the reference stepped (nan: not reached)
    overshoot: float         # m past the new depth (≥ 0)
    settling_time: float     # s after the step (nan: not settled)

    @property
    def overshoot_percent(self) -> float:
        return 100.0 * self.overshoot / abs(self.after - self.before)


@dataclass(frozen=True)
class LevelStats:
    depth: float             # m
    start: float             # along-track m
    end: float
    samples: int             # steady-part samples
    rms: float               # m (nan without steady samples)
    max: float               # m


@dataclass(frozen=True)
class DepthMetrics:
    steps: tuple[StepStats, ...]
    levels: tuple[LevelStats, ...]
    pitch_range: tuple[float, float]  # rad
    shallowest: float                 # m
    band: float                       # settling band, fraction of the step
    hold: float                       # band after which a level leg counts as steady

    def lines(self) -> list[str]:
        """Human-readable summary lines."""
        lo, hi = (math.degrees(p) for p in self.pitch_range)
        out = [f'depth: pitch from {lo:.1f} deg to {hi:.1f} deg; shallowest {self.shallowest:.2f} m']
        for s in self.steps:
            settle = f'{s.settling_time:.1f} s' if math.isfinite(s.settling_time) else 'not settled'
            out.append(f'  step at s = {s.distance:g} m ({s.before:g} -> {s.after:g} m, t = {s.time:.1f} s): '
                       f'overshoot {s.overshoot:.2f} m ({s.overshoot_percent:.1f} %), '
                       f'settling ({self.band:.0%} band) {settle}')
        for v in self.levels:
            where = f'  level {v.depth:g} m (s {max(v.start, 0.0):g} to {v.end:g} m): '
            if v.samples:
                out.append(f'{where}depth error RMS {v.rms:.3f} m, max {v.max:.3f} m once within {self.hold:.1%} '
                           f'({v.samples} samples)')
            else:
                out.append(f'{where}never held within {self.hold:.1%} of the step: no steady part')
        return out


def depth_metrics(
    t: np.ndarray,
    depth: np.ndarray,
    pitch: np.ndarray,
    along: np.ndarray,
    reference: np.ndarray,
    profile: DepthProfile,
    band: float = 0.02,
    hold: float = 0.005,
) -> DepthMetrics:
    """Metrics of one run; arrays per control step (truth depth and pitch, the guidance's
    along-track distance and depth reference)."""
    error = np.abs(depth - reference)
    steps = []
    settled_from: dict[float, int] = {}  # level start → first steady index
    for s, before, after in profile.steps():
        idx = np.flatnonzero((along >= s) & (along < _level_end(profile, s)))
        if len(idx) == 0:
            continue
        direction = math.copysign(1.0, after - before)
        overshoot = max(0.0, float(np.max(direction * (depth[idx] - after))))
        j = _settled(depth[idx] - after, band * abs(after - before))
        settling = float(t[idx[j]] - t[idx[0]]) if j < len(idx) else math.nan
        j_hold = _settled(depth[idx] - after, hold * abs(after - before))
        if j_hold < len(idx):
            settled_from[s] = int(idx[j_hold])
        steps.append(StepStats(s, before, after, float(t[idx[0]]), overshoot, settling))
    step_starts = {s for s, _, _ in profile.steps()}
    levels = []
    for leg in profile.levels():
        idx = np.flatnonzero((along >= leg.start) & (along < leg.end))
        if len(idx) == 0:
            continue
        if leg.start in step_starts:
            first = settled_from.get(leg.start)
            idx = idx[idx >= first] if first is not None else idx[:0]
        e = error[idx]
        levels.append(LevelStats(leg.depth, leg.start, leg.end, len(e),
                                 float(np.sqrt(np.mean(e**2))) if len(e) else math.nan,
                                 float(e.max()) if len(e) else math.nan))
    return DepthMetrics(
        steps=tuple(steps),
        levels=tuple(levels),
        pitch_range=(float(pitch.min()), float(pitch.max())) if len(pitch) else (math.nan, math.nan),
        shallowest=float(depth.min()) if len(depth) else math.nan,
        band=band,
        hold=hold,
    )


def _settled(error: np.ndarray, band: float) -> int:
    """First index from which |error| ≤ band to the end (len(error) if never)."""
    outside = np.flatnonzero(np.abs(error) > band)
    return 0 if len(outside) == 0 else int(outside[-1]) + 1


def _level_end(profile: DepthProfile, start: float) -> float:
    """End of the level leg a step at ``start`` begins (or of the ramp that follows it)."""
    later = next((d for d in profile.distances if d > start), math.inf)
    return next((leg.end for leg in profile.levels() if leg.start == start), later)
