"""``auv-sim benchmark`` end to end: the example heading node through a one-run suite (the S-route
cut to 60 s), beside the built-in controller on the same seed; the table's row of one's own is
the analysis of its bag (``auv-sim analyze``, the same numbers), the built-in row is the headless
run's, and each campaign keeps its Parquet results and report."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import yaml
from repo_paths import ROOT

pytestmark = [pytest.mark.graph, pytest.mark.timeout(600)]

HEADLINE = ['cte_rms', 'cte_max', 'mission_time', 'saturation_rate']


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip('|').split('|')]


def _median(cell: str) -> float:
    """The median of a 'median / p95 / max' cell (a percentage as a fraction)."""
    first = cell.split(' / ', maxsplit=1)[0]
    return float(first[:-1]) / 100.0 if first.endswith('%') else float(first)


def test_the_example_node_beside_the_built_in(tmp_path: Path) -> None:
    suite = tmp_path / 'tiny.yaml'
    suite.write_text(yaml.safe_dump({'name': 'tiny', 'kind': 'heading_controller', 'scenarios': ['gao2012_s_route'],
                                     'seas': ['current'], 'seeds': {'first': 3, 'count': 2}, 'duration': 60,
                                     'wall_budget': 300, 'headline': HEADLINE}))
    out = tmp_path / 'out'
    command = f'{sys.executable} {ROOT / "examples" / "pd_heading_controller.py"}'
    run = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'benchmark',
                          '--external', f'heading_controller={command}', '--suite', str(suite), '--seeds', '1',
                          '--workers', '1', '--out', str(out), '--keep-bags', '--quiet'],
                         capture_output=True, text=True, timeout=500, check=False)
    assert run.returncode == 0, run.stdout + run.stderr
    table = [_cells(line) for line in run.stdout.splitlines() if line.startswith('| gao2012_s_route / current |')]
    assert [row[1] for row in table] == ['built-in (gao2012_heading_smc)', 'built-in (guo2003_smflc)',
                                         'built-in (guo2003_boundary_layer)', 'yours']
    assert [row[2] for row in table] == ['0/1'] * 4          # all cut short at 60 s: aborted, not failed
    assert all(line in (out / 'benchmark.md').read_text() for line in run.stdout.splitlines() if line.startswith('|'))
    builtin, own = (pq.read_table(out / where / 'results.parquet').to_pylist() for where in ('builtin', 'own'))
    builtin = [r for r in builtin if not r['swap']]   # the scenario's own law (the others: the table's rows 2, 3)
    assert (len(builtin), len(own)) == (1, 1)
    assert [(r['seed'], r['outcome'], r['heading_controller']) for r in (*builtin, *own)] == [
        (3, 'aborted', 'gao2012_heading_smc'), (3, 'aborted', 'external')]
    assert (out / 'builtin' / 'campaign.md').is_file() and (out / 'own' / 'campaign.md').is_file()
    # the row of one's own is what auv-sim analyze makes of its bag
    bag = out / 'own' / 'bags' / own[0]['run_id']
    analyzed = subprocess.run([sys.executable, '-m', 'auv_sim.cli', 'analyze', str(bag), '--out', str(tmp_path / 'an')],
                              capture_output=True, text=True, timeout=300, check=False)
    assert analyzed.returncode == 0, analyzed.stdout + analyzed.stderr
    metrics = json.loads((tmp_path / 'an' / 'metrics.json').read_text())
    legs = [leg for leg in metrics['route']['legs'] if leg['samples']]
    expected = {
        'cte_rms': math.sqrt(sum(leg['samples'] * leg['cte_rms_m'] ** 2 for leg in legs)
                             / sum(leg['samples'] for leg in legs)),
        'cte_max': max(leg['cte_max_m'] for leg in legs),
        'mission_time': metrics['route']['mission_time_s'],
        'saturation_rate': max(j['rate_fraction'] for j in metrics['actuators'].values()),
    }
    yours = dict(zip(HEADLINE, table[-1][3:], strict=True))
    for metric, value in expected.items():
        assert own[0][metric] == pytest.approx(value, rel=1e-9, abs=1e-12), metric
        assert _median(yours[metric]) == pytest.approx(value, rel=5e-3, abs=5e-4), metric
    # the built-in row is the headless run's, and another controller flies another track
    built = dict(zip(HEADLINE, table[0][3:], strict=True))
    assert _median(built['cte_rms']) == pytest.approx(builtin[0]['cte_rms'], rel=5e-3)
    assert builtin[0]['cte_rms'] != pytest.approx(own[0]['cte_rms'], rel=0.05)
    assert own[0]['sim_time'] == pytest.approx(60.0, abs=0.1) and builtin[0]['sim_time'] == pytest.approx(60.0, abs=0.1)
