"""Metrics of a recorded run, each computed only when the topics it needs are in the bag.

The closed-loop metrics (waypoints, cross-track error per leg, guidance modes, depth steps
and levels, navigation drift) are the ones the launcher prints: both go through
``auv_analysis.trace.trace_metrics``. The route comes from /mission/path and the depth profile
from the recorder's metadata, or — for a bag from another system — is rebuilt from the depth
reference the guidance published (``profile_from_reference``).

Further metrics: heading error RMS, the navigator's error against truth over the run,
per-joint actuator range and control effort ∫|δ̇| dt, the limiter's saturation fractions,
lockstep steps that timed out, the mission outcome, and — for a heading law of Guo et al. 2003
on differential thrust — the uncertainty f it met and its bound F
(``auv_analysis.heading_uncertainty``), from the design the recorder stored.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from auv_analysis.depth_metrics import DepthMetrics
from auv_analysis.heading_uncertainty import HeadingUncertainty, heading_uncertainty, thrust_pair
from auv_analysis.trace import ClosedLoopTrace, RunMetrics, closed_loop_trace, trace_metrics
from auv_analysis.tracking_metrics import TrackingMetrics, tracking_metrics
from auv_bag.reader import BagRecord
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Route
from auv_msgs_py.state import HORIZONTAL, View
from auv_msgs_py.types import MODE_NAMES, AdaptiveState, Mode

_STEP_M = 0.05  # a reference jump above this between two samples is a step, not a ramp
#: the recorder's JSON metadata the analysis reads: plane → controller design, joint → [low,
#: high] limits, the waypoint switching rule
RECORDED = ('designs', 'limits', 'switching')
#: an actuator within this fraction of its range from a limit is on it
AT_LIMIT = 0.005


@dataclass
class Analysis:
    """Metrics (JSON-ready), the closed-loop metrics object when available, notes on what was
    skipped and why, and the trace for the figures."""

    metrics: dict[str, Any] = field(default_factory=dict)
    run: RunMetrics | None = None
    trace: ClosedLoopTrace | None = None
    profile: DepthProfile | None = None
    route: Route | None = None
    recorded: dict[str, dict[str, Any]] = field(default_factory=dict)   # the recorder's JSON metadata
    uncertainty: HeadingUncertainty | None = None
    tracking: TrackingMetrics | None = None
    notes: list[str] = field(default_factory=list)

    def json(self) -> str:
        """The metrics as JSON (NaN and ±inf as null)."""
        return json.dumps(_finite(self.metrics), indent=2, allow_nan=False)


def _finite(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def record_trace(record: BagRecord) -> ClosedLoopTrace | None:
    """The guided steps that have truth, estimate and guidance state (None if any is missing)."""
    if record.truth is None or record.nav is None or record.guidance is None:
        return None
    complete = record.status.get(tp.MISSION_STATUS.name, {}).get('message') == tp.COMPLETE
    return closed_loop_trace(record.truth, record.nav, record.guidance, complete)


def heading_modes(record: BagRecord) -> tuple[np.ndarray, tuple[str, ...]] | None:
    """The stamps and modes of a heading law with modes (e.g. obstacle avoidance), None if it has none."""
    heading = record.diagnostics.get('heading')
    if heading is None or 'mode' not in heading:
        return None
    named = heading['mode'] != ''
    return (heading.t[named], tuple(heading['mode'][named])) if named.any() else None


def profile_from_reference(along: np.ndarray, depth: np.ndarray) -> DepthProfile:
    """A depth profile that reproduces the sampled reference D_d(s): breakpoints where the
    slope changes, two points at one distance where it jumps (a step)."""
    points = [(float(along[0]), float(depth[0]))]
    slope = 0.0
    for k in range(1, len(along)):
        ds, dd = along[k] - along[k - 1], depth[k] - depth[k - 1]
        if ds <= 0.0 and abs(dd) <= _STEP_M:
            continue
        if abs(dd) > _STEP_M and (ds <= 0.0 or abs(dd) > 1.0 * ds):
            s = max(float(along[k]), points[-1][0])
            points += [(s, float(depth[k - 1])), (s, float(depth[k]))]
            slope = 0.0
            continue
        new = dd / ds
        if abs(new - slope) > 1e-6:
            if along[k - 1] > points[-1][0]:
                points.append((float(along[k - 1]), float(depth[k - 1])))
            slope = new
    if along[-1] > points[-1][0]:
        points.append((float(along[-1]), float(depth[-1])))
    return DepthProfile.from_points(_dedupe(points))


def _dedupe(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for p in points:
        if out and p == out[-1]:
            continue
        if len(out) >= 2 and out[-1][0] == out[-2][0] == p[0]:
            out[-1] = p
            continue
        out.append(p)
    return out


def _profile(record: BagRecord, trace: ClosedLoopTrace) -> DepthProfile | None:
    if np.isnan(trace.depth_reference).any() or np.isnan(trace.along).any():
        return None
    raw = record.metadata.get('depth_profile')
    if raw:
        try:
            return DepthProfile.from_points(json.loads(raw))
        except (ValueError, TypeError):
            pass
    return profile_from_reference(trace.along, trace.depth_reference)


def analyze(record: BagRecord) -> Analysis:
    """Every metric the record's topics allow."""
    out = Analysis()
    m = out.metrics
    m['bag'] = {'path': str(record.path), 'messages': record.messages, 'topics': dict(sorted(record.counts.items())),
                **record.metadata}
    out.notes.extend(record.warnings)
    _mission(record, m, out.notes)
    trace = record_trace(record)
    if trace is None or len(trace.t) < 2:
        out.notes.append('no closed-loop metrics: needs /truth/odom, /nav/odom and /guidance/state')
    elif record.route is None or len(record.route) < 2:
        out.trace = trace    # for the figures that need no route
        out.notes.append(_route_gap(record.route))
    else:
        out.trace, out.route = trace, Route.from_points(record.route)
        out.profile = _profile(record, trace)
        out.run = trace_metrics(trace, out.route, out.profile)
        m['route'] = _route_dict(out.run)
        if out.run.glider is not None:
            m['glider'] = dataclasses.asdict(out.run.glider)
        if out.run.depth is not None:
            m['depth'] = _depth_dict(out.run.depth)
        else:
            out.notes.append('no depth metrics: /guidance/state carries no along_track / depth_reference')
    if record.guidance is not None:
        he = record.guidance['heading_error']
        m['heading_error_rms_deg'] = math.degrees(float(np.sqrt(np.mean(he**2))))
    _navigation(record, m, out.notes)
    adaptive = record.plane_diagnostics(AdaptiveState)
    if adaptive:
        m['adaptive'] = {plane: {'final_errors': a['errors'][-1].tolist(),
                                 'final_estimates': a['estimates'][-1].tolist()} for plane, a in adaptive.items()}
    out.recorded = {key: _metadata_json(record, key, out.notes) for key in RECORDED}
    _actuators(record, out.recorded['limits'], m, out.notes)
    heading_design = out.recorded['designs'].get('heading')
    if trace is not None and len(trace.t) >= 2 and heading_design is not None:
        out.uncertainty = _uncertainty(record, trace, heading_design, out.notes)
        if out.uncertainty is not None:
            m['heading_uncertainty'] = out.uncertainty.summary()
    if trace is not None and len(trace.t) >= 2 and np.any(trace.mode == MODE_NAMES.index(Mode.TRACK)):
        g = record.guidance
        assert g is not None
        reference = g['reference'][np.searchsorted(g.t, trace.t)]
        out.tracking = tracking_metrics(trace.t, trace.truth_ne, reference,
                                        {i: (s.t, s.values) for i, s in record.obstacles.items()},
                                        heading_modes(record))
        m['tracking'] = dataclasses.asdict(out.tracking)
    return out


def _route_gap(route: tuple[tuple[float, float], ...] | None) -> str:
    """Why /mission/path gives no route to measure against: it is missing, empty or one waypoint."""
    if route is None:
        return 'no route metrics: /mission/path is missing'
    if not route:
        return 'the mission path is empty: no route metrics, no route in the trajectory figure'
    return 'no route metrics: /mission/path has a single waypoint'


def _metadata_json(record: BagRecord, key: str, notes: list[str]) -> dict[str, Any]:
    """A JSON object of the recorder's metadata ({} if absent; a note if it will not parse)."""
    raw = record.metadata.get(key)
    if not raw:
        return {}
    try:
        value = json.loads(raw)
    except ValueError:
        value = None
    if not isinstance(value, dict):
        notes.append(f'metadata {key!r} is not a JSON object: ignored')
        return {}
    return value


def _uncertainty(record: BagRecord, trace: ClosedLoopTrace, design: dict[str, Any],
                 notes: list[str]) -> HeadingUncertainty | None:
    """Guo's f and F of the heading law, when it drives two thrusters whose states are recorded."""
    pair = thrust_pair(design.get('allocation', {}))
    a, nav = record.actuators, record.nav
    if pair is None or a is None or nav is None or not set(pair.joints) <= set(a.names):
        notes.append('no heading uncertainty f: needs a heading law on differential thrust and /actuators/state')
        return None
    stamps = np.intersect1d(trace.t, a.t)
    ti, ai, ni = (np.searchsorted(s, stamps) for s in (trace.t, a.t, nav.t))
    port, starboard = (a.values(j)[ai] for j in pair.joints)
    moment = pair.forces(port, starboard)[1]
    return heading_uncertainty(stamps, nav.values[ni, View.YAW], nav.values[ni, View.R], trace.desired_heading[ti],
                               trace.waypoint[ti], moment, design)


def _note(record: BagRecord, notes: list[str], note: str, *topics: tp.Topic) -> None:
    """Add ``note`` if one of ``topics`` is absent from the bag (not merely left undecoded)."""
    if any(record.counts.get(t.name, 0) == 0 for t in topics):
        notes.append(note)


def _mission(record: BagRecord, m: dict[str, Any], notes: list[str]) -> None:
    mission = record.status.get(tp.MISSION_STATUS.name)
    if mission is not None:
        m['mission'] = {'state': mission['message'], 'reason': mission.get('reason', '')}
    else:
        _note(record, notes, 'no mission outcome: /mission/status is missing', tp.MISSION_STATUS)
    plant = record.status.get(tp.PLANT_STATUS.name)
    if plant is not None:
        m['lockstep'] = {k: plant[k] for k in ('steps', 'timeouts', 'rejected') if k in plant}
    else:
        _note(record, notes, 'no lockstep counts: /sim/plant_status is missing', tp.PLANT_STATUS)


def _navigation(record: BagRecord, m: dict[str, Any], notes: list[str]) -> None:
    if record.truth is None or record.nav is None:
        _note(record, notes, 'no navigation error: needs /truth/odom and /nav/odom', tp.TRUTH_ODOM, tp.NAV_ODOM)
        return
    stamps, ti, ni = np.intersect1d(record.truth.t, record.nav.t, return_indices=True)
    if len(stamps) < 2:
        notes.append('no navigation error: /truth/odom and /nav/odom share no stamps')
        return
    truth, nav = record.truth.values[ti], record.nav.values[ni]
    err = np.hypot(nav[:, View.NORTH] - truth[:, View.NORTH], nav[:, View.EAST] - truth[:, View.EAST])
    steps = np.diff(truth[:, HORIZONTAL], axis=0)
    distance = float(np.hypot(steps[:, 0], steps[:, 1]).sum())
    m['navigation'] = {
        'horizontal_error_final_m': float(err[-1]),
        'horizontal_error_max_m': float(err.max()),
        'horizontal_error_rms_m': float(np.sqrt(np.mean(err**2))),
        'distance_m': distance,
        'drift_percent': 100.0 * float(err[-1]) / distance if distance > 0 else 0.0,
        'depth_error_rms_m': float(np.sqrt(np.mean((nav[:, View.DOWN] - truth[:, View.DOWN]) ** 2))),
    }


def _actuators(record: BagRecord, limits: dict[str, Any], m: dict[str, Any], notes: list[str]) -> None:
    joints: dict[str, dict[str, float]] = {}
    if record.actuators is None:
        _note(record, notes, 'no actuator range or effort: /actuators/state is missing', tp.ACTUATOR_STATE)
    else:
        a = record.actuators
        dt = np.diff(a.t)
        for name in a.names:
            v = a.values(name)
            rate = np.abs(np.diff(v)) / np.where(dt > 0, dt, np.inf)
            joints[name] = {'quantity': a.quantity(name).value, 'unit': a.quantity(name).unit,
                            'min': float(v.min()), 'max': float(v.max()),
                            'effort': float(np.abs(np.diff(v)).sum()),   # ∫|δ̇| dt
                            'rate_max': float(rate.max()) if len(rate) else 0.0}
            if name in limits:   # time on a limit: the limiter clips commands, an allocation may aim at it
                low, high = limits[name]
                margin = AT_LIMIT * (high - low)
                joints[name]['at_limit_fraction'] = float(np.mean((v <= low + margin) | (v >= high - margin)))
    limiter = record.status.get(tp.LIMITER_STATUS.name)
    status = mp.limiter_from_values(limiter) if limiter is not None else None
    if status is None:
        _note(record, notes, 'no saturation fractions: /control/limiter_status is missing', tp.LIMITER_STATUS)
    else:
        for js in status.joints:
            joints.setdefault(js.name, {}).update(amplitude_fraction=js.amplitude_fraction,
                                                  rate_fraction=js.rate_fraction)
    if joints:
        m['actuators'] = joints
    if record.planes:
        m['planes'] = {plane: list(names) for plane, names in record.planes.items()}


def _route_dict(run: RunMetrics) -> dict[str, Any]:
    r = run.route
    return {
        'waypoints_reached': list(r.reached), 'arrival_times_s': list(r.arrivals),
        'mission_time_s': r.mission_time, 'mode_time_s': r.mode_time,
        'distance_m': r.distance, 'dr_drift_m': r.drift_m, 'dr_drift_percent': r.drift_percent,
        'legs': [{'leg': s.leg, 'samples': s.samples, 'cte_rms_m': s.rms, 'cte_max_m': s.max,
                  'estimated_cte_rms_m': s.nav_rms} for s in r.legs],
    }


def _depth_dict(d: DepthMetrics) -> dict[str, Any]:
    return {
        'pitch_min_deg': math.degrees(d.pitch_range[0]), 'pitch_max_deg': math.degrees(d.pitch_range[1]),
        'shallowest_m': d.shallowest,
        'steps': [{'distance_m': s.distance, 'from_m': s.before, 'to_m': s.after, 'time_s': s.time,
                   'overshoot_m': s.overshoot, 'overshoot_percent': s.overshoot_percent,
                   'settling_time_s': s.settling_time} for s in d.steps],
        'levels': [{'depth_m': v.depth, 'from_m': v.start, 'to_m': v.end, 'samples': v.samples,
                    'error_rms_m': v.rms, 'error_max_m': v.max} for v in d.levels],
    }
