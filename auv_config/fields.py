"""Typed readers for YAML mappings that fail with one message naming the field.

``Fields(data, 'scenario.timing')`` reads ``timing`` entries; every error reads like
``scenario.timing.dt: must be a finite number > 0, got -1``. Unknown keys are errors too
(they are almost always typos), listing the allowed ones.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from typing import Any

from auv_config.errors import ConfigError

_MISSING = object()


class Fields:
    """A mapping being validated, with the dotted path of where it came from."""

    def __init__(self, data: Any, path: str) -> None:
        if not isinstance(data, Mapping):
            raise ConfigError(f'{path}: must be a mapping, got {type(data).__name__}')
        self.data: Mapping[str, Any] = data
        self.path = path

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
                raise ConfigError(
                    f'{self.where(str(key))}: unknown field; allowed: {", ".join(allowed)}'
                )

    def has(self, key: str) -> bool:
        """Whether ``key`` is present."""
        return key in self.data

    def raw(self, key: str, default: Any = _MISSING) -> Any:
        """The value at ``key`` unchecked, or ``default``; missing without default → error."""
        if key in self.data:
            return self.data[key]
        if default is _MISSING:
            raise self.error(key, 'missing required field')
        return default

    def sub(self, key: str, default: Any = _MISSING) -> Fields:
        """The nested mapping at ``key``."""
        return Fields(self.raw(key, default), self.where(key))

    def number(
        self,
        key: str,
        default: Any = _MISSING,
        *,
        low: float | None = None,
        high: float | None = None,
        strict_low: bool = False,
    ) -> float:
        """A finite float in [low, high] (or (low, high] with ``strict_low``)."""
        return check_number(self.raw(key, default), self.where(key), low=low, high=high,
                            strict_low=strict_low)

    def positive(self, key: str, default: Any = _MISSING) -> float:
        """A finite float > 0."""
        return self.number(key, default, low=0.0, strict_low=True)

    def integer(self, key: str, default: Any = _MISSING, *, low: int = 0, high: int | None = None) -> int:
        """An integer in [low, high]."""
        value = self.raw(key, default)
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(key, f'must be an integer, got {value!r}')
        if value < low or (high is not None and value > high):
            rng = f'[{low}, {high}]' if high is not None else f'>= {low}'
            raise self.error(key, f'must be an integer {rng}, got {value}')
        return value

    def string(self, key: str, default: Any = _MISSING, *, choices: Iterable[str] | None = None) -> str:
        """A string, optionally one of ``choices``."""
        value = self.raw(key, default)
        if not isinstance(value, str):
            raise self.error(key, f'must be a string, got {value!r}')
        if choices is not None:
            choices = tuple(choices)
            if value not in choices:
                raise self.error(key, f'must be one of {", ".join(choices)}; got {value!r}')
        return value

    def boolean(self, key: str, default: Any = _MISSING) -> bool:
        """A bool."""
        value = self.raw(key, default)
        if not isinstance(value, bool):
            raise self.error(key, f'must be true or false, got {value!r}')
        return value

    def vector(self, key: str, length: int, default: Any = _MISSING) -> tuple[float, ...]:
        """A list of ``length`` finite numbers."""
        value = self.raw(key, default)
        if not isinstance(value, list | tuple) or len(value) != length:
            raise self.error(key, f'must be a list of {length} numbers, got {value!r}')
        return tuple(check_number(v, f'{self.where(key)}[{i}]') for i, v in enumerate(value))


def check_number(
    value: Any,
    where: str,
    *,
    low: float | None = None,
    high: float | None = None,
    strict_low: bool = False,
) -> float:
    """``value`` as a finite float within the bounds, else a ConfigError naming ``where``."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ConfigError(f'{where}: must be a finite number{_bounds(low, high, strict_low)}, got {value!r}')
    value = float(value)
    below = low is not None and (value <= low if strict_low else value < low)
    above = high is not None and value > high
    if below or above:
        raise ConfigError(f'{where}: must be a finite number{_bounds(low, high, strict_low)}, got {value:g}')
    return value


def _bounds(low: float | None, high: float | None, strict_low: bool) -> str:
    if low is None and high is None:
        return ''
    if high is None:
        return f' {">" if strict_low else ">="} {low:g}'
    if low is None:
        return f' <= {high:g}'
    return f' in {"(" if strict_low else "["}{low:g}, {high:g}]'


def points(f: Fields, key: str, names: str, least: int) -> list[tuple[float, float]]:
    """A YAML list of at least ``least`` [a, b] number pairs (``names`` says what a, b are)."""
    raw = f.raw(key)
    where = f.where(key)
    if not isinstance(raw, list) or len(raw) < least:
        raise f.error(key, f'must be a list of at least {least} [{names}] points, got {raw!r}')
    out = []
    for i, p in enumerate(raw):
        if not isinstance(p, list | tuple) or len(p) != 2:
            raise f.error(key, f'[{i}] must be [{names}], got {p!r}')
        out.append((check_number(p[0], f'{where}[{i}][0]'), check_number(p[1], f'{where}[{i}][1]')))
    return out
