"""A node's law parameters (``auv_config.law_parameters``): what the scenario's readers took, nested
mappings flattened with dots, named as ``--set`` takes them, valued in the file's units, and every
one of them settable before start as a set."""

from __future__ import annotations

import json

import pytest
from repo_paths import SCENARIOS

from auv_config.fields import Fields, Reading
from auv_config.law_parameters import SECTIONS, LawParameter, law_parameters, ros_value
from auv_config.scenario import Scenario, load_scenario
from auv_msgs_py.node_kinds import KINDS

SCENARIO = 'gao2012_s_route'
#: the heading SMC's gains, as their scenario keys and its parameters' fields name them
HEADING_GAINS = ('design_speed', 'lam', 'eta1', 'phi1', 'lam2', 'eta2', 'phi2', 'singular_cos', 'rate_share',
                 'rate_tau')


def _values(scenario: Scenario, kind: str) -> dict[str, object]:
    return {p.name: p.value for p in law_parameters(scenario, kind)}


def test_readings_flatten_nested_mappings_with_dots_in_the_order_read() -> None:
    """A key of a nested mapping is its path below the mapping read; a default read is recorded as
    read; a mapping read twice keeps one record; a key read whole and then as a mapping is a mapping."""
    f = Fields({'a': 1.5, 'outer': {'inner': {'x': [1, 2]}, 'flag': True}, 'both': {'k': 'v'}}, 'scenario')
    f.number('a')
    f.sub('outer').sub('inner').vector('x', 2)
    f.sub('outer').boolean('flag')
    f.string('missing', 'dflt')
    f.raw('both')
    f.sub('both').string('k', choices=('v', 'w'))
    assert list(f.readings()) == [
        (('a',), Reading(1.5, 'a finite number')),
        (('outer', 'inner', 'x'), Reading([1.0, 2.0], 'a list of 2 finite numbers')),
        (('outer', 'flag'), Reading(True, 'true or false')),
        (('missing',), Reading('dflt', 'a string')),
        (('both', 'k'), Reading('v', 'one of v, w')),
    ]


@pytest.mark.parametrize(('value', 'held'), [
    (True, True), (3, 3), (0.25, 0.25), ('ekf', 'ekf'),
    ([1.0, 2.5], [1.0, 2.5]), ((1, 2.5), [1.0, 2.5]), ([1, 2], [1, 2]), (['usbl', 'gps'], ['usbl', 'gps']),
    ([True, False], [True, False]),
    ([[0.0, 1.0], [2.0, 3.0]], '[[0.0, 1.0], [2.0, 3.0]]'), ([], '[]'), ([1, 'a'], '[1, "a"]'),
    ({'rudder': 0.1}, '{"rudder": 0.1}'), ([True, 1], '[true, 1]'),
])
def test_a_value_is_held_as_itself_an_array_or_its_json_text(value: object, held: object) -> None:
    assert ros_value(value) == held
    assert type(ros_value(value)) is type(held)


def test_the_heading_controllers_parameters_are_its_laws_exactly() -> None:
    """Named by the --set path, the type first, then every gain with the value the law was built with
    (defaults filled in), described by its scenario path, its law and its rule."""
    scenario = load_scenario(SCENARIO)
    params = scenario.gnc.controllers['heading'].params.params
    laws = law_parameters(scenario, 'heading_controller')
    assert [p.name for p in laws] == ['controllers.heading.type', *(f'controllers.heading.{k}' for k in HEADING_GAINS)]
    assert laws[0].value == 'gao2012_heading_smc'
    assert {p.name: p.value for p in laws[1:]} == {f'controllers.heading.{k}': getattr(params, k)
                                                   for k in HEADING_GAINS}
    lam = laws[2]
    assert lam == LawParameter(
        'controllers.heading.lam', params.lam,
        'scenario.command_source.controllers.heading.lam (gao2012_heading_smc): a finite number > 0 and <= 10. '
        'Read-only: give it before start as a set (auv-sim run --set NAME=VALUE, or the node\'s '
        '-p set:="[\'NAME=VALUE\']"); it cannot change once the node runs.',
        'a finite number > 0 and <= 10')


def test_the_guidance_and_the_navigator_have_theirs_in_the_files_units() -> None:
    """An angle ``*_deg`` in degrees, as the file gives it; a list of names as a string array."""
    scenario = load_scenario(SCENARIO)
    assert _values(scenario, 'guidance') == {'guidance.type': 'gao2012_los_cte', 'guidance.los_enter_deg': 40.0,
                                             'guidance.los_exit_deg': 30.0, 'guidance.lookahead': 15.0,
                                             'guidance.cte_lookahead': 15.0, 'guidance.integral_gain': 0.0}
    assert _values(scenario, 'navigator') == {'navigation.type': 'ekf', 'navigation.aids': ['usbl'],
                                              'navigation.initial_sigma': 0.5, 'navigation.gate_probability': 0.999,
                                              'navigation.stale_timeout': 1.0}
    enter = law_parameters(scenario, 'guidance')[1]
    assert enter.description.startswith('scenario.command_source.guidance.los_enter_deg (gao2012_los_cte): '
                                        'a finite number in (0, 180], in degrees. ')


def test_a_set_changes_the_parameter_as_it_changes_the_law() -> None:
    scenario = load_scenario(SCENARIO, sets=('controllers.heading.lam=0.2', 'guidance.lookahead=20'))
    assert _values(scenario, 'heading_controller')['controllers.heading.lam'] == 0.2
    assert scenario.gnc.controllers['heading'].params.params.lam == 0.2
    assert _values(scenario, 'guidance')['guidance.lookahead'] == 20.0


def test_a_law_outside_a_nodes_sections_is_not_its_parameter() -> None:
    scenario = load_scenario(SCENARIO)
    assert not any(p.name.startswith('controllers.') for p in law_parameters(scenario, 'guidance'))
    assert law_parameters(scenario, 'recorder') == ()


def test_every_node_kind_has_its_sections() -> None:
    assert set(SECTIONS) == set(KINDS)


@pytest.mark.parametrize('name', sorted(p.stem for p in SCENARIOS.glob('*.yaml')))
def test_every_parameter_given_back_as_a_set_loads_the_same_scenario(name: str) -> None:
    """Every parameter of every node, given as the set ``NAME=VALUE`` (a string as itself, anything
    else as its JSON text), loads the scenario it came from: each is settable before start by name."""
    scenario = load_scenario(name)
    laws = [p for kind in SECTIONS for p in law_parameters(scenario, kind)]
    if scenario.gnc is not None:
        assert {p.name for p in laws} >= {f'controllers.{plane}.type' for plane in scenario.gnc.controllers}
    sets = tuple(f'{p.name}={p.value if isinstance(p.value, str) else json.dumps(p.value)}' for p in laws)
    again = load_scenario(name, sets=sets)
    assert again.readings == scenario.readings
