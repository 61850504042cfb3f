"""``external:``: which kinds of a graph may be the user's own process, and how their command is given."""

from __future__ import annotations

import pytest

from auv_config.errors import ConfigError
from auv_config.external import external_set
from auv_config.scenario import load_scenario


def test_commands_and_nodes_started_by_hand() -> None:
    sc = load_scenario('gao2012_s_route', sets=['external.heading_controller=python3 "my node.py" --fast',
                                                'external.navigator=null', 'external.limiter=[./lim, -v]'])
    assert sc.external == {'heading_controller': ('python3', 'my node.py', '--fast'), 'navigator': None,
                           'limiter': ('./lim', '-v')}
    assert 'heading_controller' in sc.nodes            # still a node of the graph: someone else's
    assert load_scenario('turning_circle').external == {}


@pytest.mark.parametrize(('text', 'message'), [
    ('external.plant=x', 'scenario.external.plant: cannot be external: it owns the simulation and /clock'),
    ('external.heading_controller=x', 'scenario.external.heading_controller: is not a node of this graph; external '
                                      'may name open_loop, limiter, recorder'),
    ('external.limiter=[]', 'scenario.external.limiter: must be a command line (a non-empty list of strings, or one '
                            'string), or null to start the node by hand; got []'),
    ('external.limiter=[a, 1]', 'scenario.external.limiter: must be a command line'),
    ('external.limiter="a \'b"', 'scenario.external.limiter: cannot be split into a command line (No closing '
                                 'quotation)'),
    ('external=[1]', 'scenario.external: must be a mapping, got list'),
])
def test_what_cannot_be_external_is_one_line(text: str, message: str) -> None:
    with pytest.raises(ConfigError) as err:
        load_scenario('turning_circle', sets=[text])
    assert str(err.value).startswith(message) and '\n' not in str(err.value)


def test_the_cli_option_is_a_set() -> None:
    assert external_set('navigator') == 'external.navigator=null'
    assert external_set('heading_controller=python3 x.py') == 'external.heading_controller="python3 x.py"'
    assert external_set('guidance=') == 'external.guidance=""'       # then refused: an empty command line
