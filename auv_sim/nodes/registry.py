"""Node kind → node class, for the in-process launcher and graph tests."""

from __future__ import annotations

from auv_control.nodes.limiter_node import LimiterNode
from auv_control.nodes.open_loop_node import OpenLoopNode
from auv_dynamics.nodes.plant_node import PlantNode
from auv_sim.nodes.recorder_node import RecorderNode
from auv_sim.nodes.runtime import ScenarioNode

NODE_CLASSES: dict[str, type[ScenarioNode]] = {
    'plant': PlantNode,
    'open_loop': OpenLoopNode,
    'limiter': LimiterNode,
    'recorder': RecorderNode,
}
