"""The end-of-run regression record: every shipped scenario × sea at seed 1, headless, and a set
of them as in-process node graphs read back from their bags.

``python test/regression_runs.py`` rewrites the headless fixtures (``gao2012_seed1.json`` for the
Gao scenarios, ``scenarios_seed1.json`` for every other one) and ``python test/regression_runs.py
--graph [SEA ...]`` the in-process graph runs of ``gao2012_seed1_graph.json`` and
``scenarios_seed1_graph.json`` (only do either when a change of the arithmetic is intended and
explained); ``test_regression.py`` compares headless and in-process graph runs with them.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import sys
from pathlib import Path
from typing import Any

import portable_arithmetic  # noqa: F401  (first: before numpy loads)

# isort: split
import numpy as np
from repo_paths import SCENARIOS as SCENARIO_DIR

FIXTURES = Path(__file__).resolve().parent / 'fixtures'
FIXTURE = FIXTURES / 'gao2012_seed1.json'
SCENARIOS = ('gao2012_s_route', 'gao2012_z_depth', 'gao2012_3d')
#: every other shipped scenario
OTHERS = tuple(sorted(p.stem for p in SCENARIO_DIR.glob('*.yaml') if p.stem not in SCENARIOS))
SEAS = ('calm', 'current', 'waves')
#: headless fixture file → the scenarios it records (each in every sea)
HEADLESS = {FIXTURE: SCENARIOS, FIXTURES / 'scenarios_seed1.json': OTHERS}
#: graph fixture file → the runs it records: every Gao scenario in calm water and the waves on the
#: shortest; one scenario of each other paper and an open-loop one in calm water
GRAPH = {FIXTURES / 'gao2012_seed1_graph.json': (*((s, 'calm') for s in SCENARIOS), ('gao2012_z_depth', 'waves')),
         FIXTURES / 'scenarios_seed1_graph.json': tuple((s, 'calm') for s in (
             'guo2003_square', 'nguyen2020_dive_cruise_ascend', 'underactuated_moving_obstacle_stop',
             'turning_circle'))}


def digest(array: np.ndarray) -> str:
    """sha256 of an array's float64 bytes (bit for bit)."""
    return hashlib.sha256(np.ascontiguousarray(array, dtype=np.float64).tobytes()).hexdigest()


def plain(value: object) -> object:
    """A metrics dataclass as JSON-ready data (NaN as the string 'nan')."""
    if dataclasses.is_dataclass(value):
        return {f.name: plain(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [plain(v) for v in value]
    if isinstance(value, float) and not math.isfinite(value):
        return repr(value)
    return value


def record(scenario: str, sea: str) -> dict[str, object]:
    """Metrics and trajectory hashes of one headless run: the truth, the actuators and the limited
    commands bit for bit, and a closed loop's end-of-run metrics."""
    from auv_config.scenario import load_scenario
    from auv_sim.headless import headless_metrics, run_headless

    sc = load_scenario(scenario, sea=sea, seed=1)
    res = run_headless(sc)
    return {
        'steps': len(res.t),
        'complete': bool(res.complete),
        'aborted': res.aborted,
        'truth_sha256': digest(res.x),
        'actuators_sha256': digest(res.actuators),
        'commands_sha256': digest(res.commands),
        'final_state': [float(v) for v in res.x[-1]],
        'metrics': plain(headless_metrics(res, sc)) if sc.gnc is not None else None,
    }


def record_graph(scenario: str, sea: str, bag: Path) -> dict[str, object]:
    """The same record of an in-process node-graph run, read back from its bag at ``bag``, with a
    hash of every metric its analysis computes."""
    from auv_analysis.analysis import analyze
    from auv_bag.reader import read_bag
    from auv_config.scenario import load_scenario
    from auv_sim.launcher import RunOptions, run_in_process

    sc = load_scenario(scenario, sea=sea, seed=1)
    result = run_in_process(sc, RunOptions(scenario, sea, 1, 'lockstep', bag, True, quiet=True))
    truth = read_bag(bag)
    analysis = analyze(truth)
    return {
        'ok': result.ok,
        'steps': len(truth.truth.t),
        'truth_sha256': digest(truth.truth.values),
        'final_state': [float(v) for v in truth.truth.values[-1]],
        'metrics': plain(analysis.run),
        'analysis_sha256': _analysis_digest(analysis.metrics),
    }


def _analysis_digest(metrics: dict[str, Any]) -> str:
    """sha256 of an analysis's metrics as JSON, but for its ``bag`` section: the bag's path (a temporary
    directory) and its message counts (whether the plant's last status on its way down reaches
    the recorder is a race of the in-process shutdown)."""
    kept = {k: v for k, v in metrics.items() if k != 'bag'}
    return hashlib.sha256(json.dumps(plain(kept), sort_keys=True).encode()).hexdigest()


def main(argv: list[str]) -> int:
    """Rewrite the headless fixtures, or with ``--graph [SEA ...]`` the graph fixtures' runs (those
    in the seas named, all of them if none is)."""
    if argv[:1] == ['--graph']:
        import tempfile

        for path, runs in GRAPH.items():
            out = json.loads(path.read_text()) if argv[1:] and path.exists() else {}
            with tempfile.TemporaryDirectory() as tmp:
                for s, sea in runs:
                    if not argv[1:] or sea in argv[1:]:
                        out[f'{s}/{sea}'] = record_graph(s, sea, Path(tmp) / f'{s}-{sea}')
            path.write_text(json.dumps(out, indent=1, sort_keys=True) + '\n')
            print(f'wrote {path} ({len(out)} runs)')
        return 0
    for path, scenarios in HEADLESS.items():
        out = {f'{s}/{sea}': record(s, sea) for s in scenarios for sea in SEAS}
        path.write_text(json.dumps(out, indent=1, sort_keys=True) + '\n')
        print(f'wrote {path} ({len(out)} runs)')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
