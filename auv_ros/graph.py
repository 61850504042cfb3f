"""Which node kind publishes and subscribes what: the basis of the start-up barrier.

Derived from the node-kind table (``auv_msgs_py.node_kinds``) and the scenario: the navigator
subscribes what its navigator reads (the vehicle's sensors, or the truth), the plant publishes
only the sensors the vehicle carries, the recorder subscribes the recorded topics. Each node
waits until every endpoint it has is matched to at least the number of peers this predicts
for the scenario's node set, then announces itself on /sim/ready; the plant starts stepping
only when all expected nodes have announced themselves and its own endpoints are matched. A
normal lockstep run therefore loses no message and times out on no step.

A node of the user's own (``external``) need not announce itself: its peers wait for the
endpoints of its kind that the lockstep chain needs (``required``), not for the ones the table
marks optional (diagnostics out, advisory in), and the plant starts a settle time after the rest
is up (``EXTERNAL_SETTLE_S``; for one that announces itself, a settle time after it does): its
peers see its endpoints before its own writers have matched theirs, and a first answer sent then
misses the recorder. The plant refuses to start a graph
with more publishers on a topic than its kinds have (``excess_publishers``): a kind started twice,
the project's node beside the user's.

A node that waits says why every few seconds: which of its endpoints lack peers (``unmatched``)
and, the plant, what each node it waits for lacks as the ROS graph shows it (``waiting_report``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from auv_msgs_py import topics as tp
from auv_msgs_py.node_kinds import KINDS, RECORDER


@dataclass(frozen=True)
class Endpoints:
    """Topic names a node kind publishes and subscribes."""

    publishes: tuple[str, ...]
    subscribes: tuple[str, ...]


@dataclass(frozen=True)
class GraphSpec:
    """What varies with the scenario: the navigator's inputs, the vehicle's sensors, the
    recorded topics."""

    nav_inputs: tuple[str, ...] = ('imu', 'dvl', 'depth')
    sensors: tuple[str, ...] = ('imu', 'dvl', 'depth')
    record_topics: tuple[str, ...] = ()
    #: node kind → the topics its law reads, where they differ from the table's (a controller
    #: that reads the obstacle sensor)
    reads: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    #: the kinds that are the user's own processes (``Scenario.external``)
    external: frozenset[str] = frozenset()


#: wall seconds the plant waits, once the rest is up, for the nodes of the user's own (announced
#: or not): their peers see their endpoints, but their own side of the match may lag (a first
#: command lost to a writer not yet matched: the bag then lacks the answer to step 0)
EXTERNAL_SETTLE_S = 0.5


_SENSOR_TOPICS = {**{name: tp.INPUT_TOPICS[name].name for name in ('imu', 'dvl', 'depth', 'usbl', 'gps')},
                  'obstacles': tp.OBSTACLE_SENSOR.name}


def endpoints(kind: str, spec: GraphSpec) -> Endpoints:
    """Endpoints of ``kind`` in a graph of ``spec``."""
    if kind == RECORDER:
        return Endpoints(publishes=(), subscribes=spec.record_topics)
    table = KINDS[kind]
    if kind == 'navigator':
        return Endpoints(table.publishes, tuple(tp.INPUT_TOPICS[n].name for n in spec.nav_inputs))
    if kind == 'plant':
        absent = {topic for name, topic in _SENSOR_TOPICS.items() if name not in spec.sensors}
        return Endpoints(tuple(t for t in table.publishes if t not in absent), table.subscribes)
    return Endpoints(table.publishes, spec.reads.get(kind, table.subscribes))


def required(kind: str, spec: GraphSpec) -> Endpoints:
    """The endpoints of ``kind`` its peers wait for: all of them for the project's node, those
    outside the table's ``optional`` for a node of the user's own."""
    ends = endpoints(kind, spec)
    if kind not in spec.external:
        return ends
    optional = KINDS[kind].optional
    return Endpoints(tuple(t for t in ends.publishes if t not in optional),
                     tuple(t for t in ends.subscribes if t not in optional))


def recordable(nodes: Iterable[str], wanted: Sequence[str], spec: GraphSpec) -> tuple[str, ...]:
    """The topics of ``wanted`` that some node of the graph publishes."""
    published = {t for n in nodes if n != RECORDER for t in endpoints(n, spec).publishes}
    return tuple(t for t in wanted if t in published)


def expected_peers(nodes: Sequence[str], me: str, spec: GraphSpec) -> tuple[dict[str, int], dict[str, int]]:
    """(subscribers per published topic, publishers per subscribed topic) ``me`` should see."""
    others = [required(n, spec) for n in nodes if n != me]
    mine = endpoints(me, spec)
    subs = {t: sum(t in o.subscribes for o in others) for t in mine.publishes}
    pubs = {t: sum(t in o.publishes for o in others) for t in mine.subscribes}
    return subs, pubs


@dataclass(frozen=True)
class GraphView:
    """What a node sees of the ROS graph at one moment: the names of the nodes in it, and per
    topic the names of the nodes with a publisher (a subscription) on it."""

    nodes: frozenset[str]
    publishers: Mapping[str, tuple[str, ...]]
    subscribers: Mapping[str, tuple[str, ...]]


def _peers(role: str, topic: str, have: int, want: int) -> str:
    """``no publisher on /x`` or ``1 of 2 publishers on /x``."""
    return f'no {role} on {topic}' if have == 0 else f'{have} of {want} {role}s on {topic}'


def unmatched(want_subs: Mapping[str, int], have_subs: Mapping[str, int],
              want_pubs: Mapping[str, int], have_pubs: Mapping[str, int]) -> tuple[str, ...]:
    """A node's endpoints matched to fewer peers than ``expected_peers`` predicts, one text each
    (``no subscriber on /x matched``, ``1 of 2 publishers on /y matched``), its publishers first;
    none when every endpoint is matched. ``have_*``: the peers matched per topic."""
    return tuple(f'{_peers(role, t, have[t], n)} matched'
                 for role, want, have in (('subscriber', want_subs, have_subs), ('publisher', want_pubs, have_pubs))
                 for t, n in want.items() if have[t] < n)


#: what ``lacking`` says of a node that is up with everything it needs but has not announced itself
NOT_ANNOUNCED = 'up, but not announced on /sim/ready'


def _others(names: tuple[str, ...], kind: str) -> int:
    return sum(n != kind for n in names)


def _listed(verb: str, topics: Sequence[str]) -> list[str]:
    return [f'{verb} {", ".join(topics)}'] if topics else []


def lacking(kind: str, nodes: Sequence[str], spec: GraphSpec, view: GraphView) -> str:
    """Why a node of ``kind`` may not have announced itself on /sim/ready yet, as ``view`` shows
    the graph: that no node of that name is in it (and which topics it should publish and
    subscribe); or the endpoints of its kind it lacks (``not publishing /a, /b; not subscribed
    to /c``); or the peers its endpoints lack (``no publisher on /c; 1 of 2 subscribers on /a``);
    or else ``NOT_ANNOUNCED``. A name that is no node kind of the scenario's ``nodes`` (the
    launcher's monitor, a user's node) has no endpoints to check."""
    mine = required(kind, spec) if kind in nodes else Endpoints((), ())
    if kind not in view.nodes:
        should = _listed('publish', mine.publishes) + _listed('subscribe', mine.subscribes)
        return f'no node {kind!r} in the graph' + (f' (it should {" and ".join(should)})' if should else '')
    own = (_listed('not publishing', [t for t in mine.publishes if kind not in view.publishers.get(t, ())])
           + _listed('not subscribed to', [t for t in mine.subscribes if kind not in view.subscribers.get(t, ())]))
    if own or kind not in nodes:
        return '; '.join(own) or NOT_ANNOUNCED
    want_subs, want_pubs = expected_peers(nodes, kind, spec)
    have_subs = {t: _others(view.subscribers.get(t, ()), kind) for t in want_subs}
    have_pubs = {t: _others(view.publishers.get(t, ()), kind) for t in want_pubs}
    peers = [_peers('subscriber', t, have_subs[t], n) for t, n in want_subs.items() if have_subs[t] < n]
    peers += [_peers('publisher', t, have_pubs[t], n) for t, n in want_pubs.items() if have_pubs[t] < n]
    return '; '.join(peers) or NOT_ANNOUNCED


def watched_topics(waiting_for: Iterable[str], nodes: Sequence[str], spec: GraphSpec) -> tuple[str, ...]:
    """The topics ``lacking`` looks at for the nodes of ``waiting_for``: their kinds' endpoints."""
    ends = [required(k, spec) for k in waiting_for if k in nodes]
    return tuple(dict.fromkeys(t for e in ends for t in (*e.publishes, *e.subscribes)))


def waiting_report(waiting_for: Iterable[str], nodes: Sequence[str], spec: GraphSpec,
                   view: GraphView) -> tuple[str, ...]:
    """One line per node the plant still waits for (``waiting_for``, in name order):
    ``waiting for <name>: <what it lacks>`` (``lacking``)."""
    return tuple(f'waiting for {k}: {lacking(k, nodes, spec, view)}' for k in sorted(waiting_for))


#: the node name the ROS graph gives an endpoint before discovery has told its node's name
DDS_UNKNOWN_NAME = '_NODE_NAME_UNKNOWN_'
#: how ``excess_publishers`` names such an endpoint's node
UNNAMED = 'a node not named yet'


def excess_publishers(nodes: Sequence[str], spec: GraphSpec, view: GraphView) -> tuple[str, ...]:
    """One line per topic with more publishers in ``view`` than the kinds of ``nodes`` have
    (each counted with every topic of its kind, optional ones included): ``/control/command:
    4 publishers (depth_controller, heading_controller, heading_controller, speed_controller),
    the graph has 3``; a node whose name discovery has not told yet is ``UNNAMED``. None for a
    graph whose every kind runs once."""
    lines = []
    for topic, names in view.publishers.items():
        have = sum(topic in endpoints(n, spec).publishes for n in nodes if n != RECORDER)
        if len(names) > have:
            named = sorted(UNNAMED if n == DDS_UNKNOWN_NAME else n for n in names)
            lines.append(f'{topic}: {len(names)} publishers ({", ".join(named)}), the graph has {have}')
    return tuple(lines)


def published_topics(nodes: Iterable[str], spec: GraphSpec) -> tuple[str, ...]:
    """Every topic some kind of ``nodes`` publishes: those ``excess_publishers`` looks at."""
    return tuple(dict.fromkeys(t for n in nodes if n != RECORDER for t in endpoints(n, spec).publishes))
