"""Every shipped scenario × sea at seed 1 ends exactly as recorded (``test/fixtures``): the truth
trajectory, the actuators and the commands bit for bit and every end-of-run metric, headless; a
set of them as in-process node graphs, read back from their bags, with every metric of their
analysis."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from regression_runs import GRAPH, HEADLESS, SEAS, record, record_graph

pytestmark = pytest.mark.slow

RUNS = [(path, s, sea) for path, scenarios in HEADLESS.items() for s in scenarios for sea in SEAS]
GRAPH_RUNS = [(path, s, sea) for path, runs in GRAPH.items() for s, sea in runs]


def _same(got: dict[str, object], want: dict[str, object]) -> None:
    """Every recorded field but the final state (its hash is there) is unchanged."""
    for key, value in want.items():
        if key != 'final_state':
            assert got[key] == value, key


@pytest.mark.parametrize(('fixture', 'scenario', 'sea'), RUNS, ids=[f'{s}/{sea}' for _, s, sea in RUNS])
def test_headless_run_is_unchanged(fixture: Path, scenario: str, sea: str) -> None:
    _same(record(scenario, sea), json.loads(fixture.read_text())[f'{scenario}/{sea}'])


@pytest.mark.graph
@pytest.mark.parametrize(('fixture', 'scenario', 'sea'), GRAPH_RUNS, ids=[f'{s}/{sea}' for _, s, sea in GRAPH_RUNS])
def test_in_process_graph_run_is_unchanged(fixture: Path, scenario: str, sea: str, tmp_path: Path) -> None:
    _same(record_graph(scenario, sea, tmp_path / 'bag'), json.loads(fixture.read_text())[f'{scenario}/{sea}'])
