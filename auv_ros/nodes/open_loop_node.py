"""`open_loop` node: answers every /clock tick with the scenario's time-table command on
/control/command, and reports the mission on /mission/status (complete once the table's
duration has run: at that tick it sends the status instead of a command, so the plant
stops on the same step as the headless runner)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from rclpy.context import Context
from rosgraph_msgs.msg import Clock

from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros.runtime import ScenarioNode, main_for


class OpenLoopNode(ScenarioNode):
    """Time-table command source."""

    kind = 'open_loop'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self._table = self.scenario.open_loop
        self._cmd = self.publisher(tp.CONTROL_COMMAND)
        self._status = self.publisher(tp.MISSION_STATUS)
        self.subscription(tp.CLOCK, self._on_clock)
        self._state = tp.RUNNING
        self._status.publish(mm.status('mission', tp.RUNNING, 'open-loop time table'))

    def _on_clock(self, msg: Clock) -> None:
        if self._state != tp.RUNNING:
            return
        t_ns = mp.to_ns(msg.clock)
        t = t_ns / 1e9
        if self._table.complete(t):
            self._state = tp.COMPLETE
            self._status.publish(mm.status('mission', tp.COMPLETE, f'time table done at t = {t:.2f} s'))
            return
        self._cmd.publish(mm.joint_state_cdr(t_ns, self.joint_names, self.joint_fields, self._table.command_at(t)))


NODE = OpenLoopNode
main = main_for(OpenLoopNode)

if __name__ == '__main__':
    raise SystemExit(main())
