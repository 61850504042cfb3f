"""The YAML reader of the configuration."""

from __future__ import annotations

import pytest

from auv_config.errors import ConfigError
from auv_config.files import parse_yaml


def test_parse_yaml_names_where_the_text_came_from() -> None:
    assert parse_yaml('{a: [1.5, 2, x]}', 'here') == {'a': [1.5, 2, 'x']}
    with pytest.raises(ConfigError) as info:
        parse_yaml('a: 1\na: 2', 'here')
    assert str(info.value) == "here: line 2, column 1: duplicate key 'a' (first at line 1)"
