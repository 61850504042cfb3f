"""Dead reckoning and the per-stamp input sync of the lockstep nodes."""

from __future__ import annotations

import math

import pytest

from auv_dynamics.sensors import ATMOSPHERE_PA
from auv_guidance.dead_reckoning import DeadReckoning, DeadReckoningParams
from auv_msgs_py.types import DepthReading, DvlReading, ImuReading
from auv_ros.stamp_sync import StampSync


def test_perfect_sensors_integrate_a_straight_track() -> None:
    """Heading 30°, 1.5 m/s for 100 s: the estimate lands 150 m along the heading."""
    dr = DeadReckoning(DeadReckoningParams((10.0, -5.0, 0.0), drift_fraction=0.01), 0.05)
    imu = ImuReading((0.0, 0.0, math.radians(30.0)), (0.0, 0.0, 0.0), (0.0, 0.0, -9.81))
    x = []
    for k in range(2001):
        x = dr.update({'imu': imu, 'dvl': DvlReading((1.5, 0.0, 0.0)) if k % 4 == 0 else None,
                       'depth': DepthReading(ATMOSPHERE_PA + 1025.0 * 9.81 * 7.0) if k % 2 == 0 else None})
    assert x[6] == pytest.approx(10.0 + 150.0 * math.cos(math.radians(30.0)), abs=1e-9)
    assert x[7] == pytest.approx(-5.0 + 150.0 * math.sin(math.radians(30.0)), abs=1e-9)
    assert x[8] == pytest.approx(7.0)
    assert dr.distance == pytest.approx(150.0)
    assert dr.sigma == pytest.approx(math.hypot(0.5, 1.5))
    assert dr.covariance()[0] == pytest.approx(dr.sigma**2)


def test_stamp_sync_completes_in_any_order_and_drops_stale_stamps() -> None:
    sync = StampSync(lambda t: ('a', 'b') if t % 2 == 0 else ('a',))
    assert sync.add(2, 'b', 1) is None
    assert sync.add(1, 'a', 0) == {'a': 0}
    assert sync.add(4, 'b', 5) is None
    assert sync.add(2, 'a', 2) == {'b': 1, 'a': 2}
    assert sync.add(6, 'a', 7) is None
    assert sync.add(6, 'b', 8) == {'a': 7, 'b': 8}
    assert sync.dropped == 1  # stamp 4 never completed
