"""The limiter node on its topics, fed faulty /control/command messages by a probe: it answers
only the complete stamps, warns of each kind of fault once (read from /rosout) and counts them
all in /control/limiter_status."""

from __future__ import annotations

import time
from collections.abc import Callable

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import Log
from rclpy.context import Context
from rclpy.experimental import EventsExecutor
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import JointState

from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros.qos import to_rclpy
from auv_ros.registry import node_class

pytestmark = pytest.mark.graph

MS = 1_000_000
FIELDS = {'rudder': 'position', 'stern_plane': 'position', 'bow_plane': 'position'}
#: (stamp, joints) in the order sent, each joint at 0.1
SENT = [
    (50 * MS, ('rudder', 'bow_plane')),      # bow_plane: no plane drives it
    (50 * MS, ('rudder',)),                  # rudder again for 0.05 s
    (50 * MS, ('stern_plane',)),             # 0.05 s complete
    (100 * MS, ('rudder',)),                 # 0.1 s never completes
    (150 * MS, ('rudder', 'stern_plane', 'bow_plane')),   # 0.15 s complete; bow_plane again
    (175 * MS, ('rudder',)),                 # between two steps
    (10, ('rudder', 'stern_plane')),         # between two steps
]
NOTE = "; counting such faults in /control/limiter_status '{}', warned of only once"
WARNINGS = [
    "command for joint 'bow_plane' at t = 0.050 s dropped: no plane drives it; driven: rudder (heading), "
    'stern_plane (depth)' + NOTE.format('undriven'),
    "joint 'rudder' commanded twice for t = 0.050 s (two publishers commanding it?); the first command is kept"
    + NOTE.format('duplicate'),
    't = 0.100 s never got all its parts (no command for stern_plane (depth)) before a later step was complete'
    + NOTE.format('incomplete'),
    'command stamped 175000000 ns (t = 0.175 s) dropped: at no plant step (every 0.05 s from 0 to 1500 s)'
    + NOTE.format('off_step'),
]


def _spin(executor: EventsExecutor, until: Callable[[], bool], what: str, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not until():
        assert time.monotonic() < deadline, f'timed out waiting for {what}'
        executor.spin_once(timeout_sec=0.05)


def test_the_limiter_warns_of_each_fault_once_and_counts_them_all(ros_domain: int) -> None:
    context = Context()
    rclpy.init(context=context, domain_id=ros_domain, signal_handler_options=SignalHandlerOptions.NO)
    executor = EventsExecutor(context=context)
    limiter = node_class('limiter')(context, {'scenario': 'gao2012_s_route', 'wait_report': 0.0})
    probe = rclpy.create_node('probe', context=context)
    command = probe.create_publisher(JointState, tp.CONTROL_COMMAND.name, to_rclpy(tp.CONTROL_COMMAND.qos))
    warnings: list[str] = []
    answered: list[int] = []
    status: list[DiagnosticStatus] = []

    def on_log(msg: Log) -> None:
        if msg.name == 'limiter' and msg.level == Log.WARN:
            warnings.append(msg.msg)

    probe.create_subscription(Log, '/rosout', on_log, 100)
    probe.create_subscription(JointState, tp.ACTUATOR_COMMAND.name, lambda m: answered.append(mp.to_ns(m.header.stamp)),
                              to_rclpy(tp.ACTUATOR_COMMAND.qos))
    probe.create_subscription(DiagnosticStatus, tp.LIMITER_STATUS.name, status.append, to_rclpy(tp.LIMITER_STATUS.qos))
    try:
        for n in (limiter, probe):
            executor.add_node(n)
        _spin(executor, lambda: command.get_subscription_count() > 0, 'the limiter to subscribe')
        for t_ns, joints in SENT:
            command.publish(mm.joint_state_cdr(t_ns, joints, [FIELDS[j] for j in joints], [0.1] * len(joints)))
        _spin(executor, lambda: len(warnings) == len(WARNINGS) and len(answered) == 2, 'the warnings and answers')
        limiter.close()           # publishes its status
        _spin(executor, lambda: bool(status), 'the limiter status')
        got = mp.limiter_from_values(mp.status_values(status[-1]))
        assert got is not None
        assert (got.incomplete, got.duplicate, got.undriven, got.off_step) == (1, 1, 2, 2)
        assert warnings == WARNINGS
        assert answered == [50 * MS, 150 * MS]
    finally:
        executor.shutdown()
        for n in (limiter, probe):
            n.destroy_node()
        rclpy.shutdown(context=context)
