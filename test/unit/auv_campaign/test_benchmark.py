"""Benchmark suites and graph campaigns, without flying: a suite's validation (one line naming
the field), the two campaigns it makes (the same runs, one's own with ``mode: graph`` and the
node's command in every run's sets), the side-by-side table, and the command line's one-line
errors."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import pytest
import yaml

from auv_campaign.benchmark import benchmark_specs, comparison, load_suite, parse_suite, shipped
from auv_campaign.errors import SpecError
from auv_campaign.runs import expand
from auv_campaign.spec import parse_spec, spec_hash
from auv_config.errors import ConfigError

SUITE: dict[str, Any] = {'name': 's', 'kind': 'heading_controller', 'scenarios': ['guo2003_square'],
                         'seas': ['calm', 'current'], 'seeds': {'first': 4, 'count': 3}, 'duration': 30}
COMMAND = 'python3 my_heading.py --gain 2'


def suite(**changes: Any) -> Any:
    return parse_suite({**SUITE, **changes}, 'suite s')


@pytest.mark.parametrize(('changes', 'message'), [
    ({'mode': 'graph'}, 'suite s.mode: unknown field; allowed: name, description, kind, scenarios'),
    ({'kind': 'rudder'}, "suite s.kind: must be one of "),
    ({'kind': 'plant'}, "suite s.kind: must be one of "),
    ({'kind': 'depth_controller'}, 'suite s.scenarios: guo2003_square has no depth_controller node (its nodes: '),
    ({'seeds': {'first': 1}}, 'suite s.seeds.count: missing'),
    ({'headline': ['cte']}, "suite s.headline: unknown metric 'cte'"),
])
def test_suite_errors(changes: dict[str, Any], message: str) -> None:
    with pytest.raises(ConfigError, match='^' + re.escape(message)):
        suite(**changes)


def test_the_two_campaigns_fly_the_same_runs_one_with_the_node_of_ones_own() -> None:
    s = suite()
    assert (s.kind, s.seeds) == ('heading_controller', (4, 5, 6))
    builtin, own = benchmark_specs(s, 'heading_controller', COMMAND, 2)
    assert (builtin.name, own.name, builtin.mode, own.mode) == ('s-builtin', 's-own', 'headless', 'graph')
    assert list(builtin.seeds) == list(own.seeds) == [4, 5]
    b, o = list(expand(builtin)), list(expand(own))
    assert [(r.scenario, r.sea, r.seed) for r in b if r.swap is None] == [(r.scenario, r.sea, r.seed) for r in o]
    assert len(o) == 4
    # beside the scenario's own heading law, every other that fits the AUV-HM1
    assert sorted({r.swap for r in b} - {None}) == [('heading', 'guo2003_boundary_layer'),
                                                     ('heading', 'underactuated_smc')]
    assert len(b) == 12
    depth = parse_suite({**SUITE, 'kind': 'depth_controller', 'scenarios': ['gao2012_z_depth'], 'seas': ['calm']},
                        'suite d')
    crossed = benchmark_specs(depth, 'depth_controller', COMMAND, 1)[0]   # the depth laws only
    assert [v.swap for v in crossed.variants] == [None, ('depth', 'depth_pd')]
    external = f'external.heading_controller={json.dumps(COMMAND)}'
    assert all(external not in r.sets for r in b) and all(external in r.sets and 'duration=30.0' in r.sets for r in o)
    assert spec_hash(own) != spec_hash(benchmark_specs(s, 'heading_controller', 'python3 other.py', 2)[1])
    assert len(benchmark_specs(s, 'heading_controller', COMMAND, None)[0].seeds) == 3


@pytest.mark.parametrize(('kind', 'seeds', 'message'), [
    ('depth_controller', None, '--external depth_controller: suite s benchmarks a heading_controller node'),
    ('heading_controller', 4, '--seeds: must be an integer in [1, 3] (the seeds of suite s), got 4'),
    ('heading_controller', 0, '--seeds: must be an integer in [1, 3]'),
])
def test_benchmark_spec_errors(kind: str, seeds: int | None, message: str) -> None:
    with pytest.raises(SpecError, match='^' + re.escape(message)):
        benchmark_specs(suite(), kind, COMMAND, seeds)


def test_the_mode_and_nodes_are_part_of_what_a_spec_flies_its_bags_kept_are_not() -> None:
    """A store's results are bound to its spec's hash: a graph campaign never resumes a headless
    one's rows (nor one of another node's), while keeping the bags or not flies the same runs."""
    base = {'name': 'c', 'scenarios': ['guo2003_square'], 'seas': ['calm'], 'seeds': [1]}
    headless = spec_hash(parse_spec(base, 'c'))
    graph = spec_hash(parse_spec({**base, 'mode': 'graph'}, 'c'))
    kept = spec_hash(parse_spec({**base, 'mode': 'graph', 'keep_bags': True}, 'c'))
    assert headless != graph == kept


def _row(sea: str, seed: int, who: str, cte: float, outcome: str = 'complete', swap: str = '') -> dict[str, Any]:
    return {'scenario': 'gao2012_s_route', 'sea': sea, 'seed': seed, 'outcome': outcome, 'heading_controller': who,
            'cte_rms': cte, 'saturation_rate': 0.25, 'swap': swap}


def test_the_table_sets_each_built_in_law_beside_ones_own_the_scenarios_own_first() -> None:
    builtin = [_row('calm', 1, 'guo2003_smflc', 0.7, swap='heading:guo2003_smflc'),
               _row('calm', 1, 'gao2012_heading_smc', 0.1), _row('calm', 2, 'gao2012_heading_smc', 0.3),
               _row('waves', 1, 'gao2012_heading_smc', 0.5)]
    own = [_row('calm', 1, 'external', 1.0), _row('calm', 2, 'external', math.nan, 'failed'),
           _row('waves', 1, 'external', 2.0, 'aborted')]
    lines = comparison(builtin, own, 'heading_controller', ['cte_rms', 'saturation_rate'])
    assert lines[0] == '| scenario / sea | node | complete | cte_rms (m) | saturation_rate |'
    assert lines[2:] == [
        '| gao2012_s_route / calm | built-in (gao2012_heading_smc) | 2/2 | 0.2 / 0.29 / 0.3 | 25.0% / 25.0% / 25.0% |',
        '| gao2012_s_route / calm | built-in (guo2003_smflc) | 1/1 | 0.7 / 0.7 / 0.7 | 25.0% / 25.0% / 25.0% |',
        '| gao2012_s_route / calm | yours | 1/2 | 1 / 1 / 1 | 25.0% / 25.0% / 25.0% |',
        '| gao2012_s_route / waves | built-in (gao2012_heading_smc) | 1/1 | 0.5 / 0.5 / 0.5 | 25.0% / 25.0% / 25.0% |',
        '| gao2012_s_route / waves | yours | 0/1 | 2 / 2 / 2 | 25.0% / 25.0% / 25.0% |',
    ]


@pytest.mark.slow
def test_shipped_suites_are_valid() -> None:
    assert {'heading', 'depth', 'heading_hm1'} <= set(shipped())
    kinds = {name: load_suite(name).kind for name in shipped()}
    assert kinds['heading'] == kinds['heading_hm1'] == 'heading_controller'
    assert kinds['depth'] == 'depth_controller'


@pytest.mark.parametrize(('argv', 'message'), [
    (['benchmark'], None),
    (['benchmark', '--external', 'heading_controller'], "auv-sim: --external: must be KIND=COMMAND"),
    (['benchmark', '--external', 'heading_controller= '], "auv-sim: --external: must be KIND=COMMAND"),
    (['benchmark', '--external', 'heading_controller=x', '--seeds', 'two'],
     "auv-sim: --seeds: must be a whole number >= 1, got 'two'"),
    (['benchmark', '--external', 'heading_controller=x', '--workers', '0'],
     "auv-sim: --workers: must be a whole number >= 1, got '0'"),
    (['benchmark', '--external', 'heading_controller=x', '--out', ''], 'auv-sim: --out: must name a directory'),
    (['benchmark', '--external', 'speed_controller=x'],
     'auv-sim: --external speed_controller: no shipped benchmark suite for this kind'),
    (['benchmark', '--external', 'heading_controller=x', '--suite', 'nope'],
     "auv-sim: --suite 'nope': no such file or shipped suite; shipped: depth, heading"),
])
def test_cli_errors_are_one_line(argv: list[str], message: str | None, capsys: pytest.CaptureFixture[str]) -> None:
    from auv_sim.cli import main

    if message is None:   # argparse's own: a missing required option
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2
        assert 'the following arguments are required: --external' in capsys.readouterr().err
        return
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(message) and err.count('\n') == 1


def test_a_suite_file_of_ones_own(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / 'mine.yaml'
    path.write_text(yaml.safe_dump({**SUITE, 'seeds': {'first': 1, 'count': 1}}))
    assert load_suite(str(path)).source == str(path)
    from auv_sim.cli import main

    assert main(['benchmark', '--external', 'depth_controller=x', '--suite', str(path)]) == 2
    assert capsys.readouterr().err == ('auv-sim: --external depth_controller: suite s benchmarks a heading_controller '
                                       'node; give --external heading_controller=COMMAND or another --suite\n')


def test_a_node_edited_since_its_runs_is_another_campaign(tmp_path: Path) -> None:
    """The files an external command names are part of what the campaign flies: the own side of
    a benchmark is flown afresh once the node's script changes, and resumed while it does not."""
    script = tmp_path / 'my_heading.py'
    script.write_text('print(1)\n')
    base = {'name': 'c', 'scenarios': ['guo2003_square'], 'seas': ['calm'], 'seeds': [1], 'mode': 'graph',
            'external': {'heading_controller': f'python3 {script}'}}
    before = spec_hash(parse_spec(base, 'c'))
    assert spec_hash(parse_spec(base, 'c')) == before
    script.write_text('print(2)\n')
    assert spec_hash(parse_spec(base, 'c')) != before
