"""Records on the wire: a per-step record (a frozen dataclass of the contract) is defined once, and
its wire keys, their order and its table columns all come from ``dataclasses.fields``.

A record travels as the key/values of a DiagnosticStatus, every float as its ``repr`` (the
receiver parses back the same bits) unless its field names a format. Each field has a shape:

* a scalar, under its own name or the one key its metadata gives (``wire('path_heading_ned')``);
* a fixed tuple, one key per element (``wire('reference_north', 'reference_east')``);
* a numbered tuple of any length, as ``e1``, ``e2``, … (``numbered('e')``);
* a nested record, flattened in place;
* a tuple of named records (each with a ``name`` field), as ``<name>.<key>`` (``by_name()``).

A field with a default is optional: left off the wire while it holds its default and read back
as the default when absent.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from enum import Enum, IntEnum
from operator import attrgetter
from typing import Any, Generic, TypeVar

R = TypeVar('R')


class Shape(IntEnum):
    """How a field's values map to wire keys."""

    SCALAR = 0
    FIXED = 1
    NUMBERED = 2
    NESTED = 3
    BY_NAME = 4


def wire(*keys: str, fmt: str = '') -> dict[str, Any]:
    """Field metadata: the field's wire keys (one per element) and the format of its floats."""
    return {'keys': keys, 'fmt': fmt}


def numbered(prefix: str) -> dict[str, Any]:
    """Field metadata: a variable-length tuple of floats sent as ``prefix1``, ``prefix2``, …"""
    return {'prefix': prefix}


def by_name() -> dict[str, Any]:
    """Field metadata: a tuple of records with a ``name`` field, their keys sent as ``<name>.<key>``."""
    return {'by_name': True}


@dataclass(frozen=True)
class Column:
    """One field of a record: its name and shape, the type of its elements (float, int, bool, str,
    an enum, or a record type for a nested or by-name field), its fixed wire keys, whether it is
    optional and its default, the format of its floats ('' = repr) and a numbered field's prefix."""

    name: str
    shape: Shape
    kind: type
    keys: tuple[str, ...] = ()
    optional: bool = False
    default: Any = None
    fmt: str = ''
    prefix: str = ''


#: appends a column's key/values for its value to a list
Encoder = Callable[[Any, list[tuple[str, str]]], None]
#: a column's value in the key/values (KeyError: a required key is missing; ValueError: a value
#: will not parse or is not finite)
Decoder = Callable[[Mapping[str, str]], Any]


class RecordCodec(Generic[R]):
    """The wire form and the table columns of record type ``cls``: each column's encoder and
    decoders are built once, so that a record crosses the wire at the cost of its keys."""

    def __init__(self, cls: type[R]) -> None:
        self.cls = cls
        hints = typing.get_type_hints(cls)
        self.columns = tuple(_column(f, hints[f.name]) for f in dataclasses.fields(cls))  # type: ignore[arg-type]
        self._get = attrgetter(*(c.name for c in self.columns))
        self._encoders = tuple(_encoder(c) for c in self.columns)
        self._decoders: dict[tuple[bool, bool], tuple[Decoder, ...]] = {}

    @property
    def keys(self) -> tuple[str, ...]:
        """The fixed wire keys in order (a numbered or by-name field's depend on the record)."""
        return tuple(k for c in self.columns for k in (codec(c.kind).keys if c.shape is Shape.NESTED else c.keys))

    def values(self, record: R) -> tuple[Any, ...]:
        """The record's field values in column order."""
        got = self._get(record)
        return got if len(self.columns) > 1 else (got,)

    def encode(self, record: R) -> list[tuple[str, str]]:
        """The key/values of ``record`` in column order, optional fields at their default left off."""
        out: list[tuple[str, str]] = []
        for encode, value in zip(self._encoders, self.values(record), strict=True):
            encode(value, out)
        return out

    def decode(self, kv: Mapping[str, str], *, complete: bool = True, finite: bool = True) -> R | None:
        """The record of key/values ``kv``, or None if a required key is missing, a value will not
        parse, or (``finite``) a float of a required field is not finite. ``complete`` False: a
        missing float reads as NaN (a bag from before its key joined the contract, or another
        system's)."""
        decoders = self._decoders.get((complete, finite))
        if decoders is None:
            decoders = self._decoders[complete, finite] = tuple(_decoder(c, complete, finite) for c in self.columns)
        try:
            return self.cls(*[decode(kv) for decode in decoders])
        except (KeyError, ValueError, TypeError):
            return None


def _column(f: dataclasses.Field[Any], hint: Any) -> Column:
    """The column of field ``f`` of type ``hint``."""
    optional = f.default is not dataclasses.MISSING
    default = f.default if optional else None
    meta = f.metadata
    if 'prefix' in meta:
        return Column(f.name, Shape.NUMBERED, float, (), optional, default, prefix=meta['prefix'])
    if meta.get('by_name'):
        return Column(f.name, Shape.BY_NAME, typing.get_args(hint)[0], (), optional, default)
    if dataclasses.is_dataclass(hint):
        return Column(f.name, Shape.NESTED, hint, (), optional, default)  # type: ignore[arg-type]
    keys, fmt = tuple(meta.get('keys') or (f.name,)), meta.get('fmt', '')
    if typing.get_origin(hint) is tuple:
        args = typing.get_args(hint)
        if len(args) != len(keys) or Ellipsis in args:
            msg = f'{f.name}: a fixed tuple needs one wire key per element, has {keys}'
            raise TypeError(msg)
        return Column(f.name, Shape.FIXED, args[0], keys, optional, default, fmt)
    return Column(f.name, Shape.SCALAR, hint, keys, optional, default, fmt)


def _encoder(c: Column) -> Encoder:
    """The encoder of column ``c``."""
    if c.shape is Shape.NESTED:
        nested: RecordCodec[Any] = codec(c.kind)
        return lambda value, out: out.extend(nested.encode(value))
    if c.shape is Shape.BY_NAME:
        item: RecordCodec[Any] = codec(c.kind)
        return lambda value, out: out.extend((f'{v.name}.{k}', text) for v in value
                                             for k, text in item.encode(v) if k != 'name')
    text = _formatter(c.kind, c.fmt)
    if c.shape is Shape.NUMBERED:
        prefix = c.prefix
        return lambda value, out: out.extend((f'{prefix}{i}', text(v)) for i, v in enumerate(value, start=1))
    if c.shape is Shape.FIXED:
        keys = c.keys
        if c.optional:
            is_default = _default_test(c.default)

            def optional_tuple(value: Any, out: list[tuple[str, str]]) -> None:
                if not is_default(value):
                    out.extend(zip(keys, map(text, value), strict=True))
            return optional_tuple
        return lambda value, out: out.extend(zip(keys, map(text, value), strict=True))
    key = c.keys[0]
    if c.optional:
        is_default = _default_test(c.default)

        def optional(value: Any, out: list[tuple[str, str]]) -> None:
            if not is_default(value):
                out.append((key, text(value)))
        return optional
    return lambda value, out: out.append((key, text(value)))


def _formatter(kind: type, fmt: str) -> Callable[[Any], str]:
    """Value → its diagnostic text: a float as its repr (exact) or in ``fmt``, an enum as its value."""
    if kind is float:
        return (lambda v: format(float(v), fmt)) if fmt else (lambda v: repr(float(v)))
    if issubclass(kind, Enum):
        return lambda v: str(v.value)
    return str


def _decoder(c: Column, complete: bool, finite: bool) -> Decoder:
    """The decoder of column ``c`` (``RecordCodec.decode`` says what ``complete`` and ``finite`` mean)."""
    if c.shape is Shape.NESTED:
        nested: RecordCodec[Any] = codec(c.kind)

        def record(kv: Mapping[str, str]) -> Any:
            got = nested.decode(kv, complete=complete, finite=finite)
            if got is None:
                raise KeyError(c.name)
            return got
        return record
    if c.shape is Shape.NUMBERED:
        prefix = c.prefix

        def numbered_values(kv: Mapping[str, str]) -> tuple[float, ...]:
            count = sum(1 for k in kv if k.startswith(prefix) and k[len(prefix):].isdigit())
            return tuple(float(kv[f'{prefix}{i}']) for i in range(1, count + 1))
        return numbered_values
    if c.shape is Shape.BY_NAME:
        item: RecordCodec[Any] = codec(c.kind)
        return lambda kv: _decode_named(item, kv)
    parse = _PARSERS.get(c.kind, c.kind)
    check = finite and c.kind is float and not c.optional
    missing = c.default if c.optional else math.nan
    lenient = c.optional or (not complete and c.kind is float)

    def element(kv: Mapping[str, str], key: str) -> Any:
        text = kv.get(key)
        if text is None:
            if not lenient:
                raise KeyError(key)
            return missing
        value = parse(text)
        if check and not math.isfinite(value):
            raise ValueError(key)
        return value
    if c.shape is Shape.SCALAR:
        key = c.keys[0]
        return lambda kv: element(kv, key)
    keys = c.keys

    def fixed(kv: Mapping[str, str]) -> tuple[Any, ...]:
        if c.optional and all(k not in kv for k in keys):
            return c.default   # type: ignore[no-any-return]
        return tuple(element(kv, k) if k in kv or not c.optional else math.nan for k in keys)
    return fixed


def _decode_named(item: RecordCodec[Any], kv: Mapping[str, str]) -> tuple[Any, ...]:
    """The named records of a by-name field, in the order their names first appear: each one that
    has every key of its type."""
    names = dict.fromkeys(k.partition('.')[0] for k in kv if '.' in k)
    out = []
    for name in names:
        sub = {k[len(name) + 1:]: v for k, v in kv.items() if k.startswith(f'{name}.')}
        got = item.decode({**sub, 'name': name}, finite=False)
        if got is not None:
            out.append(got)
    return tuple(out)


def _default_test(default: Any) -> Callable[[Any], bool]:
    """Whether an optional field's value is its default (NaN is a NaN default's value)."""
    if isinstance(default, float) and math.isnan(default):
        return math.isnan
    if isinstance(default, tuple) and all(isinstance(d, float) and math.isnan(d) for d in default):
        return lambda v: all(map(math.isnan, v))
    return lambda v: bool(v == default)


def _bool(text: str) -> bool:
    if text not in ('True', 'False'):
        raise ValueError(text)
    return text == 'True'


_PARSERS: dict[type, Callable[[str], Any]] = {float: float, int: int, bool: _bool, str: str}


def codec(cls: type[R]) -> RecordCodec[R]:
    """The codec of record type ``cls`` (one per type)."""
    got = _CODECS.get(cls)
    if got is None:
        got = _CODECS[cls] = RecordCodec(cls)
    return got


_CODECS: dict[type, RecordCodec[Any]] = {}


def table_columns(record: Any) -> Iterator[tuple[str, type, int]]:
    """(name, element type, width) of each table column of records like ``record``: a scalar field
    has width 0, a fixed tuple its length, a numbered tuple the length ``record`` gives it (a
    table sized by its first record); nested and by-name fields have none."""
    c = codec(type(record))
    for column, value in zip(c.columns, c.values(record), strict=True):
        if column.shape is Shape.SCALAR:
            yield column.name, column.kind, 0
        elif column.shape in (Shape.FIXED, Shape.NUMBERED):
            yield column.name, column.kind, len(value)
