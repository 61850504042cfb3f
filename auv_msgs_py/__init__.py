"""The message contract of auv_gnc: topics, QoS, frame ids and NED/FRD ↔ ENU/FLU conversions."""
