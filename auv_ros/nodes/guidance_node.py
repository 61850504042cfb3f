"""`guidance` node: the scenario's guidance law (``guidance.type``; Gao et al. 2012 §3.1 CTE/LOS).

For every /nav/odom and /guidance/leg of one stamp t_k it publishes the guidance state on
/guidance/state (active waypoint, mode, cross-track error, headings, distance to go,
along-track distance, depth reference and its rate) and the reference pose on
/guidance/reference. Non-finite inputs are rejected and counted.

Parameters (read-only, ``docs/extending.md``): the scenario's and the law's, ``guidance.type`` and each
of its keys (``guidance.lookahead`` …); one changes before start as a set
(``-p set:="['guidance.lookahead=20']"``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from rclpy.context import Context

from auv_config.gnc import build_guidance
from auv_config.guidance import GUIDANCE
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros.runtime import main_for
from auv_ros.synced_node import SyncedNode


class GuidanceNode(SyncedNode):
    """Guidance law on the active leg."""

    kind = 'guidance'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        gnc = self.require_gnc()
        self.guidance = build_guidance(gnc, self.scenario.context)
        self._state = self.publisher(tp.GUIDANCE_STATE)
        self._reference = self.publisher(tp.GUIDANCE_REFERENCE)
        self.read(GUIDANCE[gnc.guidance.type].reads)

    def on_inputs(self, t_ns: int, values: Sequence[Any]) -> None:
        g = self.guidance.update(*values)
        self._state.publish(mm.guidance_state_cdr(t_ns, g))
        self._reference.publish(mm.pose_stamped_cdr(t_ns, g.reference[0], g.reference[1], g.depth, g.desired_heading))


NODE = GuidanceNode
main = main_for(GuidanceNode)

if __name__ == '__main__':
    raise SystemExit(main())
