"""The results of a campaign: one Parquet file (pyarrow), a row per run, written as runs finish.

Rows are appended in small Parquet parts under ``results.parts/`` (each written to a temporary
name and renamed, so a part is whole or absent), and merged into ``results.parquet`` when the
campaign ends, is interrupted, or is started again. A campaign killed outright therefore loses
no finished row: its parts are merged by the next start, which skips every run already there.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from auv_campaign.errors import CampaignError

RESULTS = 'results.parquet'
PARTS = 'results.parts'
#: the schema metadata key of the spec's report settings (the report reads them from the file alone)
SPEC_KEY = b'auv_campaign.spec'


def read_results(path: Path) -> pa.Table:
    """A results file (``results.parquet``) as a table."""
    try:
        return pq.read_table(path)
    except (OSError, pa.ArrowException) as exc:
        raise CampaignError(f'{path}: not a readable campaign results file ({exc})') from exc


def _column(values: list[Any]) -> list[Any]:
    """A column's values, as text if they mix kinds (a grid over numbers and words)."""
    kinds = {type(v) for v in values if v is not None}
    if len(kinds) > 1 and not kinds <= {int, float}:
        return [None if v is None else str(v) for v in values]
    return values


def _table(rows: Iterable[Mapping[str, Any]]) -> pa.Table:
    """Rows as a table: a column per key of any row (null where a row has none)."""
    rows = list(rows)
    keys = list(dict.fromkeys(k for r in rows for k in r))
    return pa.table({k: _column([r.get(k) for r in rows]) for k in keys})


class ResultStore:
    """The results of one campaign directory."""

    def __init__(self, out: Path, campaign: str, meta: Mapping[str, Any]) -> None:
        self.out = out
        self.campaign = campaign
        self._meta = {SPEC_KEY: json.dumps(dict(meta)).encode()}
        self.path = out / RESULTS
        self.parts = out / PARTS
        self._pending: list[dict[str, Any]] = []
        self._next = 0
        self.merge()
        self.done = self._done_ids()
        if self.done and (pq.read_schema(self.path).metadata or {}).get(SPEC_KEY) != self._meta[SPEC_KEY]:
            self._write(read_results(self.path))   # the spec's report settings changed: the file says so

    def _write(self, table: pa.Table) -> None:
        """Replace ``results.parquet`` atomically, with the spec's report settings."""
        tmp = self.path.with_suffix('.tmp')
        pq.write_table(table.replace_schema_metadata(self._meta), tmp)
        os.replace(tmp, self.path)

    def _done_ids(self) -> set[str]:
        if not self.path.exists():
            return set()
        table = read_results(self.path)
        names = set(table.column('campaign').to_pylist())
        if names - {self.campaign}:
            raise CampaignError(f'{self.out}: holds the results of campaign {", ".join(sorted(names))}, not '
                                f'{self.campaign}; choose another --out')
        return set(table.column('run_id').to_pylist())

    def add(self, row: Mapping[str, Any]) -> None:
        """Queue one finished run (``flush`` writes it)."""
        self._pending.append(dict(row))

    def flush(self) -> None:
        """Write the queued rows as one part (atomically)."""
        if not self._pending:
            return
        self.parts.mkdir(parents=True, exist_ok=True)
        while (self.parts / f'part-{self._next:06d}.parquet').exists():
            self._next += 1
        final = self.parts / f'part-{self._next:06d}.parquet'
        tmp = final.with_suffix('.tmp')
        pq.write_table(_table(self._pending), tmp)
        os.replace(tmp, final)
        self.done.update(r['run_id'] for r in self._pending)
        self._pending.clear()

    def merge(self) -> None:
        """Fold every part into ``results.parquet`` (one row per run id, the newest kept)."""
        parts = sorted(self.parts.glob('part-*.parquet')) if self.parts.exists() else []
        if not parts:
            return
        tables = [read_results(self.path)] if self.path.exists() else []
        tables += [read_results(p) for p in parts]
        rows = [r for t in tables for r in t.to_pylist()]
        newest = {r['run_id']: r for r in rows}
        self._write(_table(newest.values()))
        for p in parts:
            p.unlink()
        self.parts.rmdir()
