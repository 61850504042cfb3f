"""One campaign run on a worker: load the scenario as ``auv-sim run`` would with the run's
``--set`` arguments, fly it headless (``auv_sim.headless``, the node graph's cores) or, in a
``mode: graph`` campaign, as a lockstep node graph (``auv_campaign.graph_run``), and return its
row (the same columns either way). Whatever happens, a row comes back: a run that raises (a plant that diverged, a NaN
state) is *failed* with the exception's text, one cut short by the mission (a silent sensor, a
broach) is *aborted* with the reason, one that took longer than its wall budget is *over_budget*.
"""

from __future__ import annotations

import json
import math
import shutil
import time
import traceback
from dataclasses import replace
from typing import Any

import numpy as np

from auv_analysis.trace import RunMetrics
from auv_analysis.tracking_metrics import tracking_metrics
from auv_bag.recover import bag_state
from auv_campaign.graph_run import GraphOptions, fly, outcome, score_bag
from auv_campaign.metrics import metrics_row
from auv_campaign.runs import RunSpec
from auv_config.scenario import Scenario, load_scenario
from auv_msgs_py.state import HORIZONTAL
from auv_msgs_py.types import MODE_NAMES, Mode
from auv_sim.headless import HeadlessResult, headless_metrics, run_headless

#: outcomes of a run, in the order reports list them
OUTCOMES = ('complete', 'aborted', 'over_budget', 'failed')
#: the controller column of a plane whose node is one's own (``external``)
EXTERNAL = 'external'
#: how many loaded scenarios a worker keeps (a campaign's variants × seas × grid points)
LOADED_MAX = 64

#: the scenarios this worker process has loaded, by (scenario, sea, sets): loading reads and
#: validates the YAML of the scenario, its vehicle, sensors and sea (~50 ms), and the seeds of
#: a campaign share one load (the seed is a field of the frozen scenario, used only by the run)
_loaded: dict[tuple[str, str, tuple[str, ...]], Scenario] = {}


def forget_scenarios() -> None:
    """Drop the loaded scenarios (a campaign starts: its files may have changed since the last)."""
    _loaded.clear()


def run_scenario(run: RunSpec) -> Scenario:
    """The scenario of ``run``, as ``load_scenario`` gives it, loaded once per worker for all its seeds."""
    key = (run.scenario, run.sea, run.sets)
    scenario = _loaded.get(key)
    if scenario is None:
        scenario = load_scenario(run.scenario, sea=run.sea, sets=run.sets)
        if len(_loaded) >= LOADED_MAX:
            del _loaded[next(iter(_loaded))]
        _loaded[key] = scenario
    # as loaded with the seed given: the file's own seed is not read
    return replace(scenario, seed=run.seed, readings={k: v for k, v in scenario.readings.items() if k != 'seed'})


def identity(run: RunSpec, campaign: str) -> dict[str, Any]:
    """The columns that say which run a row is."""
    return {
        'run_id': run.run_id, 'campaign': campaign, 'scenario': run.scenario, 'sea': run.sea, 'seed': run.seed,
        'swap': f'{run.swap[0]}:{run.swap[1]}' if run.swap is not None else '',
        'sets': json.dumps(list(run.sets)), 'parameters': json.dumps(dict(run.parameters)),
        'model_error': json.dumps(dict(run.factors)),
        # a grid value that is a mapping or a list (a whole section) is a column of its JSON
        **{f'param.{k}': json.dumps(v) if isinstance(v, dict | list) else v for k, v in run.parameters.items()},
        **{f'error.{k}': v for k, v in run.factors.items()},
    }


def execute(run: RunSpec, campaign: str, graph: GraphOptions | None = None) -> dict[str, Any]:
    """Fly ``run`` and return its row (never raises for a run that goes wrong): headless, or with
    ``graph`` as a lockstep node graph scored from its bag (``auv_campaign.graph_run``)."""
    row = identity(run, campaign)
    start = time.monotonic()
    try:
        scenario = run_scenario(run)
        gnc = scenario.gnc
        row['vehicle'] = scenario.vehicle.name
        row['guidance'] = gnc.guidance.type if gnc is not None else ''
        for plane in ('heading', 'depth', 'speed'):
            row[f'{plane}_controller'] = (EXTERNAL if f'{plane}_controller' in scenario.external else
                                          gnc.controllers[plane].type if gnc and plane in gnc.controllers else '')
        if graph is None:
            _headless(run, scenario, row, start)
        else:
            _graph(run, scenario, graph, row, start)
    except Exception as exc:   # a run's failure, whatever the law raised, is a row, not the campaign's end
        row.update(outcome='failed', reason=f'{type(exc).__name__}: {exc}', traceback=traceback.format_exc(),
                   wall_time=time.monotonic() - start)
    return row


def _timing(row: dict[str, Any], start: float, sim: float) -> None:
    wall = time.monotonic() - start
    row.update(wall_time=wall, sim_time=sim, real_time_factor=sim / wall if wall > 0 else math.nan)


def _headless(run: RunSpec, scenario: Scenario, row: dict[str, Any], start: float) -> None:
    """The columns of a headless run."""
    gnc = scenario.gnc
    res = run_headless(scenario, wall_budget=run.wall_budget)
    sim = float(res.t[-1] - res.t[0]) if len(res.t) else 0.0
    _timing(row, start, sim)
    if res.over_budget:
        row.update(outcome='over_budget', reason=f'over its wall budget of {run.wall_budget:g} s '
                                                 f'after {sim:.1f} s of sim time')
    elif res.complete:
        row.update(outcome='complete', reason='')
    else:
        row.update(outcome='aborted', reason=res.aborted or 'the mission did not complete within its duration')
    g = res.loop.guidance if res.loop is not None else None
    if gnc is not None and g is not None and len(g) > 1:
        row.update(headless_row(res, scenario, headless_metrics(res, scenario)))


def headless_row(res: HeadlessResult, scenario: Scenario, metrics: RunMetrics) -> dict[str, float]:
    """The metrics columns of a closed-loop headless run with its end-of-run ``metrics``: those and
    the trajectory tracking of its TRACK steps pooled by ``metrics_row``, with the limiter's saturation."""
    assert res.loop is not None and scenario.gnc is not None
    g = res.loop.guidance
    m = len(g)
    tracked = (tracking_metrics(res.t[:m], res.x[:m, HORIZONTAL], g['reference'], {}, None)
               if np.any(g['mode'] == MODE_NAMES.index(Mode.TRACK)) else None)
    saturation = {j: (s.amplitude_fraction, s.rate_fraction)
                  for j, s in zip(scenario.vehicle.actuator_names, res.limiter.stats, strict=True)}
    return metrics_row(metrics, tracked, scenario.gnc.route.route, saturation)


def _graph(run: RunSpec, scenario: Scenario, graph: GraphOptions, row: dict[str, Any], start: float) -> None:
    """The columns of a graph run: its launcher's outcome, the sim time and metrics of its bag."""
    flight = fly(run.scenario, run.sea, run.seed, run.sets, run.wall_budget, graph, run.run_id)
    try:
        row['outcome'], row['reason'] = outcome(flight, run.wall_budget)
        _timing(row, start, float(flight.result.get('sim_time') or 0.0))
        if scenario.gnc is not None and bag_state(flight.bag) == 'ok':
            metrics, sim = score_bag(flight.bag, scenario.gnc.route.route, scenario.vehicle.actuator_names)
            row.update(metrics, sim_time=sim, real_time_factor=sim / row['wall_time'])
    finally:
        if not graph.keep:
            shutil.rmtree(flight.bag, ignore_errors=True)
