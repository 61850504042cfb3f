"""A node that computes once per lockstep step from several inputs of the same stamp.

The inputs are what the node's registry entry ``reads`` (``READS``: the estimate, the active leg,
the guidance state), each a contract topic subscribed raw and the decoder of its serialized
messages (``auv_ros.raw_inputs``: stamp and value, None for a non-finite or malformed one, which
is rejected, counted and logged); when every input of a stamp is in, ``on_inputs(t_ns, values)``
runs with the values in the order read. The guidance and the controller nodes are such nodes.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from rclpy.context import Context

from auv_msgs_py import topics as tp
from auv_msgs_py.topics import Topic
from auv_ros import raw_inputs
from auv_ros.raw_inputs import Decoder
from auv_ros.runtime import ScenarioNode
from auv_ros.stamp_sync import StampSync

#: what an entry may read → its topic and decoder
READS: dict[str, tuple[Topic, Decoder]] = {
    'estimate': (tp.NAV_ODOM, raw_inputs.state),
    'leg': (tp.GUIDANCE_LEG, raw_inputs.leg),
    'guidance': (tp.GUIDANCE_STATE, raw_inputs.guidance),
}


class SyncedNode(ScenarioNode):
    """Subclasses call ``read`` once and implement ``on_inputs``."""

    def __init__(self, context: Context, overrides: Mapping[str, Any] | None = None) -> None:
        super().__init__(context, overrides)
        self.rejected = 0
        self._reads: tuple[str, ...] = ()
        self._sync: StampSync | None = None

    def read(self, reads: Sequence[str]) -> None:
        """Subscribe the inputs ``reads`` (keys of ``READS``); a step runs once all of one stamp are in."""
        self._reads = tuple(reads)
        self._sync = StampSync(lambda _t: self._reads)
        for key in self._reads:
            topic, decode = READS[key]
            self.subscription(topic, lambda raw, key=key, decode=decode: self._add(key, *decode(raw)), raw=True)

    def on_inputs(self, t_ns: int, values: Sequence[Any]) -> None:
        """Compute and publish step ``t_ns`` from its complete inputs, in the order read."""
        raise NotImplementedError

    def _add(self, key: str, t_ns: int, value: object | None) -> None:
        if value is None:
            self.rejected += 1
            self.get_logger().warning(f'rejected a non-finite {key} input ({self.rejected} so far)')
            return
        assert self._sync is not None
        got = self._sync.add(t_ns, key, value)
        if got is not None:
            self.on_inputs(t_ns, [got[k] for k in self._reads])
