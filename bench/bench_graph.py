"""Node-graph real-time factor (sim s per wall s) in lockstep: multi-process and in-process.

Targets: the S-route multi-process ≥ 20x, also with a heading controller of one's own in a
process of its own (``examples/pd_heading_controller.py``, the rest composed), the turning circle
in-process ≥ 50x, at the default rates (20 Hz lockstep). The S-route runs five ways in one go, so
that the ratios hold on a noisy machine: one process per node (``--compose none``), the loop in
one process and the recorder in another (``--compose loop``), the default grouping (every node in
one process: ``launcher.DEFAULT_COMPOSE``), the default grouping with the outside heading node, and
in-process; a multi-process figure is the launcher's (start-up of the node processes included, as
the CLI prints it). The in-process turning circle also
samples its resident set size: flat memory means the same RSS a quarter of the way through the
run as at its end (the recorder's chunk buffer is bounded).
"""

from __future__ import annotations

import os
import sys
import tempfile
import threading
from pathlib import Path

from auv_config.external import external_set
from auv_config.scenario import load_scenario
from auv_sim.launcher import DEFAULT_COMPOSE, RunOptions, RunResult, run_in_process, run_multi_process


def _rss_mib() -> float:
    with open('/proc/self/statm') as f:
        return int(f.read().split()[1]) * os.sysconf('SC_PAGE_SIZE') / 2**20


def _sample_rss(samples: list[float], done: threading.Event) -> None:
    while not done.wait(0.25):
        samples.append(_rss_mib())


def _turning_circle_in_process(tmp: Path) -> None:
    sc = load_scenario('turning_circle')
    samples: list[float] = []
    done = threading.Event()
    sampler = threading.Thread(target=_sample_rss, args=(samples, done))
    sampler.start()
    res = run_in_process(sc, RunOptions('turning_circle', None, None, 'lockstep', tmp / 'tc', True, quiet=True))
    done.set()
    sampler.join()
    print(f'in-process    lockstep turning_circle: {res.real_time_factor:6.1f}x real time '
          f'({res.sim_time:.0f} s sim, stepping only); RSS {samples[len(samples) // 4]:.1f} MiB at 1/4, '
          f'{samples[-1]:.1f} MiB at the end')


#: the example heading controller, started as a node of one's own
OWN_HEADING = external_set(f'heading_controller={sys.executable} '
                           f'{Path(__file__).resolve().parents[1] / "examples" / "pd_heading_controller.py"}')


def _s_route(tmp: Path) -> None:
    name = 'gao2012_s_route'
    layouts: dict[str, tuple[tuple[str, ...] | None, tuple[str, ...]]] = {
        'one process per node': (('none',), ()),
        'recorder apart (loop)': (('loop',), ()),
        f'default ({", ".join(DEFAULT_COMPOSE)})': (DEFAULT_COMPOSE, ()),
        'own heading node + default': (DEFAULT_COMPOSE, (OWN_HEADING,)),
        'in-process': (None, ())}
    results: dict[str, RunResult] = {}
    for i, (label, (compose, sets)) in enumerate(layouts.items()):
        bag = tmp / f'route{i}'
        sc = load_scenario(name, sea='calm', sets=sets)
        if compose is None:
            results[label] = run_in_process(sc, RunOptions(name, 'calm', None, 'lockstep', bag, True, quiet=True))
        else:
            results[label] = run_multi_process(sc, RunOptions(name, 'calm', None, 'lockstep', bag, quiet=True,
                                                              compose=compose, sets=sets))
        assert results[label].ok, results[label].reason
    base = next(iter(results.values())).real_time_factor
    for label, res in results.items():
        print(f'{name} calm, {label:28s}: {res.real_time_factor:6.1f}x real time '
              f'({res.sim_time:.0f} s sim in {res.wall_time:.1f} s wall), {res.real_time_factor / base:4.2f}x '
              f'one process per node')


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        _turning_circle_in_process(Path(tmp))
        _s_route(Path(tmp))


if __name__ == '__main__':
    main()
