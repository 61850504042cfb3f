"""The example PD heading controller (examples/pd_heading_controller.py) with one deliberate
protocol fault, named by the first argument, for the tests of ``auv-sim check-node``:

* ``stamp``: its commands stamped 1 ms after the step they answer;
* ``qos``: its command publisher best effort (the protocol's is reliable);
* ``missing``: no subscription on /guidance/state (so it never answers);
* ``silent``: every endpoint in place, never an answer.

(A wrong joint needs no fault of its own: ``-p joint:=bow_plane``.)
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import JointState

_SPEC = importlib.util.spec_from_file_location(
    'pd_heading_controller', Path(__file__).resolve().parents[2] / 'examples' / 'pd_heading_controller.py')
assert _SPEC is not None and _SPEC.loader is not None
pd = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(pd)


class Faulty(pd.PdHeading):  # type: ignore[name-defined,misc]
    """The example's node, broken as ``fault`` says."""

    def __init__(self, fault: str) -> None:
        super().__init__()
        if fault == 'qos':
            self.destroy_publisher(self.command)
            self.command = self.create_publisher(
                JointState, '/control/command', QoSProfile(depth=2000, reliability=ReliabilityPolicy.BEST_EFFORT))
        elif fault == 'missing':
            for sub in [s for s in self.subscriptions if s.topic_name == '/guidance/state']:
                self.destroy_subscription(sub)
        elif fault == 'stamp':
            publish = self.command.publish

            def late(msg: JointState) -> None:
                msg.header.stamp.nanosec += 1_000_000
                if msg.header.stamp.nanosec >= 1_000_000_000:
                    msg.header.stamp.sec += 1
                    msg.header.stamp.nanosec -= 1_000_000_000
                publish(msg)

            self.command.publish = late
        elif fault == 'silent':
            self.answer = lambda: None
        else:
            raise SystemExit(f'faulty_heading.py: unknown fault {fault!r}')


def main(argv: list[str]) -> None:
    rclpy.init(args=argv)
    pd.spin(Faulty(argv[1]))

if __name__ == '__main__':
    main(sys.argv)
