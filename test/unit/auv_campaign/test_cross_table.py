"""The controller × vehicle table of a crossed campaign: each law with the guidance it flew, and a
cell that did not complete every run saying what ended the others."""

from __future__ import annotations

from typing import Any

from auv_campaign.report import cross_table, reason_kind
from auv_campaign.spec import submerged_sets


def _row(seed: int, sea: str, outcome: str = 'complete', reason: str = '', swap: str = '') -> dict[str, Any]:
    return {'scenario': 'guo2003_square', 'sea': sea, 'seed': seed, 'vehicle': 'auv_hm1', 'guidance': 'guo2003_los',
            'heading_controller': 'guo2003_smflc', 'swap': swap, 'outcome': outcome, 'reason': reason,
            'cte_rms_long': 0.5 + 0.1 * seed}


def test_a_cell_names_the_guidance_and_what_ended_the_runs_that_did_not_complete() -> None:
    rows = [_row(s, 'calm') for s in range(1, 5)] + [
        _row(1, 'waves', 'aborted', 'broached at t = 12.30 s: the hull is 7% out of the water'),
        _row(2, 'waves', 'aborted', 'broached at t = 40.00 s: the hull is 6% out of the water'),
        _row(3, 'waves', 'aborted', 'the mission did not complete within its duration'),
        _row(4, 'waves')]
    lines = cross_table(rows, {'heading': ['cte_rms_long']}, ['calm', 'waves'])
    assert lines[0] == '| controller (plane) | vehicle | scenario | guidance | metric | calm | waves |'
    assert lines[2] == ('| guo2003_smflc (heading) | auv_hm1 | guo2003_square | guo2003_los | cte_rms_long (m) | '
                        '0.75 / 0.885 | 0.75 / 0.885 (1/4 complete: broached 2, time spent 1) |')


def test_the_kinds_of_end() -> None:
    assert reason_kind({'outcome': 'aborted', 'reason': 'broached at t = 1 s'}) == 'broached'
    assert reason_kind({'outcome': 'over_budget', 'reason': 'over its wall budget'}) == 'over budget'
    assert reason_kind({'outcome': 'failed', 'reason': 'ZeroDivisionError: float division by zero'}) == \
        'ZeroDivisionError'


def test_in_waves_a_shallow_constant_depth_scenario_dives_to_the_vehicle_s_operating_depth() -> None:
    """The AUV-HM1 (operating depth 6 m) on Guo's square at 2 m: in waves its start and depth
    reference go to 6 m; in calm water, and a route with a depth profile of its own, stay."""
    assert submerged_sets('guo2003_square', 'waves') == ('initial.position=[0.0, 0.0, 6.0]',
                                                         'guidance.depth_profile=[[0.0, 6.0]]')
    assert submerged_sets('guo2003_square', 'calm') == ()
    assert submerged_sets('gao2012_3d', 'waves') == ()
