"""Headless runner: the same cores as the node graph, stepped in a plain loop without ROS.

It reproduces lockstep exactly: at step k the sensors are sampled, the command source (the
open-loop table, or the closed-loop pipeline of ``auv_pipeline``, built by the same
functions the nodes use) answers t_k, the limiter
limits it, and the world holds the result over [t_k, t_{k+1}). The run ends when the
source is done (table duration, last waypoint) or at the time limit. Results are stored in
arrays preallocated for the whole run.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from auv_analysis.trace import ClosedLoopTrace, RunMetrics, closed_loop_trace, trace_metrics
from auv_bag.series import RecordSeries, Series
from auv_config.gnc import build_closed_loop, build_command
from auv_config.scenario import Scenario
from auv_config.world import world_config
from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.errors import BroachError
from auv_dynamics.world import World
from auv_msgs_py.state import SIZE
from auv_msgs_py.types import GuidanceOutput

#: control steps between two looks at the wall clock (a run's wall budget)
BUDGET_CHECK = 100


@dataclass(frozen=True)
class ClosedLoopRecord:
    """The closed loop's record of every guided control step (every step but the one that completes
    the mission, which has no guidance output — as in a bag): the estimate, as /nav/odom carries
    it (the 12-state view, then the horizontal position covariance P_NN, P_NE, P_EE in m², zero for
    a navigator without one), the guidance output and, per plane whose law publishes one, its
    diagnostics (a sliding surface or an adaptive law's state) — the series a bag of the run holds."""

    nav: Series
    guidance: RecordSeries[GuidanceOutput]
    diagnostics: dict[str, RecordSeries[Any]]


@dataclass(frozen=True)
class HeadlessResult:
    """Truth at every control step: t (s), x (12-state NED/FRD), actuators, commands; the
    run ends early when the mission completes or is aborted, when the hull broaches, or when it
    has taken longer than its wall budget (``over_budget``)."""

    t: np.ndarray
    x: np.ndarray
    actuators: np.ndarray
    commands: np.ndarray
    limiter: SaturationRateLimiter
    complete: bool
    loop: ClosedLoopRecord | None
    aborted: str | None = None   # why the run was cut short (a silent sensor, the budget spent, a broach)
    over_budget: bool = False


def run_headless(scenario: Scenario, duration: float | None = None, wall_budget: float | None = None) -> HeadlessResult:
    """Run ``scenario`` until its source is done (or for ``duration`` s of sim time, or until
    ``wall_budget`` s of wall time are spent: checked every ``BUDGET_CHECK`` control steps)."""
    deadline = time.monotonic() + wall_budget if wall_budget is not None else math.inf
    world = World(world_config(scenario))
    table = scenario.open_loop
    gnc = scenario.gnc
    loop = build_closed_loop(gnc, scenario.context, scenario.sensors) if gnc is not None else None
    limit = loop.command if loop is not None else build_command(None, scenario.context)
    end = min(duration if duration is not None else scenario.duration, scenario.time_limit)
    steps = round(end / scenario.timing.control_period)
    n_act = len(scenario.vehicle.actuators)
    t = np.empty(steps + 1)
    x = np.empty((steps + 1, SIZE))   # the 6-DOF view of the state
    act = np.empty((steps + 1, n_act))
    cmd = np.full((steps + 1, n_act), np.nan)
    nav = np.zeros((steps + 1, SIZE + 3))
    guidance: RecordSeries[GuidanceOutput] = RecordSeries(GuidanceOutput, steps + 1)
    diagnostics: dict[str, RecordSeries[Any]] = {}
    navigator = loop.navigation.navigator if loop is not None else None
    covariance = None   # the navigator's horizontal position covariance, if it keeps one
    if navigator is not None and navigator.position_covariance() is not None:
        covariance = navigator.position_covariance
    complete = False
    aborted: str | None = None
    over_budget = False
    mission_over = False   # the closed loop ended it (its last step has no guidance output)
    plant = world.plant
    k = 0
    for k in range(steps + 1):
        tk = world.time
        t[k] = tk
        view = plant.view()
        x[k] = view
        act[k] = plant.actuators.values
        sample = world.sample_sensors()
        if loop is not None:
            sample['truth'] = view
            out = loop.step(tk, sample)
            g = out.guidance
            if g is None:
                complete = out.aborted is None
                aborted = out.aborted
                mission_over = True
                break
            nav[k, :SIZE] = out.nav
            if covariance is not None:
                nav[k, SIZE:] = covariance()
            guidance.append(tk, g)
            for plane, law_out in out.outputs.items():
                if law_out.diagnostics is not None:
                    if plane not in diagnostics:   # sized for the whole run: no per-step growth
                        diagnostics[plane] = RecordSeries(type(law_out.diagnostics), steps + 1)
                    diagnostics[plane].append(tk, law_out.diagnostics)
            command = out.command
        else:
            assert table is not None
            if table.complete(tk):
                complete = True
                break
            command = limit(tk, list(table.command_at(tk)))
        cmd[k] = command
        if k < steps:
            try:
                world.step(command)
            except BroachError as exc:
                aborted = f'plant: {exc}'
                break
        if k % BUDGET_CHECK == 0 and time.monotonic() > deadline:
            over_budget = True
            break
    n = k + 1
    record = None
    if loop is not None:
        m = k if mission_over else n
        record = ClosedLoopRecord(Series(t[:m], nav[:m]), guidance, diagnostics)
    return HeadlessResult(t[:n], x[:n], act[:n], cmd[:n], limit.limiter, complete, record, aborted, over_budget)


def headless_trace(res: HeadlessResult) -> ClosedLoopTrace:
    """The metrics trace of a closed-loop headless run (the same as read from its bag)."""
    assert res.loop is not None
    return closed_loop_trace(Series(res.t, res.x), res.loop.nav, res.loop.guidance, res.complete)


def headless_metrics(res: HeadlessResult, scenario: Scenario) -> RunMetrics:
    """Route and depth metrics of a closed-loop headless run (the same as of its bag)."""
    assert scenario.gnc is not None
    gnc = scenario.gnc
    return trace_metrics(headless_trace(res), gnc.route.route, gnc.depth_profile)
