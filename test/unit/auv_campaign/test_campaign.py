"""A campaign of a few short runs on the embedded Dask cluster (two worker processes): one row per
run with its outcome, a run that raises recorded as failed while the others go on, a run over
its wall budget recorded as such, an interrupted campaign keeping its finished rows, a re-start
skipping them, a row equal to the same run flown alone, and the report built from the file."""

from __future__ import annotations

import math
import shutil
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq
import pytest
import yaml

from auv_campaign.engine import run_campaign
from auv_campaign.report import campaign_report
from auv_campaign.runs import expand
from auv_campaign.spec import load_spec
from auv_campaign.worker import execute
from auv_config.files import config_dir

pytestmark = pytest.mark.timeout(300)
NOT_COMPARED = ('wall_time', 'real_time_factor', 'traceback')


@pytest.fixture
def campaign(tmp_path: Path) -> Path:
    """A spec of 3 scenarios × 2 seeds, 12 s each; the third's vehicle file disappears once the spec
    is validated, so its runs raise on the workers."""
    vehicle = tmp_path / 'hm1.yaml'
    shutil.copy(config_dir() / 'vehicles' / 'auv_hm1.yaml', vehicle)
    doomed = yaml.safe_load((config_dir() / 'scenarios' / 'guo2003_square.yaml').read_text())
    doomed.update(name='doomed', vehicle=str(vehicle))
    (tmp_path / 'doomed.yaml').write_text(yaml.safe_dump(doomed))
    spec = {'name': 'mini', 'scenarios': ['underactuated_circle', 'gao2012_s_route', str(tmp_path / 'doomed.yaml')],
            'seas': ['current'], 'seeds': [1, 2], 'duration': 12.0, 'wall_budget': 120.0,
            'headline': ['cte_rms', 'heading_error_rms_deg', 'saturation_rate'], 'thresholds': {'cte_rms': 5.0}}
    path = tmp_path / 'mini.yaml'
    path.write_text(yaml.safe_dump(spec))
    return path


def _nan_is_none(value: Any) -> Any:
    return None if isinstance(value, float) and math.isnan(value) else value


def _rows(out: Path) -> dict[str, dict[str, Any]]:
    return {r['run_id']: r for r in pq.read_table(out / 'results.parquet').to_pylist()}


@pytest.mark.slow
def test_campaign_on_the_embedded_cluster(campaign: Path, tmp_path: Path) -> None:
    spec = load_spec(str(campaign))
    (tmp_path / 'hm1.yaml').unlink()
    out = tmp_path / 'out'
    summary = run_campaign(spec, out, workers=2, progress=False)
    assert (summary.total, summary.flown, summary.skipped, summary.failed) == (6, 6, 0, 2)
    rows = _rows(out)
    assert set(rows) == {r.run_id for r in expand(spec)}
    by = {(r['scenario'].rsplit('/', 1)[-1], r['seed']): r for r in rows.values()}
    for seed in (1, 2):
        circle, route, doomed = by['underactuated_circle', seed], by['gao2012_s_route', seed], by['doomed.yaml', seed]
        assert circle['outcome'] == 'complete' and circle['heading_controller'] == 'underactuated_smc'
        assert circle['vehicle'] == 'maritime_i' and circle['sim_time'] == pytest.approx(12.0, abs=0.06)
        assert route['outcome'] == 'aborted' and 'duration 12 s spent' in route['reason']
        assert route['heading_controller'] == 'gao2012_heading_smc' and route['depth_controller'] == 'depth_pd'
        assert math.isfinite(route['heading_error_rms_deg']) and 0.0 <= route['saturation_rate'] <= 1.0
        assert doomed['outcome'] == 'failed' and doomed['reason'].startswith('ConfigError: scenario.vehicle: ')
        assert 'hm1.yaml' in doomed['reason']
    # a row is the run flown alone, here, to the last digit of every metric
    alone = execute(list(expand(spec))[2], spec.name)
    cluster = rows[alone['run_id']]
    compared = [k for k in alone if k not in NOT_COMPARED]
    assert set(compared) <= set(cluster)
    assert [_nan_is_none(alone[k]) for k in compared] == [_nan_is_none(cluster[k]) for k in compared]
    # started again: nothing to fly
    again = run_campaign(spec, out, workers=2, progress=False)
    assert (again.flown, again.skipped) == (0, 6)
    report = campaign_report(out / 'results.parquet')
    text = report.read_text()
    assert '| underactuated_circle / current | 2 | 2 complete |' in text
    assert '2 failed' in text and 'ConfigError: scenario.vehicle' in text
    assert "auv-sim run gao2012_s_route --sea current --seed 2 --set 'duration=12.0' --bag runs/mini-" in text
    assert (out / 'box_cte_rms.png').stat().st_size > 1000


@pytest.mark.slow
def test_interrupted_campaign_keeps_its_rows_and_resumes(campaign: Path, tmp_path: Path) -> None:
    spec = load_spec(str(campaign))
    out = tmp_path / 'out'
    seen: list[str] = []

    def stop(row: dict[str, Any]) -> None:
        seen.append(row['run_id'])
        if len(seen) == 2:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_campaign(spec, out, workers=2, progress=False, on_row=stop)
    kept = _rows(out)
    assert set(kept) == set(seen)
    # resumed on a cluster of its own (--scheduler): used as it is, and left running
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, dashboard_address=None) as cluster:
        rest = run_campaign(spec, out, scheduler=cluster.scheduler_address, progress=False)
        with Client(cluster.scheduler_address) as client:
            assert len(client.scheduler_info()['workers']) == 1
    assert (rest.skipped, rest.flown) == (2, 4)
    assert len(_rows(out)) == 6 and not (out / 'results.parts').exists()


def test_a_run_over_its_wall_budget_is_recorded_so(campaign: Path) -> None:
    run = list(expand(load_spec(str(campaign))))[2]                     # the S-route, 12 s of sim time
    row = execute(type(run)(**{**run.__dict__, 'wall_budget': 1e-3}), 'mini')
    assert row['outcome'] == 'over_budget' and row['reason'].startswith('over its wall budget of 0.001 s')
    assert row['sim_time'] < 12.0


def test_a_run_whose_plant_diverges_is_failed(campaign: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from auv_campaign import worker
    from auv_dynamics.errors import DivergenceError

    def diverge(*_: Any, **__: Any) -> None:
        raise DivergenceError('plant state diverged at t = 3.000 s: nan')

    monkeypatch.setattr(worker, 'run_headless', diverge)
    row = execute(next(expand(load_spec(str(campaign)))), 'mini')
    assert row['outcome'] == 'failed'
    assert row['reason'] == 'DivergenceError: plant state diverged at t = 3.000 s: nan'


def test_a_worker_loads_a_scenario_once_for_all_its_seeds(monkeypatch: pytest.MonkeyPatch) -> None:
    """The seeds of one (scenario, sea, sets) share one load on a worker, and each run's scenario
    is the one ``auv-sim run --seed`` would load, field for field."""
    from auv_campaign import worker
    from auv_campaign.runs import RunSpec
    from auv_config.scenario import load_scenario

    worker.forget_scenarios()
    loads: list[str] = []
    monkeypatch.setattr(worker, 'load_scenario', lambda name, **kw: loads.append(name) or load_scenario(name, **kw))
    for seed in (3, 7, 3):
        run = RunSpec('gao2012_s_route', 'waves', seed, ('duration=5.0',))
        assert worker.run_scenario(run) == load_scenario('gao2012_s_route', sea='waves', seed=seed,
                                                         sets=('duration=5.0',))
    assert loads == ['gao2012_s_route']
    worker.forget_scenarios()
    worker.run_scenario(run)
    assert loads == ['gao2012_s_route'] * 2
