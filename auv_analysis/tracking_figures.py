"""Figures of the underactuated-vehicle paper's §5 (trajectory tracking with obstacle avoidance):
the track against the reference with the obstacles' paths, radii and the avoidance's safety
distance; the position and heading errors over time; τ_X, τ_N and both thrusters against their
limits; and the avoidance mode over time."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from auv_analysis.analysis import heading_modes
from auv_analysis.figure_kit import Plot, Run, finish
from auv_bag.reader import BagRecord
from auv_msgs_py.frames import wrap_angle

#: the avoidance modes, bottom to top of the mode figure
MODES = ('track', 'static', 'left', 'right', 'stop')


def _tracked(runs: Sequence[Run]) -> list[Run]:
    return [r for r in runs if r[2].tracking is not None]


def _reference(rec: BagRecord, t: np.ndarray) -> np.ndarray:
    """The guidance's reference point (N, E) at the trace's stamps."""
    g = rec.guidance
    assert g is not None
    return g['reference'][np.searchsorted(g.t, t)]


def _track(fig: Figure, runs: Sequence[Run]) -> str | None:
    flown = _tracked(runs)
    if not flown:
        return 'needs a trajectory-tracking run (guidance mode track)'
    ax = fig.subplots()
    for i, (label, rec, an) in enumerate(flown):
        tr = an.trace
        if i == 0:
            ref = _reference(rec, tr.t)
            ax.plot(ref[:, 1], ref[:, 0], 'k--', lw=1.0, label='reference')
            avoid = an.recorded.get('designs', {}).get('heading', {}).get('avoidance', {})
            margin = max(avoid.get('d_min', 0.0), avoid.get('d1_min', 0.0)) + avoid.get('vehicle_radius', 0.0)
            for ident, s in rec.obstacles.items():
                n, e, radius = s.values[:, 0], s.values[:, 1], s.values[0, 2]
                line, = ax.plot(e, n, ':', lw=0.8, label=f'obstacle {ident} path')
                approach = next((a for a in an.tracking.approaches if a.obstacle == ident), None)
                k = int(np.searchsorted(s.t, approach.time).clip(0, len(s.t) - 1)) if approach else 0
                ax.add_patch(Circle((e[k], n[k]), radius, color=line.get_color(), alpha=0.4,
                                    label=f'obstacle {ident} at the closest approach'))
                if margin > 0.0:
                    ax.add_patch(Circle((e[k], n[k]), radius + margin, fill=False, ls='--', lw=0.7,
                                        color=line.get_color(), label='safety distance' if ident == 1 else None))
        ax.plot(tr.truth_ne[:, 1], tr.truth_ne[:, 0], lw=1.2, label=f'{label} track')
    ax.set_aspect('equal', adjustable='datalim')
    finish(ax, xlabel='east y (m)', ylabel='north x (m)', title='Track against the reference, with the obstacles')
    return None


def _errors(fig: Figure, runs: Sequence[Run]) -> str | None:
    flown = _tracked(runs)
    if not flown:
        return 'needs a trajectory-tracking run (guidance mode track)'
    top, bottom = fig.subplots(2, 1, sharex=True)
    for label, rec, an in flown:
        tr = an.trace
        error = np.hypot(*(tr.truth_ne - _reference(rec, tr.t)).T)
        top.plot(tr.t, error, lw=1.0, label=label)
        heading = [wrap_angle(a - b) for a, b in zip(tr.heading, tr.desired_heading, strict=True)]
        bottom.plot(tr.t, np.degrees(heading), lw=1.0, label=label)
    top.set(ylabel='position error (m)', title='Tracking errors')
    top.grid(alpha=0.3)
    top.legend(fontsize=8)
    finish(bottom, xlabel='time (s)', ylabel="ψ − the reference's course (deg)", title='')
    return None


def _thrust(fig: Figure, runs: Sequence[Run]) -> str | None:
    found = [(label, rec, an.recorded.get('designs', {}).get('heading', {})) for label, rec, an in _tracked(runs)]
    found = [(label, rec, d) for label, rec, d in found if 'arm' in d and rec.actuators is not None]
    if not found:
        return "needs an underactuated_smc heading law's recorded design and /actuators/state"
    forces, thrusters = fig.subplots(2, 1, sharex=True)
    for i, (label, rec, d) in enumerate(found):
        a = rec.actuators
        port, starboard = (a.values(j) for j in d['joints'])
        forces.plot(a.t, port + starboard, lw=1.0, label=f'{label} τ_X (N)')
        forces.plot(a.t, d['arm'] * (port - starboard), lw=1.0, label=f'{label} τ_N (N·m)')
        for joint, values in zip(d['joints'], (port, starboard), strict=True):
            thrusters.plot(a.t, values, lw=1.0, label=f'{label} {joint.replace("_", " ")}')
        if i == 0:
            for bound in (d['tau_x_max'], -d['tau_x_max'], d['tau_n_max'], -d['tau_n_max']):
                forces.axhline(bound, ls='--', lw=0.6, color='0.5')
            for bound in _recorded_limits(runs, d['joints'][0]):
                thrusters.axhline(bound, ls='--', lw=0.6, color='0.5')
    forces.set(ylabel='τ_X (N), τ_N (N·m)', title="Forces against (22)'s limits, thrusters against theirs")
    forces.legend(fontsize=7)
    forces.grid(alpha=0.3)
    finish(thrusters, xlabel='time (s)', ylabel='thrust (N)', title='')
    return None


def _recorded_limits(runs: Sequence[Run], joint: str) -> list[float]:
    return list(runs[0][2].recorded.get('limits', {}).get(joint, ()))


def _modes(fig: Figure, runs: Sequence[Run]) -> str | None:
    found = [(label, modes) for label, rec, _ in runs if (modes := heading_modes(rec)) is not None]
    if not found:
        return "needs an avoiding law's modes on /control/heading/state"
    ax = fig.subplots()
    for label, (t, modes) in found:
        ax.step(t, [MODES.index(m) if m in MODES else np.nan for m in modes], where='post', lw=1.0, label=label)
    ax.set_yticks(range(len(MODES)), MODES)
    finish(ax, xlabel='time (s)', ylabel='avoidance mode', title='Obstacle avoidance mode')
    return None


FIGURES: dict[str, tuple[Plot, str]] = {
    'tracking_track': (_track, 'underactuated SMC Figs (track and obstacles)'),
    'tracking_errors': (_errors, 'position and heading errors'),
    'tracking_thrust': (_thrust, 'τ_X, τ_N and the thrusters'),
    'avoidance_mode': (_modes, 'avoidance mode'),
}
