"""A running node's law parameters through the standard parameter services (what ``ros2 param
list/get/describe/set`` call): the scenario's values exactly, read-only, and changed before start
by a ``set`` given as a string array."""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from typing import Any

import pytest
import rclpy
from rcl_interfaces.msg import Parameter as ParameterMsg
from rcl_interfaces.msg import ParameterType
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters, SetParameters
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter, parameter_value_to_python
from rclpy.signals import SignalHandlerOptions

from auv_config.errors import ConfigError
from auv_config.law_parameters import law_parameters
from auv_config.scenario import load_scenario
from auv_ros.registry import node_class
from auv_ros.runtime import ScenarioNode

pytestmark = pytest.mark.graph
SCENARIO = 'gao2012_s_route'
#: how long a service call may take (wall s) before the test fails
CALL_TIMEOUT = 10.0


class _Caller:
    """A client node calling a running node's parameter services, both on one executor."""

    def __init__(self, executor: EventsExecutor, client: Node, target: str) -> None:
        self.executor, self.client, self.target = executor, client, target

    def call(self, srv_type: Any, service: str, request: Any) -> Any:
        """The response of ``/<target>/<service>``, spinning until it arrives."""
        client = self.client.create_client(srv_type, f'/{self.target}/{service}')
        try:
            assert client.wait_for_service(timeout_sec=CALL_TIMEOUT)
            future = client.call_async(request)
            self.executor.spin_until_future_complete(future, timeout_sec=CALL_TIMEOUT)
            assert future.done()
            return future.result()
        finally:
            self.client.destroy_client(client)

    def names(self) -> list[str]:
        return list(self.call(ListParameters, 'list_parameters', ListParameters.Request()).result.names)

    def values(self, names: Sequence[str]) -> dict[str, Any]:
        response = self.call(GetParameters, 'get_parameters', GetParameters.Request(names=list(names)))
        return {n: _plain(parameter_value_to_python(v)) for n, v in zip(names, response.values, strict=True)}


def _plain(value: Any) -> Any:
    """A parameter's value with an array as a list."""
    return value if isinstance(value, bool | int | float | str) else list(value)


@contextmanager
def _running(domain: int, kind: str, overrides: dict[str, Any],
             args: Sequence[str] = ()) -> Iterator[tuple[ScenarioNode, _Caller]]:
    """Node ``kind`` (``overrides``; ``args`` its command line's ``--ros-args``) and a caller of its
    parameter services, spinning in one Context on ``domain``."""
    context = Context()
    rclpy.init(args=['test', '--ros-args', *args] if args else None, context=context, domain_id=domain,
               signal_handler_options=SignalHandlerOptions.NO)
    executor = EventsExecutor(context=context)
    nodes: list[Node] = []
    try:
        node = node_class(kind)(context, overrides)
        nodes.append(node)
        nodes.append(rclpy.create_node('parameter_client', context=context))
        for n in nodes:
            executor.add_node(n)
        yield node, _Caller(executor, nodes[1], kind)
    finally:
        executor.shutdown()
        for n in nodes:
            n.destroy_node()
        rclpy.shutdown(context=context)


@pytest.mark.parametrize('kind', ['heading_controller', 'depth_controller', 'guidance', 'navigator'])
def test_a_nodes_law_parameters_are_the_scenarios_values_through_the_services(ros_domain: int, kind: str) -> None:
    """list_parameters names every law parameter; get_parameters gives the scenario's exact values;
    describe_parameters marks them read-only with their description; set_parameters is refused."""
    laws = law_parameters(load_scenario(SCENARIO), kind)
    assert laws
    with _running(ros_domain, kind, {'scenario': SCENARIO}) as (_, caller):
        names = caller.names()
        assert {'scenario', 'set'} | {p.name for p in laws} <= set(names)
        assert caller.values([p.name for p in laws]) == {p.name: p.value for p in laws}
        described = caller.call(DescribeParameters, 'describe_parameters',
                                DescribeParameters.Request(names=[p.name for p in laws])).descriptors
        assert [(d.name, d.read_only, d.description, d.additional_constraints) for d in described] == [
            (p.name, True, p.description, p.rule) for p in laws]
        first = laws[-1]
        change = ParameterMsg(name=first.name, value=Parameter(first.name, value=first.value).to_parameter_msg().value)
        results = caller.call(SetParameters, 'set_parameters', SetParameters.Request(parameters=[change])).results
        assert [r.successful for r in results] == [False]
        assert 'read-only' in results[0].reason


def test_the_heading_law_is_the_typed_parameters(ros_domain: int) -> None:
    """The type a string, gains doubles: what `ros2 param get` prints."""
    with _running(ros_domain, 'heading_controller', {'scenario': SCENARIO}) as (_, caller):
        response = caller.call(GetParameters, 'get_parameters', GetParameters.Request(
            names=['controllers.heading.type', 'controllers.heading.lam']))
        assert [(v.type, v.string_value, v.double_value) for v in response.values] == [
            (ParameterType.PARAMETER_STRING, 'gao2012_heading_smc', 0.0), (ParameterType.PARAMETER_DOUBLE, '', 0.1)]


@pytest.mark.parametrize('args', [
    (),
    ('-p', "set:=['controllers.heading.lam=0.25','controllers.heading.rate_tau=7']"),
])
def test_a_string_array_set_changes_the_law_and_its_parameters(ros_domain: int, args: tuple[str, ...]) -> None:
    """``set`` as a string array, given as an override or on the command line (``-p set:=[...]``):
    the law and the parameters the services show both have the set values."""
    sets = ['controllers.heading.lam=0.25', 'controllers.heading.rate_tau=7']
    overrides: dict[str, Any] = {'scenario': SCENARIO} if args else {'scenario': SCENARIO, 'set': sets}
    with _running(ros_domain, 'heading_controller', overrides, args) as (node, caller):
        assert caller.values(['set']) == {'set': sets}
        assert caller.values(['controllers.heading.lam', 'controllers.heading.rate_tau']) == {
            'controllers.heading.lam': 0.25, 'controllers.heading.rate_tau': 7.0}
        law = node.scenario.gnc.controllers['heading'].params.params
        assert (law.lam, law.rate_tau) == (0.25, 7.0)


@pytest.mark.parametrize(('value', 'why'), [
    (0.3, 'parameters controllers.heading.lam overridden'),
    (1, "Trying to set parameter 'controllers.heading.lam' to '1' of type 'INTEGER', expecting type 'DOUBLE': "
        'controllers.heading.lam'),
])
def test_a_law_parameter_given_as_an_override_is_refused_naming_the_set(ros_domain: int, value: object,
                                                                        why: str) -> None:
    """``-p controllers.heading.lam:=0.3`` would show a value the law does not have: one ConfigError
    line saying to give it as a set; the scenario's own value is accepted."""
    context = Context()
    rclpy.init(context=context, domain_id=ros_domain, signal_handler_options=SignalHandlerOptions.NO)
    try:
        node_class('heading_controller')(context, {'scenario': SCENARIO, 'controllers.heading.lam': 0.1}).destroy_node()
        with pytest.raises(ConfigError) as info:
            node_class('heading_controller')(context, {'scenario': SCENARIO, 'controllers.heading.lam': value})
        assert str(info.value) == (f'{why}: a law parameter is read from the scenario; give it as a set '
                                   '(--set NAME=VALUE, or -p set:="[\'NAME=VALUE\']"), not as -p NAME:=VALUE')
    finally:
        rclpy.shutdown(context=context)
