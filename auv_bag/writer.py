"""Write rosbag2 directories as ``ros2 bag record -s mcap`` does (metadata version 9).

Layout: ``<dir>/metadata.yaml`` + ``<dir>/<dir-name>_0.mcap``. The MCAP file has profile
``ros2``, one ``ros2msg`` schema per type with its full dependency text (rosbags'
``generate_msgdef(..., ros_version=2)``, what Foxglove and mcap-ros2 decode), ``cdr``
channels whose metadata carries ``offered_qos_profiles`` and ``topic_type_hash``
(RIHS01), zstd chunks flushed as they fill, and a ``rosbag2`` metadata record. No rclpy:
the recorder node feeds it serialized messages.
"""

from __future__ import annotations

import struct
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import yaml
from mcap.writer import CompressionType, Writer
from rosbags.typesys import Stores, get_typestore

from auv_bag.errors import BagError
from auv_msgs_py.topics import QosSpec, Topic

ROS_DISTRO = 'jazzy'
_INFINITE = {'sec': 9223372036, 'nsec': 854775807}
_STAMP = struct.Struct('<iI')
#: Types whose CDR payload starts with a builtin_interfaces/Time (directly or via Header).
STAMPED_TYPES = frozenset({
    'rosgraph_msgs/msg/Clock', 'nav_msgs/msg/Odometry', 'nav_msgs/msg/Path', 'sensor_msgs/msg/Imu',
    'sensor_msgs/msg/FluidPressure', 'sensor_msgs/msg/JointState',
    'geometry_msgs/msg/TwistWithCovarianceStamped', 'geometry_msgs/msg/Vector3Stamped',
})



def qos_yaml(spec: QosSpec) -> str:
    """The offered_qos_profiles YAML text of rosbag2 metadata v9 for one publisher."""
    profile = {
        'history': 'keep_last',
        'depth': spec.depth,
        'reliability': 'reliable' if spec.reliable else 'best_effort',
        'durability': 'transient_local' if spec.transient_local else 'volatile',
        'deadline': dict(_INFINITE),
        'lifespan': dict(_INFINITE),
        'liveliness': 'automatic',
        'liveliness_lease_duration': dict(_INFINITE),
        'avoid_ros_namespace_conventions': False,
    }
    return yaml.safe_dump([profile], sort_keys=False).strip()


def header_stamp_ns(data: bytes | memoryview) -> int:
    """The leading builtin_interfaces/Time of a little-endian CDR payload, ns."""
    sec, nanosec = _STAMP.unpack_from(data, 4)
    return sec * 1_000_000_000 + nanosec


@dataclass
class _Channel:
    topic: Topic
    channel_id: int
    count: int = 0


class BagWriter:
    """One rosbag2 MCAP bag being written; ``close()`` finalises it (idempotent)."""

    def __init__(self, path: Path, topics: Iterable[Topic], custom_data: Mapping[str, str] | None = None,
                 chunk_size: int = 1 << 20) -> None:
        self.path = Path(path)
        self.mcap_path = self.path / f'{self.path.name}_0.mcap'
        if (self.path / 'metadata.yaml').exists() or self.mcap_path.exists():
            raise BagError(f'bag directory {self.path} already holds a bag')
        self.path.mkdir(parents=True, exist_ok=True)
        self._stream = self.mcap_path.open('wb')
        self._writer = Writer(self._stream, chunk_size=chunk_size, compression=CompressionType.ZSTD)
        self._writer.start(profile='ros2', library='auv_gnc')
        self.custom_data = dict(custom_data or {})
        store = get_typestore(Stores.ROS2_JAZZY)
        schemas: dict[str, int] = {}
        self._channels: dict[str, _Channel] = {}
        self._hashes: dict[str, str] = {}
        for topic in topics:
            if topic.type not in schemas:
                msgdef, _ = store.generate_msgdef(topic.type, ros_version=2)
                schemas[topic.type] = self._writer.register_schema(
                    name=topic.type, encoding='ros2msg', data=msgdef.encode()
                )
                self._hashes[topic.type] = store.hash_rihs01(topic.type)
            cid = self._writer.register_channel(
                topic=topic.name,
                message_encoding='cdr',
                schema_id=schemas[topic.type],
                metadata={
                    'offered_qos_profiles': qos_yaml(topic.qos),
                    'topic_type_hash': self._hashes[topic.type],
                },
            )
            self._channels[topic.name] = _Channel(topic, cid)
        self._start = None
        self._end = 0
        self._closed = False

    @property
    def message_count(self) -> int:
        """Messages written so far."""
        return sum(c.count for c in self._channels.values())

    def write(self, topic: str, log_time_ns: int, data: bytes) -> None:
        """Append one serialized message."""
        ch = self._channels[topic]
        self._writer.add_message(ch.channel_id, log_time=log_time_ns, data=data,
                                 publish_time=log_time_ns, sequence=ch.count)
        ch.count += 1
        if self._start is None or log_time_ns < self._start:
            self._start = log_time_ns
        self._end = max(self._end, log_time_ns)

    def _metadata(self) -> dict:
        start = self._start or 0
        duration = max(0, self._end - start)
        count = self.message_count
        return {
            'version': 9,
            'storage_identifier': 'mcap',
            'duration': {'nanoseconds': duration},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': count,
            'topics_with_message_count': [
                {
                    'topic_metadata': {
                        'name': c.topic.name,
                        'type': c.topic.type,
                        'serialization_format': 'cdr',
                        'offered_qos_profiles': qos_yaml(c.topic.qos),
                        'type_description_hash': self._hashes[c.topic.type],
                    },
                    'message_count': c.count,
                }
                for c in self._channels.values()
            ],
            'compression_format': '',
            'compression_mode': '',
            'relative_file_paths': [self.mcap_path.name],
            'files': [
                {
                    'path': self.mcap_path.name,
                    'starting_time': {'nanoseconds_since_epoch': start},
                    'duration': {'nanoseconds': duration},
                    'message_count': count,
                }
            ],
            'custom_data': self.custom_data,
            'ros_distro': ROS_DISTRO,
        }

    def close(self) -> None:
        """Finish the MCAP file (summary, index) and write metadata.yaml."""
        if self._closed:
            return
        self._closed = True
        info = self._metadata()
        self._writer.add_metadata('rosbag2', {
            'serialized_metadata': yaml.safe_dump(info, sort_keys=False),
            'ROS_DISTRO': ROS_DISTRO,
        })
        self._writer.finish()
        self._stream.close()
        text = yaml.safe_dump({'rosbag2_bagfile_information': info}, sort_keys=False)
        tmp = self.path / 'metadata.yaml.tmp'
        tmp.write_text(text, encoding='utf-8')
        tmp.replace(self.path / 'metadata.yaml')
