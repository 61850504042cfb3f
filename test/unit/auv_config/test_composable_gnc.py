"""Composable GNC: every law's default parameters designed from the vehicle it flies (and a paper
scenario's kept), and a law paired with a guidance that lacks what it needs refused in one line."""

from __future__ import annotations

import math
import re

import pytest

from auv_config.controllers import CONTROLLERS
from auv_config.errors import ConfigError
from auv_config.guidance import GUIDANCE
from auv_config.scenario import load_scenario
from auv_msgs_py.types import OPTIONAL_REFERENCES


def _design(scenario: str, *sets: str) -> dict:
    gnc = load_scenario(scenario, sets=sets).gnc
    assert gnc is not None
    return gnc.designs['heading']


def test_the_smflc_on_the_nps_auv2_takes_the_rudder_s_authority() -> None:
    """G_u = N_max = 2337.1 N·m at 1.5 m/s (test_yaw_authority); G_ψ = Φ / ε* with Φ = 28.97°;
    the design record names both as designed from the vehicle, beside the authority."""
    design = _design('gao2012_s_route', 'controllers.heading={type: guo2003_smflc}')
    assert design['g_u'] == pytest.approx(2337.09, abs=0.01)
    epsilon = design['input']['cores'][3]        # S_1 of the 2 m + 1 = 5 cores
    assert math.degrees(design['g_psi'] * epsilon) == pytest.approx(28.97, abs=0.01)
    assert design['from_vehicle'] == ['g_u', 'g_psi_deg']
    assert design['authority']['moment'] == design['g_u']
    crisp = _design('gao2012_s_route', 'controllers.heading={type: guo2003_boundary_layer}')
    assert crisp['gain'] == pytest.approx(2337.09, abs=0.01)
    assert math.degrees(crisp['layer']) == pytest.approx(28.97, abs=0.01)
    assert crisp['from_vehicle'] == ['layer_deg', 'gain']


def test_a_paper_scenario_keeps_its_paper_s_numbers() -> None:
    design = _design('guo2003_square')
    assert (design['g_u'], math.degrees(design['g_psi'])) == pytest.approx((93.16, 16.2))
    assert 'from_vehicle' not in design


def test_the_smflc_on_maritime_i_is_widened_to_its_balance_bound() -> None:
    """The rate-limited layer of the light Maritime I (4.0°) would break the balance bound (23);
    the designed G_ψ is the least that meets it, with 1 % to spare."""
    design = _design('underactuated_circle', 'controllers.heading={type: guo2003_smflc}')
    bound = (80.0 / 0.3) * (0.7 / 0.3) * design['g_psi'] / design['g_u']
    assert design['g_u'] == pytest.approx(100.0)
    assert bound == pytest.approx(1.01 * 2.0, rel=1e-3)   # the map's slope at the origin is 2


def test_a_law_with_a_guidance_that_lacks_what_it_needs_is_refused_naming_both() -> None:
    with pytest.raises(ConfigError, match='^' + re.escape(
            'scenario.command_source.controllers.depth.type: nguyen2020_pitch needs the guidance\'s desired_pitch, '
            'which guidance gao2012_los_cte does not give (of the optional references desired_pitch, '
            'desired_speed, reference_velocity, reference_acceleration, desired_heading_rate it gives '
            'desired_heading_rate)') + '$'):
        load_scenario('nguyen2020_dive_cruise_ascend', sets=('guidance={type: gao2012_los_cte}',))


def test_what_the_entries_declare_is_among_the_optional_references() -> None:
    for name in GUIDANCE:
        assert set(GUIDANCE[name].provides) <= set(OPTIONAL_REFERENCES), name
    for name in CONTROLLERS:
        assert set(CONTROLLERS[name].needs) <= set(OPTIONAL_REFERENCES), name
