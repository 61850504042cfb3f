"""The closed loop stage by stage, as the node graph computes it, for the headless runner.

Navigation → mission (waypoint switcher) → guidance → every controller → command stage, each
stage fed exactly what its node would receive: where the graph sends an attitude in a message,
the value goes through the same quaternion round trip (``frames.wire_state``,
``frames.attitude_through_quaternion``, compiled), so the headless and node-graph trajectories agree to
rounding. Everything else the messages carry (negations, swaps, floats as repr) crosses
unchanged.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import Any, NamedTuple, Protocol

from auv_control.control_output import ControlOutput
from auv_dynamics.jit import njit
from auv_msgs_py.frames import attitude_through_quaternion
from auv_msgs_py.parse import wire_obstacles
from auv_msgs_py.topics import ABORTED
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, GuidanceOutput, ImuReading, Leg, is_finite
from auv_pipeline.command import CommandStage
from auv_pipeline.mission import MissionStage
from auv_pipeline.navigation import NavigationStage


class Guidance(Protocol):
    """A guidance law: the reference for the estimate on the active leg (and, for a law of time,
    at the step's time: its ``reads``)."""

    def update(self, *inputs: Any) -> GuidanceOutput: ...


#: a controller: its ``reads`` (the estimate, the guidance state, …) → its output
Controller = Callable[..., ControlOutput]


_READINGS = (ImuReading, DvlReading, DepthReading, FixReading)
#: the attitude's wire round trip compiled: the same operations, so the same numbers (a test
#: compares them), for a quarter of the interpreter's time; it runs twice a control step
through_quaternion = njit(attitude_through_quaternion)


def wire_state(x: Sequence[float]) -> list[float]:
    """``frames.wire_state``: a 12-state as the receiver of its Odometry message sees it."""
    out = list(x)
    out[9:12] = through_quaternion(out[9], out[10], out[11])
    return out


def wire_reading(name: str, reading: Any) -> Any:
    """A sensor reading as the navigator receives it from its message (None: rejected as non-finite)."""
    if isinstance(reading, _READINGS) and not is_finite(reading):
        return None
    if isinstance(reading, ImuReading):
        return ImuReading(through_quaternion(*reading.attitude), reading.rates, reading.specific_force)
    if name == 'truth':
        return wire_state(reading)
    return reading


class LoopStep(NamedTuple):
    """One control step: the estimate, the leg, the guidance, each controller's output and the
    limited command; ``command`` is None once the mission is over (``aborted`` says why if it
    did not complete)."""

    nav: list[float] | None
    leg: Leg | None
    guidance: GuidanceOutput | None
    outputs: Mapping[str, ControlOutput]
    command: tuple[float, ...] | None
    aborted: str | None = None


class ClosedLoop:
    """The GNC chain of a closed-loop scenario."""

    def __init__(self, navigation: NavigationStage, mission: MissionStage, guidance: tuple[Guidance, Sequence[str]],
                 controllers: Mapping[str, tuple[Controller, Sequence[str]]], command: CommandStage) -> None:
        """Each law comes with what it reads, in its order: 'estimate', 'leg', 'guidance', 'time',
        'obstacles' (what the obstacle sensor sees, through the wire's round trip) — the registry
        entries' ``reads``, as their nodes subscribe them."""
        self.navigation = navigation
        self.mission = mission
        self.guidance, self._guidance_reads = guidance[0], tuple(guidance[1])
        self.controllers = {plane: law for plane, (law, _) in controllers.items()}
        self._controller_reads = {plane: tuple(reads) for plane, (_, reads) in controllers.items()}
        self._laws = tuple((plane, law, self._controller_reads[plane]) for plane, law in self.controllers.items())
        #: whether a law reads the obstacles (their wire round trip is skipped otherwise)
        self._obstacles = any('obstacles' in reads
                              for reads in (self._guidance_reads, *self._controller_reads.values()))
        self.command = command

    def step(self, t: float, readings: Mapping[str, Any]) -> LoopStep:
        """The command answering the inputs (sensor readings, ``truth``) of the step at ``t`` s."""
        t_ns = round(t * 1e9)
        nav_stage = self.navigation
        for name in nav_stage.sensors:
            if readings.get(name) is not None:
                nav_stage.seen(name, t_ns)
        fault = nav_stage.check(t_ns)
        if fault is not None:
            self.mission.abort(f'navigator: {fault}')
            return LoopStep(None, None, None, {}, None, self.mission.reason)
        nav = wire_state(nav_stage.estimate({n: wire_reading(n, readings.get(n)) for n in nav_stage.reads}))
        leg = self.mission.step(t_ns, nav)
        if leg is None:
            return LoopStep(nav, None, None, {}, None, self.mission.reason if self.mission.state == ABORTED else None)
        inputs: dict[str, Any] = {'estimate': nav, 'leg': leg, 'time': t_ns / 1e9}
        if self._obstacles:
            inputs['obstacles'] = wire_obstacles(readings.get('obstacles') or ())
        guidance = self.guidance.update(*[inputs[k] for k in self._guidance_reads])
        inputs['guidance'] = guidance
        outputs = {plane: law(*[inputs[k] for k in reads]) for plane, law, reads in self._laws}
        parts = {joint: value for out in outputs.values() for joint, value in out.commands.items()}
        return LoopStep(nav, leg, guidance, outputs, self.command(t, self.command.merge(parts)))
