"""What a waiting node says it waits for (``auv_ros.graph``): its own endpoints short of peers, and
for the plant what each node not yet announced lacks, from a snapshot of the ROS graph."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from auv_ros import graph as g

NODES = ('plant', 'navigator', 'waypoint_switcher', 'guidance', 'heading_controller', 'limiter')
SPEC = g.GraphSpec()
HEADING_ENDPOINTS = ('/control/command', '/control/heading/state', '/nav/odom', '/guidance/state')


def _view(up: Mapping[str, g.Endpoints], others: Sequence[str] = ()) -> g.GraphView:
    """The graph with the nodes of ``up`` on their endpoints, and nodes ``others`` on none."""
    topics = {t for e in up.values() for t in (*e.publishes, *e.subscribes)}
    return g.GraphView(frozenset((*up, *others)),
                       {t: tuple(n for n, e in up.items() if t in e.publishes) for t in topics},
                       {t: tuple(n for n, e in up.items() if t in e.subscribes) for t in topics})


def _running(*kinds: str) -> dict[str, g.Endpoints]:
    return {k: g.endpoints(k, SPEC) for k in kinds}


def test_own_endpoints_short_of_peers_one_text_each_publishers_first() -> None:
    want_subs, want_pubs = g.expected_peers(NODES, 'plant', SPEC)
    have_subs = {**want_subs, '/clock': 1, '/sensors/dvl': 0}
    have_pubs = {**want_pubs, '/actuators/command': 0}
    assert g.unmatched(want_subs, have_subs, want_pubs, have_pubs) == (
        '1 of 2 subscribers on /clock matched', 'no subscriber on /sensors/dvl matched',
        'no publisher on /actuators/command matched')
    assert g.unmatched(want_subs, {**want_subs, '/clock': 3}, want_pubs, want_pubs) == ()


def test_a_node_not_in_the_graph_names_the_topics_it_should_have() -> None:
    view = _view(_running('plant', 'navigator', 'waypoint_switcher', 'guidance', 'limiter'))
    assert g.waiting_report({'heading_controller'}, NODES, SPEC, view) == (
        "waiting for heading_controller: no node 'heading_controller' in the graph (it should publish "
        '/control/command, /control/heading/state and subscribe /nav/odom, /guidance/state)',)


def test_a_node_up_without_some_of_its_endpoints_names_them() -> None:
    partial = g.Endpoints(('/control/heading/state',), ('/guidance/state',))
    view = _view({**_running('plant', 'navigator', 'waypoint_switcher', 'guidance', 'limiter'),
                  'heading_controller': partial})
    assert g.lacking('heading_controller', NODES, SPEC, view) == (
        'not publishing /control/command; not subscribed to /nav/odom')


def test_a_node_with_all_its_endpoints_names_the_peers_missing() -> None:
    view = _view(_running('plant', 'waypoint_switcher', 'heading_controller', 'limiter'))
    assert g.lacking('heading_controller', NODES, SPEC, view) == (
        'no publisher on /nav/odom; no publisher on /guidance/state')
    # the navigator's /nav/odom: 3 subscribers expected (switcher, guidance, controller), 2 up
    view = _view(_running('plant', 'navigator', 'waypoint_switcher', 'heading_controller', 'limiter'))
    assert g.lacking('navigator', NODES, SPEC, view) == '2 of 3 subscribers on /nav/odom'


def test_a_node_with_everything_up_has_not_announced_itself() -> None:
    view = _view(_running(*NODES))
    assert g.lacking('guidance', NODES, SPEC, view) == g.NOT_ANNOUNCED == 'up, but not announced on /sim/ready'


def test_names_that_are_no_node_kind_of_the_scenario_have_no_endpoints_to_check() -> None:
    """The launcher's monitor, a user's own node: whether a node of that name is up."""
    assert g.waiting_report(['my_node', 'auv_sim_monitor'], NODES, SPEC, _view(_running(*NODES), ['my_node'])) == (
        "waiting for auv_sim_monitor: no node 'auv_sim_monitor' in the graph",
        'waiting for my_node: up, but not announced on /sim/ready')


def test_the_topics_to_look_at_are_the_waited_for_kinds_endpoints_once_each() -> None:
    assert g.watched_topics(['heading_controller', 'my_node', 'guidance'], NODES, SPEC) == (
        *HEADING_ENDPOINTS, '/guidance/reference', '/guidance/leg')


EXTERNAL_HEADING = g.GraphSpec(record_topics=('/control/command', '/control/heading/state'),
                               external=frozenset({'heading_controller'}))


def test_peers_of_a_node_of_ones_own_wait_only_for_its_chain_endpoints() -> None:
    assert g.required('heading_controller', EXTERNAL_HEADING) == g.Endpoints(
        ('/control/command',), ('/nav/odom', '/guidance/state'))
    assert g.required('heading_controller', SPEC) == g.endpoints('heading_controller', SPEC)
    nodes = (*NODES, 'recorder')
    _, recorder_pubs = g.expected_peers(nodes, 'recorder', EXTERNAL_HEADING)
    assert recorder_pubs == {'/control/command': 1, '/control/heading/state': 0}
    _, limiter_pubs = g.expected_peers(nodes, 'limiter', EXTERNAL_HEADING)
    assert limiter_pubs['/control/command'] == 1
    # the recorder still takes the diagnostics topic, should the node publish it
    assert g.recordable(nodes, ('/control/heading/state',), EXTERNAL_HEADING) == ('/control/heading/state',)


def test_a_kind_started_twice_is_seen_as_excess_publishers() -> None:
    up = _running(*NODES)
    view = _view(up)
    topics = g.published_topics(NODES, SPEC)
    assert '/control/command' in topics and '/sim/ready' not in topics
    assert g.excess_publishers(NODES, SPEC, view) == ()
    doubled = g.GraphView(view.nodes, {**view.publishers, '/control/command': ('heading_controller', 'my_heading')},
                          view.subscribers)
    assert g.excess_publishers(NODES, SPEC, doubled) == (
        '/control/command: 2 publishers (heading_controller, my_heading), the graph has 1',)
    unnamed = g.GraphView(view.nodes, {**view.publishers, '/control/command': ('heading_controller',
                                                                               g.DDS_UNKNOWN_NAME)}, view.subscribers)
    assert g.excess_publishers(NODES, SPEC, unnamed) == (
        '/control/command: 2 publishers (a node not named yet, heading_controller), the graph has 1',)
