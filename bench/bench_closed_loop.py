"""Closed-loop scenarios' real-time factors: headless, in-process lockstep, multi-process launcher.

    python bench/bench_closed_loop.py [SCENARIO ...]   (default: gao2012_s_route gao2012_3d)

Targets: gao2012_s_route headless ≥ 400x, in-process ≥ 50x, multi-process ≥ 20x for the whole
launcher run (start-up and shutdown included); gao2012_3d is reported the same way. Ratios
from this one run; the machines are noisy.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

from auv_config.scenario import load_scenario
from auv_sim.headless import run_headless
from auv_sim.launcher import RunOptions, run_in_process


def bench(name: str) -> None:
    sc = load_scenario(name)
    start = time.perf_counter()
    res = run_headless(sc)
    wall = time.perf_counter() - start
    sim = res.t[-1]
    print(f'headless      {name}: {sim / wall:6.1f}x real time ({sim:.0f} s sim in {wall:.1f} s)')
    with tempfile.TemporaryDirectory() as tmp:
        r = run_in_process(sc, RunOptions(name, None, None, 'lockstep', Path(tmp) / 'a', True, quiet=True))
        print(f'in-process    {name}: {r.real_time_factor:6.1f}x real time (stepping only, {len(sc.nodes)} nodes)')
        start = time.monotonic()
        subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'run', name, '--bag', str(Path(tmp) / 'b'), '--quiet'],
                       check=True, capture_output=True)
        wall = time.monotonic() - start
        print(f'multi-process {name}: {sim / wall:6.1f}x real time ({sim:.0f} s sim in {wall:.1f} s wall, '
              f'start-up and shutdown included)')


def main() -> None:
    for name in sys.argv[1:] or ('gao2012_s_route', 'gao2012_3d'):
        bench(name)


if __name__ == '__main__':
    main()
