"""Saturation-rate limiter: for any input sequence the output stays within amplitude and rate."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.vehicle import Limits

LIMITS = [Limits.symmetric(math.pi / 3, math.radians(20.0)), Limits.symmetric(157.08, 50.0)]
commands = st.lists(
    st.tuples(st.floats(0.001, 1.0), st.one_of(st.floats(-1e6, 1e6), st.just(math.nan), st.just(math.inf)),
              st.floats(-1e6, 1e6)),
    min_size=1, max_size=60,
)


@given(commands)
def test_output_within_amplitude_and_rate(seq: list[tuple[float, float, float]]) -> None:
    lim = SaturationRateLimiter(LIMITS, (0.0, 0.0))
    t, prev = 0.0, lim.output
    for dt, a, b in seq:
        t += dt
        out = lim(t, (a, b))
        for y, y0, limit in zip(out, prev, LIMITS, strict=True):
            assert math.isfinite(y)
            assert limit.low - 1e-12 <= y <= limit.high + 1e-12
            assert limit.rate_low * dt - 1e-9 <= y - y0 <= limit.rate_high * dt + 1e-9
        prev = out


def test_counts_saturation_time_and_rejects_nan() -> None:
    lim = SaturationRateLimiter(LIMITS, (0.0, 0.0))
    lim(0.0, (0.0, 0.0))
    for k in range(1, 101):  # 10 s of a 90° rudder command at 10 Hz
        lim(k * 0.1, (math.pi / 2, 0.0))
    st = lim.stats[0]
    assert st.amplitude_fraction == 1.0
    # the rate limit holds for (60°) / (20°/s) = 3 s of the 10 s
    assert st.rate_fraction == pytest.approx(0.3, abs=0.011)
    assert lim.output[0] == math.pi / 3
    assert lim(10.1, (math.nan, 0.0)) == lim.output
    assert lim.rejected == 1
