"""The end-of-run metrics of one run (headless, or a graph run's bag) as one flat row of numbers.

Everything the analysis computes of a run at its end (``auv_analysis.trace.RunMetrics``: route,
depth, heading, glider) plus the limiter's saturation, pooled into scalars a campaign can
compare across seeds. Cross-track errors are those of ``auv_analysis.route_metrics`` (truth,
after the 40 m turn transient of each leg); a leg is *long* when it is at least half as long as
the route's longest (the S-route's 275 m legs, not its 60 m turns). Depth errors pool the steady
part of every level leg; glider pitch errors pool the glide and ascent phases.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from auv_analysis.trace import RunMetrics
from auv_analysis.tracking_metrics import TrackingMetrics
from auv_msgs_py.mission import Route


@dataclass(frozen=True)
class Metric:
    """One column: its unit and what it measures."""

    unit: str
    description: str


#: every metric a campaign row carries (beside the per-joint saturation columns ``sat.<joint>.amplitude|rate``)
METRICS: dict[str, Metric] = {
    'mission_time': Metric('s', 'time from start to mission complete (or to the end of the run)'),
    'waypoints_reached': Metric('', 'waypoints reached in order'),
    'distance': Metric('m', 'true horizontal distance travelled'),
    'drift_m': Metric('m', 'final horizontal navigation error'),
    'drift_percent': Metric('%', 'final navigation error per distance travelled'),
    'nav_error_rms': Metric('m', 'horizontal navigation error RMS over the run'),
    'nav_error_max': Metric('m', 'largest horizontal navigation error'),
    'nees_mean': Metric('', 'time-averaged horizontal-position NEES (2 when consistent; NaN without covariance)'),
    'nees_within_95': Metric('', 'fraction of steps whose NEES is within the χ²₂ 95 % bound (0.95 when consistent)'),
    'cte_rms': Metric('m', 'cross-track error RMS over every leg (truth, after the turn transient)'),
    'cte_max': Metric('m', 'largest cross-track error over every leg'),
    'cte_rms_long': Metric('m', 'cross-track error RMS over the long legs'),
    'cte_max_long': Metric('m', 'largest cross-track error on the long legs'),
    'depth_error_rms': Metric('m', 'depth error RMS over the steady part of the level legs'),
    'depth_error_max': Metric('m', 'largest depth error over the steady part of the level legs'),
    'depth_overshoot_max': Metric('m', 'largest overshoot of a depth step'),
    'heading_error_rms_deg': Metric('°', 'heading error RMS against the desired heading'),
    'pitch_error_rms_deg': Metric('°', 'glider pitch error RMS over the glide and ascent phases'),
    'cruise_depth_rms': Metric('m', 'glider depth error RMS in cruise'),
    'cruise_speed_rms': Metric('m/s', 'glider speed error RMS in cruise'),
    'tracking_error_rms': Metric('m', 'position error RMS against a trajectory reference, once first on it'),
    'tracking_error_max': Metric('m', 'largest position error against a trajectory reference, once first on it'),
    'tracking_converged_at': Metric('s', 'when the position error first fell below 0.5 m'),
    'saturation_amplitude': Metric('', 'largest fraction of the time a joint was amplitude-limited'),
    'saturation_rate': Metric('', 'largest fraction of the time a joint was rate-limited'),
}


def _pooled(values: Iterable[tuple[float, float]]) -> float:
    """RMS of groups of (weight: samples or seconds, rms), pooled (NaN without samples)."""
    pairs = [(n, r) for n, r in values if n > 0 and math.isfinite(r)]
    total = sum(n for n, _ in pairs)
    return math.sqrt(sum(n * r * r for n, r in pairs) / total) if total else math.nan


def _largest(values: Iterable[float]) -> float:
    finite = [v for v in values if math.isfinite(v)]
    return max(finite) if finite else math.nan


def metrics_row(metrics: RunMetrics, tracking: TrackingMetrics | None, route: Route,
                saturation: Mapping[str, tuple[float, float]]) -> dict[str, float]:
    """The flat metrics of one run (NaN where the run has no such figure; ``tracking``: of a run
    that tracked a trajectory; ``saturation``: each joint's fractions of the time the limiter held
    it at its amplitude and at its rate limit, ``auv_control.limiter.SaturationStats``)."""
    r = metrics.route
    longest = max(s.length for s in route.segments)
    legs = [s for s in r.legs if s.samples]
    long_legs = [s for s in legs if route.segments[s.leg - 1].length >= 0.5 * longest]
    row = {
        'mission_time': r.mission_time,
        'waypoints_reached': float(len(r.reached)),
        'distance': r.distance,
        'drift_m': r.drift_m,
        'drift_percent': r.drift_percent,
        'cte_rms': _pooled((s.samples, s.rms) for s in legs),
        'cte_max': _largest(s.max for s in legs),
        'cte_rms_long': _pooled((s.samples, s.rms) for s in long_legs),
        'cte_max_long': _largest(s.max for s in long_legs),
        'heading_error_rms_deg': math.degrees(metrics.heading.error_rms),
    }
    nav = metrics.navigation
    row.update({'nav_error_rms': nav.error_rms, 'nav_error_max': nav.error_max, 'nees_mean': nav.nees_mean,
                'nees_within_95': nav.nees_within_95} if nav is not None else
               dict.fromkeys(('nav_error_rms', 'nav_error_max', 'nees_mean', 'nees_within_95'), math.nan))
    d = metrics.depth
    row['depth_error_rms'] = _pooled((v.samples, v.rms) for v in d.levels) if d is not None else math.nan
    row['depth_error_max'] = _largest(v.max for v in d.levels) if d is not None else math.nan
    row['depth_overshoot_max'] = _largest(s.overshoot for s in d.steps) if d is not None and d.steps else math.nan
    g = metrics.glider
    phases = [p for p in g.phases if p.phase in ('glide', 'ascend')] if g is not None else []
    row['pitch_error_rms_deg'] = (math.degrees(_pooled((p.duration, p.pitch_error_rms) for p in phases))
                                  if phases else math.nan)
    row['cruise_depth_rms'] = g.cruise_depth_rms if g is not None else math.nan
    row['cruise_speed_rms'] = g.cruise_speed_rms if g is not None else math.nan
    row['tracking_error_rms'] = tracking.error_rms if tracking is not None else math.nan
    row['tracking_error_max'] = tracking.error_max if tracking is not None else math.nan
    row['tracking_converged_at'] = tracking.converged_at if tracking is not None else math.nan
    amplitude, rate = [], []
    for joint, (amp, rt) in saturation.items():
        row[f'sat.{joint}.amplitude'] = amp
        row[f'sat.{joint}.rate'] = rt
        amplitude.append(amp)
        rate.append(rt)
    row['saturation_amplitude'] = max(amplitude, default=0.0)
    row['saturation_rate'] = max(rate, default=0.0)
    return {k: float(v) for k, v in row.items()}

