"""The ``set`` parameter takes the run's ``--set`` as the launcher passes them (a JSON list in a
string) and as a user types them on a command line (``-p set:="['a=1','b=2']"``: a string array)."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

import pytest
import rclpy
from rclpy.context import Context

from auv_config.errors import ConfigError
from auv_ros.runtime import ScenarioNode, sets_parameter

SCENARIO = 'gao2012_s_route'


class _Probe(ScenarioNode):
    """A scenario node and nothing more (the limiter's endpoints)."""

    kind = 'limiter'


@pytest.mark.parametrize(('value', 'sets'), [
    ('["seed=8", "sea=waves"]', ('seed=8', 'sea=waves')),
    (['seed=8', 'sea=waves'], ('seed=8', 'sea=waves')),
    ('[]', ()),
    ('', ()),
    (None, ()),          # `-p set:=[]`: ROS leaves the parameter unset
])
def test_sets_from_a_json_string_or_a_string_array(value: object, sets: tuple[str, ...]) -> None:
    assert sets_parameter(value) == sets


@pytest.mark.parametrize(('value', 'message'), [
    ('seed=8', 'parameter set: must be a string array or a JSON list of KEY=VALUE strings '
               '(Expecting value: line 1 column 1 (char 0))'),
    ('{"seed": 8}', "parameter set: must be a string array or a JSON list of KEY=VALUE strings, got {'seed': 8}"),
    ([1, 2], 'parameter set: must be a string array or a JSON list of KEY=VALUE strings, got [1, 2]'),
    (True, 'parameter set: must be a string array or a JSON list of KEY=VALUE strings, got True'),
])
def test_anything_else_is_one_config_error(value: object, message: str) -> None:
    with pytest.raises(ConfigError) as info:
        sets_parameter(value)
    assert str(info.value) == message


@contextmanager
def _context(domain: int, args: Sequence[str] = ()) -> Iterator[Context]:
    ctx = Context()
    rclpy.init(args=['probe', '--ros-args', *args] if args else None, context=ctx, domain_id=domain)
    try:
        yield ctx
    finally:
        rclpy.shutdown(context=ctx)


def _seed(context: Context, overrides: dict[str, Any] | None = None) -> int:
    node = _Probe(context, {'scenario': SCENARIO, **(overrides or {})})
    try:
        return node.scenario.seed
    finally:
        node.destroy_node()


def test_a_node_takes_the_sets_as_a_json_string_or_a_string_array(ros_domain: int) -> None:
    with _context(ros_domain) as context:
        assert _seed(context, {'set': '["seed=8"]'}) == 8
        assert _seed(context, {'set': ['seed=9']}) == 9


@pytest.mark.parametrize(('arg', 'seed'), [("set:=['seed=10','sea=waves']", 10), ('set:="[\\"seed=11\\"]"', 11)])
def test_a_node_takes_the_sets_from_its_command_line_in_either_form(ros_domain: int, arg: str, seed: int) -> None:
    with _context(ros_domain, ('-p', arg)) as context:
        assert _seed(context) == seed
