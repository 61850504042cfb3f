"""The campaign result store: one campaign per directory (a lock naming its holder), every row
durable (fsynced part) before ``add`` returns, a merge that can be cut anywhere and repeated,
results bound to their spec's hash, and a directory it cannot use refused before anything flies."""

from __future__ import annotations

import errno
import json
import os
import subprocess
import sys
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from auv_campaign import results
from auv_campaign.errors import CampaignError, StoreFull
from auv_campaign.results import LOCK, PARTS, RESULTS, ResultStore

META = {'name': 'c', 'headline': ['cte_rms'], 'seas': ['calm'], 'thresholds': {}, 'table': {}}


def _row(i: int, **more: Any) -> dict[str, Any]:
    return {'run_id': f'r{i}', 'campaign': 'c', 'scenario': 's', 'sea': 'calm', 'seed': i, 'outcome': 'complete',
            'cte_rms': 0.1 * i, **more}


def _store(out: Path, spec_hash: str = 'a' * 64, **kw: Any) -> ResultStore:
    return ResultStore(out, 'c', spec_hash, META, **kw)


def _ids(path: Path) -> list[str]:
    return pq.read_table(path).column('run_id').to_pylist()


def test_a_row_is_on_disk_when_add_returns(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    synced: list[str] = []
    real = os.fsync

    def fsync(fd: int) -> None:
        synced.append(os.readlink(f'/proc/self/fd/{fd}'))
        real(fd)

    with _store(tmp_path) as store:
        monkeypatch.setattr(results.os, 'fsync', fsync)
        store.add(_row(1))
        part = tmp_path / PARTS / 'part-00000001.parquet'
        assert _ids(part) == ['r1'] and store.done == {'r1'}
        # the part's bytes under their temporary name, then the directory that holds the rename
        assert synced == [str(tmp_path / PARTS / '.part-00000001.parquet.tmp'), str(tmp_path / PARTS)]
        monkeypatch.undo()
        store.merge()
    assert _ids(tmp_path / RESULTS) == ['r1'] and not (tmp_path / PARTS).exists()


def test_a_second_holder_is_refused_naming_the_first(tmp_path: Path) -> None:
    holder = subprocess.Popen(
        [sys.executable, '-c', 'import sys; from pathlib import Path; from auv_campaign.results import ResultStore; '
         f's = ResultStore(Path({str(tmp_path)!r}), "c", "a" * 64, {{}}); print("held", flush=True); sys.stdin.read()'],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline() == 'held\n'
        with pytest.raises(CampaignError, match=rf'^--out {tmp_path}: campaign c \(pid {holder.pid} on .+, since '
                                                r'.+\) is writing there; wait for it to end or choose another --out$'):
            _store(tmp_path)
    finally:
        holder.kill()
        holder.wait()
    _store(tmp_path).close()   # the lock went with its process


def test_the_lock_is_held_until_close(tmp_path: Path) -> None:
    first = _store(tmp_path)
    with pytest.raises(CampaignError, match=f'campaign c \\(pid {os.getpid()} '):
        _store(tmp_path)
    first.close()
    _store(tmp_path).close()
    assert json.loads((tmp_path / LOCK).read_text())['pid'] == os.getpid()


def test_a_merge_cut_before_the_parts_go_is_repeated_without_duplicates(tmp_path: Path,
                                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    with _store(tmp_path) as store:
        for i in range(3):
            store.add(_row(i))
        calls = {'n': 0}
        real = Path.unlink

        def unlink(self: Path, missing_ok: bool = False) -> None:
            calls['n'] += 1
            if calls['n'] == 2:
                raise KeyboardInterrupt   # killed between removing the first part and the second
            real(self, missing_ok)

        monkeypatch.setattr(Path, 'unlink', unlink)
        with pytest.raises(KeyboardInterrupt):
            store.merge()
        monkeypatch.undo()
        assert sorted(_ids(tmp_path / RESULTS)) == ['r0', 'r1', 'r2']
        assert len(list((tmp_path / PARTS).glob('part-*'))) == 2
    with _store(tmp_path) as again:           # the next start merges what is left
        assert again.done == {'r0', 'r1', 'r2'}
    assert sorted(_ids(tmp_path / RESULTS)) == ['r0', 'r1', 'r2'] and not (tmp_path / PARTS).exists()


def test_a_write_cut_short_leaves_no_part_and_its_temporary_is_swept(tmp_path: Path) -> None:
    (tmp_path / PARTS).mkdir()
    (tmp_path / PARTS / '.part-00000007.parquet.tmp').write_bytes(b'PAR1 torn')
    (tmp_path / '.results.parquet.tmp').write_bytes(b'PAR1 torn')
    with _store(tmp_path) as store:
        assert store.done == set()
    assert sorted(p.name for p in tmp_path.iterdir()) == [LOCK, PARTS] and not any((tmp_path / PARTS).iterdir())


def test_results_are_bound_to_their_spec(tmp_path: Path) -> None:
    with _store(tmp_path, 'a' * 64) as store:
        store.add(_row(1))
        store.merge()
    with pytest.raises(CampaignError, match=rf'^--out {tmp_path}: holds results of spec aaaaaaaaaaaa, not this one '
                                            rf'\(bbbbbbbbbbbb\) in results.parquet: add --new to move them to '
                                            rf'{tmp_path}/previous-<time>/ and start afresh, or choose another --out$'):
        _store(tmp_path, 'b' * 64)
    with _store(tmp_path, 'b' * 64, new=True) as fresh:
        assert fresh.done == set()
    (aside,) = tmp_path.glob('previous-*')
    assert _ids(aside / RESULTS) == ['r1'] and not (tmp_path / RESULTS).exists()


def test_leftover_parts_of_another_spec_are_refused(tmp_path: Path) -> None:
    store = _store(tmp_path, 'a' * 64)
    store.add(_row(1))
    store._lock.release()            # killed before its merge: the part stays
    with pytest.raises(CampaignError, match=r'holds results of spec aaaaaaaaaaaa, not this one .* in part-00000001'):
        _store(tmp_path, 'b' * 64)


def test_report_settings_may_change_over_the_same_results(tmp_path: Path) -> None:
    with _store(tmp_path) as store:
        store.add(_row(1))
        store.merge()
    with ResultStore(tmp_path, 'c', 'a' * 64, {**META, 'headline': ['cte_max']}) as again:
        assert again.done == {'r1'}
    meta = pq.read_schema(tmp_path / RESULTS).metadata
    assert json.loads(meta[results.SPEC_KEY])['headline'] == ['cte_max']


@pytest.mark.parametrize(('make', 'message'), [
    (lambda d: pq.write_table(pa.table({'x': [1]}), d / RESULTS),
     'results.parquet: not a campaign results file (no auv_campaign.spec metadata): choose another --out'),
    (lambda d: (d / RESULTS).write_bytes(b'not parquet'), 'results.parquet: not a readable campaign results file'),
    (lambda d: pq.write_table(pa.table({'run_id': ['x']}).replace_schema_metadata({results.SPEC_KEY: b'{}'}),
                              d / RESULTS),
     'results.parquet: not a campaign results file (no campaign, scenario, sea, seed, outcome column)'),
])
def test_a_foreign_file_is_refused_in_one_line(tmp_path: Path, make: Any, message: str) -> None:
    make(tmp_path)
    with pytest.raises(CampaignError) as err:
        _store(tmp_path)
    assert str(err.value).startswith(f'{tmp_path}/{message}') and '\n' not in str(err.value)


def test_an_out_that_is_a_file_is_refused(tmp_path: Path) -> None:
    (tmp_path / 'f').write_text('x')
    with pytest.raises(CampaignError, match=f'^--out {tmp_path}/f: is a file, not a directory$'):
        _store(tmp_path / 'f')


def test_a_full_disk_is_store_full_and_keeps_the_rows_before(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    with _store(tmp_path) as store:
        store.add(_row(1))
        real = pq.write_table

        def full(table: pa.Table, where: Any, **kw: Any) -> None:
            real(table, where, **kw)
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

        monkeypatch.setattr(results.pq, 'write_table', full)
        with pytest.raises(StoreFull, match=f'^{tmp_path / PARTS}: No space left on device writing '
                                            'part-00000002.parquet$'):
            store.add(_row(2))
        assert store.done == {'r1'} and [p.name for p in (tmp_path / PARTS).iterdir()] == ['part-00000001.parquet']
        with pytest.raises(StoreFull):
            store.merge()
        monkeypatch.undo()
        store.merge()
    assert _ids(tmp_path / RESULTS) == ['r1']


def test_a_directory_without_room_is_refused_before_anything(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def no_room(*_: Any) -> Any:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(results.os, 'fsync', no_room)
    with pytest.raises(CampaignError, match=f'^--out {tmp_path}: cannot write a results part of 256 kB there '
                                            r'\(No space left on device\)$'):
        _store(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == [LOCK]
    monkeypatch.undo()
    _store(tmp_path).close()     # refused, and let go
