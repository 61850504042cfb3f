"""Which node kind publishes and subscribes what: the basis of the start-up barrier.

Derived from the node-kind table (``auv_msgs_py.node_kinds``) and the scenario: the navigator
subscribes what its navigator reads (the vehicle's sensors, or the truth), the plant publishes
only the sensors the vehicle carries, the recorder subscribes the recorded topics. Each node
waits until every endpoint it has is matched to at least the number of peers this predicts
for the scenario's node set, then announces itself on /sim/ready; the plant starts stepping
only when all expected nodes have announced themselves and its own endpoints are matched. A
normal lockstep run therefore loses no message and times out on no step.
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


def recordable(nodes: Iterable[str], wanted: Sequence[str], spec: GraphSpec) -> tuple[str, ...]:
    """The topics of ``wanted`` that some node of the graph publishes."""
    published = {t for n in nodes if n != RECORDER for t in endpoints(n, spec).publishes}
    return tuple(t for t in wanted if t in published)


def expected_peers(nodes: Sequence[str], me: str, spec: GraphSpec) -> tuple[dict[str, int], dict[str, int]]:
    """(subscribers per published topic, publishers per subscribed topic) ``me`` should see."""
    others = [endpoints(n, spec) for n in nodes if n != me]
    mine = endpoints(me, spec)
    subs = {t: sum(t in o.subscribes for o in others) for t in mine.publishes}
    pubs = {t: sum(t in o.publishes for o in others) for t in mine.subscribes}
    return subs, pubs
