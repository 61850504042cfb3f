"""`guidance` node: the scenario's guidance law (``guidance.type``; Gao et al. 2012 §3.1 CTE/LOS).

For every /nav/odom and /guidance/leg of one stamp t_k it publishes the guidance state on
/guidance/state (active waypoint, mode, cross-track error, headings, distance to go,
along-track distance, depth reference and its rate) and the reference pose on
/guidance/reference. Non-finite inputs are rejected and counted.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.context import Context

from auv_config.gnc import build_guidance
from auv_msgs_py import messages as mm
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_ros.runtime import ScenarioNode, main_for
from auv_ros.stamp_sync import StampSync

INPUTS = ('nav', 'leg')


class GuidanceNode(ScenarioNode):
    """Guidance law on the active leg."""

    kind = 'guidance'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self.guidance = build_guidance(self.require_gnc(), self.scenario.context)
        self._state = self.publisher(tp.GUIDANCE_STATE)
        self._reference = self.publisher(tp.GUIDANCE_REFERENCE)
        self._sync = StampSync(lambda _t: INPUTS)
        self.subscription(tp.NAV_ODOM, self._on_nav)
        self.subscription(tp.GUIDANCE_LEG, self._on_leg)
        self.rejected = 0

    def _on_nav(self, msg: Odometry) -> None:
        self._add(mp.to_ns(msg.header.stamp), 'nav', mp.state_from_odometry(msg))

    def _on_leg(self, msg: DiagnosticArray) -> None:
        self._add(mp.to_ns(msg.header.stamp), 'leg', mp.leg_from_state(msg))

    def _add(self, t_ns: int, key: str, value: object | None) -> None:
        if value is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected a non-finite {key} input ({self.rejected} so far)')
            return
        got = self._sync.add(t_ns, key, value)
        if got is None:
            return
        g = self.guidance.update(got['nav'], got['leg'])
        self._state.publish(mm.guidance_state(t_ns, g))
        self._reference.publish(mm.pose_stamped(t_ns, g.reference[0], g.reference[1], g.depth, g.desired_heading))


NODE = GuidanceNode
main = main_for(GuidanceNode)

if __name__ == '__main__':
    raise SystemExit(main())
