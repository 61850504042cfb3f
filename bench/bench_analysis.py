"""Bag analysis throughput: record the gao2012_s_route (in-process, lockstep), then time
reading + metrics (messages per second of the whole bag; target ≥ 100k/s) and the full
`auv-sim analyze` (metrics, seven figures, report). Ratios from this one run."""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

from auv_analysis.analysis import analyze
from auv_analysis.report import analyze_bag
from auv_bag.reader import read_bag
from auv_config.scenario import load_scenario
from auv_sim.launcher import RunOptions, run_in_process


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        bag = Path(tmp) / 's_route'
        run_in_process(load_scenario('gao2012_s_route'), RunOptions('gao2012_s_route', None, None, 'lockstep', bag,
                                                                    True, quiet=True))
        best = float('inf')
        for _ in range(3):
            start = time.perf_counter()
            record = read_bag(bag)
            analyze(record)
            best = min(best, time.perf_counter() - start)
        n = record.messages
        print(f'read + metrics, gao2012_s_route bag: {n} messages in {best:.2f} s = {n / best / 1000:.0f}k msg/s '
              f'(best of 3; target 100k/s)')
        start = time.perf_counter()
        report = analyze_bag(bag, Path(tmp) / 'analysis')
        print(f'auv-sim analyze (metrics, {len(report.figures)} figures, report): {time.perf_counter() - start:.2f} s')


if __name__ == '__main__':
    main()
