"""The node kinds of the graph — the one table from which the launcher, the start-up barrier's
expected endpoints (``auv_ros.graph``), the node registry (``auv_ros.registry``), the scenario's
node-set validation and setup.py's console scripts are derived.

Each kind: the module whose ``main`` runs it (``ros2 run auv_gnc <kind>``), the topics it
publishes and subscribes, and which command source it belongs to (``None``: every graph).
Standard library only, so that setup.py can read it without installing anything.
"""

from __future__ import annotations

from dataclasses import dataclass

from auv_msgs_py import topics as tp


@dataclass(frozen=True)
class NodeKind:
    """One kind of node."""

    name: str
    module: str
    publishes: tuple[str, ...]
    subscribes: tuple[str, ...]
    source: str | None = None       # 'gnc' or 'open_loop': only graphs with that command source
    plane: str | None = None        # a controller node: the plane it controls
    needs: str | None = None        # only in a scenario with this part of the world ('obstacles')
    #: topics of ``publishes`` and ``subscribes`` outside the lockstep chain (diagnostics out,
    #: advisory in) that a node of the user's own may leave out: no peer waits for them
    optional: tuple[str, ...] = ()
    main: str = 'main'              # the module's entry function
    cls: str = 'NODE'               # the module's node class


def _names(*topics: tp.Topic) -> tuple[str, ...]:
    return tuple(t.name for t in topics)


def _controller(plane: str, state: tp.Topic) -> NodeKind:
    return NodeKind(f'{plane}_controller', 'auv_ros.nodes.controller_node',
                    _names(tp.CONTROL_COMMAND, state), _names(tp.NAV_ODOM, tp.GUIDANCE_STATE), 'gnc', plane,
                    optional=_names(state), main=f'{plane}_main', cls=f'{plane.upper()}_NODE')


KINDS: dict[str, NodeKind] = {k.name: k for k in (
    NodeKind('plant', 'auv_ros.nodes.plant_node',
             _names(tp.CLOCK, tp.TRUTH_ODOM, tp.IMU, tp.DVL, tp.DEPTH, tp.USBL, tp.GPS, tp.OBSTACLE_SENSOR,
                    tp.CURRENT, tp.WAVE_ELEVATION, tp.ACTUATOR_STATE, tp.PLANT_STATUS),
             _names(tp.ACTUATOR_COMMAND, tp.MISSION_STATUS)),
    NodeKind('open_loop', 'auv_ros.nodes.open_loop_node', _names(tp.CONTROL_COMMAND, tp.MISSION_STATUS),
             _names(tp.CLOCK), 'open_loop'),
    NodeKind('navigator', 'auv_ros.nodes.navigator_node', _names(tp.NAV_ODOM, tp.NAV_STATUS),
             _names(tp.IMU, tp.DVL, tp.DEPTH, tp.USBL, tp.GPS), 'gnc', optional=_names(tp.NAV_STATUS)),
    NodeKind('waypoint_switcher', 'auv_ros.nodes.waypoint_switcher_node',
             _names(tp.GUIDANCE_LEG, tp.MISSION_PATH, tp.MISSION_STATUS),
             _names(tp.NAV_ODOM, tp.CLOCK, tp.NAV_STATUS), 'gnc',
             optional=_names(tp.MISSION_PATH, tp.CLOCK, tp.NAV_STATUS)),
    NodeKind('guidance', 'auv_ros.nodes.guidance_node', _names(tp.GUIDANCE_STATE, tp.GUIDANCE_REFERENCE),
             _names(tp.NAV_ODOM, tp.GUIDANCE_LEG), 'gnc', optional=_names(tp.GUIDANCE_REFERENCE)),
    _controller('heading', tp.HEADING_CONTROL_STATE),
    _controller('depth', tp.DEPTH_CONTROL_STATE),
    _controller('speed', tp.SPEED_CONTROL_STATE),
    NodeKind('obstacles', 'auv_ros.nodes.obstacles_node', _names(tp.WORLD_OBSTACLES), _names(tp.CLOCK),
             needs='obstacles'),
    NodeKind('limiter', 'auv_ros.nodes.limiter_node', _names(tp.ACTUATOR_COMMAND, tp.LIMITER_STATUS),
             _names(tp.CONTROL_COMMAND, tp.MISSION_STATUS, tp.CLOCK),
             optional=_names(tp.LIMITER_STATUS, tp.MISSION_STATUS, tp.CLOCK)),
    NodeKind('recorder', 'auv_ros.nodes.recorder_node', (), ()),
)}
#: the one optional kind of every graph, stopped last so it records everything
RECORDER = 'recorder'


def console_scripts() -> list[str]:
    """setup.py entry points: ``<kind> = <module>:<main>`` for every kind."""
    return [f'{k.name} = {k.module}:{k.main}' for k in KINDS.values()]
