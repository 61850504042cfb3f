"""`limiter` node: /control/command → saturation-rate limiter → /actuators/command.

Every command is answered with the same stamp (so lockstep never stalls): a non-finite
command is rejected, counted and answered with the held output. Saturation time per joint
is published on /control/limiter_status.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from rclpy.context import Context
from sensor_msgs.msg import JointState

from auv_msgs_py import messages as mm
from auv_msgs_py import topics as tp
from auv_sim.headless import make_limiter
from auv_sim.nodes.runtime import ScenarioNode, main_for

STATUS_EVERY = 20


class LimiterNode(ScenarioNode):
    """Fin/thruster saturation-rate limiter."""

    kind = 'limiter'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self.limiter = make_limiter(self.scenario)
        self._out = self.publisher(tp.ACTUATOR_COMMAND)
        self._status = self.publisher(tp.LIMITER_STATUS)
        self.subscription(tp.CONTROL_COMMAND, self._on_command)
        self._n = 0

    def _on_command(self, msg: JointState) -> None:
        t_ns = mm.to_ns(msg.header.stamp)
        command = mm.command_from_joint_state(msg, self.joint_names, self.joint_fins, self.limiter.output)
        out = self.limiter(t_ns / 1e9, command if command is not None else (math.nan,))
        self._out.publish(mm.joint_state(t_ns, self.joint_names, self.joint_fins, out))
        self._n += 1
        if self._n % STATUS_EVERY == 0:
            self._publish_status()

    def _publish_status(self) -> None:
        values: dict[str, object] = {'rejected': self.limiter.rejected}
        for name, st in zip(self.joint_names, self.limiter.stats, strict=True):
            values[f'{name}.amplitude_fraction'] = f'{st.amplitude_fraction:.4f}'
            values[f'{name}.rate_fraction'] = f'{st.rate_fraction:.4f}'
        self._status.publish(mm.status('limiter', 'running', '', values))

    def close(self) -> None:
        self._publish_status()


main = main_for(LimiterNode)

if __name__ == '__main__':
    raise SystemExit(main())
