"""Composition (``--compose``): the groups a run is split into, the command that starts a group,
and the errors of a bad grouping."""

from __future__ import annotations

from pathlib import Path

import pytest

from auv_config.scenario import load_scenario
from auv_sim.errors import LaunchError
from auv_sim.launcher import DEFAULT_COMPOSE, RunOptions, group_command, process_groups

S_ROUTE = ('plant', 'navigator', 'waypoint_switcher', 'guidance', 'heading_controller', 'depth_controller', 'limiter',
           'recorder')


def test_named_and_listed_groups_split_the_graph_into_processes() -> None:
    assert process_groups(S_ROUTE, DEFAULT_COMPOSE) == [S_ROUTE]
    assert process_groups(S_ROUTE, ('none',)) == [(k,) for k in S_ROUTE]
    assert process_groups(S_ROUTE, ('loop',)) == [S_ROUTE[:-1], ('recorder',)]
    assert process_groups(S_ROUTE, ('gnc',)) == [S_ROUTE[1:-1], ('plant',), ('recorder',)]
    assert process_groups(S_ROUTE, ('plant, navigator,guidance', 'recorder,limiter')) == [
        ('plant', 'navigator', 'guidance'), ('recorder', 'limiter'), ('waypoint_switcher',), ('heading_controller',),
        ('depth_controller',)]
    assert process_groups(('plant', 'open_loop', 'limiter', 'recorder'), ('loop',)) == [
        ('plant', 'open_loop', 'limiter'), ('recorder',)]


@pytest.mark.parametrize(('compose', 'error'), [
    (('plant,sonar',), 'sonar is not a node of this scenario'),
    (('plant,open_loop',), 'open_loop is not a node of this scenario'),
    (('gnc', 'plant,limiter'), 'a node may be in one group only (limiter)'),
    (('plant,plant',), 'a node may be in one group only'),
])
def test_a_bad_grouping_is_refused_before_anything_starts(compose: tuple[str, ...], error: str) -> None:
    with pytest.raises(LaunchError, match=error.replace('(', r'\(').replace(')', r'\)')):
        process_groups(S_ROUTE, compose)


def test_a_group_runs_its_nodes_on_one_executor_with_the_parameters_of_all(tmp_path: Path) -> None:
    scenario = load_scenario('gao2012_s_route')
    opts = RunOptions('gao2012_s_route', None, None, 'lockstep', tmp_path / 'bag')
    command = group_command(('plant', 'recorder'), opts, scenario)
    assert "run_kinds(['plant', 'recorder'])" in command[2]
    assert f'bag:="{tmp_path / "bag"}"' in command     # the recorder's own parameter
    assert group_command(('plant',), opts, scenario)[2].endswith('from auv_ros.nodes.plant_node import main; '
                                                                 'sys.exit(main())')
