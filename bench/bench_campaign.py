"""S-route throughput for campaigns: the shipped configuration (tactical suite, EKF with USBL) and
the paper's dead reckoning, each per run in this one process and as a 60-run campaign (20 seeds ×
calm/current/waves) on the embedded Dask cluster, with the campaign's extrapolation to 1000 runs;
and, given a checkout of Fossen's PythonVehicleSimulator (``PVS_SRC=/path/to/it``), its REMUS 100
depth-and-heading autopilot timed in the same sitting, as a ratio per simulated second.

"Alone" flies the campaign's own task (``auv_campaign.worker.execute``: the scenario loaded once,
the run, its metrics row) for seeds 1-2 in every sea, one after the other in this process, before
and after the campaign; the campaign's scaling is its aggregate rate over the workers' count
times that, over the whole campaign and at its steady rate. Targets: 1000
shipped runs in ≤ 10 min on 2 cores, scaling ≥ 0.85, the shipped S-route ≥ 20x PVS per simulated
second. 1000 runs: the campaign's time to its first row, 999 more at its steady rate (first to
last row) and its tail after the last. Figures are of this one run (the machines are noisy:
compare figures of one run).

Writes ``results/bench/s-route.md`` (embedded in docs/benchmarks.md) and prints it.

    .venv/bin/python bench/bench_campaign.py [--runs 60] [--workers 2]
    PVS_SRC=~/PythonVehicleSimulator .venv/bin/python bench/bench_campaign.py
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pyarrow.parquet as pq

from auv_campaign.engine import run_campaign
from auv_campaign.runs import RunSpec
from auv_campaign.spec import parse_spec
from auv_campaign.worker import execute

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / 'results' / 'bench' / 's-route.md'
SEAS = ('calm', 'current', 'waves')
#: configuration → its ``command_source.navigation`` (None: the scenario's own, the shipped EKF)
CONFIGS: dict[str, dict[str, object] | None] = {'shipped (EKF + USBL)': None,
                                                'dead reckoning': {'type': 'dead_reckoning'}}
#: seeds flown alone per sea
ALONE_SEEDS = (1, 2)
#: PythonVehicleSimulator's main.py defaults: 0.02 s steps, 10000 of them
PVS_STEP, PVS_STEPS = 0.02, 10000
_PVS = '''
import sys, time
sys.path.insert(0, sys.argv[1])
from python_vehicle_simulator.lib import simulate
from python_vehicle_simulator.vehicles import remus100
vehicle = remus100('depthHeadingAutopilot', 30, 50, 1525, 0.5, 170)
start = time.perf_counter()
simulate({steps}, {step}, vehicle)
print(time.perf_counter() - start)
'''


def _sets(navigation: dict[str, object] | None) -> tuple[str, ...]:
    return () if navigation is None else (f'command_source.navigation={json.dumps(navigation)}',)


def alone(navigation: dict[str, object] | None) -> tuple[float, float]:
    """(sim s, wall s) of the campaign's task flown for ``ALONE_SEEDS`` in every sea, here."""
    execute(RunSpec('gao2012_s_route', 'calm', 1, ('duration=5.0', *_sets(navigation))), 'bench')  # kernels loaded
    sim = wall = 0.0
    for sea in SEAS:
        for seed in ALONE_SEEDS:
            start = time.perf_counter()
            row = execute(RunSpec('gao2012_s_route', sea, seed, _sets(navigation)), 'bench')
            wall += time.perf_counter() - start
            sim += row['sim_time']
    return sim, wall


def campaign(navigation: dict[str, object] | None, runs: int, workers: int) -> dict[str, float]:
    """The campaign's wall time, sim time, rows and mean per-run real-time factor."""
    spec: dict[str, object] = {'name': 'bench', 'scenarios': ['gao2012_s_route'], 'seas': list(SEAS),
                               'seeds': {'first': 1, 'count': max(1, runs // len(SEAS))}}
    if navigation is not None:
        spec['grid'] = {'command_source.navigation': [navigation]}
    arrivals: list[float] = []
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        summary = run_campaign(parse_spec(spec, 'bench'), Path(tmp), workers=workers, progress=False,
                               on_row=lambda _: arrivals.append(time.perf_counter() - start))
        wall = time.perf_counter() - start
        rows = pq.read_table(Path(tmp) / 'results.parquet').to_pylist()
    complete = sum(r['outcome'] == 'complete' for r in rows)
    # the steady rate: rows from the first to the last arrival (the cluster's start-up and the
    # last runs' tail, when a worker may have nothing left, are a campaign's fixed cost)
    steady = (len(arrivals) - 1) / (arrivals[-1] - arrivals[0])
    return {'wall': wall, 'sim': summary.sim_time, 'rows': len(rows), 'complete': complete,
            'per_run': sum(r['real_time_factor'] for r in rows) / len(rows),
            'steady': steady * summary.sim_time / len(rows),   # sim s per wall s at the steady rate
            'thousand': arrivals[0] + 999 / steady + (wall - arrivals[-1])}


def pvs(src: str) -> float:
    """Wall seconds of PVS's REMUS 100 autopilot over PVS_STEPS steps (a fresh process)."""
    script = _PVS.format(steps=PVS_STEPS, step=PVS_STEP)
    out = subprocess.run([sys.executable, '-c', script, str(Path(src).expanduser() / 'src')], check=True,
                         capture_output=True, text=True, env={**os.environ, 'MPLBACKEND': 'Agg'}).stdout
    return float(out.strip().splitlines()[-1])


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--runs', type=int, default=60, help='campaign runs (a multiple of 3: the seas)')
    p.add_argument('--workers', type=int, default=os.cpu_count() or 1)
    args = p.parse_args()
    lines = [f'One run of `bench/bench_campaign.py` ({os.cpu_count()} cores, {args.workers} workers, '
             f'{args.runs}-run campaigns: seeds 1-{args.runs // len(SEAS)} × {"/".join(SEAS)}; alone: the same '
             f'task for seeds {ALONE_SEEDS[0]}-{ALONE_SEEDS[-1]} in every sea, in one process, before and after).', '',
             '| S-route | alone: per run, ms per sim s | campaign: wall, runs/min | aggregate | per run on a worker '
             '| scaling: aggregate / (workers × alone), whole / steady | 1000 runs (its start-up, its steady rate) |',
             '|---|---|---|---|---|---|---|']
    shipped_ms = None
    for name, navigation in CONFIGS.items():
        before = alone(navigation)
        c = campaign(navigation, args.runs, args.workers)
        after = alone(navigation)   # before and after: the machine's speed drifts within minutes
        sim, wall = before[0] + after[0], before[1] + after[1]
        aggregate = c['sim'] / c['wall']
        scaling = aggregate / (args.workers * sim / wall)
        steady = c['steady'] / (args.workers * sim / wall)
        ms = 1e3 * wall / sim
        shipped_ms = shipped_ms if shipped_ms is not None else ms
        lines.append(f'| {name} | {sim / wall:.0f}x, {ms:.2f} | {c["wall"]:.1f} s, {60.0 * c["rows"] / c["wall"]:.1f} '
                     f'({c["complete"]}/{c["rows"]} complete) | {aggregate:.0f}x | {c["per_run"]:.0f}x | '
                     f'{scaling:.2f} / {steady:.2f} | {c["thousand"] / 60.0:.1f} min |')
    src = os.environ.get('PVS_SRC')
    lines.append('')
    if src:
        pvs_wall = pvs(src)
        pvs_ms = 1e3 * pvs_wall / (PVS_STEP * PVS_STEPS)
        lines.append(f'PythonVehicleSimulator REMUS 100 depth-and-heading autopilot ({PVS_STEPS} steps of '
                     f'{PVS_STEP:g} s, its main.py): {pvs_ms:.2f} ms per sim s ({1e3 / pvs_ms:.0f}x real time); '
                     f'the shipped S-route, alone, is {pvs_ms / shipped_ms:.1f}x faster per simulated second.')
    else:
        lines.append('PythonVehicleSimulator: not timed (set PVS_SRC to a checkout of it).')
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text('\n'.join(lines) + '\n')
    print('\n'.join(lines))


if __name__ == '__main__':
    main()
