"""A campaign under faults: killed outright at random points (≥ 20 times), its workers killed at
random points (≥ 20 times), two campaigns racing on one --out (≥ 20 times), SIGTERM and SIGHUP,
a cluster left without workers, a disk full before and during the campaign and a read-only one.
Whatever happens: every file in --out is whole, no finished row is lost or kept twice, nothing is
left running, and the campaign started again completes with exactly the spec's runs."""

from __future__ import annotations

import errno
import os
import random
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pyarrow.parquet as pq
import pytest
import yaml
from launch_helpers import cmdline, wait_until

from auv_campaign import engine, results
from auv_campaign.engine import run_campaign
from auv_campaign.results import PARTS, RESULTS, ResultStore
from auv_campaign.runs import expand
from auv_campaign.spec import load_spec

pytestmark = [pytest.mark.slow, pytest.mark.timeout(900)]
TRIALS = 20
#: sim s of a run in the fault tests that kill a flying campaign: ~50 ms of a worker's time (a
#: worker loads the scenario once, so a 3 s run takes ~3 ms and 300 of them are over at once)
FLYING_S = 120.0
#: sim s of each raced run: long enough (the turning circle's time limit) that the two campaigns, started together,
#: overlap on the machine however their start-ups differ
RACE_S = 400.0


def _spec(tmp_path: Path, count: int, duration: float = 3.0, name: str = 'faults') -> Path:
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump({'name': name, 'scenarios': ['turning_circle'], 'seas': ['calm'],
                                    'seeds': {'first': 1, 'count': count}, 'duration': duration,
                                    'headline': ['mission_time']}))
    return path


def _campaign(spec: Path, out: Path, *extra: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, '-m', 'auv_sim.cli', 'campaign', str(spec), '--out', str(out), '--quiet',
                             *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _descendants(pid: int) -> set[int]:
    """Every live process below ``pid``."""
    parents: dict[int, int] = {}
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                parents[int(entry.name)] = int((entry / 'stat').read_text().rsplit(')', 1)[1].split()[1])
            except (OSError, IndexError, ValueError):
                continue
    out, frontier = set(), {pid}
    while frontier:
        frontier = {p for p, pp in parents.items() if pp in frontier} - out
        out |= frontier
    return out


def _alive(pid: int) -> bool:
    try:
        return Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def _durable_ids(out: Path) -> list[str]:
    """The run ids --out holds (results and parts), every file read whole."""
    files = ([out / RESULTS] if (out / RESULTS).exists() else []) + sorted((out / PARTS).glob('part-*.parquet'))
    return [i for f in files for i in pq.read_table(f).column('run_id').to_pylist()]


def _rows_while_it_runs(out: Path) -> int:
    """How many rows --out holds, read while the campaign may be merging (0 when a part is gone, or
    when results.parquet was replaced between pyarrow's reads of it: its footer from one file, its
    pages from the next)."""
    try:
        return len(set(_durable_ids(out)))
    except OSError:
        return 0


def _final_ids(out: Path) -> list[str]:
    assert not (out / PARTS).exists()
    return pq.read_table(out / RESULTS).column('run_id').to_pylist()


def test_kill_9_at_random_points_keeps_every_finished_row(tmp_path: Path) -> None:
    spec = _spec(tmp_path, 300, duration=FLYING_S)
    out = tmp_path / 'out'
    rng = random.Random(7)
    kept = 0
    for trial in range(TRIALS):
        proc = _campaign(spec, out, '--workers', '1')
        if trial % 2:   # while it starts (or flies, if it starts fast) ...
            time.sleep(rng.uniform(0.3, 6.0))        # the fault's moment, not a synchronisation
        else:           # ... or once it flies: after a row of its own, at a random point of the next runs
            wait_until(lambda k=kept: _rows_while_it_runs(out) > k, 120.0, 'a row')
            time.sleep(rng.uniform(0.0, 1.5))
        below = _descendants(proc.pid)
        proc.kill()
        proc.wait()
        wait_until(lambda b=below: not any(_alive(p) for p in b), 10.0, 'the workers end with their campaign')
        ids = set(_durable_ids(out))                 # every file whole
        assert len(ids) >= kept                      # no row once on disk is lost
        kept = len(ids)
        if (out / RESULTS).exists():
            merged = pq.read_table(out / RESULTS).column('run_id').to_pylist()
            assert len(merged) == len(set(merged))   # none kept twice
    assert 0 < kept < 300
    done = _campaign(spec, out, '--workers', '2')
    _, err = done.communicate(timeout=600)
    assert done.returncode == 0, err
    ids = _final_ids(out)
    assert sorted(ids) == sorted(r.run_id for r in expand(load_spec(str(spec))))


def test_workers_killed_at_random_points(tmp_path: Path) -> None:
    spec = _spec(tmp_path, 600, duration=FLYING_S)
    out = tmp_path / 'out'
    proc = _campaign(spec, out, '--workers', '2')
    wait_until(lambda: _rows_while_it_runs(out) > 0, 120.0, 'a first row')   # the cluster is up
    rng = random.Random(11)
    kills = 0
    while kills < TRIALS and proc.poll() is None:
        time.sleep(rng.uniform(0.3, 2.5))            # the fault's moment
        workers = [p for p in _descendants(proc.pid) if 'spawn_main' in cmdline(p)]
        if workers:
            os.kill(rng.choice(workers), signal.SIGKILL)
            kills += 1
    _, err = proc.communicate(timeout=600)
    assert kills == TRIALS, f'the campaign ended before its workers were killed 20 times: {err}'
    if proc.returncode != 0:   # a loaded machine: the nannies could not restart workers for a while
        assert proc.returncode == 1 and err.splitlines()[-1] == (
            f'auv-sim: campaign the cluster has had no worker for {engine.NO_WORKER_S:g} s; its finished runs are '
            f'kept in {out}: start it again to resume'), err
        proc = _campaign(spec, out, '--workers', '2')   # resumed: every run once, whatever was killed
        _, err = proc.communicate(timeout=600)
    assert proc.returncode == 0, err
    rows = pq.read_table(out / RESULTS).to_pylist()
    assert sorted(r['run_id'] for r in rows) == sorted(r.run_id for r in expand(load_spec(str(spec))))
    assert {r['outcome'] for r in rows} <= {'complete', 'failed'}
    assert all('KilledWorker' in r['reason'] for r in rows if r['outcome'] == 'failed')
    report = (out / 'campaign.md').read_text()
    assert report.splitlines()[2].startswith('600 runs: ')


def _cluster(workers: int) -> Any:
    """A Dask cluster of the test's own (on free ports only, as the embedded one)."""
    from distributed import LocalCluster

    return LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None,
                        scheduler_kwargs={'dashboard': False, 'dashboard_address': '127.0.0.1:0'})


@pytest.fixture(scope='module')
def scheduler() -> Iterator[str]:
    with _cluster(2) as cluster:
        yield cluster.scheduler_address


def test_two_campaigns_racing_on_one_out(tmp_path: Path, scheduler: str) -> None:
    spec = _spec(tmp_path, 2, duration=RACE_S)
    expected = sorted(r.run_id for r in expand(load_spec(str(spec))))
    refused = 0
    for trial in range(TRIALS):
        out = tmp_path / f'out{trial}'
        pair = [_campaign(spec, out, '--scheduler', scheduler) for _ in range(2)]
        ends = [p.communicate(timeout=300) for p in pair]
        codes = sorted(p.returncode for p in pair)
        flown = [int(o.split('runs        : ')[1].split()[0]) for o, _ in ends if 'runs        : ' in o]
        assert sum(flown) == 2, ends                  # every run flown once
        assert _final_ids(out) and sorted(_final_ids(out)) == expected
        if codes == [0, 2]:
            refused += 1
            err = next(e for p, (_, e) in zip(pair, ends, strict=True) if p.returncode == 2)
            assert err.count('\n') == 1 and f'--out {out}: campaign faults (pid ' in err
            assert 'is writing there; wait for it to end or choose another --out' in err
        else:
            assert codes == [0, 0]                    # one after the other: the second found it done
    assert refused >= TRIALS // 2


@pytest.mark.parametrize('sig', [signal.SIGTERM, signal.SIGHUP, signal.SIGINT])
def test_a_signal_stops_the_campaign_with_its_rows(tmp_path: Path, sig: int) -> None:
    spec = _spec(tmp_path, 300)
    out = tmp_path / 'out'
    proc = _campaign(spec, out, '--workers', '1')
    wait_until(lambda: (out / PARTS).is_dir() and any((out / PARTS).glob('part-*')), 120.0, 'a first row')
    below = _descendants(proc.pid)
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + sig
    name = signal.Signals(sig).name
    assert err.splitlines()[-1] == (f'auv-sim: campaign stopped by {name}; its finished runs are kept in {out}: '
                                    'start it again to resume')
    assert len(_final_ids(out)) >= 1
    wait_until(lambda: not any(_alive(p) for p in below), 10.0, 'the workers end')


def test_a_cluster_without_workers_ends_the_campaign(tmp_path: Path) -> None:
    spec = load_spec(str(_spec(tmp_path, 50)))
    out = tmp_path / 'out'
    with _cluster(1) as cluster:
        def retire(row: dict[str, Any]) -> None:
            cluster.scale(0)

        summary = run_campaign(spec, out, scheduler=cluster.scheduler_address, progress=False, no_worker_timeout=3.0,
                               on_row=retire)
    assert summary.stopped == 'the cluster has had no worker for 3 s'
    assert summary.flown >= 1 and len(_final_ids(out)) == summary.flown


@contextmanager
def _tmpfs(where: Path, options: str) -> Iterator[Path]:
    where.mkdir()
    mounted = os.geteuid() == 0 and subprocess.run(['mount', '-t', 'tmpfs', '-o', options, 'tmpfs', str(where)],
                                                   check=False, capture_output=True).returncode == 0
    if not mounted:
        pytest.skip('cannot mount a tmpfs here (the store tests fake a full disk instead)')
    try:
        yield where
    finally:
        subprocess.run(['umount', '-l', str(where)], check=True)


@pytest.mark.parametrize(('options', 'inside', 'message'), [
    ('size=128k', False, 'cannot write a results part of 256 kB there (No space left on device)'),
    ('ro', True, 'cannot create it (Read-only file system)'),
    ('ro', False, 'not writable (Read-only file system)'),
])
def test_an_out_it_cannot_write_is_refused_before_flying(tmp_path: Path, options: str, inside: bool,
                                                         message: str) -> None:
    spec = _spec(tmp_path, 4)
    with _tmpfs(tmp_path / 'fs', options) as fs:
        out = fs / 'out' if inside else fs
        proc = _campaign(spec, out)
        stdout, err = proc.communicate(timeout=120)
    assert proc.returncode == 2 and err.count('\n') == 1 and message in err, err
    assert 'runs        :' not in stdout                 # nothing flown


@pytest.fixture
def small_disk(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[tuple[Path, Callable[[], None]]]:
    """A 2 MB tmpfs and what fills it up; where no tmpfs can be mounted, a directory and a faked
    full disk (every Parquet write then fails with ENOSPC)."""
    try:
        with _tmpfs(tmp_path / 'fs', 'size=2m') as fs:
            def fill() -> None:
                with (fs / 'filler').open('wb') as f:
                    with pytest.raises(OSError) as full:
                        while True:
                            f.write(b'\0' * 65536)
                    assert full.value.errno == errno.ENOSPC

            yield fs, fill
            return
    except pytest.skip.Exception:
        pass

    def fake() -> None:
        def full(*_: Any, **__: Any) -> None:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        monkeypatch.setattr(results.pq, 'write_table', full)

    yield tmp_path, fake


def test_a_disk_full_midway_stops_with_the_rows_kept(tmp_path: Path, small_disk: tuple[Path, Callable[[], None]],
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    spec = load_spec(str(_spec(tmp_path, 6)))
    fs, fill = small_disk
    written: list[str] = []

    def after_two(row: dict[str, Any]) -> None:
        written.append(row['run_id'])
        if len(written) == 2:
            fill()

    out = fs / 'out'
    summary = run_campaign(spec, out, workers=1, progress=False, on_row=after_two)
    assert summary.stopped.startswith(f'{out / PARTS}: No space left on device writing part-00000003.parquet: '
                                      'the run ')
    assert summary.flown == 2 and sorted(_durable_ids(out)) == sorted(written)
    (fs / 'filler').unlink(missing_ok=True)
    monkeypatch.undo()
    rest = run_campaign(spec, out, workers=1, progress=False)
    assert (rest.skipped, rest.flown, rest.stopped) == (2, 4, '')
    assert sorted(_final_ids(out)) == sorted(r.run_id for r in expand(spec))


def test_each_row_is_durable_before_the_next_run_is_handed_out(tmp_path: Path,
                                                               monkeypatch: pytest.MonkeyPatch) -> None:
    from distributed import Client

    spec = load_spec(str(_spec(tmp_path, 12)))
    events: list[tuple[str, str]] = []
    submit, add = Client.submit, ResultStore.add

    def logged_submit(self: Any, fn: Any, run: Any, *a: Any, **kw: Any) -> Any:
        events.append(('submit', run.run_id))
        return submit(self, fn, run, *a, **kw)

    def logged_add(self: ResultStore, row: Any) -> None:
        add(self, row)
        events.append(('durable', row['run_id']))

    monkeypatch.setattr(Client, 'submit', logged_submit)
    monkeypatch.setattr(ResultStore, 'add', logged_add)
    summary = run_campaign(spec, tmp_path / 'out', workers=2, progress=False)
    assert summary.flown == 12
    submitted = durable = 0
    for kind, _ in events:
        submitted += kind == 'submit'
        durable += kind == 'durable'
        assert submitted - durable <= 2               # in flight: at most one run per worker
    assert [i for k, i in events if k == 'durable'] and durable == 12


def test_the_run_count_is_bounded_before_expansion(tmp_path: Path) -> None:
    from auv_campaign.spec import parse_spec
    from auv_config.errors import ConfigError

    base = {'name': 'big', 'scenarios': ['turning_circle']}
    with pytest.raises(ConfigError, match=r'^big.seeds.count: must be an integer in \[1, 1000000\], got 4294967295$'):
        parse_spec({**base, 'seeds': {'first': 0, 'count': 4294967295}}, 'big')
    with pytest.raises(ConfigError, match=r'^big.seeds: the spec lists 1999998 runs; at most 1000000$'):
        parse_spec({**base, 'seas': ['calm', 'current'], 'seeds': {'first': 0, 'count': 999999}}, 'big')
    spec = parse_spec({**base, 'seeds': {'first': 0, 'count': 999999}}, 'big')
    assert spec.size == 999999 and isinstance(spec.seeds, range)
    runs = expand(spec)
    assert [next(runs).seed for _ in range(3)] == [0, 1, 2]     # listed as they are handed out


def test_scheduler_and_workers_errors_are_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from auv_sim.cli import main

    spec = str(_spec(tmp_path, 2))
    cores = os.cpu_count() or 1
    cases = [
        (['--scheduler', 'not a url'], "auv-sim: --scheduler: must be a Dask scheduler address tcp://HOST:PORT (or "
                                       "tls://), port in [1, 65535], got 'not a url'"),
        (['--scheduler', 'tcp://127.0.0.1:1'], f'auv-sim: --scheduler tcp://127.0.0.1:1: no Dask scheduler answered '
                                               f'within {engine.CONNECT_S:g} s'),
        (['--out', ''], 'auv-sim: --out: must name a directory, got an empty path'),
        (['--out', spec], f'auv-sim: --out {spec}: is a file, not a directory'),
        (['--workers', '0'], f'auv-sim: --workers: must be an integer in [1, {cores}] (the cores), got 0'),
    ]
    for extra, message in cases:
        argv = ['campaign', spec, *(['--out', str(tmp_path / 'o')] if '--out' not in extra else []), *extra]
        assert main(argv) == 2, extra
        assert capsys.readouterr().err == message + '\n'
    assert not (tmp_path / 'o').exists()


@pytest.mark.parametrize(('meta', 'columns', 'message'), [
    (b'{not json', None, 'its campaign metadata is not JSON'),
    (b'[1, 2]', None, 'metadata: must be a mapping'),
    (b'{"name": "c", "seas": ["calm"], "headline": ["nope"]}', None, "metadata.headline: unknown metric 'nope'"),
    (b'{"name": "c", "seas": ["calm"], "headline": ["cte_rms"]}', ['run_id'], 'not a campaign results file (no '
                                                                             'campaign, scenario, sea, seed, outcome '
                                                                             'column)'),
    (b'{"name": "c", "seas": ["calm"], "headline": ["cte_rms"]}', [], 'holds no runs: nothing to report'),
])
def test_campaign_report_of_crafted_files_is_one_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                      meta: bytes, columns: list[str] | None, message: str) -> None:
    import pyarrow as pa

    from auv_sim.cli import main

    names = list(results.IDENTITY) if columns is None else columns
    rows = 0 if columns == [] else 1
    table = pa.table({c: ['x'] * rows for c in (names or results.IDENTITY)})
    path = tmp_path / RESULTS
    pq.write_table(table.replace_schema_metadata({results.SPEC_KEY: meta}), path)
    assert main(['campaign-report', str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f'auv-sim: {path}') and message in err and err.count('\n') == 1, err


def _listening_ports(pid: int) -> set[int]:
    """The TCP ports process ``pid`` listens on (its sockets' inodes matched in /proc/net/tcp*)."""
    inodes = set()
    for fd in Path(f'/proc/{pid}/fd').iterdir():
        try:
            target = os.readlink(fd)
        except OSError:
            continue
        if target.startswith('socket:['):
            inodes.add(target[8:-1])
    ports = set()
    for table in ('tcp', 'tcp6'):
        for line in Path(f'/proc/net/{table}').read_text().splitlines()[1:]:
            fields = line.split()
            if fields[3] == '0A' and fields[9] in inodes:       # LISTEN
                ports.add(int(fields[1].rsplit(':', 1)[1], 16))
    return ports


def test_the_embedded_cluster_holds_no_fixed_port() -> None:
    client, cluster = engine.start_client(None, 1)
    try:
        ports = _listening_ports(os.getpid())
        assert ports and 8787 not in ports                     # the dashboard's usual port stays free
    finally:
        client.close()
        cluster.close()
