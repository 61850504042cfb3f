"""`depth_controller` node: holds the scenario's depth with the stern plane (``auv_control.depth_pd``),
answering every /nav/odom with /control/command naming only ``stern_plane``."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.context import Context

from auv_control.depth_pd import DepthPd
from auv_dynamics.vehicle import ActuatorKind
from auv_msgs_py import messages as mm
from auv_msgs_py import topics as tp
from auv_sim.nodes.runtime import ScenarioNode, main_for


class DepthControllerNode(ScenarioNode):
    """Stern plane from the depth law."""

    kind = 'depth_controller'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        gnc = self.require_gnc()
        self.law = DepthPd(gnc.depth)
        (self._joint,) = gnc.driven[self.kind]
        self._fin = (self.scenario.vehicle.actuator(self._joint).kind is ActuatorKind.FIN,)
        self._cmd = self.publisher(tp.CONTROL_COMMAND)
        self.subscription(tp.NAV_ODOM, self._on_nav)
        self.rejected = 0

    def _on_nav(self, msg: Odometry) -> None:
        x = mm.state_from_odometry(msg)
        if x is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected non-finite /nav/odom ({self.rejected} so far)')
            return
        self._cmd.publish(mm.joint_state(mm.to_ns(msg.header.stamp), (self._joint,), self._fin, (self.law(x),)))


main = main_for(DepthControllerNode)

if __name__ == '__main__':
    raise SystemExit(main())
