"""Run a campaign on Dask distributed.

By default an embedded ``LocalCluster`` with one single-threaded worker process per core (the
runs are pure Python and hold the GIL); ``scheduler='tcp://host:8786'`` submits to an existing
cluster unchanged (its workers need this package installed). Each run is one task
(``auv_campaign.worker.execute``; in a ``mode: graph`` campaign each task starts the run's
launcher, ``auv_campaign.graph_run``, and its bag goes under ``<out>/bags/``). The runs are
listed and handed out one at a time, as many at once as the cluster has worker threads: a
finished run's row is on disk (``auv_campaign.results``) before the next run is submitted, so
whatever ends the campaign it loses at most the runs in flight, and a re-started one skips every
row it holds. Progress is a tqdm bar: runs done / total, failures, ETA and the aggregate
real-time factor (sim seconds flown per wall second, all workers together).

The campaign ends early, with its rows kept and the reason in its summary, on SIGINT, SIGTERM
or SIGHUP, on a full disk, and when the cluster has had no worker for ``no_worker_timeout``
seconds.
"""

from __future__ import annotations

import contextlib
import logging
import os
import re
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import dask.config
from distributed import Client, LocalCluster, wait
from distributed.diagnostics.plugin import WorkerPlugin

from auv_campaign.errors import CampaignError, StoreFull
from auv_campaign.graph_run import GraphOptions, watch_parent
from auv_campaign.results import ResultStore
from auv_campaign.runs import RunSpec, expand
from auv_campaign.spec import CampaignSpec, report_settings, spec_hash
from auv_campaign.worker import execute, forget_scenarios, identity
from auv_ros.process import StopSignals

#: seconds between looks at the signals and the cluster while no run finishes
POLL_S = 0.5
#: the embedded cluster's worker settings: no statistical profiler (``start_client``)
WORKER_CONFIG = {'distributed.worker.profile.enabled': False}
#: seconds a cluster may go without any worker before the campaign ends
NO_WORKER_S = 60.0
#: seconds a worker of the embedded cluster may be missing before it is replaced
RESPAWN_S = 15.0
#: seconds to reach a --scheduler
CONNECT_S = 10.0
#: the directory under --out of a graph campaign's bags (``auv_campaign.graph_run``), one per run id
BAGS = 'bags'
#: a Dask scheduler address: protocol://host:port (IPv6 hosts in brackets)
ADDRESS = re.compile(r'(tcp|tls)://(\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9][A-Za-z0-9.-]*):(\d{1,5})')


@dataclass(frozen=True)
class CampaignSummary:
    """What a campaign did: runs listed, skipped (already recorded), flown now, failed now, the
    wall time and sim time of this invocation, and why it ended early ('' if it did not; the
    signal if one ended it)."""

    total: int
    skipped: int
    flown: int
    failed: int
    wall_time: float
    sim_time: float
    results: Path
    stopped: str = ''
    signal: int | None = None

    @property
    def real_time_factor(self) -> float:
        """Sim seconds per wall second, every worker together."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else 0.0


def scheduler_address(text: str) -> str:
    """A ``--scheduler`` address, checked: ``tcp://host:port`` or ``tls://host:port``."""
    m = ADDRESS.fullmatch(text)
    if m is None or not 1 <= int(m.group(3)) <= 65535:
        raise CampaignError(f'--scheduler: must be a Dask scheduler address tcp://HOST:PORT (or tls://), port in '
                            f'[1, 65535], got {text!r}')
    return text


class ParentWatch(WorkerPlugin):
    """A Dask worker plugin (``Client.register_plugin``) for the embedded cluster's workers: the
    worker process ends at once when the campaign process that started it is gone (``kill -9``),
    instead of waiting out Dask's reconnection timeouts (~25 s)."""

    name = 'auv_campaign.parent_watch'

    def setup(self, worker: Any) -> None:
        """Start watching the worker process's parent."""
        watch_parent(lambda: os._exit(1))


class FreshScenarios(WorkerPlugin):
    """A Dask worker plugin registered by every campaign: a worker drops the scenarios it loaded
    for an earlier campaign (``worker.run_scenario``), whose files may have changed since."""

    name = 'auv_campaign.fresh_scenarios'

    def setup(self, worker: Any) -> None:
        """Forget the loaded scenarios."""
        forget_scenarios()


def start_client(scheduler: str | None, workers: int | None) -> tuple[Any, Any]:
    """A Dask client (and the embedded cluster it owns, or None); one line if neither comes up."""
    if scheduler is not None:
        try:
            client = Client(scheduler_address(scheduler), timeout=CONNECT_S)
        except (OSError, TimeoutError) as exc:
            raise CampaignError(f'--scheduler {scheduler}: no Dask scheduler answered within {CONNECT_S:g} s') \
                from exc
        client.register_plugin(FreshScenarios())
        return client, None
    try:
        # the scheduler's HTTP server always listens: on a free port of localhost, not 8787 for all;
        # the workers' statistical profiler (a stack walk of the running task every 10 ms, for the
        # dashboard this cluster does not serve) is off: with it a 60-run S-route campaign's runs went
        # at 439x real time on a worker, without it at 521x (one sitting)
        with dask.config.set(WORKER_CONFIG):
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR,
                                   scheduler_kwargs={'dashboard': False, 'dashboard_address': '127.0.0.1:0'})
    except (RuntimeError, OSError, TimeoutError) as exc:
        raise CampaignError(f'the local Dask cluster did not start: {exc}') from exc
    client = Client(cluster)
    client.register_plugin(ParentWatch())
    client.register_plugin(FreshScenarios())
    return client, cluster


def _failed_row(run: RunSpec, campaign: str, exc: BaseException) -> dict[str, Any]:
    """The row of a run whose task itself died (a worker lost, not the run raising)."""
    return {**identity(run, campaign), 'outcome': 'failed', 'reason': f'{type(exc).__name__}: {exc}'}


class _Respawn:
    """Replaces the embedded cluster's workers that stay missing for ``RESPAWN_S``: Dask's nanny
    restarts a killed worker, but not one killed while it restarts (the nanny is then left without
    a process, and the cluster without that worker for good)."""

    def __init__(self, cluster: Any) -> None:
        self.cluster = cluster
        self._missing: dict[Any, float] = {}

    def __call__(self, live: set[Any]) -> None:
        now = time.monotonic()
        stale = []
        for name in list(self.cluster.worker_spec):
            if name in live:
                self._missing.pop(name, None)
            elif now - self._missing.setdefault(name, now) > RESPAWN_S:
                stale.append(name)
        if stale:
            size = len(self.cluster.worker_spec)
            for name in stale:
                del self.cluster.worker_spec[name]
                del self._missing[name]
            self.cluster.scale(size)   # new workers in their place; the given-up nannies are closed


class _Flight:
    """The runs in flight on the cluster, topped up to its worker threads as rows are written."""

    def __init__(self, client: Any, campaign: str, todo: Iterator[RunSpec], cluster: Any,
                 graph: GraphOptions | None) -> None:
        self.client, self.campaign, self.todo, self.graph = client, campaign, todo, graph
        self.futures: dict[Any, RunSpec] = {}
        self._respawn = _Respawn(cluster) if cluster is not None else None
        self._workers, self._next_look = 0, 0.0

    def workers(self) -> int:
        """How many workers the cluster has (asked at most every ``POLL_S``; the embedded
        cluster's missing ones replaced in time)."""
        if time.monotonic() >= self._next_look:
            info = self.client.scheduler_info(n_workers=-1)['workers']
            if self._respawn is not None:
                self._respawn({w.get('name') for w in info.values()})
            self._workers, self._next_look = len(info), time.monotonic() + POLL_S
        return self._workers

    def top_up(self) -> None:
        slots = max(1, sum(self.client.nthreads().values()))
        while len(self.futures) < slots:
            run = next(self.todo, None)
            if run is None:
                return
            future = self.client.submit(execute, run, self.campaign, self.graph, pure=False,
                                        key=f'run-{run.run_id}')
            self.futures[future] = run

    def finished(self) -> list[dict[str, Any]]:
        """The rows of the runs that finished within ``POLL_S`` (none: an empty list)."""
        try:
            done, _ = wait(list(self.futures), timeout=POLL_S, return_when='FIRST_COMPLETED')
        except TimeoutError:
            return []
        rows = []
        for future in done:
            run = self.futures.pop(future)
            try:
                rows.append(future.result())
            except Exception as exc:   # a lost worker, whatever it raised, fails this run, not the campaign
                rows.append(_failed_row(run, self.campaign, exc))
        return rows

    def cancel(self) -> None:
        self.client.cancel(list(self.futures))
        self.futures.clear()


@dataclass
class _Tally:
    flown: int = 0
    failed: int = 0
    sim: float = 0.0


def run_campaign(spec: CampaignSpec, out: Path, *, scheduler: str | None = None, workers: int | None = None,
                 progress: bool = True, new: bool = False, no_worker_timeout: float = NO_WORKER_S,
                 on_row: Callable[[dict[str, Any]], None] | None = None) -> CampaignSummary:
    """Fly every run of ``spec`` not yet in ``out``'s results, each row durable as it comes; ``new``
    moves results of another spec aside instead of refusing them."""
    start = time.monotonic()
    tally = _Tally()
    with ResultStore(out, spec.name, spec_hash(spec), report_settings(spec), new=new) as store, \
            StopSignals() as signals:
        skipped = len(store.done)
        stopped = ''
        try:
            if skipped < spec.size:
                stopped = _on_cluster(spec, store, scheduler, workers, progress, tally, signals, no_worker_timeout,
                                      on_row)
        finally:
            try:
                store.merge()
            except StoreFull as exc:
                stopped = stopped or f'{exc}; the rows stay in {store.parts.name}/, merged by the next start'
    return CampaignSummary(spec.size, skipped, tally.flown, tally.failed, time.monotonic() - start, tally.sim,
                           store.path, stopped, signals.received)


def _on_cluster(spec: CampaignSpec, store: ResultStore, scheduler: str | None, workers: int | None,
                progress: bool, tally: _Tally, signals: StopSignals, no_worker_timeout: float,
                on_row: Callable[[dict[str, Any]], None] | None) -> str:
    """Fly the runs ``store`` lacks on a cluster brought up (and down) here; why it stopped early."""
    from tqdm import tqdm

    client, cluster = start_client(scheduler, workers)
    bar = tqdm(total=spec.size, initial=len(store.done), unit='run', disable=not progress, dynamic_ncols=True)
    bags = store.out.absolute() / BAGS
    graph = GraphOptions(str(bags), spec.keep_bags) if spec.mode == 'graph' else None
    flight = _Flight(client, spec.name, (r for r in expand(spec) if r.run_id not in store.done), cluster, graph)
    try:
        return _fly(flight, store, tally, bar, signals, no_worker_timeout, on_row)
    finally:
        flight.cancel()
        bar.close()
        client.close()
        if cluster is not None:
            cluster.close()
        with contextlib.suppress(OSError):   # no bag kept (or none yet): the directory goes
            bags.rmdir()


def _fly(flight: _Flight, store: ResultStore, tally: _Tally, bar: Any, signals: StopSignals,
         no_worker_timeout: float, on_row: Callable[[dict[str, Any]], None] | None) -> str:
    """Hand out the runs and write their rows until none is left; why it stopped early ('' if not)."""
    start = time.monotonic()
    idle_since: float | None = None
    flight.top_up()
    while flight.futures:
        if signals.name is not None:
            return f'stopped by {signals.name}'
        rows = flight.finished()
        for row in rows:
            try:
                store.add(row)
            except StoreFull as exc:
                return f'{exc}: the run {row["run_id"]} is not recorded'
            tally.flown += 1
            tally.failed += row['outcome'] == 'failed'
            tally.sim += row.get('sim_time') or 0.0
            wall = time.monotonic() - start
            bar.set_postfix(failed=tally.failed, rtf=f'{tally.sim / wall:.0f}x' if wall > 0 else '-')
            bar.update()
            if on_row is not None:
                on_row(row)
        if rows:
            flight.top_up()
        if flight.workers():
            idle_since = None
        elif idle_since is None:
            idle_since = time.monotonic()
        elif time.monotonic() - idle_since > no_worker_timeout:
            return f'the cluster has had no worker for {no_worker_timeout:g} s'
    return ''
