"""Paper-style figures of one run or an overlay of several (matplotlib, no display needed).

Gao et al. 2012's figures: the trajectory against the route (Figs 4, 7, 10; north up, east to
the right), the cross-track error (5, 8, 11), rudder and yaw (6, 9, 12), depth against its
reference (13, 16; depth down), hydroplane and pitch (14, 17), the sliding surface and the
boundary layer (15, 18); and the navigator's error against truth. A figure whose topics are
missing is skipped (its name is returned with the reason).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from auv_analysis import guo_figures, nguyen_figures, tracking_figures
from auv_analysis.figure_kit import Plot, Run, finish
from auv_analysis.route_metrics import cross_track_series
from auv_guidance.waypoint_switcher import SwitchRule
from auv_msgs_py.joints import Quantity
from auv_msgs_py.state import HORIZONTAL, View
from auv_msgs_py.types import MODE_NAMES, SlidingState


def _trajectory(fig: Figure, runs: Sequence[Run]) -> str | None:
    ax = fig.subplots()
    drawn = False
    for i, (label, rec, an) in enumerate(runs):
        if rec.route and i == 0:   # an empty /mission/path has no route to draw
            n, e = np.array(rec.route).T
            ax.plot(e, n, 'k--', lw=1.0, label='route')
            ax.plot(e, n, 'ko', ms=4)
            _waypoint_circles(ax, rec.route, an.recorded.get('switching', {}))
        if rec.truth is not None:
            ax.plot(rec.truth.values[:, View.EAST], rec.truth.values[:, View.NORTH], lw=1.2, label=f'{label} truth')
            drawn = True
        if rec.nav is not None and len(runs) == 1:
            ax.plot(rec.nav.values[:, View.EAST], rec.nav.values[:, View.NORTH], lw=0.8, ls=':',
                    label=f'{label} estimate')
    if not drawn:
        return 'needs /truth/odom'
    ax.set_aspect('equal', adjustable='datalim')
    finish(ax, xlabel='east (m)', ylabel='north (m)', title='Trajectory against the route')
    return None


def _waypoint_circles(ax: Axes, route: Sequence[tuple[float, float]], switching: dict) -> None:
    """The acceptance circle of each waypoint after the first (radius R_w, or Guo's x_o of (25))."""
    if switching.get('rule') not in (SwitchRule.RADIUS.value, SwitchRule.CIRCLE.value):
        return
    radius = float(switching['threshold'])
    for k, (n, e) in enumerate(route[1:]):
        ax.add_patch(Circle((e, n), radius, fill=False, ls=':', lw=0.8, color='k',
                            label=f'waypoint circle {radius:g} m' if k == 0 else None))


def _cross_track(fig: Figure, runs: Sequence[Run]) -> str | None:
    ax = fig.subplots()
    drawn = False
    for label, _, an in runs:
        tr = an.trace
        if tr is None or an.route is None:
            continue
        ax.plot(tr.t, cross_track_series(tr.truth_ne, tr.waypoint, an.route), lw=1.0, label=f'{label} truth')
        if len(runs) == 1:
            ax.plot(tr.t, cross_track_series(tr.nav_ne, tr.waypoint, an.route), lw=0.8, ls=':',
                    label=f'{label} estimate (regulated)')
            los = tr.mode == MODE_NAMES.index('los')
            ax.fill_between(tr.t, 0, 1, where=los, transform=ax.get_xaxis_transform(), color='0.85',
                            label='LOS mode')
        drawn = True
    if not drawn:
        return 'needs /truth/odom, /nav/odom, /guidance/state and /mission/path'
    finish(ax, xlabel='time (s)', ylabel='cross-track error e (m, + starboard)', title='Cross-track error')
    return None


def _plane_and_angle(plane: str, angle: int, angle_name: str, title: str) -> Plot:
    """The joints a plane's controller drives (each in its unit, angles in degrees) above the
    attitude angle that plane steers."""
    def plot(fig: Figure, runs: Sequence[Run]) -> str | None:
        top, bottom = fig.subplots(2, 1, sharex=True)
        drawn, units = False, set()
        for i, (label, rec, an) in enumerate(runs):
            a, tr = rec.actuators, rec.truth
            joints = [j for j in rec.planes.get(plane, ()) if a is not None and j in a.names]
            if a is None or tr is None or not joints:
                continue
            limits = an.recorded.get('limits', {})
            for joint in joints:
                quantity = a.quantity(joint)
                angle_valued = quantity is Quantity.ANGLE
                units.add('deg' if angle_valued else quantity.unit)
                values = a.values(joint)
                line, = top.plot(a.t, np.degrees(values) if angle_valued else values, lw=1.0,
                                 label=f'{label} {joint.replace("_", " ")}' if len(runs) > 1
                                 else joint.replace('_', ' '))
                if i == 0 and joint in limits:   # the limiter's amplitude limits, from the vehicle file
                    for k, bound in enumerate(limits[joint]):
                        top.axhline(np.degrees(bound) if angle_valued else bound, ls='--', lw=0.7,
                                    color=line.get_color(),
                                    label=f'{joint.replace("_", " ")} limits' if k == 0 else None)
            bottom.plot(tr.t, np.degrees(tr.values[:, angle]), lw=1.0, label=label)
            drawn = True
        if not drawn:
            return f'needs /actuators/state, /truth/odom and the recorder\'s plane metadata ({plane} joints)'
        top.set(ylabel=f'{plane} actuators ({", ".join(sorted(units))})', title=title)
        bottom.set(xlabel='time (s)', ylabel=f'{angle_name} (deg)')
        top.legend(fontsize=8)
        if len(runs) > 1:
            bottom.legend(fontsize=8)
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
        return None
    return plot


def _depth(fig: Figure, runs: Sequence[Run]) -> str | None:
    ax = fig.subplots()
    drawn = False
    for i, (label, _, an) in enumerate(runs):
        tr = an.trace
        if tr is None:
            continue
        if i == 0:
            ax.plot(tr.t, tr.depth_reference, 'k--', lw=1.0, label='reference')
        ax.plot(tr.t, tr.depth, lw=1.2, label=f'{label} depth')
        drawn = True
    if not drawn:
        return 'needs /truth/odom, /nav/odom and /guidance/state'
    ax.invert_yaxis()
    finish(ax, xlabel='time (s)', ylabel='depth (m, down)', title='Depth against the reference')
    return None


def _sliding(fig: Figure, runs: Sequence[Run]) -> str | None:
    ax = fig.subplots()
    drawn = False
    for label, rec, _ in runs:
        s = rec.plane_diagnostics(SlidingState).get('depth')
        if s is None:
            continue
        sigma, phi, feasible = s['sigma'], s['phi'].copy(), s['feasible']
        phi[~feasible] = np.nan   # no layer could keep the command within the limits: φ is meaningless
        line, = ax.plot(s.t, sigma, lw=1.0, label=f'{label} σ')
        ax.plot(s.t, phi, lw=0.8, ls='--', color=line.get_color(), label=f'{label} ±φ')
        ax.plot(s.t, -phi, lw=0.8, ls='--', color=line.get_color())
        if not feasible.all():
            ax.plot(s.t[~feasible], np.zeros(np.count_nonzero(~feasible)), 'x', ms=3, color=line.get_color(),
                    label=f'{label} limits bind')
        drawn = True
    if not drawn:
        return 'needs /control/depth/state (a sliding-mode depth controller)'
    ax.set_yscale('symlog', linthresh=1.0)
    finish(ax, xlabel='time (s)', ylabel='σ, φ (m)', title='Sliding surface σ and dynamic boundary layer φ')
    return None


def _navigation(fig: Figure, runs: Sequence[Run]) -> str | None:
    ax = fig.subplots()
    drawn = False
    for label, rec, _ in runs:
        if rec.truth is None or rec.nav is None:
            continue
        stamps, ti, ni = np.intersect1d(rec.truth.t, rec.nav.t, return_indices=True)
        d = rec.nav.values[ni, HORIZONTAL] - rec.truth.values[ti, HORIZONTAL]
        ax.plot(stamps, np.hypot(d[:, 0], d[:, 1]), lw=1.0, label=f'{label} horizontal')
        ax.plot(stamps, np.abs(rec.nav.values[ni, View.DOWN] - rec.truth.values[ti, View.DOWN]), lw=0.8, ls=':',
                label=f'{label} depth')
        drawn = True
    if not drawn:
        return 'needs /truth/odom and /nav/odom'
    finish(ax, xlabel='time (s)', ylabel='|estimate - truth| (m)', title='Navigator estimate against truth')
    return None


FIGURES: dict[str, tuple[Plot, str]] = {
    'trajectory': (_trajectory, 'Gao Figs 4, 7, 10'),
    'cross_track_error': (_cross_track, 'Gao Figs 5, 8, 11'),
    'heading_actuators': (_plane_and_angle('heading', View.YAW, 'yaw ψ', 'Heading actuators and yaw'),
                          'Gao Figs 6, 9, 12'),
    'depth': (_depth, 'Gao Figs 13, 16'),
    'depth_actuators': (_plane_and_angle('depth', View.PITCH, 'pitch θ', 'Depth actuators and pitch'),
                        'Gao Figs 14, 17'),
    'sliding_surface': (_sliding, 'Gao Figs 15, 18'),
    'navigation_error': (_navigation, 'estimate against truth'),
    **guo_figures.FIGURES,
    **nguyen_figures.FIGURES,
    **tracking_figures.FIGURES,
}


def write_figures(runs: Sequence[Run], out: Path, fmt: str) -> tuple[dict[str, Path], dict[str, str]]:
    """Draw every figure the runs' topics allow into ``out``; (written, skipped: reason)."""
    written, skipped = {}, {}
    for name, (plot, _) in FIGURES.items():
        fig = Figure(figsize=(7.5, 5.0), layout='constrained')  # no pyplot: no display, no global state
        why = plot(fig, runs)
        if why is None:
            path = out / f'{name}.{fmt}'
            fig.savefig(path, dpi=110)
            written[name] = path
        else:
            skipped[name] = why
    return written, skipped

