"""No ``--set KEY=VALUE``, however mangled, gives a traceback.

Each example takes a shipped scenario and one to three sets: a key that is a real field's dotted
path, a top-level or command-source key, or any text; a value that is random YAML-ish text (flow
and block punctuation, anchors, aliases, tags, quotes), a dumped random value, deep nesting,
a huge number (a long run of digits, a long hex integer, a float with a huge exponent, YAML 1.2
forms), or aliases that multiply. Loading the scenario with them must apply them (the scenario
is valid) or raise a ConfigError of one line, and nothing else.
"""

from __future__ import annotations

from collections.abc import Iterator
from itertools import pairwise
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from repo_paths import SCENARIOS

from auv_config.errors import ConfigError
from auv_config.overrides import SOURCE_KEYS, TOP_KEYS
from auv_config.scenario import load_scenario

pytestmark = pytest.mark.slow

NAMES = sorted(p.stem for p in SCENARIOS.glob('*.yaml'))


def _paths(node: Any, path: tuple[str, ...] = ()) -> Iterator[str]:
    """The dotted path of every mapping key under ``node``."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield '.'.join((*path, str(key)))
            yield from _paths(value, (*path, str(key)))


FIELDS = sorted({p for name in NAMES for p in _paths(yaml.safe_load((SCENARIOS / f'{name}.yaml').read_text()))})
KEYS = st.one_of(st.sampled_from(FIELDS), st.sampled_from(TOP_KEYS + SOURCE_KEYS), st.text(max_size=20))

YAMLISH = st.text(alphabet='[]{}:,-?&*!|>\'"#%@` \n\t0123456789.eE+_xyz~', max_size=60)
LEAVES = st.one_of(st.floats(), st.integers(), st.text(max_size=10), st.booleans(), st.none())
DUMPED = st.recursive(LEAVES, lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=6), inner,
                                                                                            max_size=3),
                      max_leaves=12).map(lambda v: yaml.safe_dump(v, default_flow_style=True).strip())


@st.composite
def nesting(draw: st.DrawFn) -> str:
    """Lists or flow mappings nested up to 5000 deep, closed or not."""
    depth = draw(st.integers(1, 5000))
    opener, closer = draw(st.sampled_from([('[', ']'), ('{a: ', '}'), ('[{a: ', '}]'), ('- ', '')]))
    return opener * depth + '0' + closer * draw(st.integers(0, depth))


@st.composite
def huge_number(draw: st.DrawFn) -> str:
    """A number past what an int or a float holds, or in a YAML 1.2 form."""
    digits = '9' * draw(st.one_of(st.sampled_from([4300, 4301, 6000]), st.integers(1, 6000)))
    sign = draw(st.sampled_from(['', '-', '+']))
    return sign + draw(st.sampled_from([
        digits, f'0x{"f" * len(digits)}', f'{digits}.5', f'1e{digits}', f'1.5e-{digits}', f'.{digits}', f'{digits}e3',
        f'{digits[:400]}', f'1_{digits}', '1e300', '1E-3', '-2.5e+4', '.5', '.inf', '.NaN', '1e309',
    ]))


@st.composite
def aliases(draw: st.DrawFn) -> str:
    """Anchored lists whose aliases multiply, ``levels`` deep and ``width`` wide."""
    levels, width = draw(st.integers(1, 12)), draw(st.integers(1, 12))
    names = [f'n{i}' for i in range(levels + 1)]
    parts = [f'{names[0]}: &{names[0]} [{", ".join(["x"] * width)}]']
    parts += [f'{c}: &{c} [{", ".join([f"*{p}"] * width)}]' for p, c in pairwise(names)]
    return '{' + ', '.join(parts) + '}'


VALUES = st.one_of(YAMLISH, DUMPED, nesting(), huge_number(), aliases())


def _fuzz(n: int) -> settings:
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@_fuzz(600)
@given(name=st.sampled_from(NAMES), sets=st.lists(st.tuples(KEYS, VALUES), min_size=1, max_size=3))
def test_a_mangled_set_applies_or_is_refused_in_one_line(name: str, sets: list[tuple[str, str]]) -> None:
    try:
        load_scenario(name, sets=[f'{key}={value}' for key, value in sets])
    except ConfigError as exc:
        assert str(exc) and '\n' not in str(exc), str(exc)
