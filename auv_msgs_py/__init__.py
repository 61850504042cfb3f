"""The message contract of auv_gnc: the plain data on the wire, topics and QoS, the node kinds, frame ids and
NED/FRD ↔ ENU/FLU conversions; its rclpy codec is ``auv_ros.messages`` and ``auv_ros.qos``."""
