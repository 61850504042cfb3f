"""Node-graph real-time factor (sim s per wall s) in lockstep: multi-process and in-process.

Targets: multi-process ≥ 20x, in-process ≥ 50x at the default rates (20 Hz lockstep).
The multi-process figure is for the whole launcher run, start-up included. The in-process
run also samples its resident set size: flat memory means the same RSS a quarter of the
way through the run as at its end (the recorder's chunk buffer is bounded).
"""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from auv_config.scenario import load_scenario
from auv_sim.launcher import RunOptions, run_in_process


def _rss_mib() -> float:
    with open('/proc/self/statm') as f:
        return int(f.read().split()[1]) * os.sysconf('SC_PAGE_SIZE') / 2**20


def _sample_rss(samples: list[float], done: threading.Event) -> None:
    while not done.wait(0.25):
        samples.append(_rss_mib())


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        sc = load_scenario('turning_circle')
        samples: list[float] = []
        done = threading.Event()
        sampler = threading.Thread(target=_sample_rss, args=(samples, done))
        sampler.start()
        res = run_in_process(sc, RunOptions('turning_circle', None, None, 'lockstep', Path(tmp) / 'a', True,
                                            quiet=True))
        done.set()
        sampler.join()
        print(f'in-process    lockstep turning_circle: {res.real_time_factor:6.1f}x real time '
              f'({res.sim_time:.0f} s sim, stepping only); RSS {samples[len(samples) // 4]:.1f} MiB at 1/4, '
              f'{samples[-1]:.1f} MiB at the end')
        start = time.monotonic()
        subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'run', 'turning_circle', '--bag', str(Path(tmp) / 'b'),
                        '--quiet'], check=True, capture_output=True)
        wall = time.monotonic() - start
        print(f'multi-process lockstep turning_circle: {sc.open_loop.duration / wall:6.1f}x real time '
              f'({sc.open_loop.duration:.0f} s sim in {wall:.1f} s wall, start-up and shutdown included)')


if __name__ == '__main__':
    main()
