"""`auv-sim analyze` and `auv-sim compare`: metrics.json, figures and a Markdown report for one
bag, or one table and overlay figures across several."""

from __future__ import annotations

import json
import math
import shlex
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_analysis.analysis import Analysis, analyze
from auv_analysis.errors import AnalysisError
from auv_analysis.figures import FIGURES, Run, write_figures
from auv_bag.reader import read_bag
from auv_msgs_py.joints import Quantity

FORMATS = ('png', 'svg')


@dataclass(frozen=True)
class Report:
    """Where the outputs went and what was skipped."""

    out: Path
    analysis: Analysis | None
    figures: dict[str, Path]
    skipped: dict[str, str]


def _cell(value: object, spec: str = '.3f') -> str:
    if isinstance(value, float):
        return format(value, spec) if math.isfinite(value) else '–'
    return '–' if value is None else str(value)


def default_out(bag: Path) -> Path:
    """BAG/analysis/ for a bag directory, <file stem>_analysis/ beside a single .mcap file."""
    return bag / 'analysis' if bag.is_dir() else bag.with_name(f'{bag.stem}_analysis')


def _check_format(fmt: str) -> None:
    if fmt not in FORMATS:
        raise AnalysisError(f'--format: must be one of {", ".join(FORMATS)}, got {fmt!r}')


def _prepare(out: Path) -> None:
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise AnalysisError(f'--out: cannot create {out}: {exc.strerror}') from exc


def analyze_bag(bag: Path, out: Path | None = None, fmt: str = 'png') -> Report:
    """Analyse one bag into ``out`` (metrics.json, figures, report.md)."""
    _check_format(fmt)
    record = read_bag(bag)
    out = out or default_out(bag)
    _prepare(out)
    an = analyze(record)
    figures, skipped = write_figures([(bag.name, record, an)], out, fmt)
    (out / 'metrics.json').write_text(an.json() + '\n')
    (out / 'report.md').write_text(_report_md(bag, an, figures, skipped))
    return Report(out, an, figures, skipped)


def _report_md(bag: Path, an: Analysis, figures: dict[str, Path], skipped: dict[str, str]) -> str:
    m = an.metrics
    lines = [f'# Run analysis: `{bag.name}`', '']
    meta = {k: v for k, v in m['bag'].items() if k in ('scenario', 'sea', 'seed', 'mode')}
    lines.append(f'{m["bag"]["messages"]} messages on {len(m["bag"]["topics"])} topics'
                 + (f'; {", ".join(f"{k} {v}" for k, v in meta.items())}' if meta else '') + '.')
    external = external_nodes(m['bag'])
    if external:
        lines.append('Nodes of the user\'s own: ' + '; '.join(
            f'{kind} (`{shlex.join(command)}`)' if command else f'{kind} (started by hand)'
            for kind, command in external.items()) + '.')
    if 'mission' in m:
        lines.append(f'Mission **{m["mission"]["state"]}**: {m["mission"]["reason"]}.')
    if 'lockstep' in m:
        steps = m['lockstep']
        lines.append(f'Lockstep steps {steps.get("steps", "?")}, timed out {steps.get("timeouts", "?")}.')
    lines.append('')
    if an.run is not None:
        tracking = an.tracking.lines() if an.tracking is not None else []
        lines += ['## Metrics', '', '```', *an.run.lines(), *tracking, '```', '']
    if 'navigation' in m:
        n = m['navigation']
        lines += [f'Navigation: horizontal error final {n["horizontal_error_final_m"]:.2f} m '
                  f'({n["drift_percent"]:.2f} % of {n["distance_m"]:.0f} m), max {n["horizontal_error_max_m"]:.2f} m, '
                  f'RMS {n["horizontal_error_rms_m"]:.2f} m.', '']
    if 'heading_error_rms_deg' in m:
        lines += [f'Heading error ψ + β − ψ_i RMS {m["heading_error_rms_deg"]:.2f}°.', '']
    for plane, a in m.get('adaptive', {}).items():
        lines += [f'Adaptive {plane} law at the end: errors ' + ', '.join(f'{v:+.4g}' for v in a['final_errors'])
                  + '; estimates ' + ', '.join(f'{v:.4g}' for v in a['final_estimates']) + '.', '']
    if 'heading_uncertainty' in m:
        u = m['heading_uncertainty']
        design = (f' (the design assumed {u["design_bound_nm"]:.1f} N·m)' if u['design_bound_nm'] is not None else '')
        lines += [f'Heading uncertainty (Guo Fig. 14): F = {_cell(u["bound_nm"], ".1f")} N·m = '
                  f'{_cell(u["bound_kgf_m"], ".2f")} kgf·m{design}, the largest |f| over {u["intervals"]} of '
                  f'{u["of_intervals"]} control intervals near SE = 0; '
                  f'f RMS there {_cell(u["rms_nm"], ".1f")} N·m.', '']
    if 'actuators' in m:
        lines += ['| joint | unit | min | max | ∫\\|δ̇\\| dt | max rate | on a limit | amplitude-saturated '
                  '| rate-saturated |', '|---|---|---|---|---|---|---|---|---|']
        for joint, a in m['actuators'].items():
            angle = a.get('quantity') == Quantity.ANGLE.value
            scale = 180.0 / math.pi if angle else 1.0
            unit = 'deg' if angle else a.get('unit', '')
            lines.append(f'| {joint} | {unit} | {_cell(a.get("min", math.nan) * scale, ".2f")} '
                         f'| {_cell(a.get("max", math.nan) * scale, ".2f")} '
                         f'| {_cell(a.get("effort", math.nan) * scale, ".1f")} '
                         f'| {_cell(a.get("rate_max", math.nan) * scale, ".2f")} '
                         f'| {_cell(a.get("at_limit_fraction", math.nan), ".1%")} '
                         f'| {_cell(a.get("amplitude_fraction", math.nan), ".1%")} '
                         f'| {_cell(a.get("rate_fraction", math.nan), ".1%")} |')
        lines += ['', 'Angles in degrees (rates in deg/s); every other joint in its own unit (rates per second). '
                  'On a limit: the state within 0.5 % of its range from a limit; saturated: commands the limiter '
                  'clipped.', '']
    lines += ['## Figures', '']
    for name, path in figures.items():
        lines += [f'### {name.replace("_", " ")} ({FIGURES[name][1]})', '', f'![{name}]({path.name})', '']
    notes = [*an.notes, *(f'figure {k} skipped: {v}' for k, v in skipped.items())]
    if notes:
        lines += ['## Notes', '', *(f'* {n}' for n in notes), '']
    return '\n'.join(lines)


def _aggregate(rows: list[dict[str, Any]], key: str, agg: str) -> float:
    """The largest ``key`` of ``rows`` (agg 'max'), or the RMS of them (agg 'rms'); NaN if none."""
    vals = [r[key] for r in rows if r[key] is not None and math.isfinite(r[key])]
    if not vals:
        return math.nan
    return max(vals) if agg == 'max' else math.sqrt(sum(v * v for v in vals) / len(vals))


def _legs(m: dict[str, Any]) -> list[dict[str, Any]]:
    return m.get('route', {}).get('legs', [])


def _levels(m: dict[str, Any]) -> list[dict[str, Any]]:
    return m.get('depth', {}).get('levels', [])


def _plane_saturation(m: dict[str, Any], plane: str, kind: str = 'rate') -> float:
    """The largest ``kind`` fraction ('rate' or 'amplitude' saturated, or 'at_limit') among the
    joints a plane's controller drives."""
    actuators = m.get('actuators', {})
    rows = [actuators.get(j, {}) for j in m.get('planes', {}).get(plane, ())]
    return _aggregate([{'r': r.get(f'{kind}_fraction')} for r in rows], 'r', 'max')


#: compare-table columns: header → its value from one run's metrics dict
COLUMNS: dict[str, Callable[[dict[str, Any]], object]] = {
    'mission': lambda m: m.get('mission', {}).get('state'),
    'time (s)': lambda m: m.get('route', {}).get('mission_time_s', math.nan),
    'waypoints': lambda m: len(m.get('route', {}).get('waypoints_reached', [])),
    'CTE RMS (m)': lambda m: _aggregate(_legs(m), 'cte_rms_m', 'rms'),
    'CTE max (m)': lambda m: _aggregate(_legs(m), 'cte_max_m', 'max'),
    'LOS time (s)': lambda m: m.get('route', {}).get('mode_time_s', {}).get('los', math.nan),
    'depth RMS (m)': lambda m: _aggregate(_levels(m), 'error_rms_m', 'rms'),
    'depth max (m)': lambda m: _aggregate(_levels(m), 'error_max_m', 'max'),
    'navigation drift (%)': lambda m: m.get('navigation', {}).get('drift_percent', math.nan),
    'heading at-limit': lambda m: _plane_saturation(m, 'heading', 'at_limit'),
    'heading rate-sat': lambda m: _plane_saturation(m, 'heading'),
    'depth rate-sat': lambda m: _plane_saturation(m, 'depth'),
    'heading F (N·m)': lambda m: m.get('heading_uncertainty', {}).get('bound_nm', math.nan),
    'timeouts': lambda m: m.get('lockstep', {}).get('timeouts'),
}


def compare_bags(bags: Sequence[Path], out: Path, fmt: str = 'png') -> Report:
    """One table of metrics across ``bags`` and overlay figures, into ``out``."""
    if len(bags) < 2:
        raise AnalysisError(f'compare needs at least two bags, got {len(bags)}')
    _check_format(fmt)
    records = [read_bag(bag) for bag in bags]
    labels = [_label(bag, record.metadata) for bag, record in zip(bags, records, strict=True)]
    if len(set(labels)) < len(labels):   # the same scenario, sea and seed (runs with --set): name the bags
        labels = [f'{label} [{bag.name}]' for label, bag in zip(labels, bags, strict=True)]
    runs: list[Run] = [(label, record, analyze(record)) for label, record in zip(labels, records, strict=True)]
    _prepare(out)
    figures, skipped = write_figures(runs, out, fmt)
    cols = COLUMNS
    lines = ['# Run comparison', '', '| run | ' + ' | '.join(cols) + ' |', '|---' * (len(cols) + 1) + '|']
    for label, _, an in runs:
        cells = []
        for header, f in cols.items():
            v = f(an.metrics)
            fraction = 'sat' in header or 'limit' in header
            cells.append(_cell(v, '.1%') if fraction else _cell(v, '.3f' if '(m)' in header else '.2f'))
        lines.append(f'| {label} | ' + ' | '.join(cells) + ' |')
    lines += ['', 'CTE and depth columns: RMS over the legs/levels of their RMS, and the largest max.', '',
              '## Figures', '']
    for name, path in figures.items():
        lines += [f'### {name.replace("_", " ")}', '', f'![{name}]({path.name})', '']
    notes = [f'{label}: {n}' for label, _, an in runs for n in an.notes]
    notes += [f'figure {k} skipped: {v}' for k, v in skipped.items()]
    if notes:
        lines += ['## Notes', '', *(f'* {n}' for n in notes), '']
    (out / 'comparison.md').write_text('\n'.join(lines))
    (out / 'comparison.json').write_text('[\n' + ',\n'.join(an.json() for _, _, an in runs) + '\n]\n')
    return Report(out, None, figures, skipped)


def _label(bag: Path, meta: dict[str, str]) -> str:
    if 'scenario' not in meta:
        return bag.name
    external = external_nodes(meta)
    own = f' [own {", ".join(external)}]' if external else ''
    return f'{meta["scenario"]}{own} ({meta.get("sea", "?")}, seed {meta.get("seed", "?")})'


def external_nodes(meta: Mapping[str, Any]) -> dict[str, list[str] | None]:
    """The recorder's ``external`` entry: kind → command (None: started by hand); {} if none or unreadable."""
    try:
        value = json.loads(meta.get('external') or '{}')
    except ValueError:
        return {}
    return value if isinstance(value, dict) else {}
