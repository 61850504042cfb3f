"""`<plane>_controller` nodes: the scenario's controller of one plane (``controllers.<plane>``,
a controller-registry entry: Gao et al. 2012's heading SMC, its depth SMC, the depth PD, …).

For each step it pairs /nav/odom and /guidance/state of the same stamp, and publishes the
joints the law drives on /control/command (a JointState naming only those joints); a
sliding-mode law also publishes its surface σ, boundary layer φ, equivalent command and
feasibility on /control/<plane>/state, an adaptive law its errors and parameter estimates.
Non-finite inputs are rejected and counted; that step gets no command from here (the limiter
holds it).

Parameters (read-only, ``docs/extending.md``): the scenario's and the law's, ``controllers.<plane>.type``
and each of its keys (``controllers.heading.lam`` …); one changes before start as a set
(``-p set:="['controllers.heading.lam=0.2']"``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from rclpy.context import Context

from auv_config.gnc import build_controller
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros.runtime import main_for
from auv_ros.synced_node import SyncedNode


class ControllerNode(SyncedNode):
    """One plane's controller; subclasses set ``kind`` and ``plane``."""

    plane = ''

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        gnc = self.require_gnc()
        self.law = build_controller(gnc, self.plane, self.scenario.context)
        self._joints = gnc.driven[self.plane]
        vehicle = self.scenario.vehicle
        self._fields = tuple(vehicle.actuator(j).quantity.field for j in self._joints)
        self._cmd = self.publisher(tp.CONTROL_COMMAND)
        self._state = self.publisher(tp.PLANE_STATE[self.plane])
        self.read(gnc.controller_inputs[self.plane])

    def on_inputs(self, t_ns: int, values: Sequence[Any]) -> None:
        out = self.law(*values)
        self._cmd.publish(mm.joint_state_cdr(t_ns, self._joints, self._fields, [out.commands[j] for j in self._joints]))
        if out.diagnostics is not None:   # after the command: the limiter is waiting for that
            self._state.publish(mm.controller_state_cdr(t_ns, self.plane, out.diagnostics))


class HeadingControllerNode(ControllerNode):
    kind = 'heading_controller'
    plane = 'heading'


class DepthControllerNode(ControllerNode):
    kind = 'depth_controller'
    plane = 'depth'


class SpeedControllerNode(ControllerNode):
    kind = 'speed_controller'
    plane = 'speed'


HEADING_NODE = HeadingControllerNode
DEPTH_NODE = DepthControllerNode
SPEED_NODE = SpeedControllerNode
heading_main = main_for(HeadingControllerNode)
depth_main = main_for(DepthControllerNode)
speed_main = main_for(SpeedControllerNode)
