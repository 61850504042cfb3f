"""The headless closed loop's wire round trips (``auv_pipeline.closed_loop``): the compiled
attitude round trip gives the numbers of the contract's, so headless and node-graph runs agree."""

from __future__ import annotations

import numpy as np

from auv_msgs_py import frames
from auv_pipeline.closed_loop import through_quaternion, wire_state


def test_the_compiled_round_trip_is_the_contracts_bit_for_bit() -> None:
    rng = np.random.default_rng(7)
    angles = rng.uniform(-7.0, 7.0, (20000, 3))
    angles[:, 1] *= 0.25
    for phi, theta, psi in angles.tolist():
        assert through_quaternion(phi, theta, psi) == frames.attitude_through_quaternion(phi, theta, psi)
    state = [0.5, 0.0, 0.1, 0.0, 0.0, 0.01, 10.0, -3.0, 6.0, *angles[0].tolist()]
    assert wire_state(state) == frames.wire_state(state)
