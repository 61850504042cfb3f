"""Bags we write open with rosbags AnyReader and the mcap-ros2 decoder, contents exact."""

from __future__ import annotations

from pathlib import Path

import yaml
from mcap.reader import make_reader
from mcap_ros2.reader import read_ros2_messages
from rclpy.serialization import serialize_message
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from auv_bag.writer import BagWriter, header_stamp_ns
from auv_msgs_py import topics as tp
from auv_ros import messages as mm


def _write(path: Path) -> None:
    bag = BagWriter(path, [tp.ACTUATOR_COMMAND, tp.TRUTH_ODOM, tp.MISSION_STATUS])
    for k in range(5):
        t = k * 50_000_000
        cmd = serialize_message(mm.joint_state(t, ['rudder', 'propeller'], ['position', 'velocity'], [0.1 * k, 125.0]))
        assert header_stamp_ns(cmd) == t
        bag.write('/actuators/command', t, cmd)
        state = [1.5, 0.0, 0.0, 0.0, 0.0, 0.0, float(k), 0.0, 30.0, 0.0, 0.0, 0.0]
        bag.write('/truth/odom', t, serialize_message(mm.odometry(t, state)))
    bag.write('/mission/status', 200_000_000, serialize_message(mm.status('mission', 'complete', 'done')))
    bag.close()


def test_rosbags_reads_back_exact_contents(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    _write(path)
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        rows = [(c.topic, t, reader.deserialize(raw, c.msgtype)) for c, t, raw in reader.messages()]
    cmds = [m for topic, _, m in rows if topic == '/actuators/command']
    assert [list(m.position) for m in cmds][3] == [0.30000000000000004, 0.0]
    assert list(cmds[3].velocity) == [0.0, 125.0] and list(cmds[3].effort) == [0.0, 0.0]
    odom = [m for topic, _, m in rows if topic == '/truth/odom']
    assert odom[4].pose.pose.position.y == 4.0 and odom[4].pose.pose.position.z == -30.0
    assert [t for topic, t, _ in rows if topic == '/truth/odom'] == [k * 50_000_000 for k in range(5)]
    status = next(m for topic, _, m in rows if topic == '/mission/status')
    assert status.message == 'complete'


def test_metadata_and_mcap_schema_as_rosbag2_writes_them(tmp_path: Path) -> None:
    path = tmp_path / 'bag'
    _write(path)
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert info['version'] == 9 and info['storage_identifier'] == 'mcap'
    assert info['message_count'] == 11
    assert info['relative_file_paths'] == ['bag_0.mcap']
    topics = {t['topic_metadata']['name']: t for t in info['topics_with_message_count']}
    assert topics['/truth/odom']['message_count'] == 5
    assert topics['/mission/status']['topic_metadata']['type_description_hash'].startswith('RIHS01_')
    assert 'durability: transient_local' in topics['/mission/status']['topic_metadata']['offered_qos_profiles']
    with (path / 'bag_0.mcap').open('rb') as f:
        reader = make_reader(f)
        header = reader.get_header()
        summary = reader.get_summary()
    assert header.profile == 'ros2'
    schemas = {s.name: s for s in summary.schemas.values()}
    odom_schema = schemas['nav_msgs/msg/Odometry']
    assert odom_schema.encoding == 'ros2msg'
    assert b'MSG: geometry_msgs/PoseWithCovariance' in odom_schema.data
    channel = next(c for c in summary.channels.values() if c.topic == '/truth/odom')
    assert channel.message_encoding == 'cdr'
    assert channel.metadata['topic_type_hash'].startswith('RIHS01_')
    assert 'reliability: reliable' in channel.metadata['offered_qos_profiles']
    decoded = [m.ros_msg for m in read_ros2_messages(str(path / 'bag_0.mcap'), topics=['/actuators/command'])]
    assert [m.header.stamp.nanosec for m in decoded] == [k * 50_000_000 for k in range(5)]
