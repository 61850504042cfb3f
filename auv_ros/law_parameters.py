"""A node's law parameters as read-only ROS parameters (``auv_config.law_parameters``: which,
named and valued how), declared once the scenario is loaded.

Their values are the scenario's, the run's sets applied; the standard parameter services
(``ros2 param list/get/describe``) show them and refuse to change them. An override of one of them
(``--ros-args -p NAME:=VALUE``, a parameters file) would make the parameter show a value the law
does not have: a node given one that differs from the scenario's refuses to start, naming the set
that changes it.
"""

from __future__ import annotations

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.exceptions import InvalidParameterTypeException
from rclpy.node import Node

from auv_config.errors import ConfigError
from auv_config.law_parameters import law_parameters
from auv_config.scenario import Scenario


def _refused(what: str) -> ConfigError:
    return ConfigError(f'{what}: a law parameter is read from the scenario; give it as a set '
                       '(--set NAME=VALUE, or -p set:="[\'NAME=VALUE\']"), not as -p NAME:=VALUE')


def declare_law_parameters(node: Node, kind: str, scenario: Scenario) -> None:
    """Declare the parameters of node ``kind``'s law in ``scenario`` on ``node``, read-only, at once
    (one parameter event); a ConfigError if an override gives one of them another value or type."""
    laws = law_parameters(scenario, kind)
    try:
        declared = node.declare_parameters('', [
            (p.name, p.value, ParameterDescriptor(description=p.description, additional_constraints=p.rule,
                                                  read_only=True))
            for p in laws])
    except InvalidParameterTypeException as exc:
        raise _refused(str(exc)) from exc
    differing = [p.name for p, d in zip(laws, declared, strict=True)
                 if (list(d.value) if isinstance(p.value, list) else d.value) != p.value]   # an array's as a list
    if differing:
        raise _refused(f'parameters {", ".join(differing)} overridden')
