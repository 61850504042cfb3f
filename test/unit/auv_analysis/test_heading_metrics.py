"""Heading step responses measured as a control engineer would: against an analytic second-order
response whose overshoot, rise and settling are known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_analysis.heading_metrics import heading_metrics


def _second_order(t: np.ndarray, size: float, zeta: float, omega: float) -> np.ndarray:
    wd = omega * math.sqrt(1 - zeta**2)
    phase = math.acos(zeta)
    return size * (1 - np.exp(-zeta * omega * t) * np.sin(wd * t + phase) / math.sqrt(1 - zeta**2))


def test_a_second_order_step_response() -> None:
    t = np.arange(0.0, 120.0, 0.05)
    zeta, omega, size = 0.4, 0.5, math.radians(90.0)
    psi = _second_order(t, size, zeta, omega)
    m = heading_metrics(t, psi, np.full_like(t, size))
    (step,) = m.steps
    assert step.time == 0.0 and step.size == pytest.approx(size)
    assert step.overshoot == pytest.approx(size * math.exp(-math.pi * zeta / math.sqrt(1 - zeta**2)), rel=1e-3)
    t10 = t[np.argmax(psi >= 0.1 * size)]
    t90 = t[np.argmax(psi >= 0.9 * size)]
    assert step.rise_time == pytest.approx(t90 - t10, abs=1e-9)
    outside = np.flatnonzero(np.abs(psi - size) > math.radians(2.0))
    assert step.settling_time == pytest.approx(t[outside[-1] + 1])
    assert abs(step.steady_error) < 1e-6


def test_steps_at_waypoint_switches_and_the_wrap_at_north() -> None:
    """Desired 350° then 20° (a 30° step across north) at t = 50 s; the heading follows exactly
    one sample later each time."""
    t = np.arange(0.0, 100.0, 0.5)
    desired = np.where(t < 50.0, math.radians(350.0), math.radians(20.0))
    heading = np.roll(desired, 1)
    heading[0] = desired[0]
    m = heading_metrics(t, heading, desired)
    (step,) = m.steps
    assert step.time == 50.0 and step.size == pytest.approx(math.radians(30.0))
    assert step.overshoot == 0.0 and step.settling_time == 0.5
    assert m.error_rms == pytest.approx(math.sqrt(math.radians(30.0) ** 2 / len(t)))


def test_a_response_that_never_settles_has_no_settling_time() -> None:
    t = np.arange(0.0, 60.0, 0.5)
    desired = np.full_like(t, math.radians(90.0))
    heading = desired + math.radians(5.0) * np.sin(0.3 * t)
    heading[0] = 0.0
    (step,) = heading_metrics(t, heading, desired).steps
    assert math.isnan(step.settling_time)
