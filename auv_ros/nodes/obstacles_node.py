"""`obstacles` node: the world's obstacles (``obstacles.list`` of the scenario) where they are at
every /clock tick, on /world/obstacles — a MarkerArray of cylinders (centre, diameter) and velocity
arrows (``messages.obstacle_markers``), the ground truth that Foxglove draws and the bag keeps.
The vehicle never reads it: its avoidance sees the plant's range-limited /sensors/obstacles."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from rclpy.context import Context
from rosgraph_msgs.msg import Clock

from auv_config.errors import ConfigError
from auv_msgs_py import parse as mp
from auv_msgs_py import topics as tp
from auv_ros import messages as mm
from auv_ros.runtime import ScenarioNode, main_for


class ObstaclesNode(ScenarioNode):
    """Obstacle world."""

    kind = 'obstacles'

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        if self.scenario.obstacles is None:
            raise ConfigError(f'scenario {self.scenario.name}: the obstacles node needs an obstacles section')
        self._field = self.scenario.obstacles.field
        self._pub = self.publisher(tp.WORLD_OBSTACLES)
        self.subscription(tp.CLOCK, self._on_clock)

    def _on_clock(self, msg: Clock) -> None:
        t_ns = mp.to_ns(msg.clock)
        self._pub.publish(mm.obstacle_markers(t_ns, self._field.at(t_ns / 1e9)))


NODE = ObstaclesNode
main = main_for(ObstaclesNode)

if __name__ == '__main__':
    raise SystemExit(main())
