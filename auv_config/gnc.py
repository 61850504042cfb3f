"""The closed-loop (``command_source.type: gnc``) part of a scenario, validated, and the
pipeline stages built from it (the same for the node graph and the headless runner).

```yaml
command_source:
  type: gnc
  duration: 1500.0                 # sim-time budget: the mission ends at the last waypoint, aborts here
  navigation: {type: dead_reckoning, initial_sigma: 0.5, drift_fraction: 0.005, velocity_tau: 0.0,
               stale_timeout: 1.0}  # or {type: truth}
  route:
    waypoints: [[0, 0], [275, 60]]                # NED (north, east), m
    switching: {rule: radius, threshold: 10.0}    # or projection (ρ) or circle (x_o)
  guidance: {type: gao2012_los_cte, los_enter_deg: 40.0, los_exit_deg: 30.0, lookahead: 15.0,
             depth_profile: [[0, 80], [250, 80], [250, 40]]}  # (along-track m, depth m)
  controllers:                     # one per plane, each a controller-registry entry
    heading: {type: gao2012_heading_smc, lam: 0.15, eta1: 0.02, phi1: 0.05, lam2: 0.4, eta2: 0.05, phi2: 0.05}
    depth: {type: gao2012_depth_smc, design_speed: 1.5, poles: [0, -0.3, -0.4, -0.5], eta: 0.5, phi0: 1.0}
  fixed: {propeller: 125.0, bow_plane_deg: 0.0}  # joints no controller drives
  safe: {propeller: 30.0}                        # failsafe command (others 0)
```
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from auv_config.controllers import CONTROLLERS
from auv_config.fields import DISTANCE_M, Fields, points
from auv_config.guidance import GUIDANCE
from auv_config.joints import only_joint_values
from auv_config.navigators import NAVIGATORS
from auv_config.registry import BuildContext, GuidanceEntry
from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.plant import InitialState
from auv_dynamics.sensors import SensorSpec
from auv_dynamics.vehicle import VehicleParams
from auv_dynamics.world import sensor_every
from auv_guidance.waypoint_switcher import RouteParams, SwitchParams, SwitchRule, WaypointSwitcher
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Route
from auv_msgs_py.types import OPTIONAL_REFERENCES
from auv_pipeline.closed_loop import ClosedLoop, Controller
from auv_pipeline.command import CommandStage
from auv_pipeline.mission import MissionStage
from auv_pipeline.navigation import NavigationStage

#: the planes a closed loop has controllers for, each its own node (``<plane>_controller``)
PLANES = ('heading', 'depth', 'speed')
#: the largest waypoint acceptance threshold (radius, projection or circle distance), m
THRESHOLD_M = 10_000.0
#: the longest a navigator or a sensor may be silent before the mission aborts, s
STALE_TIMEOUT_S = 3600.0


@dataclass(frozen=True)
class Component:
    """A registry entry chosen by ``type:`` and its validated parameters."""

    type: str
    params: Any


@dataclass(frozen=True)
class GncConfig:
    """Navigator, route, guidance and per-plane controllers of a closed-loop scenario."""

    duration: float
    navigation: Component
    stale_timeout: float                   # s of sim time without an estimate or a sensor before aborting
    route: RouteParams
    guidance: Component
    controllers: Mapping[str, Component]   # plane → controller
    driven: Mapping[str, tuple[str, ...]]  # plane → joints its controller commands
    fixed: Mapping[str, float]             # joint → constant command
    safe: tuple[float, ...]                # failsafe command, vehicle joint order

    @property
    def driven_joints(self) -> tuple[str, ...]:
        """Every joint some controller drives."""
        return tuple(j for joints in self.driven.values() for j in joints)

    @property
    def depth_profile(self) -> DepthProfile | None:
        """The vertical reference the guidance follows along the route, if it has one."""
        return GUIDANCE[self.guidance.type].depth_profile(self.guidance.params)

    @property
    def designs(self) -> dict[str, dict[str, Any]]:
        """Plane → the design its controller declares (``ControllerEntry.design``), with its type."""
        out = {}
        for plane, c in self.controllers.items():
            describe = CONTROLLERS[c.type].design
            if describe is not None:
                out[plane] = {'type': c.type, **describe(c.params)}
        return out

    @property
    def controller_inputs(self) -> dict[str, tuple[str, ...]]:
        """Plane → what its controller reads."""
        return {plane: CONTROLLERS[c.type].inputs(c.params) for plane, c in self.controllers.items()}

    @property
    def nav_inputs(self) -> tuple[str, ...]:
        """What the navigator reads: sensor names, or ``truth``."""
        return NAVIGATORS[self.navigation.type].reads(self.navigation.params)


def _route(f: Fields) -> RouteParams:
    f.only(('waypoints', 'switching'))
    try:
        route = Route.from_points(points(f, 'waypoints', 'north, east', 2, ((-DISTANCE_M, DISTANCE_M),) * 2))
    except ValueError as exc:
        raise f.error('waypoints', str(exc)) from exc
    sw = f.sub('switching')
    sw.only(('rule', 'threshold'))
    return RouteParams(route, SwitchParams(SwitchRule(sw.string('rule', choices=[r.value for r in SwitchRule])),
                                           sw.positive('threshold', ceiling=THRESHOLD_M)))


def _reference_route(path: list[tuple[float, float]]) -> RouteParams:
    """The route that draws a timed reference's path (consecutive repeats dropped; a reference at
    rest gets a 1 m stub); its waypoints switch by projection and never end the mission."""
    points = [p for i, p in enumerate(path) if i == 0 or p != path[i - 1]]
    if len(points) < 2:
        points.append((points[0][0] + 1.0, points[0][1]))
    return RouteParams(Route.from_points(points), SwitchParams(SwitchRule.PROJECTION, 0.5))


def _controllers(f: Fields, ctx: BuildContext) -> tuple[dict[str, Component], dict[str, tuple[str, ...]]]:
    f.only(PLANES)
    controllers, driven = {}, {}
    owner: dict[str, str] = {}
    for plane in PLANES:
        if not f.has(plane):
            continue
        cf = f.sub(plane)
        entry = CONTROLLERS.choose(cf)
        if plane not in entry.planes:
            raise cf.error('type', f'{entry.name} controls {", ".join(entry.planes)}, not {plane}')
        params = entry.parse(cf, ctx)
        joints = entry.drives(params, ctx)
        for joint in joints:
            if joint in owner:
                raise cf.error('type', f'{entry.name} drives {joint}, which the {owner[joint]} controller drives')
            owner[joint] = plane
        controllers[plane] = Component(entry.name, params)
        driven[plane] = joints
    if not controllers:
        raise f.error(PLANES[0], f'a closed loop needs at least one controller (planes: {", ".join(PLANES)})')
    return controllers, driven


def _check_references(f: Fields, controllers: Mapping[str, Component], guidance: GuidanceEntry[Any]) -> None:
    """Every controller's ``needs`` among what the guidance law ``provides``: else one error naming both."""
    for plane, component in controllers.items():
        missing = [r for r in CONTROLLERS[component.type].needs if r not in guidance.provides]
        if missing:
            gives = ', '.join(guidance.provides) or 'none of them'
            raise f.sub(plane).error('type', f'{component.type} needs the guidance\'s {", ".join(missing)}, which '
                                             f'guidance {guidance.name} does not give (of the optional references '
                                             f'{", ".join(OPTIONAL_REFERENCES)} it gives {gives})')


def parse_gnc(f: Fields, vehicle: VehicleParams, initial: InitialState, time_limit: float,
              control_period: float, sensors: tuple[SensorSpec, ...] = ()) -> GncConfig:
    """Validate ``command_source`` of type gnc (``sensors``: the scenario's, which a navigator
    takes its noise model from; the vehicle's if empty)."""
    f.only(('type', 'duration', 'navigation', 'route', 'guidance', 'controllers', 'fixed', 'safe'))
    duration = f.positive('duration')
    if duration > time_limit:
        raise f.error('duration', f'must be <= time_limit ({time_limit:g} s), got {duration:g}')
    ctx = BuildContext(vehicle, initial, control_period, sensors=sensors or vehicle.sensors)
    nf = f.sub('navigation', {'type': 'dead_reckoning'})
    navigator = NAVIGATORS.choose(nf)
    gf = f.sub('guidance')
    guidance = GUIDANCE.choose(gf)
    guidance_params = guidance.parse(gf, ctx)
    controllers, driven = _controllers(f.sub('controllers'), ctx)
    _check_references(f.sub('controllers'), controllers, guidance)
    driven_joints = {j for joints in driven.values() for j in joints}
    undriven = tuple(n for n in vehicle.actuator_names if n not in driven_joints)
    fixed = dict.fromkeys(undriven, 0.0)
    fixed.update(only_joint_values(f.sub('fixed', {}), vehicle, undriven))
    safe_values = only_joint_values(f.sub('safe', {}), vehicle, vehicle.actuator_names)
    return GncConfig(
        duration=duration,
        navigation=Component(navigator.name, navigator.parse(nf, ctx)),
        stale_timeout=nf.positive('stale_timeout', 1.0, ceiling=STALE_TIMEOUT_S),
        route=(_route(f.sub('route')) if f.has('route') or guidance.path is None
               else _reference_route(guidance.path(guidance_params, duration))),
        guidance=Component(guidance.name, guidance_params),
        controllers=controllers,
        driven=driven,
        fixed=fixed,
        safe=tuple(safe_values.get(n, 0.0) for n in vehicle.actuator_names),
    )


# --- the stages of the pipeline, built from the validated configuration ----------------------------


def make_limiter(vehicle: VehicleParams, initial: InitialState) -> SaturationRateLimiter:
    """The limiter of a vehicle's command limits, starting from the initial actuator positions."""
    return SaturationRateLimiter([a.limits for a in vehicle.actuators],
                                 initial.actuators or (0.0,) * len(vehicle.actuators))


def build_navigation(gnc: GncConfig, ctx: BuildContext, sensors: Any) -> NavigationStage:
    """The navigation stage: the navigator with the scenario's sensor schedule."""
    entry = NAVIGATORS[gnc.navigation.type]
    period_ns = round(ctx.control_period * 1e9)
    return NavigationStage(entry.build(gnc.navigation.params, ctx), sensor_every(sensors, ctx.control_period),
                           period_ns, round(gnc.stale_timeout * 1e9))


def build_mission(gnc: GncConfig) -> MissionStage:
    """The mission stage: the waypoint switcher on the route, within the sim-time budget."""
    return MissionStage(WaypointSwitcher(gnc.route), round(gnc.stale_timeout * 1e9), round(gnc.duration * 1e9),
                        timed=GUIDANCE[gnc.guidance.type].path is not None)


def build_guidance(gnc: GncConfig, ctx: BuildContext) -> Any:
    """The guidance law."""
    return GUIDANCE[gnc.guidance.type].build(gnc.guidance.params, ctx)


def build_controller(gnc: GncConfig, plane: str, ctx: BuildContext) -> Controller:
    """The controller of ``plane``."""
    component = gnc.controllers[plane]
    return CONTROLLERS[component.type].build(component.params, ctx)


def build_command(gnc: GncConfig | None, ctx: BuildContext) -> CommandStage:
    """The command stage (merge, failsafe, limiter); open loop: the limiter alone."""
    vehicle = ctx.vehicle
    limiter = make_limiter(vehicle, ctx.initial)
    if gnc is None:
        return CommandStage(limiter, vehicle.actuator_names, (), {}, None)
    return CommandStage(limiter, vehicle.actuator_names, gnc.driven_joints, gnc.fixed, gnc.safe)


def build_closed_loop(gnc: GncConfig, ctx: BuildContext, sensors: Any) -> ClosedLoop:
    """Every stage, chained (the headless runner)."""
    return ClosedLoop(build_navigation(gnc, ctx, sensors), build_mission(gnc),
                      (build_guidance(gnc, ctx), GUIDANCE[gnc.guidance.type].reads),
                      {plane: (build_controller(gnc, plane, ctx), CONTROLLERS[c.type].inputs(c.params))
                       for plane, c in gnc.controllers.items()},
                      build_command(gnc, ctx))
