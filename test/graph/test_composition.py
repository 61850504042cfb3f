"""Composition (``--compose``): nodes co-hosted in one process on one executor fly the same
trajectory, step for step, as one process per node and as the cores headless."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from launch_helpers import bag_truth, headless_truth
from regression_runs import plain

from auv_analysis.analysis import analyze
from auv_bag.reader import read_bag
from auv_config.overrides import read_set_file
from auv_config.scenario import load_scenario
from auv_sim.launcher import DEFAULT_COMPOSE, RunOptions, process_groups, run_multi_process

#: the S-route's first leg only, shortened to 41 m: the mission completes after ~20 s of sim time
SHORT_ROUTE = ('command_source.route.waypoints=[[0, 0], [40, 9]]',)

pytestmark = pytest.mark.graph


def test_composed_graphs_fly_the_same_route_as_one_process_per_node(tmp_path: Path) -> None:
    """One process per node, the default grouping (all in one) and two explicit groups (the
    recorder with some of the nodes: it closes last in its process, and the others' messages
    reach it from another) give the same trajectory bit for bit (the headless one to 1e-9) and
    the same end-of-run metrics."""
    scenario = load_scenario('gao2012_s_route', sets=SHORT_ROUTE)
    layouts = {'none': ('none',), 'default': DEFAULT_COMPOSE,
               'groups': ('plant,navigator,guidance', 'waypoint_switcher,heading_controller,limiter,recorder')}
    headless = headless_truth(scenario)
    truths, metrics = {}, {}
    for name, compose in layouts.items():
        bag = tmp_path / name
        result = run_multi_process(scenario, RunOptions('gao2012_s_route', None, None, 'lockstep', bag, quiet=True,
                                                        sets=SHORT_ROUTE, compose=compose))
        assert result.ok, (name, result.reason)
        assert result.plant['timeouts'] == '0', name
        assert sorted(p.stem for p in (bag / 'logs').glob('*.log')) == sorted(
            '+'.join(g) for g in process_groups(scenario.nodes, compose))
        truths[name] = bag_truth(bag)
        assert len(truths[name]) == len(headless) == int(result.plant['steps']) + 1, name
        metrics[name] = plain(analyze(read_bag(bag)).run)
    np.testing.assert_allclose(truths['none'], headless, rtol=0, atol=1e-9)
    np.testing.assert_array_equal(truths['default'], truths['none'])
    np.testing.assert_array_equal(truths['groups'], truths['none'])
    assert metrics['none']['route']['reached'] == [1]
    assert metrics['default'] == metrics['none'] == metrics['groups']


def test_sets_past_the_command_line_limit_reach_the_nodes_through_the_set_file(tmp_path: Path) -> None:
    """Three values of 60 kB, together more than one argument of a command line may be (128 KiB):
    the nodes fly the short route they set, and the set file stays with the logs."""
    sets = (*SHORT_ROUTE, *(f'description={c * 60_000}' for c in 'xyz'))
    scenario = load_scenario('gao2012_s_route', sets=sets)
    bag = tmp_path / 'bag'
    result = run_multi_process(scenario, RunOptions('gao2012_s_route', None, None, 'lockstep', bag, quiet=True,
                                                    sets=sets, compose=('loop',)))
    assert result.ok, result.reason
    assert result.mission['state'] == 'complete' and float(result.plant['sim_time']) < 40.0
    assert read_set_file(bag / 'logs' / 'sets.json') == sets
