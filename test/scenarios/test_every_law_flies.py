"""Every heading, depth and speed law flies every shipped route it fits, with the parameters
designed from the vehicle: in calm water each law of the cross table's scenarios (and the Gao
S-route) completes its mission headless; and the target of composable GNC: the two laws of Guo
et al. 2003 on the NPS AUV II round the S-route on Gao's own guidance reach all seven waypoints
with a cross-track RMS of at most 1 m on the long legs."""

from __future__ import annotations

import pytest

from auv_campaign.runs import RunSpec
from auv_campaign.spec import Variant, cross_variants
from auv_campaign.worker import execute

pytestmark = pytest.mark.slow

ROUTES = ('gao2012_s_route', 'gao2012_3d', 'guo2003_square', 'nguyen2020_dive_cruise_ascend', 'underactuated_circle')
VARIANTS = [v for scenario in ROUTES for v in (Variant(scenario), *cross_variants(scenario))]


def _fly(variant: Variant) -> dict:
    return execute(RunSpec(variant.scenario, 'calm', 1, variant.sets, wall_budget=600.0), 'every_law')


@pytest.mark.parametrize('variant', VARIANTS, ids=[f'{v.scenario}:{v.swap[1] if v.swap else "own"}'
                                                   for v in VARIANTS])
def test_the_law_completes_the_route_in_calm_water(variant: Variant) -> None:
    row = _fly(variant)
    assert row['outcome'] == 'complete', row.get('reason')


def test_the_cross_variants_are_the_laws_that_fit() -> None:
    """What the registry and the vehicles offer: the SMFLC fits Maritime I once its G_ψ is designed
    to meet the balance bound (23)."""
    assert {(v.scenario, v.swap) for v in VARIANTS if v.swap} == {
        ('gao2012_s_route', ('heading', 'guo2003_smflc')), ('gao2012_s_route', ('heading', 'guo2003_boundary_layer')),
        ('gao2012_s_route', ('depth', 'gao2012_depth_smc')),
        ('gao2012_3d', ('heading', 'guo2003_smflc')), ('gao2012_3d', ('heading', 'guo2003_boundary_layer')),
        ('gao2012_3d', ('depth', 'depth_pd')),
        ('guo2003_square', ('heading', 'guo2003_boundary_layer')), ('guo2003_square', ('heading', 'underactuated_smc')),
        ('underactuated_circle', ('heading', 'guo2003_smflc')),
        ('underactuated_circle', ('heading', 'guo2003_boundary_layer'))}


@pytest.mark.parametrize('law', ['guo2003_smflc', 'guo2003_boundary_layer'])
def test_guo_s_laws_fly_the_s_route_on_gao_s_guidance_within_a_metre(law: str) -> None:
    row = _fly(Variant('gao2012_s_route', ('heading', law)))
    assert row['outcome'] == 'complete' and row['waypoints_reached'] == 7
    assert row['cte_rms_long'] <= 1.0
