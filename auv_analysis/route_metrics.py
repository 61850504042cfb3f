"""Route-following metrics of a run, from arrays (a headless result or a bag read back).

* waypoints reached, in order (from the active-waypoint trace);
* per leg, the true cross-track error (truth position against the leg, Gao eqs. (16)-(17))
  RMS and max over the leg's steady part — from ``transient`` metres after the leg's start
  (the turn onto it) to its end — and the RMS of the estimated one (navigation estimate
  against the leg: what the controller sees and regulates; the difference is navigation
  error);
* time in each guidance mode; mission time;
* navigation drift: |p̂ - p| in the horizontal at the end, as % of the true distance
  travelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from auv_msgs_py.mission import Route, Segment, cross_track_error, distance_to_go
from auv_msgs_py.types import MODE_NAMES


@dataclass(frozen=True)
class LegStats:
    leg: int             # segment index i (from waypoint i-1 to i)
    samples: int         # steady-part samples
    rms: float           # m (nan without steady samples)
    max: float           # m
    nav_rms: float       # m, estimated cross-track error RMS over the estimate's steady part


@dataclass(frozen=True)
class RouteMetrics:
    reached: tuple[int, ...]        # waypoint indices reached, in order
    arrivals: tuple[float, ...]     # s, when each was reached (the step the next became active)
    legs: tuple[LegStats, ...]
    mode_time: dict[str, float]     # s per mode
    mission_time: float             # s
    distance: float                 # m, true horizontal distance travelled
    drift_m: float                  # m, final horizontal DR error
    drift_percent: float            # % of distance travelled

    def lines(self) -> list[str]:
        """Human-readable summary lines."""
        reached = (f'waypoints reached in order: {list(self.reached)} at t = '
                   + ', '.join(f'{a:.1f}' for a in self.arrivals) + ' s') if self.reached else 'no waypoint reached'
        out = [reached,
               f'mission time {self.mission_time:.1f} s over {self.distance:.0f} m; '
               + ', '.join(f'{m} mode {v:.1f} s' for m, v in self.mode_time.items()),
               f'navigation drift {self.drift_m:.2f} m'
               + (f' = {self.drift_percent:.2f} % of distance travelled' if math.isfinite(self.drift_percent) else ''),
               'cross-track error after the turn transient (truth): ']
        flown = [s for s in self.legs if s.samples]
        out += [f'  leg {s.leg}: RMS {s.rms:.3f} m, max {s.max:.3f} m ({s.samples} samples); '
                f'estimate RMS {s.nav_rms:.3f} m' for s in flown]
        if not flown:
            out[-1] += 'no leg flown past it'
        return out


def route_metrics(
    t: np.ndarray,
    truth_ne: np.ndarray,
    nav_ne: np.ndarray,
    waypoint: np.ndarray,
    mode: np.ndarray,
    route: Route,
    complete: bool,
    transient: float = 40.0,
) -> RouteMetrics:
    """Metrics of one run; arrays are per control step (waypoint = active target index),
    ``complete`` whether the guidance reported the last waypoint reached."""
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.0
    # the active target only moves forward: every index it left behind was reached, in order
    reached = [int(w) for w in np.unique(waypoint) if np.any(waypoint > w)]
    arrivals = [float(t[np.argmax(waypoint > w)]) for w in reached]
    if complete:
        reached.append(len(route.segments))
        arrivals.append(float(t[-1] + dt))  # the completing step follows the last guided one
    legs = []
    for i, seg in enumerate(route.segments, start=1):
        idx = np.flatnonzero(waypoint == i)
        arr = _steady_errors(truth_ne[idx], seg, transient)
        est = _steady_errors(nav_ne[idx], seg, transient)
        legs.append(LegStats(i, len(arr), _rms(arr), float(arr.max()) if len(arr) else math.nan, _rms(est)))
    steps = np.diff(truth_ne, axis=0)
    distance = float(np.hypot(steps[:, 0], steps[:, 1]).sum())
    drift = float(np.hypot(*(nav_ne[-1] - truth_ne[-1])))
    return RouteMetrics(
        reached=tuple(reached),
        arrivals=tuple(arrivals),
        legs=tuple(legs),
        mode_time={name: float(np.count_nonzero(mode == code) * dt) for code, name in enumerate(MODE_NAMES)},
        mission_time=float(t[-1] - t[0]),
        distance=distance,
        drift_m=drift,
        drift_percent=100.0 * drift / distance if distance > 0 else 0.0,
    )



def cross_track_series(points: np.ndarray, waypoint: np.ndarray, route: Route) -> np.ndarray:
    """Signed cross-track error e (eqs. (16)-(17)) of each (N, E) point against its active leg."""
    segs = route.segments
    return np.array([cross_track_error((n, e), segs[min(max(int(w), 1), len(segs)) - 1])
                     for (n, e), w in zip(points.tolist(), waypoint.tolist(), strict=True)])


def _steady_errors(points: np.ndarray, seg: Segment, transient: float) -> np.ndarray:
    # Python floats, not numpy scalars: the same numbers, the math module's speed
    return np.abs(np.array([cross_track_error((n, e), seg) for n, e in points.tolist()
                            if seg.length - distance_to_go((n, e), seg) >= transient]))


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values**2))) if len(values) else math.nan
