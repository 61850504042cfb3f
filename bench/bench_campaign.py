"""Campaign throughput: Gao S-route runs (seeds × calm/current/waves) on the embedded Dask cluster.

Prints, measured in this one run: the wall time of the campaign, runs per minute, the aggregate
real-time factor (sim seconds of every worker per wall second), the mean per-run real-time
factor on a worker, the ratio of the two (the cluster's parallel efficiency times the workers),
and the wall time 1000 such runs would take at this rate. Target: 1000 runs in ≤ 15 min on a
2-core machine. ``--runs 1000`` flies the full thousand.
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

import pyarrow.parquet as pq

from auv_campaign.engine import run_campaign
from auv_campaign.spec import parse_spec


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument('--runs', type=int, default=60, help='runs in all (a multiple of 3: the seas)')
    p.add_argument('--workers', type=int, default=os.cpu_count())
    args = p.parse_args()
    spec = parse_spec({'name': 'bench', 'scenarios': ['gao2012_s_route'], 'seas': ['calm', 'current', 'waves'],
                       'seeds': {'first': 1, 'count': max(1, args.runs // 3)}}, 'bench')
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        summary = run_campaign(spec, Path(tmp), workers=args.workers, progress=False)
        wall = time.perf_counter() - start
        rows = pq.read_table(Path(tmp) / 'results.parquet').to_pylist()
    per_run = sum(r['real_time_factor'] for r in rows) / len(rows)
    aggregate = summary.sim_time / wall
    print(f'campaign {len(rows)} S-route runs on {args.workers} workers: {wall:.1f} s wall '
          f'(cluster start-up included), {60.0 * len(rows) / wall:.1f} runs/min')
    print(f'  aggregate {aggregate:.0f}x real time; per run on a worker {per_run:.0f}x; '
          f'aggregate / per-run = {aggregate / per_run:.2f} (of {args.workers} workers)')
    print('  outcomes: ' + ', '.join(f'{o} {sum(r["outcome"] == o for r in rows)}'
                                      for o in sorted({r["outcome"] for r in rows})))
    print(f'  1000 runs at this rate: {1000 * wall / len(rows) / 60:.1f} min (target <= 15 min)')


if __name__ == '__main__':
    main()
