"""Every Gao 2012 scenario × sea at seed 1 ends exactly as it did before the architecture moved
(``test/fixtures``): the truth trajectory bit for bit and every end-of-run metric, headless and
as an in-process node graph (read back from its bag)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from regression_runs import FIXTURE, SCENARIOS, SEAS, digest, plain, record

GRAPH_FIXTURE = FIXTURE.with_name('gao2012_seed1_graph.json')
RUNS = [(s, sea) for s in SCENARIOS for sea in SEAS]


@pytest.mark.parametrize(('scenario', 'sea'), RUNS)
def test_headless_run_is_unchanged(scenario: str, sea: str) -> None:
    want = json.loads(FIXTURE.read_text())[f'{scenario}/{sea}']
    got = record(scenario, sea)
    assert got['steps'] == want['steps'] and got['complete'] == want['complete']
    assert got['truth_sha256'] == want['truth_sha256']
    assert got['metrics'] == want['metrics']


@pytest.mark.slow
@pytest.mark.graph
@pytest.mark.parametrize(('scenario', 'sea'), RUNS)
def test_in_process_graph_run_is_unchanged(scenario: str, sea: str, tmp_path: Path) -> None:
    from auv_analysis.analysis import analyze
    from auv_bag.reader import read_bag
    from auv_config.scenario import load_scenario
    from auv_sim.launcher import RunOptions, run_in_process

    want = json.loads(GRAPH_FIXTURE.read_text())[f'{scenario}/{sea}']
    sc = load_scenario(scenario, sea=sea, seed=1)
    bag = tmp_path / 'bag'
    result = run_in_process(sc, RunOptions(scenario, sea, 1, 'lockstep', bag, True, quiet=True))
    record_ = read_bag(bag)
    assert result.ok == want['ok']
    assert len(record_.truth.t) == want['steps']
    assert digest(record_.truth.values) == want['truth_sha256']
    assert plain(analyze(record_).run) == want['metrics']
