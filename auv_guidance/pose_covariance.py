"""The navigators' pose covariance: 6 × 6, row-major over the pose η = [N E D φ θ ψ] of the 6-DOF view
(``auv_msgs_py.state.ETA``), m² and rad²."""

from __future__ import annotations

from auv_msgs_py.state import ETA, View

#: the pose covariance's rows (and columns)
POSE_SIZE = ETA.stop - ETA.start


def pose_index(entry: View) -> int:
    """The row (and column) of the view's pose entry ``entry`` in the pose covariance."""
    return int(entry) - ETA.start


def pose_cell(row: View, column: View) -> int:
    """The row-major flat index of the entry (``row``, ``column``) of the pose covariance."""
    return pose_index(row) * POSE_SIZE + pose_index(column)
