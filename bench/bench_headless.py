"""Headless throughput: integration steps per second and real-time factor, per sea.

Prints figures measured in this one run (machines here are noisy: compare ratios, not
absolute numbers across runs). Target: ≥ 400x real time for the NPS AUV II with sensors.
"""

from __future__ import annotations

import time

from auv_config.scenario import load_scenario
from auv_sim.headless import run_headless


def main() -> None:
    for sea in ('calm', 'current', 'waves', 'current+waves'):
        sc = load_scenario('turning_circle', sea=sea)
        start = time.perf_counter()
        res = run_headless(sc, duration=120.0)
        wall = time.perf_counter() - start
        steps = round(res.t[-1] / sc.timing.dt)
        print(f'headless turning_circle sea={sea:14s} dt={sc.timing.dt:g}s: {steps / wall:8.0f} steps/s, '
              f'{res.t[-1] / wall:6.1f}x real time')


if __name__ == '__main__':
    main()
