"""A node's law parameters and the scenario's parameters every node declares share one namespace:
no law parameter of any shipped scenario takes the name of one of the others."""

from __future__ import annotations

import pytest
from repo_paths import SCENARIOS

from auv_config.law_parameters import SECTIONS, law_parameters
from auv_config.scenario import load_scenario
from auv_ros.runtime import SCENARIO_PARAMETERS


@pytest.mark.parametrize('name', sorted(p.stem for p in SCENARIOS.glob('*.yaml')))
def test_no_law_parameter_is_named_as_a_scenario_parameter(name: str) -> None:
    scenario = load_scenario(name)
    names = {p.name for kind in SECTIONS for p in law_parameters(scenario, kind)}
    assert names
    assert not names & {*SCENARIO_PARAMETERS, 'use_sim_time', 'start_type_description_service'}
