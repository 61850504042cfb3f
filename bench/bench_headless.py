"""Headless throughput: integration steps per second and real-time factor, per sea.

Prints figures measured in this one run (machines here are noisy: compare ratios, not
absolute numbers across runs). Targets: ≥ 400x real time for the NPS AUV II with sensors, and
the gao2012_s_route closed loop ≥ 450x real time per core in every sea, with its EKF and with
dead reckoning (``bench_campaign.py`` gives the same routes per run and in campaigns).

The figures exclude numba's start-up (a first short run). The S-route runs with the compiled
kernels (``auv_dynamics.jit``): its whole route (best of three) with its EKF and with dead
reckoning, and its first ``SPAN`` s here
and, in a subprocess with ``NUMBA_DISABLE_JIT=1``, interpreted (the ratio). The compile time is
that of the first short run of a fresh process with an empty cache (``NUMBA_CACHE_DIR`` a new
directory), numba's start-up included; the start-up time that of a second fresh process, the
cache filled.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time

from auv_config.scenario import load_scenario
from auv_sim.headless import run_headless

SEAS = ('calm', 'current', 'waves')
#: the S-route navigated as the paper does, for the EKF's cost
DEAD_RECKONING = 'command_source.navigation={type: dead_reckoning}'
#: seconds of the S-route timed interpreted (and compiled, for the ratio)
SPAN = 60.0
_INTERPRETED = f'''
import json, time
from auv_config.scenario import load_scenario
from auv_sim.headless import run_headless
walls = {{}}
for sea in {SEAS!r}:
    sc = load_scenario('gao2012_s_route', sea=sea)
    start = time.perf_counter()
    run_headless(sc, duration={SPAN})
    walls[sea] = time.perf_counter() - start
print(json.dumps(walls))
'''
_FIRST_RUN = '''
import time
from auv_config.scenario import load_scenario
from auv_sim.headless import run_headless
sc = load_scenario('gao2012_s_route', sea='waves')
start = time.perf_counter()
run_headless(sc, duration=0.05)
print(time.perf_counter() - start)
'''


def _python(script: str, **env: str) -> str:
    return subprocess.run([sys.executable, '-c', script], check=True, capture_output=True, text=True,
                          env={**os.environ, **env}).stdout


def turning_circle() -> None:
    run_headless(load_scenario('turning_circle', sea='waves'), duration=1.0)   # numba started, the kernels loaded
    for sea in ('calm', 'current', 'waves', 'current+waves'):
        sc = load_scenario('turning_circle', sea=sea)
        start = time.perf_counter()
        res = run_headless(sc, duration=120.0)
        wall = time.perf_counter() - start
        steps = round(res.t[-1] / sc.timing.dt)
        print(f'headless turning_circle sea={sea:14s} dt={sc.timing.dt:g}s: {steps / wall:8.0f} steps/s, '
              f'{res.t[-1] / wall:6.1f}x real time')


def s_route() -> None:
    with tempfile.TemporaryDirectory() as cache:
        cold = float(_python(_FIRST_RUN, NUMBA_CACHE_DIR=cache))
        warm = float(_python(_FIRST_RUN, NUMBA_CACHE_DIR=cache))
    print(f'kernels: first run {cold:.1f} s with an empty cache (compiling), {warm:.2f} s from the cache '
          '(numba start-up included)')
    interpreted = json.loads(_python(_INTERPRETED, NUMBA_DISABLE_JIT='1'))
    for sea in SEAS:
        sc = load_scenario('gao2012_s_route', sea=sea)
        dead = load_scenario('gao2012_s_route', sea=sea, sets=(DEAD_RECKONING,))
        best = span = best_dr = float('inf')
        for _ in range(3):
            start = time.perf_counter()
            res = run_headless(sc)
            best = min(best, time.perf_counter() - start)
            start = time.perf_counter()
            run_headless(sc, duration=SPAN)
            span = min(span, time.perf_counter() - start)
            start = time.perf_counter()
            res_dr = run_headless(dead)
            best_dr = min(best_dr, time.perf_counter() - start)
        print(f'headless gao2012_s_route sea={sea:8s}: {res.t[-1] / best:6.0f}x real time compiled '
              f'({res.t[-1]:.0f} s sim in {best:.2f} s); first {SPAN:g} s: {SPAN / span:5.0f}x compiled, '
              f'{SPAN / interpreted[sea]:5.1f}x interpreted, ratio {interpreted[sea] / span:5.1f}; '
              f'with dead reckoning {res_dr.t[-1] / best_dr:6.0f}x (the EKF costs {best / res.t[-1] * 1e3:.2f} '
              f'against {best_dr / res_dr.t[-1] * 1e3:.2f} ms per sim second)')


def main() -> None:
    turning_circle()
    s_route()


if __name__ == '__main__':
    main()
