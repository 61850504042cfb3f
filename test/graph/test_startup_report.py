"""A graph with a node missing says so while it waits: the plant names the node and the topics it
should have, and what the nodes that are up still lack; each waiting node names its own endpoints
short of peers. Read from /rosout, as any ROS tool sees the nodes' logs."""

from __future__ import annotations

import time

import pytest
import rclpy
from rcl_interfaces.msg import Log
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.signals import SignalHandlerOptions

from auv_ros.registry import node_class

pytestmark = pytest.mark.graph

#: one report of the plant (every line of it, in order) with open_loop never started
PLANT_REPORT = [
    'waiting for limiter: no publisher on /control/command; no publisher on /mission/status',
    "waiting for open_loop: no node 'open_loop' in the graph "
    '(it should publish /control/command, /mission/status and subscribe /clock)',
    'endpoints not matched yet: 1 of 2 subscribers on /clock matched; no publisher on /mission/status matched',
]
LIMITER_REPORT = ['endpoints not matched yet: no publisher on /control/command matched; '
                  'no publisher on /mission/status matched']


def test_the_plant_names_a_missing_node_and_what_the_others_lack(short_scenario, ros_domain: int) -> None:
    path = short_scenario('turning_circle', 2.0, nodes=['plant', 'open_loop', 'limiter'])
    context = Context()
    rclpy.init(context=context, domain_id=ros_domain, signal_handler_options=SignalHandlerOptions.NO)
    executor = EventsExecutor(context=context)
    nodes = [node_class(k)(context, {'scenario': str(path), 'wait_report': 0.2}) for k in ('plant', 'limiter')]
    probe = rclpy.create_node('probe', context=context)
    logs: dict[str, list[str]] = {'plant': [], 'limiter': []}
    probe.create_subscription(Log, '/rosout', lambda m: logs.get(m.name, []).append(m.msg), 100)

    def reported() -> bool:
        return logs['plant'][-3:] == PLANT_REPORT and logs['limiter'][-1:] == LIMITER_REPORT

    try:
        for n in (*nodes, probe):
            executor.add_node(n)
        deadline = time.monotonic() + 30.0
        while not reported() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert logs['plant'][-3:] == PLANT_REPORT, logs['plant']
        assert logs['limiter'][-1:] == LIMITER_REPORT, logs['limiter']
        assert nodes[0].state == 'waiting'
    finally:
        executor.shutdown()
        for n in (*nodes, probe):
            n.destroy_node()
        rclpy.shutdown(context=context)
