"""Typed readers for YAML mappings that fail with one message naming the field.

``Fields(data, 'scenario.timing')`` reads ``timing`` entries; every error is one line like
``scenario.timing.dt: must be a finite number in (0, 0.1], got -1``, stating the allowed range.
Unknown keys are errors too (they are almost always typos), listing the allowed ones.

Every number is bounded: a quantity with a physical range by its range (``low``/``high``,
written "in [low, high]"), one that is only one-sided by nature — a gain, a time, a length —
by a ``ceiling`` far beyond any real use (written "> 0 and <= ceiling"), so that no accepted
value overflows or loses all precision downstream. The bounds several files share are below.
"""

from __future__ import annotations

import math
import reprlib
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from auv_config.errors import ConfigError

#: every angle in degrees (a field named ``*_deg``) lies within ±ANGLE_DEG, or a narrower range
ANGLE_DEG = 360.0
#: |north|, |east| and along-track distances (m): a quarter of the Earth's circumference
DISTANCE_M = 1.0e7
#: the greatest depth (m): the deepest ocean is 10.9 km
DEPTH_M = 11_000.0

_MISSING = object()
#: the type of a value a reader keeps (``Fields.note``)
V = TypeVar('V')
Bounds = tuple[float | None, float | None]


class _Short(reprlib.Repr):
    """``repr`` cut short, safe for any YAML value (an integer too long for ``str`` included)."""

    def __init__(self) -> None:
        super().__init__()
        self.maxstring = self.maxother = 40
        self.maxlist = self.maxtuple = self.maxdict = self.maxset = self.maxfrozenset = 6
        self.maxlevel = 2

    def repr_int(self, x: int, level: int) -> str:
        if abs(x) < 10**20:
            return repr(x)
        try:
            digits = str(len(str(abs(x))))
        except ValueError:   # past Python's int-to-str digit limit
            digits = f'about {int(x.bit_length() * math.log10(2)) + 1}'
        return f'<an integer of {digits} digits>'


_SHORT = _Short()


def shown(value: Any) -> str:
    """``repr(value)``, shortened to fit in a one-line error message."""
    return _SHORT.repr(value)


def _key(key: Any) -> str:
    """A mapping key as a path component: itself if a short printable string, else its repr."""
    return key if isinstance(key, str) and key.isprintable() and 0 < len(key) <= 60 else shown(key)


@dataclass(frozen=True)
class Reading:
    """What a reader accepted for one key: the value in the file's units (a number as a float,
    an angle in degrees; the default if the key is absent) and the rule it obeys, in the words of
    the field's error message ('a finite number > 0 and <= 10'; '' for a value read unchecked)."""

    value: Any
    rule: str = ''


class Fields:
    """A mapping being validated, with the dotted path of where it came from."""

    def __init__(self, data: Any, path: str) -> None:
        if not isinstance(data, Mapping):
            raise ConfigError(f'{path}: must be a mapping, got {type(data).__name__}')
        self.data: Mapping[str, Any] = data
        self.path = path
        #: key → what was read there: a value, or the mapping read with ``sub``
        self._read: dict[str, Reading | Fields] = {}

    def where(self, key: str) -> str:
        """Dotted path of ``key``."""
        return f'{self.path}.{key}'

    def error(self, key: str, message: str) -> ConfigError:
        """A ConfigError about ``key``."""
        return ConfigError(f'{self.where(key)}: {message}')

    def only(self, allowed: Iterable[str]) -> None:
        """Reject keys outside ``allowed``."""
        allowed = tuple(allowed)
        for key in self.data:
            if key not in allowed:
                raise ConfigError(f'{self.where(_key(key))}: unknown field; allowed: {", ".join(allowed)}')

    def has(self, key: str) -> bool:
        """Whether ``key`` is present."""
        return key in self.data

    def _value(self, key: str, default: Any) -> Any:
        if key in self.data:
            return self.data[key]
        if default is _MISSING:
            raise self.error(key, 'missing required field')
        return default

    def note(self, key: str, value: V, rule: str = '') -> V:
        """Keep ``value`` as what was accepted for ``key`` (a reader of its own calls it once the
        value is valid), unless ``key`` was read as a mapping; returns ``value``."""
        if not isinstance(self._read.get(key), Fields):
            self._read[key] = Reading(value, rule)
        return value

    def raw(self, key: str, default: Any = _MISSING) -> Any:
        """The value at ``key`` unchecked, or ``default``; missing without default → error."""
        return self.note(key, self._value(key, default))

    def sub(self, key: str, default: Any = _MISSING) -> Fields:
        """The nested mapping at ``key`` (read twice, one record of its readings)."""
        child = Fields(self._value(key, default), self.where(key))
        earlier = self._read.get(key)
        if isinstance(earlier, Fields):
            child._read = earlier._read
        self._read[key] = child
        return child

    def readings(self) -> Iterator[tuple[tuple[str, ...], Reading]]:
        """(key path below this mapping, reading) of every key read here and in the mappings read
        with ``sub``, in the order first read; a key read both whole and as a mapping, as a mapping."""
        for key, read in self._read.items():
            if isinstance(read, Fields):
                for path, reading in read.readings():
                    yield (key, *path), reading
            else:
                yield (key,), read

    def number(
        self,
        key: str,
        default: Any = _MISSING,
        *,
        low: float | None = None,
        high: float | None = None,
        strict_low: bool = False,
        ceiling: float | None = None,
    ) -> float:
        """A finite float in [low, high] (or (low, high] with ``strict_low``), or >= low and
        <= ``ceiling`` (see ``check_number``)."""
        value = check_number(self._value(key, default), self.where(key), low=low, high=high,
                             strict_low=strict_low, ceiling=ceiling)
        return self.note(key, value, f'a finite number{_bounds(low, high, strict_low, ceiling)}')

    def positive(self, key: str, default: Any = _MISSING, *, ceiling: float | None = None) -> float:
        """A finite float > 0 (and <= ``ceiling``)."""
        return self.number(key, default, low=0.0, strict_low=True, ceiling=ceiling)

    def angle(self, key: str, default: Any = _MISSING, *, low: float = -ANGLE_DEG, high: float = ANGLE_DEG,
              strict_low: bool = False) -> float:
        """An angle given in degrees (a ``*_deg`` field) in [low, high] within ±ANGLE_DEG, in radians."""
        assert key.endswith('_deg') and -ANGLE_DEG <= low < high <= ANGLE_DEG, (key, low, high)
        return math.radians(self.number(key, default, low=low, high=high, strict_low=strict_low))

    def integer(self, key: str, default: Any = _MISSING, *, low: int = 0, high: int | None = None) -> int:
        """An integer in [low, high]."""
        value = self._value(key, default)
        rng = f'in [{low}, {high}]' if high is not None else f'>= {low}'
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f'must be an integer {rng}, got {shown(value)}')
        if value < low or (high is not None and value > high):
            raise self.error(key, f'must be an integer {rng}, got {shown(value)}')
        return self.note(key, value, f'an integer {rng}')

    def string(self, key: str, default: Any = _MISSING, *, choices: Iterable[str] | None = None) -> str:
        """A string, optionally one of ``choices``."""
        value = self._value(key, default)
        if choices is not None:
            choices = tuple(choices)
            if not isinstance(value, str) or value not in choices:
                raise self.error(key, f'must be one of {", ".join(choices)}; got {shown(value)}')
        if not isinstance(value, str):
            raise self.error(key, f'must be a string, got {shown(value)}')
        return self.note(key, value, f'one of {", ".join(choices)}' if choices is not None else 'a string')

    def boolean(self, key: str, default: Any = _MISSING) -> bool:
        """A bool."""
        value = self._value(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f'must be true or false, got {shown(value)}')
        return self.note(key, value, 'true or false')

    def vector(self, key: str, length: int, default: Any = _MISSING, *, low: float | Sequence[float] | None = None,
               high: float | Sequence[float] | None = None) -> tuple[float, ...]:
        """A list of ``length`` finite numbers, each in [low, high] (a bound per component if a sequence)."""
        value = self._value(key, default)
        if not isinstance(value, list | tuple) or len(value) != length:
            raise self.error(key, f'must be a list of {length} numbers, got {shown(value)}')
        lows = low if isinstance(low, Sequence) else (low,) * length
        highs = high if isinstance(high, Sequence) else (high,) * length
        out = tuple(check_number(v, f'{self.where(key)}[{i}]', low=lo, high=hi)
                    for i, (v, lo, hi) in enumerate(zip(value, lows, highs, strict=True)))
        self.note(key, list(out), f'a list of {length} finite numbers')
        return out


def check_number(
    value: Any,
    where: str,
    *,
    low: float | None = None,
    high: float | None = None,
    strict_low: bool = False,
    ceiling: float | None = None,
) -> float:
    """``value`` as a finite float within the bounds, else a ConfigError naming ``where``.

    [low, high] — (low, high] with ``strict_low`` — is a range ("in [low, high]"); ``ceiling``
    caps a quantity bounded below only by nature ("> low and <= ceiling"); not both."""
    assert high is None or ceiling is None
    rng = _bounds(low, high, strict_low, ceiling)
    if isinstance(value, bool) or not isinstance(value, int | float) or not _finite(value):
        raise ConfigError(f'{where}: must be a finite number{rng}, got {shown(value)}')
    number = float(value)
    top = high if high is not None else ceiling
    below = low is not None and (number <= low if strict_low else number < low)
    if below or (top is not None and number > top):
        raise ConfigError(f'{where}: must be a finite number{rng}, got {number:g}')
    return number


def _finite(value: float) -> bool:
    """Whether a YAML number is a finite float (an integer too large for a float is not)."""
    try:
        return math.isfinite(value)
    except OverflowError:
        return False


def _bounds(low: float | None, high: float | None, strict_low: bool, ceiling: float | None) -> str:
    """The allowed range as a phrase: ' in [low, high]', ' > low and <= ceiling', ' >= low', ..."""
    if low is not None and high is not None:
        return f' in {"(" if strict_low else "["}{low:g}, {high:g}]'
    parts = [f'{">" if strict_low else ">="} {low:g}'] if low is not None else []
    top = high if high is not None else ceiling
    if top is not None:
        parts.append(f'<= {top:g}')
    return f' {" and ".join(parts)}' if parts else ''


def points(f: Fields, key: str, names: str, least: int,
           bounds: tuple[Bounds, Bounds] = ((None, None), (None, None))) -> list[tuple[float, float]]:
    """A YAML list of at least ``least`` [a, b] number pairs (``names`` says what a, b are),
    a within ``bounds[0]`` and b within ``bounds[1]`` (each (low, high), None for no bound)."""
    return [(a, b) for a, b in rows(f, key, names, least, bounds, noun='points')]


def rows(f: Fields, key: str, names: str, least: int, bounds: Sequence[Bounds],
         noun: str = 'rows') -> list[tuple[float, ...]]:
    """A YAML list of at least ``least`` rows of len(bounds) numbers (``names`` says what they
    are), each within its (low, high) bounds (None for no bound)."""
    raw = f.raw(key)
    where = f.where(key)
    if not isinstance(raw, list) or len(raw) < least:
        raise f.error(key, f'must be a list of at least {least} [{names}] {noun}, got {shown(raw)}')
    out = []
    for i, p in enumerate(raw):
        if not isinstance(p, list | tuple) or len(p) != len(bounds):
            raise ConfigError(f'{where}[{i}]: must be [{names}], got {shown(p)}')
        out.append(tuple(check_number(v, f'{where}[{i}][{j}]', low=low, high=high)
                         for j, (v, (low, high)) in enumerate(zip(p, bounds, strict=True))))
    f.note(key, [list(row) for row in out], f'a list of at least {least} [{names}] {noun}')
    return out
