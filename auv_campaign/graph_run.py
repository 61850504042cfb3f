"""One campaign run as a lockstep node graph (``mode: graph``), flown as ``auv-sim run`` flies it.

The worker (a Dask worker's task thread) starts a launcher process of its own for the run
(``python -m auv_campaign.graph_run``, the job on its stdin), which flies it with
``auv_sim.launcher.run_multi_process``: the default composition (``launcher.DEFAULT_COMPOSE``),
the run's external nodes started from their commands, a ROS domain leased for the run
(``auv_ros.domains``: concurrent runs never share one) and a bag under the campaign's
``bags/<run_id>/``; it prints the launcher's ``RunResult`` as one JSON line. A process of its
own because the launcher needs a main thread (its stop signals) and because it must stop
however its worker ends:

* the launcher watches the worker (``auv_ros.process.LauncherWatch``: PR_SET_PDEATHSIG and
  polling) and sends itself SIGTERM when it is gone, even after ``kill -9``: the launcher then
  stops its nodes in order, and its nodes watch the launcher in turn, so no process is left;
* the worker sends it SIGTERM when the run's wall budget is spent (the row is *over_budget*),
  and kills it if it has not ended ``KILL_S`` later (its nodes then stop by themselves).

The worker then scores the bag (``score_bag``): the analysis of ``auv_analysis.analysis.analyze``
fed to the same ``auv_campaign.metrics.metrics_row`` as a headless run, so graph rows have the
headless rows' columns. The bag is deleted once scored unless the spec keeps it (``keep_bags``).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_analysis.analysis import analyze
from auv_bag.reader import read_bag
from auv_campaign.metrics import metrics_row
from auv_msgs_py.mission import Route
from auv_ros.process import LauncherWatch

#: seconds a launcher sent SIGTERM has to stop its nodes (their own stop takes up to 15 s each
#: group: ``launcher.stop_processes``) before it is killed
KILL_S = 45.0
#: what the launcher's child prints of its result (``auv_sim.launcher.RunResult``)
RESULT_FIELDS = ('ok', 'reason', 'sim_time')


@dataclass(frozen=True)
class GraphOptions:
    """Where a graph campaign's runs record their bags, and whether the bags stay once scored."""

    bags: str            # an absolute directory: <out>/bags
    keep: bool = False


@dataclass(frozen=True)
class GraphFlight:
    """What the launcher of one run said (``RESULT_FIELDS``), whether the worker stopped it for
    its wall budget, and where its bag is."""

    result: Mapping[str, Any]
    over_budget: bool
    bag: Path
    log: str      # the launcher's stderr, for a run that failed


def watch_parent(action: Callable[[], None]) -> None:
    """Call ``action`` (once, on a daemon thread) when this process's parent is gone."""
    watch = LauncherWatch(str(os.getppid()))

    def wait() -> None:
        while not watch.gone():
            time.sleep(0.5)
        action()

    threading.Thread(target=wait, name='parent-watch', daemon=True).start()


def fly(scenario: str, sea: str, seed: int, sets: tuple[str, ...], wall_budget: float,
        graph: GraphOptions, run_id: str) -> GraphFlight:
    """Fly one run in a launcher process of its own into ``<bags>/<run_id>``; see the module docstring."""
    bag = Path(graph.bags) / run_id
    shutil.rmtree(bag, ignore_errors=True)   # what a killed attempt at this run left: never a recorded row's
    bag.parent.mkdir(parents=True, exist_ok=True)
    job = json.dumps({'scenario': scenario, 'sea': sea, 'seed': seed, 'sets': list(sets), 'bag': str(bag)})
    proc = subprocess.Popen([sys.executable, '-m', 'auv_campaign.graph_run'], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    over_budget = False
    try:
        try:
            out, err = proc.communicate(job, timeout=wall_budget)
        except subprocess.TimeoutExpired:
            over_budget = True
            proc.send_signal(signal.SIGTERM)
            try:
                out, err = proc.communicate(timeout=KILL_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                out, err = proc.communicate()
    finally:
        if proc.poll() is None:   # this thread was interrupted: the launcher must not outlive its run
            proc.kill()
            proc.wait()
    lines = out.strip().splitlines()
    try:
        result = json.loads(lines[-1]) if lines else {}
    except ValueError:
        result = {}
    return GraphFlight(result, over_budget, bag, err)


def outcome(flight: GraphFlight, wall_budget: float) -> tuple[str, str]:
    """(outcome, reason) of a graph run, in the headless rows' terms (``auv_campaign.worker.OUTCOMES``):
    a completed mission is *complete*; a mission aborted or a plant stopped (its time limit, a
    broach) *aborted*; stopped for its wall budget *over_budget*; anything else (a node that died,
    a stall, a launcher that printed no result) *failed*."""
    r = flight.result
    sim = float(r.get('sim_time') or 0.0)
    if flight.over_budget:
        return 'over_budget', f'over its wall budget of {wall_budget:g} s after {sim:.1f} s of sim time'
    if not r:
        tail = ' | '.join(flight.log.strip().splitlines()[-5:])
        return 'failed', f'the launcher printed no result: {tail}'
    if r['ok']:
        return 'complete', ''
    reason = str(r['reason'])
    return ('aborted' if reason.startswith(('mission aborted', 'plant stopped')) else 'failed'), reason


def score_bag(bag: Path, route: Route, joints: tuple[str, ...]) -> tuple[dict[str, float], float]:
    """The metrics columns of a run's bag (none without closed-loop metrics) and its sim time (the
    truth's span): the analysis of the bag, pooled by ``metrics_row`` as a headless run's; each
    joint's saturation fractions are the limiter's last status (4 decimals on the wire)."""
    record = read_bag(bag)
    sim = float(record.truth.t[-1] - record.truth.t[0]) if record.truth is not None and len(record.truth.t) else 0.0
    analysis = analyze(record)
    if analysis.run is None:
        return {}, sim
    actuators = analysis.metrics.get('actuators', {})
    saturation = {j: (actuators.get(j, {}).get('amplitude_fraction', math.nan),
                      actuators.get(j, {}).get('rate_fraction', math.nan)) for j in joints}
    return metrics_row(analysis.run, analysis.tracking, route, saturation), sim


def main() -> int:
    """The launcher process of one run: the job (JSON on stdin) flown by ``run_multi_process``,
    its result printed as one JSON line; SIGTERM to itself when its worker is gone."""
    watch_parent(lambda: os.kill(os.getpid(), signal.SIGTERM))
    job = json.loads(sys.stdin.read())
    from auv_config.scenario import load_scenario
    from auv_sim.launcher import RunOptions, run_multi_process

    scenario = load_scenario(job['scenario'], sea=job['sea'], seed=job['seed'], sets=job['sets'])
    opts = RunOptions(job['scenario'], job['sea'], job['seed'], 'lockstep', Path(job['bag']), quiet=True,
                      sets=tuple(job['sets']))
    result = run_multi_process(scenario, opts, out=sys.stderr)
    print(json.dumps({k: getattr(result, k) for k in RESULT_FIELDS}), flush=True)
    return 0


if __name__ == '__main__':
    raise SystemExit(main())
