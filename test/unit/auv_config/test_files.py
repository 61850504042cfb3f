"""The YAML reader of the configuration: YAML 1.2's floats besides YAML 1.1's, every shipped file
read exactly as before."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from repo_paths import CONFIG, SCENARIOS

from auv_config.errors import ConfigError
from auv_config.files import parse_yaml, read_yaml
from auv_config.scenario import load_scenario


@pytest.mark.parametrize('path', sorted(CONFIG.rglob('*.yaml')), ids=lambda p: str(p.relative_to(CONFIG)))
def test_a_shipped_file_reads_as_yaml_1_1_reads_it(path: Path) -> None:
    """Value for value and type for type (the reprs: 12 == 12.0, but not as text)."""
    assert repr(read_yaml(path, 'x')) == repr(yaml.safe_load(path.read_text()))


def test_a_yaml_1_2_float_in_a_file_is_refused_by_the_fields_bound(tmp_path: Path) -> None:
    path = tmp_path / 's.yaml'
    path.write_text((SCENARIOS / 'turning_circle.yaml').read_text().replace('time_limit: 400.0', 'time_limit: 1e300'))
    with pytest.raises(ConfigError) as info:
        load_scenario(str(path))
    assert str(info.value) == ('scenario.time_limit: must be <= 50000 s (1000000 control steps of 0.05 s, the most a '
                               'run records), got 1e+300')


def test_parse_yaml_names_where_the_text_came_from() -> None:
    assert parse_yaml('{a: [1e3, 2, x]}', 'here') == {'a': [1000.0, 2, 'x']}
    with pytest.raises(ConfigError) as info:
        parse_yaml('a: 1\na: 2', 'here')
    assert str(info.value) == "here: line 2, column 1: duplicate key 'a' (first at line 1)"
