"""Run a campaign on Dask distributed.

By default an embedded ``LocalCluster`` with one single-threaded worker process per core (the
runs are pure Python and hold the GIL); ``scheduler='tcp://host:8786'`` submits to an existing
cluster unchanged (its workers need this package installed). Each run is one task
(``auv_campaign.worker.execute``); rows are written as they finish (``auv_campaign.results``),
every ``FLUSH_S`` seconds and at the end, so an interrupted campaign keeps its finished runs and
a re-started one skips them. Progress is a tqdm bar: runs done / total, failures, ETA and the
aggregate real-time factor (sim seconds flown per wall second, all workers together).
"""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from auv_campaign.results import ResultStore
from auv_campaign.runs import RunSpec, expand
from auv_campaign.spec import CampaignSpec, report_settings
from auv_campaign.worker import execute, identity

#: seconds between writes of finished rows
FLUSH_S = 5.0


@dataclass(frozen=True)
class CampaignSummary:
    """What a campaign did: runs listed, skipped (already recorded), flown now, failed now, and
    the wall time and sim time of this invocation."""

    total: int
    skipped: int
    flown: int
    failed: int
    wall_time: float
    sim_time: float
    results: Path

    @property
    def real_time_factor(self) -> float:
        """Sim seconds per wall second, every worker together."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else 0.0


def _client(scheduler: str | None, workers: int | None) -> tuple[Any, Any]:
    """A Dask client (and the embedded cluster it owns, or None)."""
    from distributed import Client, LocalCluster

    if scheduler is not None:
        return Client(scheduler), None
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _failed_row(run: RunSpec, campaign: str, exc: BaseException) -> dict[str, Any]:
    """The row of a run whose task itself died (a worker lost, not the run raising)."""
    return {**identity(run, campaign), 'outcome': 'failed', 'reason': f'{type(exc).__name__}: {exc}'}


def run_campaign(spec: CampaignSpec, out: Path, *, scheduler: str | None = None, workers: int | None = None,
                 progress: bool = True, on_row: Callable[[dict[str, Any]], None] | None = None) -> CampaignSummary:
    """Fly every run of ``spec`` not yet in ``out``'s results; write each row as it comes."""
    from distributed import as_completed
    from tqdm import tqdm

    out.mkdir(parents=True, exist_ok=True)
    store = ResultStore(out, spec.name, report_settings(spec))
    runs = expand(spec)
    todo = [r for r in runs if r.run_id not in store.done]
    start = time.monotonic()
    sim = 0.0
    failed = flown = 0
    if not todo:
        return CampaignSummary(len(runs), len(runs), 0, 0, 0.0, 0.0, store.path)
    client, cluster = _client(scheduler, workers)
    bar = tqdm(total=len(runs), initial=len(runs) - len(todo), unit='run', disable=not progress,
               dynamic_ncols=True)
    try:
        futures = {client.submit(execute, run, spec.name, pure=False, key=f'run-{run.run_id}'): run
                   for run in todo}
        last_flush = time.monotonic()
        for future in as_completed(futures):
            run = futures.pop(future)
            try:
                row = future.result()
            except Exception as exc:   # a lost worker, whatever it raised, fails this run, not the campaign
                row = _failed_row(run, spec.name, exc)
            store.add(row)
            flown += 1
            failed += row['outcome'] == 'failed'
            sim += row.get('sim_time') or 0.0
            wall = time.monotonic() - start
            bar.set_postfix(failed=failed, rtf=f'{sim / wall:.0f}x' if wall > 0 else '-')
            bar.update()
            if on_row is not None:
                on_row(row)
            if time.monotonic() - last_flush > FLUSH_S:
                store.flush()
                last_flush = time.monotonic()
    finally:
        bar.close()
        store.flush()
        store.merge()
        client.close()
        if cluster is not None:
            cluster.close()
    return CampaignSummary(len(runs), len(runs) - len(todo), flown, failed, time.monotonic() - start, sim,
                           store.path)
