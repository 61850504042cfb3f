"""Per-step series of a run: the one store the headless runner fills as it steps and the bag reader
fills as it decodes, so that a run's analysis reads the same columns from either.

``Series`` holds stamped rows of numbers (a state vector per step); ``RecordSeries`` holds stamped
contract records (``auv_msgs_py.types``) as one typed column per field, laid out from the
record's definition (``auv_msgs_py.records.table_columns``): floats as float64, integers as
int64, flags as bool, an enum as the int8 index of its member, text as objects; a fixed tuple of
k is a (n, k) column, a numbered tuple a (n, k) column whose k the first record fixes.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any, Generic, TypeVar

import numpy as np

from auv_msgs_py.records import codec, table_columns

R = TypeVar('R')
_DTYPES: dict[type, Any] = {float: np.float64, int: np.int64, bool: np.bool_, str: object}


@dataclass(frozen=True)
class Series:
    """Rows stamped t (s), sorted by time."""

    t: np.ndarray
    values: np.ndarray  # (n, k)


#: an enum → its members' codes in a table (their indices)
_CODES: dict[type, dict[Enum, int]] = {}


#: records an append keeps as they are before writing them into the columns, a column at a time
#: (a record's fields one by one into numpy cost the headless runner ~3 µs a control step)
PENDING = 256


class RecordSeries(Generic[R]):
    """Stamped records of one type, one preallocated column per field (``capacity`` rows; a
    series that fills up doubles, which only the bag reader's stream of unknown length does).
    Appended records wait, up to ``PENDING`` of them, until a read or a full buffer writes them
    into the columns together."""

    def __init__(self, kind: type[R], capacity: int) -> None:
        self.kind = kind
        self._codec = codec(kind)
        self._capacity = max(int(capacity), 1)
        self._n = 0
        self._t = np.empty(self._capacity)
        self._columns: dict[str, np.ndarray] = {}
        #: per column: the index of its field in the record's values, its name and its enum's codes
        #: (None: stored as is)
        self._plan: list[tuple[int, str, dict[Enum, int] | None]] = []
        #: the numbered fields (index in the values, width), whose length every record must keep
        self._widths: list[tuple[int, int]] = []
        #: the plan bound to the current column arrays (index, column, codes), rebound on growth
        self._writes: list[tuple[int, np.ndarray, dict[Enum, int] | None]] = []
        #: the field values of the records appended since the last write into the columns
        self._pending: list[tuple[Any, ...]] = []

    def _allocate(self, first: R) -> None:
        """Lay out the columns from the first record (a numbered field's length is its)."""
        index = {c.name: i for i, c in enumerate(self._codec.columns)}
        for name, kind, width in table_columns(first):
            shape = (self._capacity, width) if width else (self._capacity,)
            codes = None
            if issubclass(kind, Enum):
                codes = _CODES.setdefault(kind, {m: i for i, m in enumerate(kind)})
                self._columns[name] = np.zeros(shape, dtype=np.int8)
            elif kind is float:
                self._columns[name] = np.full(shape, np.nan)
            else:
                self._columns[name] = np.full(shape, '' if kind is str else 0, dtype=_DTYPES[kind])
            self._plan.append((index[name], name, codes))
            if width:
                self._widths.append((index[name], width))
        self._bind()

    def _bind(self) -> None:
        self._writes = [(i, self._columns[name], codes) for i, name, codes in self._plan]

    def append(self, t: float, record: R) -> bool:
        """Add ``record`` stamped ``t``; False (nothing added) if a numbered field's length is not the
        first record's."""
        if not self._plan:
            self._allocate(record)
        values = self._codec.values(record)
        for i, width in self._widths:
            if len(values[i]) != width:
                return False
        if self._n == self._capacity:
            self._grow()
        self._t[self._n] = t
        self._n += 1
        pending = self._pending
        pending.append(values)
        if len(pending) == PENDING:
            self._flush()
        return True

    def _flush(self) -> None:
        """Write the pending records into the columns (rows n − len(pending) … n − 1)."""
        pending = self._pending
        if not pending:
            return
        rows = slice(self._n - len(pending), self._n)
        for i, column, codes in self._writes:
            column[rows] = [v[i] for v in pending] if codes is None else [codes[v[i]] for v in pending]
        pending.clear()

    def _grow(self) -> None:
        self._flush()
        self._capacity *= 2
        self._t = np.resize(self._t, self._capacity)
        for name, col in self._columns.items():
            self._columns[name] = np.resize(col, (self._capacity, *col.shape[1:]))
        self._bind()

    def __len__(self) -> int:
        return self._n

    @property
    def t(self) -> np.ndarray:
        """The stamps, s."""
        return self._t[:self._n]

    def __getitem__(self, name: str) -> np.ndarray:
        """The column of field ``name`` (an enum's as its member codes)."""
        self._flush()
        return self._columns[name][:self._n]

    def __contains__(self, name: object) -> bool:
        return name in self._columns

    def sorted(self) -> RecordSeries[R]:
        """The rows in time order, one per stamp (the last recorded at it), as a bag is read."""
        order = np.argsort(self.t, kind='stable')
        ts = self.t[order]
        return self._select(order[np.append(ts[1:] != ts[:-1], True)] if len(ts) else order)

    def _select(self, rows: np.ndarray) -> RecordSeries[R]:
        self._flush()
        out: RecordSeries[R] = RecordSeries(self.kind, len(rows))
        out._n, out._t, out._plan, out._widths = len(rows), self.t[rows], self._plan, self._widths
        out._columns = {name: col[:self._n][rows] for name, col in self._columns.items()}
        out._bind()
        return out
