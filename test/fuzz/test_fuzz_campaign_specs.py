"""No campaign spec, however mangled, gives a traceback.

Each example takes a shipped campaign spec (config/campaigns/) and mutates it: a node replaced by
a wrong type, a non-finite, huge or negative number, an empty or deeply nested container; a key
deleted; an unknown key added. ``parse_spec`` must return a spec (whose run count is within the
bound, whose hash is computed and whose first run is listed at once) or raise a ConfigError of
one line naming the campaign.
"""

from __future__ import annotations

import copy
import math
from typing import Any

import pytest
import yaml
from document_paths import nested, walk
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from repo_paths import CONFIG

from auv_campaign.runs import expand
from auv_campaign.spec import MAX_RUNS, parse_spec, spec_hash
from auv_config.errors import ConfigError

pytestmark = pytest.mark.slow

SPECS = {p.stem: yaml.safe_load(p.read_text()) for p in sorted((CONFIG / 'campaigns').glob('*.yaml'))}


LEAVES = st.one_of(
    st.sampled_from((math.nan, math.inf, -math.inf, 10**400, 1e300, -1, 0, 0.5, 2**32, 4294967295, 999999)),
    st.floats(), st.integers(), st.text(max_size=10), st.booleans(), st.none(),
    st.sampled_from(([], {}, '', 'calm', 'turning_circle', 'cte_rms', 'heading.lam', '../x')),
)
VALUES = st.one_of(LEAVES, st.lists(LEAVES, max_size=4), st.dictionaries(st.text(max_size=6), LEAVES, max_size=3),
                   st.integers(2, 60).map(nested))


@st.composite
def mangled(draw: st.DrawFn) -> tuple[str, Any]:
    name = draw(st.sampled_from(sorted(SPECS)))
    doc = copy.deepcopy(SPECS[name])
    for _ in range(draw(st.integers(1, 3))):
        paths = [p for p in walk(doc) if p]
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent = doc
        for key in path[:-1]:
            parent = parent[key]
        how = draw(st.sampled_from(('replace', 'delete', 'add')))
        if how == 'replace':
            parent[path[-1]] = draw(VALUES)
        elif how == 'delete':
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=8))] = draw(VALUES)
    return name, doc


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(mangled())
def test_a_mangled_spec_is_a_spec_or_one_line(case: tuple[str, Any]) -> None:
    name, doc = case
    try:
        spec = parse_spec(doc, f'campaign {name}')
    except ConfigError as exc:
        text = str(exc)
        assert text.startswith(f'campaign {name}') and '\n' not in text, text
        return
    assert 1 <= spec.size <= MAX_RUNS
    assert len(spec_hash(spec)) == 64
    assert next(expand(spec)).scenario
