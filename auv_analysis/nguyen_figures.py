"""Figures of Nguyen et al. 2020 (a glider's dive, cruise and ascent in the vertical plane): the
trajectory in the x–z plane against the LOS path (Figs 5-6), the pitch against θ_d (Fig. 6), the
speed against u_d with the propeller's force (Figs 7-8), the tracking errors e₁, e₂, e₃ (Fig. 9)
and the parameter estimates â₂, â₃ over time (Figs 10-11). A figure whose topics are missing is
skipped with the reason."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from auv_analysis.figure_kit import Plot, Run, finish
from auv_analysis.glider_metrics import PHASES
from auv_msgs_py.types import MODE_NAMES, AdaptiveState

#: the mode codes of the glider phases
_GLIDER_CODES = [MODE_NAMES.index(p) for p in PHASES]


def _glider_runs(runs: Sequence[Run]) -> list[Run]:
    return [r for r in runs if r[2].trace is not None and np.isin(r[2].trace.mode, _GLIDER_CODES).any()]


def _vertical_trajectory(fig: Figure, runs: Sequence[Run]) -> str | None:
    flown = _glider_runs(runs)
    if not flown:
        return 'needs a glider mission (guidance phases glide / cruise / ascend)'
    ax = fig.subplots()
    for i, (label, _, an) in enumerate(flown):
        tr = an.trace
        if i == 0 and an.profile is not None:
            ax.plot(an.profile.distances, an.profile.depths, 'k--', lw=1.0, label='LOS path')
        for code, phase in zip(_GLIDER_CODES, PHASES, strict=True):
            sel = tr.mode == code
            ax.plot(np.where(sel, tr.along, np.nan), np.where(sel, tr.depth, np.nan), lw=1.3,
                    label=f'{label} {phase.value}' if len(flown) > 1 else phase.value)
    ax.invert_yaxis()
    finish(ax, xlabel='along-track distance x (m)', ylabel='depth z (m, down)',
           title='Trajectory in the vertical plane')
    return None


def _pitch(fig: Figure, runs: Sequence[Run]) -> str | None:
    flown = _glider_runs(runs)
    if not flown:
        return 'needs a glider mission (guidance phases glide / cruise / ascend)'
    ax = fig.subplots()
    for label, _, an in flown:
        tr = an.trace
        line, = ax.plot(tr.t, np.degrees(tr.pitch), lw=1.2, label=f'{label} θ')
        ax.plot(tr.t, np.degrees(tr.desired_pitch), lw=0.9, ls='--', color=line.get_color(), label=f'{label} θ_d')
    finish(ax, xlabel='time (s)', ylabel='pitch (deg, + nose up)', title='Pitch against the LOS pitch θ_d')
    return None


def _speed(fig: Figure, runs: Sequence[Run]) -> str | None:
    flown = _glider_runs(runs)
    if not flown:
        return 'needs a glider mission (guidance phases glide / cruise / ascend)'
    top, bottom = fig.subplots(2, 1, sharex=True)
    units = set()
    for i, (label, rec, an) in enumerate(flown):
        tr = an.trace
        line, = bottom.plot(tr.t, tr.speed, lw=1.2, label=f'{label} u')
        bottom.plot(tr.t, tr.desired_speed, lw=0.9, ls='--', color=line.get_color(), label=f'{label} u_d')
        a = rec.actuators
        for joint in (j for j in rec.planes.get('speed', ()) if a is not None and j in a.names):
            units.add(a.quantity(joint).unit)
            top.plot(a.t, a.values(joint), lw=1.0, color=line.get_color(), label=f'{label} {joint}')
            for bound in an.recorded.get('limits', {}).get(joint, ()) if i == 0 else ():
                top.axhline(bound, ls='--', lw=0.7, color='0.4')
    top.set(ylabel=f'speed-law actuators ({", ".join(sorted(units))})', title='Speed law: propeller and surge speed')
    top.legend(fontsize=8)
    top.grid(alpha=0.3)
    finish(bottom, xlabel='time (s)', ylabel='surge speed (m/s)', title='')
    return None


def _errors(fig: Figure, runs: Sequence[Run]) -> str | None:
    planes = [(label, adaptive) for label, rec, _ in runs if (adaptive := rec.plane_diagnostics(AdaptiveState))]
    if not planes:
        return 'needs an adaptive law\'s /control/<plane>/state'
    axes = fig.subplots(3, 1, sharex=True)
    names = (('depth', 0, 'e₁ = θ − θ_d (deg)', True), ('depth', 1, 'e₂ = q − q_d (deg/s)', True),
             ('speed', 0, 'e₃ = u − u_d (m/s)', False))
    for ax, (plane, col, ylabel, angle) in zip(axes, names, strict=True):
        for label, adaptive in planes:
            series = adaptive.get(plane)
            if series is None or series['errors'].shape[1] <= col:
                continue
            e = series['errors'][:, col]
            ax.plot(series.t, np.degrees(e) if angle else e, lw=1.0, label=label)
        ax.set(ylabel=ylabel)
        ax.grid(alpha=0.3)
    axes[0].set(title='Tracking errors of the adaptive laws')
    axes[-1].set(xlabel='time (s)')
    axes[0].legend(fontsize=8)
    return None


def _estimates(plane: str, what: str) -> Plot:
    def plot(fig: Figure, runs: Sequence[Run]) -> str | None:
        found = [(label, adaptive[plane], an.recorded.get('designs', {}).get(plane, {}).get('nominal'))
                 for label, rec, an in runs if plane in (adaptive := rec.plane_diagnostics(AdaptiveState))]
        if not found:
            return f'needs an adaptive law on the {plane} plane (/control/{plane}/state)'
        count = found[0][1]['estimates'].shape[1]
        cols = 3
        axes = np.atleast_1d(fig.subplots(-(-count // cols), cols, sharex=True)).ravel()
        for j in range(count):
            for label, series, nominal in found:
                if series['estimates'].shape[1] > j:
                    line, = axes[j].plot(series.t, series['estimates'][:, j], lw=1.0, label=label)
                    if nominal is not None and len(nominal) > j:   # the design model's value
                        axes[j].axhline(nominal[j], ls='--', lw=0.7, color=line.get_color())
            axes[j].set_title(f'{what}[{j + 1}]', fontsize=9)
            axes[j].grid(alpha=0.3)
        for ax in axes[count:]:
            ax.set_visible(False)
        fig.suptitle(f'Parameter estimates {what} of the {plane} law (dashed: the design model\'s)')
        fig.supxlabel('time (s)')
        return None
    return plot


FIGURES: dict[str, tuple[Plot, str]] = {
    'vertical_trajectory': (_vertical_trajectory, 'Nguyen Figs 5-6'),
    'pitch': (_pitch, 'Nguyen Fig. 6'),
    'speed': (_speed, 'Nguyen Figs 7-8'),
    'adaptive_errors': (_errors, 'Nguyen Fig. 9'),
    'pitch_estimates': (_estimates('depth', 'â₂'), 'Nguyen Fig. 10'),
    'speed_estimates': (_estimates('speed', 'â₃'), 'Nguyen Fig. 11'),
}
