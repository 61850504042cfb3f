"""`limiter` node: /control/command → command stage (merge, failsafe, saturation-rate limiter)
→ /actuators/command.

Open loop: every command names all joints and is answered at once. Closed loop: each
per-plane controller names only its joints; the parts of one stamp are merged (joints no
controller drives take the scenario's ``fixed`` values) and answered once all are in, so
lockstep never stalls and the result does not depend on arrival order. A non-finite part is
rejected, counted and replaced by the held output. The faults of the messages (a stamp whose
parts never all arrive, a joint commanded twice for one stamp, a joint no plane drives, a stamp
at no plant step: ``auv_pipeline.command_parts``) are warned of once each and counted. Once
/mission/status says aborted, the failsafe command (``safe``) replaces every command; it is
sent at once, stamped with the latest /clock, and again on every /clock tick (the rate limits
still apply: the actuators ramp to it). Saturation time per joint and those counts go to /control/limiter_status.

Parameters (read-only, ``docs/extending.md``): the scenario's and the stage's, ``fixed.<joint>``,
``safe.<joint>`` and ``initial.actuators.<joint>``; one changes before start as a set.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from diagnostic_msgs.msg import DiagnosticStatus
from rclpy.context import Context
from rosgraph_msgs.msg import Clock

from auv_config.gnc import build_command
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_msgs_py.types import JointSaturation, LimiterStatus
from auv_pipeline.command_parts import CommandParts, nan_if_missing
from auv_ros import messages as mm
from auv_ros import raw_inputs
from auv_ros.runtime import ScenarioNode, main_for

STATUS_EVERY = 20


class LimiterNode(ScenarioNode):
    """The command stage on its topics."""

    kind = 'limiter'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self.stage = build_command(self.scenario.gnc, self.scenario.context)
        self.limiter = self.stage.limiter
        self._driven = self.stage.driven
        sc = self.scenario
        step_ns = round(sc.timing.control_period * 1e9)
        self._parts = CommandParts({} if sc.gnc is None else sc.gnc.driven, self.joint_names, step_ns,
                                   round(sc.time_limit / sc.timing.control_period) * step_ns, self.get_logger().warning)
        self._index = {name: i for i, name in enumerate(self.joint_names)}
        self._out = self.publisher(tp.ACTUATOR_COMMAND)
        self._status = self.publisher(tp.LIMITER_STATUS)
        self.subscription(tp.CONTROL_COMMAND, self._on_command, raw=True)
        self.subscription(tp.MISSION_STATUS, self._on_mission)
        self.subscription(tp.CLOCK, self._on_clock)
        self._now_ns = 0
        self._n = 0

    @property
    def failsafe(self) -> bool:
        return self.stage.failsafe

    def _on_command(self, raw: bytes) -> None:
        t_ns, names, arrays = raw_inputs.joint_state(raw)
        command = mp.command_from_fields(names, arrays, self.joint_names, self.joint_fields, self.limiter.output)
        if not self._driven:
            if self._parts.check(t_ns, names):
                self._answer(t_ns, command)
            return
        got = self._parts.add(t_ns, names, nan_if_missing(command, self._index, names))
        if got is not None:
            self._answer(t_ns, self.stage.merge(got))

    def _answer(self, t_ns: int, command: list[float] | tuple[float, ...] | None) -> None:
        out = self.stage(t_ns / 1e9, command)
        self._out.publish(mm.joint_state_cdr(t_ns, self.joint_names, self.joint_fields, out))
        self._n += 1
        if self._n % STATUS_EVERY == 0:
            self._publish_status()

    def _on_mission(self, msg: DiagnosticStatus) -> None:
        if msg.message == tp.ABORTED and not self.stage.failsafe:
            self.get_logger().error(f'mission aborted ({mp.status_values(msg).get("reason", "")}): failsafe command')
            if self.stage.engage_failsafe():
                self._answer(self._now_ns, None)

    def _on_clock(self, msg: Clock) -> None:
        self._now_ns = mp.to_ns(msg.clock)
        if self.stage.failsafe and self.stage.safe is not None:
            self._answer(self._now_ns, None)

    def _publish_status(self) -> None:
        joints = tuple(JointSaturation(name, st.amplitude_fraction, st.rate_fraction)
                       for name, st in zip(self.joint_names, self.limiter.stats, strict=True))
        c = self._parts.counts
        self._status.publish(mm.limiter_status(LimiterStatus(
            self.limiter.rejected, self.stage.failsafe, joints, c.incomplete, c.duplicate, c.undriven, c.off_step)))

    def close(self) -> None:
        self._publish_status()


NODE = LimiterNode
main = main_for(LimiterNode)

if __name__ == '__main__':
    raise SystemExit(main())
