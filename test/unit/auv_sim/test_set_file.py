"""The run's ``--set`` reach node processes through the set file in the bag's logs/, not their
command lines: the file is written before any node starts, each node reads it, and a process the
system refuses to start is one line, with nothing left running."""

from __future__ import annotations

import errno
import json
import os
from pathlib import Path
from typing import Any, NoReturn

import pytest
import rclpy
from rclpy.context import Context

from auv_config.overrides import read_set_file, write_set_file
from auv_config.scenario import load_scenario
from auv_ros.runtime import ScenarioNode
from auv_sim import launcher
from auv_sim.errors import LaunchError
from auv_sim.launcher import RunOptions, group_command, node_parameters, run_multi_process

SCENARIO = 'gao2012_s_route'
#: three values of 60 kB: together past what one argument of a command line may be (128 KiB)
BIG_SETS = tuple(f'description={c * 60_000}' for c in 'xyz')


def _opts(bag: Path, in_process: bool = False, compose: tuple[str, ...] = launcher.DEFAULT_COMPOSE) -> RunOptions:
    return RunOptions(SCENARIO, None, None, 'lockstep', bag, in_process, quiet=True, sets=BIG_SETS, compose=compose)


def test_a_node_process_gets_the_set_file_and_a_node_in_process_the_sets(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIO)
    params = node_parameters('plant', _opts(tmp_path / 'bag'), scenario)
    assert params['set_file'] == str((tmp_path / 'bag' / 'logs' / 'sets.json').absolute()) and 'set' not in params
    params = node_parameters('plant', _opts(tmp_path / 'bag', in_process=True), scenario)
    assert json.loads(params['set']) == list(BIG_SETS) and 'set_file' not in params


def test_the_command_lines_do_not_grow_with_the_sets(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIO)
    command = group_command(scenario.nodes, _opts(tmp_path / 'bag'), scenario)
    assert max(len(arg) for arg in command) < 1000 and not any('xxxxx' in arg for arg in command)
    assert f'set_file:="{tmp_path / "bag" / "logs" / "sets.json"}"' in command


class _Refused:
    """A ``subprocess.Popen`` the system refuses as too long, noting what each node would have read."""

    def __init__(self, bag: Path) -> None:
        self.bag = bag
        self.seen: list[tuple[str, ...]] = []

    def __call__(self, command: list[str], **kwargs: Any) -> NoReturn:
        self.seen.append(read_set_file(self.bag / 'logs' / 'sets.json'))
        raise OSError(errno.E2BIG, os.strerror(errno.E2BIG))


def test_the_set_file_is_written_before_any_node_starts_and_a_refused_start_is_one_line(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    popen = _Refused(tmp_path / 'bag')
    monkeypatch.setattr(launcher.subprocess, 'Popen', popen)
    with pytest.raises(LaunchError) as info:
        run_multi_process(load_scenario(SCENARIO), _opts(tmp_path / 'bag', compose=('none',)))
    assert str(info.value) == "node process 'plant': cannot start it: Argument list too long"
    assert popen.seen == [BIG_SETS]          # the first start failed: no other was tried


class _Probe(ScenarioNode):
    """A scenario node and nothing more (the limiter's endpoints)."""

    kind = 'limiter'


@pytest.fixture
def context(ros_domain: int) -> Any:
    ctx = Context()
    rclpy.init(context=ctx, domain_id=ros_domain)
    yield ctx
    rclpy.shutdown(context=ctx)


def _scenario_of(context: Context, params: dict[str, Any]) -> Any:
    node = _Probe(context, params)
    try:
        return node.scenario
    finally:
        node.destroy_node()


def test_a_node_reads_its_sets_from_the_set_file(tmp_path: Path, context: Context) -> None:
    write_set_file(tmp_path / 'sets.json', (*BIG_SETS, 'seed=7'))
    scenario = _scenario_of(context, {'scenario': SCENARIO, 'set_file': str(tmp_path / 'sets.json')})
    assert scenario.description == 'z' * 60_000 and scenario.seed == 7


def test_a_node_in_process_reads_its_sets_from_the_parameter(context: Context) -> None:
    scenario = _scenario_of(context, {'scenario': SCENARIO, 'set': json.dumps(['seed=8'])})
    assert scenario.seed == 8
    assert _scenario_of(context, {'scenario': SCENARIO}).seed == load_scenario(SCENARIO).seed
