"""`waypoint_switcher` node: owns the route and the mission (Gao et al. 2012 eq. (31), Guo et
al. 2003 eq. (25); ``auv_guidance.waypoint_switcher``).

Publishes the route on /mission/path (transient-local), and for every /nav/odom stamped t_k
the active leg on /guidance/leg, which every guidance law consumes. After the last waypoint it
reports /mission/status complete, and aborted once ``command_source.duration`` is spent; if
/nav/odom falls silent for longer than ``navigation.stale_timeout`` of sim time (read on
/clock), or the navigator reports a fault on /nav/status (a silent sensor), it reports aborted
with the reason, which puts the limiter into its failsafe command.

Parameters (read-only, ``docs/extending.md``): the scenario's and the route's, ``route.waypoints`` (its
JSON text), ``route.switching.*``, ``duration`` and ``navigation.stale_timeout``; one changes before
start as a set.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.context import Context
from rosgraph_msgs.msg import Clock

from auv_config.gnc import build_mission
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros import raw_inputs
from auv_ros.runtime import ScenarioNode, main_for


class WaypointSwitcherNode(ScenarioNode):
    """Active leg and mission status."""

    kind = 'waypoint_switcher'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        gnc = self.require_gnc()
        self.mission = build_mission(gnc)
        self._leg = self.publisher(tp.GUIDANCE_LEG)
        self._status = self.publisher(tp.MISSION_STATUS)
        path = self.publisher(tp.MISSION_PATH)
        self.subscription(tp.NAV_ODOM, self._on_nav, raw=True)
        self.subscription(tp.CLOCK, self._on_clock)
        self.subscription(tp.NAV_STATUS, self._on_nav_status)
        self.rejected = 0
        profile = gnc.depth_profile
        path.publish(mm.path(0, gnc.route.route.waypoints,
                             profile.depths[0] if profile is not None else self.scenario.initial.position[2]))
        self._status.publish(mm.status('mission', tp.RUNNING, self.mission.reason))

    @property
    def state(self) -> str:
        return self.mission.state

    def _on_nav(self, raw: bytes) -> None:
        t_ns, x = raw_inputs.state(raw)
        if x is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected non-finite /nav/odom ({self.rejected} so far)')
            return
        was = self.mission.state
        leg = self.mission.step(t_ns, x)
        if leg is not None:
            self._leg.publish(mm.leg_state_cdr(t_ns, leg))
        elif was == tp.RUNNING and self.mission.state == tp.ABORTED:   # the budget spent
            self._report_abort()
        elif was == tp.RUNNING:
            self._status.publish(mm.status('mission', tp.COMPLETE, self.mission.reason,
                                           {'waypoints': len(self.mission.switcher.reached_at)}))

    def _on_nav_status(self, msg: DiagnosticStatus) -> None:
        if msg.level == DiagnosticStatus.ERROR:
            self._abort(f'navigator: {mp.status_values(msg).get("reason", msg.message)}')

    def _abort(self, reason: str) -> None:
        if self.mission.abort(reason):
            self._report_abort()

    def _report_abort(self) -> None:
        self.get_logger().error(self.mission.reason)
        self._status.publish(mm.status('mission', tp.ABORTED, self.mission.reason, error=True))

    def _on_clock(self, msg: Clock) -> None:
        if self.mission.clock(mp.to_ns(msg.clock)):
            self._report_abort()


NODE = WaypointSwitcherNode
main = main_for(WaypointSwitcherNode)

if __name__ == '__main__':
    raise SystemExit(main())
