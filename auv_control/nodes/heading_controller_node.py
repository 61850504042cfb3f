"""`heading_controller` node: the horizontal-plane SMC of Gao et al. 2012 §3.1 on the rudder.

For each step it pairs /nav/odom and /guidance/state of the same stamp and publishes the
rudder on /control/command (a JointState naming only ``rudder``). Non-finite inputs are
rejected and counted; that step gets no rudder from here (the limiter holds it).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.context import Context

from auv_control.heading_smc import HeadingSmc
from auv_dynamics.vehicle import ActuatorKind
from auv_msgs_py import messages as mm
from auv_msgs_py import topics as tp
from auv_sim.nodes.runtime import ScenarioNode, main_for
from auv_sim.nodes.stamp_sync import StampSync

INPUTS = ('nav', 'guidance')


class HeadingControllerNode(ScenarioNode):
    """Rudder from the CTE / LOS sliding-mode laws."""

    kind = 'heading_controller'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        gnc = self.require_gnc()
        self.law = HeadingSmc(gnc.heading)
        (self._joint,) = gnc.driven[self.kind]
        self._fin = (self.scenario.vehicle.actuator(self._joint).kind is ActuatorKind.FIN,)
        self._sync = StampSync(lambda _t: INPUTS)
        self._cmd = self.publisher(tp.CONTROL_COMMAND)
        self.subscription(tp.NAV_ODOM, self._on_nav)
        self.subscription(tp.GUIDANCE_STATE, self._on_guidance)
        self.rejected = 0

    def _on_nav(self, msg: Odometry) -> None:
        self._add(mm.to_ns(msg.header.stamp), 'nav', mm.state_from_odometry(msg))

    def _on_guidance(self, msg: DiagnosticArray) -> None:
        self._add(mm.to_ns(msg.header.stamp), 'guidance', mm.guidance_from_state(msg))

    def _add(self, t_ns: int, key: str, value: object | None) -> None:
        if value is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected a non-finite {key} input ({self.rejected} so far)')
            return
        got = self._sync.add(t_ns, key, value)
        if got is not None:
            rudder = self.law(got['nav'], got['guidance']).rudder
            self._cmd.publish(mm.joint_state(t_ns, (self._joint,), self._fin, (rudder,)))


main = main_for(HeadingControllerNode)

if __name__ == '__main__':
    raise SystemExit(main())
