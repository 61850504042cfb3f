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

import numpy as np

from auv_analysis.trace import ClosedLoopTrace, RunMetrics, trace_metrics
from auv_config.gnc import build_closed_loop, build_command
from auv_config.scenario import Scenario
from auv_config.world import world_config
from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.errors import BroachError
from auv_dynamics.world import World
from auv_msgs_py.types import MODE_NAMES, AdaptiveState, SlidingState

#: control steps between two looks at the wall clock (a run's wall budget)
BUDGET_CHECK = 100
#: guidance mode → its code in ``GuidanceTrace.mode``
_MODE_CODES = {name: code for code, name in enumerate(MODE_NAMES)}


@dataclass(frozen=True)
class GuidanceTrace:
    """Closed-loop extras per guided control step (every step but the one that completes
    the mission, which has no guidance output — as in a bag): estimate, active waypoint,
    mode code (index in ``MODE_NAMES``), along-track distance and depth reference (m), desired
    heading and pitch (rad) and speed (m/s, NaN where none), the guidance's reference point (N, E:
    the look-ahead or path point, or a trajectory's p_d), the depth law's sliding state
    [σ, φ, δ_eq, feasible] (NaN rows for a law without one), per plane with an adaptive law its
    parameter estimates (one row per step), and the navigator's horizontal position covariance
    (P_NN, P_NE, P_EE), m² (NaN rows for one without)."""

    nav: np.ndarray
    waypoint: np.ndarray
    mode: np.ndarray
    along: np.ndarray
    depth_reference: np.ndarray
    desired_heading: np.ndarray
    desired_pitch: np.ndarray
    desired_speed: np.ndarray
    reference: np.ndarray
    sliding: np.ndarray
    estimates: dict[str, np.ndarray]
    reached_at: tuple[int, ...]
    nav_covariance: np.ndarray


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
    guidance: GuidanceTrace | None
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
    x = np.empty((steps + 1, 12))   # the 6-DOF view of the state
    act = np.empty((steps + 1, n_act))
    cmd = np.full((steps + 1, n_act), np.nan)
    nav = np.empty((steps + 1, 12))
    waypoint = np.zeros(steps + 1, dtype=np.int32)
    mode = np.zeros(steps + 1, dtype=np.int8)
    along = np.empty(steps + 1)
    depth_ref = np.empty(steps + 1)
    desired = np.empty(steps + 1)
    pitch_ref = np.empty(steps + 1)
    speed_ref = np.empty(steps + 1)
    reference = np.empty((steps + 1, 2))
    sliding = np.full((steps + 1, 4), np.nan)
    nav_cov = np.full((steps + 1, 3), np.nan)
    navigator = loop.navigation.navigator if loop is not None else None
    has_cov = navigator is not None and navigator.position_covariance() is not None
    estimates: dict[str, np.ndarray] = {}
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
            nav[k] = out.nav
            if has_cov:
                nav_cov[k] = navigator.position_covariance()  # type: ignore[union-attr]
            waypoint[k] = g.waypoint
            mode[k] = _MODE_CODES[g.mode]
            along[k] = g.along_track
            depth_ref[k] = g.depth
            desired[k] = g.desired_heading
            pitch_ref[k] = g.desired_pitch
            speed_ref[k] = g.desired_speed
            reference[k] = g.reference
            for plane, law_out in out.outputs.items():
                d = law_out.diagnostics
                if isinstance(d, SlidingState) and plane == 'depth':
                    sliding[k] = (d.sigma, d.phi, d.equivalent, d.feasible)
                elif isinstance(d, AdaptiveState):
                    if plane not in estimates:   # sized at the first step: no per-step growth
                        estimates[plane] = np.full((steps + 1, len(d.estimates)), np.nan)
                    estimates[plane][k] = d.estimates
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
    trace = None
    if loop is not None:
        m = k if mission_over else n
        trace = GuidanceTrace(nav[:m], waypoint[:m], mode[:m], along[:m], depth_ref[:m], desired[:m], pitch_ref[:m],
                              speed_ref[:m], reference[:m], sliding[:m],
                              {plane: e[:m] for plane, e in estimates.items()}, tuple(loop.mission.switcher.reached_at),
                              nav_cov[:m])
    return HeadlessResult(t[:n], x[:n], act[:n], cmd[:n], limit.limiter, complete, trace, aborted, over_budget)


def headless_trace(res: HeadlessResult) -> ClosedLoopTrace:
    """The metrics trace of a closed-loop headless run (the same as read from its bag)."""
    assert res.guidance is not None
    g = res.guidance
    m = len(g.waypoint)
    return ClosedLoopTrace(
        t=res.t[:m], truth_ne=res.x[:m, 6:8], depth=res.x[:m, 8], pitch=res.x[:m, 10], nav_ne=g.nav[:, 6:8],
        waypoint=g.waypoint, mode=g.mode, along=g.along, depth_reference=g.depth_reference,
        heading=res.x[:m, 11], desired_heading=g.desired_heading, speed=res.x[:m, 0],
        desired_pitch=g.desired_pitch, desired_speed=g.desired_speed, complete=res.complete,
        nav_covariance=g.nav_covariance if np.isfinite(g.nav_covariance).any() else None,
    )


def headless_metrics(res: HeadlessResult, scenario: Scenario) -> RunMetrics:
    """Route and depth metrics of a closed-loop headless run (the same as of its bag)."""
    assert scenario.gnc is not None
    gnc = scenario.gnc
    return trace_metrics(headless_trace(res), gnc.route.route, gnc.depth_profile)
