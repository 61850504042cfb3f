"""``auv-sim benchmark``: a node of one's own flown through a standard suite, beside the built-in
controllers on the same scenarios, seas and seeds.

A suite is ``config/benchmarks/NAME.yaml`` (or a path): a campaign spec (``auv_campaign.spec``)
without ``mode`` and ``external``, and the node kind it benchmarks:

```yaml
name: heading
description: ...
kind: heading_controller        # the node kind it benchmarks: every scenario's graph has it
scenarios: [gao2012_s_route]
seas: [calm, current, waves]
seeds: {first: 1, count: 20}    # --seeds N flies the first N of them
duration: 600                   # optional: s of sim time each run is cut to
wall_budget: 600                # s of wall time a run may take
headline: [cte_rms_long, cte_max_long, heading_error_rms_deg, mission_time, saturation_rate]
```

The benchmark is two campaigns of the same runs (``auv_campaign.engine``), each with its
Parquet results and report (``auv_campaign.report``) in a directory of ``--out``: ``builtin/``,
the scenarios' own nodes and every other built-in law that fits the plane and the vehicle
(``auv_campaign.spec.cross_variants``) flown headless (headless and lockstep graph runs fly the same
trajectories: ``test/scenarios/test_regression.py`` pins both to the same fixtures, and a
headless run costs a few seconds where a graph run costs a minute), and ``own/``, ``mode:
graph`` with the node of one's own started from its command in every run (``external``).
``benchmark.md`` then sets them side by side (``comparison``). The default suite of a kind is the
one named after the plane it controls (``heading_controller`` → ``heading``).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_campaign.errors import SpecError
from auv_campaign.metrics import METRICS
from auv_campaign.report import Group, stats_cell
from auv_campaign.spec import DEFAULT_HEADLINE, CampaignSpec, parse_spec
from auv_config.errors import ConfigError
from auv_config.external import OWNER
from auv_config.fields import Fields, shown
from auv_config.files import config_dir, is_file, read_yaml
from auv_config.scenario import load_scenario
from auv_msgs_py.node_kinds import KINDS

#: the fields of a suite file: a campaign spec's but mode, external, keep_bags, grid, cross and
#: model_error (the built-in rows are the scenarios as shipped), and the kind
FIELDS = ('name', 'description', 'kind', 'scenarios', 'seas', 'seeds', 'duration', 'wall_budget', 'headline',
          'thresholds')
#: the campaigns of a benchmark, as the directories of --out they write
BUILTIN, OWN = 'builtin', 'own'


@dataclass(frozen=True)
class Suite:
    """A validated benchmark suite: the campaign fields its two campaigns share, and its kind."""

    name: str
    kind: str
    campaign: Mapping[str, Any]     # a campaign spec's fields (``auv_campaign.spec``) but mode and external
    seeds: tuple[int, ...]
    source: str = ''


def suites_dir() -> Path:
    """Where the shipped suites are."""
    return config_dir() / 'benchmarks'


def shipped() -> list[str]:
    """The names of the shipped suites."""
    return sorted(p.stem for p in suites_dir().glob('*.yaml'))


def suite_path(name_or_path: str) -> Path:
    """A suite file: a path, or a name under config/benchmarks/."""
    path = Path(name_or_path)
    if is_file(path):
        return path
    named = suites_dir() / f'{name_or_path}.yaml'
    if is_file(named):
        return named
    raise SpecError(f'--suite {shown(name_or_path)}: no such file or shipped suite; shipped: {", ".join(shipped())}')


def default_suite(kind: str) -> str:
    """The shipped suite of a node kind: the one named after the plane it controls."""
    plane = KINDS[kind].plane if kind in KINDS else None
    if plane is None or plane not in shipped():
        raise SpecError(f'--external {kind}: no shipped benchmark suite for this kind (the suites: '
                        f'{", ".join(shipped())} in config/benchmarks/); give --suite a file of your own')
    return plane


def parse_suite(data: Any, where: str) -> Suite:
    """Validate a suite mapping: the kind here, the rest as a campaign spec (``parse_spec``, which
    loads every scenario in every sea), and every scenario's graph has a node of the kind."""
    f = Fields(data, where)
    f.only(FIELDS)
    kind = f.string('kind', choices=[k for k in KINDS if k != OWNER])
    campaign = {k: f.raw(k) for k in FIELDS if k != 'kind' and f.has(k)}
    campaign.setdefault('headline', list(DEFAULT_HEADLINE))
    spec = parse_spec(campaign, where)
    for name in dict.fromkeys(v.scenario for v in spec.variants):
        nodes = load_scenario(name).nodes
        if kind not in nodes:
            raise f.error('scenarios', f'{name} has no {kind} node (its nodes: {", ".join(nodes)}): every scenario '
                                       f'of a {kind} suite must have one')
    return Suite(spec.name, kind, campaign, tuple(spec.seeds))


def load_suite(name_or_path: str) -> Suite:
    """Load and validate a suite."""
    path = suite_path(name_or_path)
    suite = parse_suite(read_yaml(path, f'suite {path.stem}'), f'suite {path.stem}')
    return Suite(suite.name, suite.kind, suite.campaign, suite.seeds, str(path))


def benchmark_specs(suite: Suite, kind: str, command: str, seeds: int | None,
                    keep_bags: bool = False) -> tuple[CampaignSpec, CampaignSpec]:
    """The built-in campaign and one's own of ``suite`` (its first ``seeds`` seeds, all without),
    for the node of ``kind`` started by ``command``; a SpecError naming what is wrong."""
    if kind != suite.kind:
        raise SpecError(f'--external {kind}: suite {suite.name} benchmarks a {suite.kind} node; give --external '
                        f'{suite.kind}=COMMAND or another --suite')
    if seeds is not None and not 1 <= seeds <= len(suite.seeds):
        raise SpecError(f'--seeds: must be an integer in [1, {len(suite.seeds)}] (the seeds of suite {suite.name}), '
                        f'got {seeds}')
    common = {**suite.campaign, 'seeds': list(suite.seeds[:seeds])}
    where = f'suite {suite.name}'
    plane = KINDS[kind].plane
    crossed = parse_spec({**common, 'name': f'{suite.name}-{BUILTIN}', 'cross': True}, where)
    builtin = dataclasses.replace(crossed, variants=tuple(
        v for v in crossed.variants if v.swap is None or v.swap[0] == plane))
    try:
        own = parse_spec({**common, 'name': f'{suite.name}-{OWN}', 'mode': 'graph', 'external': {kind: command},
                          'keep_bags': keep_bags}, where)
    except ConfigError as exc:
        raise SpecError(f'--external {kind}={command}: {exc}') from exc
    return builtin, own


def comparison(builtin: Sequence[Mapping[str, Any]], own: Sequence[Mapping[str, Any]], kind: str,
               headline: Sequence[str]) -> list[str]:
    """Markdown lines of the side-by-side table: per scenario × sea (in the built-in rows' order)
    a row of each built-in law of the plane (named by its controller type, the scenario's own
    first) and one of one's own, each with how many of its runs completed and, per headline
    metric, median / 95th percentile / max across seeds."""
    plane = KINDS[kind].plane
    keys = list(dict.fromkeys((r['scenario'], r['sea']) for r in [*builtin, *own]))
    lines = ['| scenario / sea | node | complete | ' + ' | '.join(
                 f'{m}{f" ({METRICS[m].unit})" if METRICS[m].unit else ""}' for m in headline) + ' |',
             '|---|---|---|' + '---|' * len(headline)]
    for scenario, sea in keys:
        here = [r for r in builtin if (r['scenario'], r['sea']) == (scenario, sea)]
        laws = dict.fromkeys(str(r.get(f'{plane}_controller') or '')   # the scenario's own (no swap) first
                             for r in sorted(here, key=lambda r: bool(r.get('swap'))))
        groups = [(f'built-in ({law})' if law else 'built-in', tuple(r for r in here
                                                                     if str(r.get(f'{plane}_controller') or '') == law))
                  for law in laws]
        groups.append(('yours', tuple(r for r in own if (r['scenario'], r['sea']) == (scenario, sea))))
        for name, runs in groups:
            group = Group(scenario, '', sea, runs)
            done = sum(r.get('outcome') == 'complete' for r in runs)
            lines.append(f'| {group.label} | {name} | {done}/{len(runs)} | '
                         + ' | '.join(stats_cell(group.values(m), m) for m in headline) + ' |')
    return lines


def benchmark_report(out: Path, suite: Suite, kind: str, command: str, builtin: Sequence[Mapping[str, Any]],
                     own: Sequence[Mapping[str, Any]], headline: Sequence[str]) -> tuple[Path, list[str]]:
    """Write ``<out>/benchmark.md``; return its path and the table's lines."""
    table = comparison(builtin, own, kind, headline)
    lines = [f'# Benchmark {suite.name}: your {kind} beside the built-in one', '',
             f'Suite: `{suite.source or suite.name}`. Yours: `{command}` (graph runs, `{OWN}/`); the built-in: '
             f'the scenarios\' own {kind} and every other built-in law that fits the vehicle (headless runs, '
             f'`{BUILTIN}/`); the same scenarios, seas and seeds. Cells: median / 95th percentile / max across seeds.',
             '', *table, '',
             f'Each campaign\'s report: [{BUILTIN}/campaign.md]({BUILTIN}/campaign.md), '
             f'[{OWN}/campaign.md]({OWN}/campaign.md).', '']
    path = out / 'benchmark.md'
    path.write_text('\n'.join(lines))
    return path, table
