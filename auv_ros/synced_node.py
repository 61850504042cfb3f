"""A node that computes once per lockstep step from several inputs of the same stamp.

Each input is a contract topic, subscribed raw, and the decoder of its serialized messages
(``auv_ros.raw_inputs``: stamp and value, None for a non-finite or malformed one, which is
rejected, counted and logged); when every input of a stamp is in, ``on_inputs(t_ns, inputs)``
runs. The guidance and the controller nodes are such nodes.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from rclpy.context import Context

from auv_msgs_py.topics import Topic
from auv_ros.raw_inputs import Decoder
from auv_ros.runtime import ScenarioNode
from auv_ros.stamp_sync import StampSync


class SyncedNode(ScenarioNode):
    """Subclasses call ``inputs`` once and implement ``on_inputs``."""

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self.rejected = 0
        self._sync: StampSync | None = None

    def inputs(self, inputs: Mapping[str, tuple[Topic, Decoder]]) -> None:
        """Subscribe ``{key: (topic, decoder)}``; a step runs once all keys of one stamp are in."""
        keys = tuple(inputs)
        self._sync = StampSync(lambda _t: keys)
        for key, (topic, decode) in inputs.items():
            self.subscription(topic, lambda raw, key=key, decode=decode: self._add(key, *decode(raw)), raw=True)

    def on_inputs(self, t_ns: int, inputs: Mapping[str, Any]) -> None:
        """Compute and publish step ``t_ns`` from its complete inputs."""
        raise NotImplementedError

    def _add(self, key: str, t_ns: int, value: object | None) -> None:
        if value is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected a non-finite {key} input ({self.rejected} so far)')
            return
        assert self._sync is not None
        got = self._sync.add(t_ns, key, value)
        if got is not None:
            self.on_inputs(t_ns, got)
