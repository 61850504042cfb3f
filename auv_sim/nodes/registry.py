"""Node kind → node class, for the in-process launcher and graph tests."""

from __future__ import annotations

from auv_control.nodes.depth_controller_node import DepthControllerNode
from auv_control.nodes.heading_controller_node import HeadingControllerNode
from auv_control.nodes.limiter_node import LimiterNode
from auv_control.nodes.open_loop_node import OpenLoopNode
from auv_dynamics.nodes.plant_node import PlantNode
from auv_guidance.nodes.guidance_node import GuidanceNode
from auv_guidance.nodes.navigator_node import NavigatorNode
from auv_sim.nodes.recorder_node import RecorderNode
from auv_sim.nodes.runtime import ScenarioNode

NODE_CLASSES: dict[str, type[ScenarioNode]] = {
    'plant': PlantNode,
    'open_loop': OpenLoopNode,
    'navigator': NavigatorNode,
    'guidance': GuidanceNode,
    'heading_controller': HeadingControllerNode,
    'depth_controller': DepthControllerNode,
    'limiter': LimiterNode,
    'recorder': RecorderNode,
}
