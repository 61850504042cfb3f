"""Property tests of the saturation-rate limiter (``auv_control.limiter``) and of the command
stage's merge and failsafe around it (``auv_pipeline.command.CommandStage``).

Generated: 1–4 joints with asymmetric amplitude windows (low ≤ high, anywhere in the finite
floats, ±1.8e308 included; some ``Limits.symmetric``) and asymmetric rate windows
(rate_low ≤ 0 ≤ rate_high, zero, subnormal and huge rates), any initial output (NaN and ±inf
included), and sequences of (t, command) whose times go forward, stay equal, go back, jump
anywhere in the finite floats (so t − t_prev can overflow) or are NaN/±inf, and whose
commands contain NaN, ±inf, huge values (±1.8e308) or have the wrong length. Tested:

* every output is finite and within [low, high] of its joint (exactly), and the change between
  two consecutive outputs is within [rate_low·Δt, rate_high·Δt], Δt = max(0, t_k − t_{k−1})
  as the limiter defines it (t_{k−1} the previous finite call time, 0 on the first call, capped
  at the largest float), up to one ulp of the outputs (rounding of y + rate·Δt) and 1e-12
  relative; a zero rate never moves, whatever Δt;
* a rejected call (non-finite or wrong-length command, or non-finite t) holds the previous
  output exactly, increments ``rejected`` by one and leaves the statistics alone; a call with a
  non-finite t changes nothing else (a limiter that never saw it gives the same outputs and
  statistics); an accepted call leaves ``rejected`` alone;
* an accepted command is clamped to [low, high]; if the clamped command is within the rate
  window it is output exactly (a feasible command passes unchanged, idempotence), else the
  output moves towards it by exactly the rate bound; and a second limiter fed the first
  one's outputs reproduces them exactly;
* statistics, per joint: ``total_time`` is the sum of the accepted calls' Δt in call order,
  ``amplitude_time``/``rate_time`` the sums over the amplitude-/rate-limited ones (exact
  float equality), fractions in [0, 1] (while total_time is finite: beyond 1.8e308 s it is ∞
  and ∞/∞ is NaN, which is left as is); ``output`` is what the last call returned;
* ``SaturationRateLimiter`` needs exactly one initial value per joint;
* ``CommandStage``: ``merge`` overrides the fixed values (0 if none) with the parts and returns
  None iff one is non-finite, which the stage then rejects; before ``engage_failsafe`` (or
  with no ``safe`` command) the stage is the bare limiter; after it every command (None
  included) is replaced by ``safe``: the outputs ramp monotonically to the clamped safe value
  within the rate limits, never overshoot, and land on it exactly once the rate allows.

Every test is derandomized and database-less (deterministic in CI): 10 000 cases in all.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from auv_control.limiter import SaturationRateLimiter
from auv_dynamics.vehicle import Limits
from auv_pipeline.command import CommandStage

pytestmark = pytest.mark.slow

BIG = sys.float_info.max
NONFINITE = (math.nan, math.inf, -math.inf)

Step = tuple[float, tuple[float, ...]]
Scenario = tuple[list[Limits], list[float], list[Step]]


def _settings(n: int) -> settings:
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


# ------------------------------------------------------------------------------ strategies
# st.floats() itself favours the nasty values (±0, ±max, subnormals, NaN, ±inf); the bounded
# branches keep commands near ordinary windows, so feasible commands are frequent too.
finite = st.floats(allow_nan=False, allow_infinity=False)
huge = st.sampled_from([1e308, -1e308, BIG, -BIG])
amplitude = st.one_of(st.floats(-10.0, 10.0), finite)
rate = st.one_of(st.just(0.0), st.floats(0.0, 100.0), st.floats(0.0, BIG))
ordinary = st.floats(-20.0, 20.0)
value = st.one_of(ordinary, ordinary, ordinary, finite, huge)         # a finite command value
element = st.one_of(value, value, value, st.floats(), st.sampled_from(NONFINITE))  # possibly non-finite
initial_value = st.one_of(ordinary, st.floats())


@st.composite
def joint_limits(draw: st.DrawFn) -> Limits:
    """An amplitude window low ≤ high and a rate window rate_low ≤ 0 ≤ rate_high, or a symmetric one."""
    a, b = draw(amplitude), draw(amplitude)
    if draw(st.integers(0, 4)) == 0:
        return Limits.symmetric(abs(a), draw(rate))
    low, high = sorted((a, b))
    return Limits(low, high, -draw(rate), draw(rate))


def _commands(n: int) -> st.SearchStrategy[tuple[float, ...]]:
    """Mostly valid n-vectors, some with non-finite elements, some of the wrong length."""
    valid = st.lists(value, min_size=n, max_size=n).map(tuple)
    right = st.lists(element, min_size=n, max_size=n).map(tuple)
    wrong = st.lists(element, max_size=n + 2).filter(lambda c: len(c) != n).map(tuple)
    return st.one_of(valid, valid, valid, right, wrong)


COMMANDS = {n: _commands(n) for n in range(1, 5)}
LIMITS = joint_limits()
TIME_KINDS = ('forward', 'forward', 'forward', 'forward a little', 'equal', 'backward', 'jump', 'bad')
moderate_time = st.floats(-1e3, 1e3)
TIME_VALUES = {'forward': st.floats(0.0, 5.0), 'forward a little': st.floats(0.0, 1e-6), 'equal': st.just(0.0),
               'backward': st.floats(0.0, 50.0), 'jump': st.one_of(moderate_time, moderate_time, finite, huge),
               'bad': st.sampled_from(NONFINITE)}
START_TIME = st.one_of(*[moderate_time] * 7, huge)


@st.composite
def _time_move(draw: st.DrawFn) -> tuple[str, float]:
    """Forward, a little forward, equal, backward, a jump anywhere, or a NaN/±inf stamp (this call only)."""
    kind = draw(st.sampled_from(TIME_KINDS))
    return kind, draw(TIME_VALUES[kind])


STEPS = {n: st.lists(st.tuples(_time_move(), COMMANDS[n]), min_size=1, max_size=20) for n in range(1, 5)}


@st.composite
def scenarios(draw: st.DrawFn) -> Scenario:
    """(limits, initial output, [(t, command), ...])."""
    n = draw(st.integers(1, 4))
    limits = [draw(LIMITS) for _ in range(n)]
    initial = [draw(initial_value) for _ in range(n)]
    t = draw(START_TIME)
    steps = []
    for (kind, x), command in draw(STEPS[n]):
        if kind == 'bad':
            steps.append((x, command))
            continue
        t = x if kind == 'jump' else t - x if kind == 'backward' else t + x
        steps.append((t, command))
    return limits, initial, steps


# ------------------------------------------------------------------------------ helpers
def clamp(x: float, lim: Limits) -> float:
    return max(lim.low, min(lim.high, x))


def rate_bounds(lim: Limits, dt: float) -> tuple[float, float]:
    """[rate_low·Δt, rate_high·Δt]; a zero rate allows no change, whatever Δt."""
    down = lim.rate_low * dt if lim.rate_low != 0 else 0.0
    up = lim.rate_high * dt if lim.rate_high != 0 else 0.0
    return down, up


def limiter_dt(t: float, last_t: float | None) -> float:
    """Δt as the limiter defines it: 0 on the first call, else max(0, t − t_prev) capped at the
    largest float (two finite stamps ~1e308 apart overflow)."""
    return 0.0 if last_t is None else min(max(0.0, t - last_t), BIG)


def is_valid(command: Sequence[float], n: int) -> bool:
    return len(command) == n and all(map(math.isfinite, command))


def assert_step_within(out: Sequence[float], prev: Sequence[float], limits: Sequence[Limits], dt: float) -> None:
    """Finite, in the amplitude window, and a change within the rate window (float rounding only)."""
    assert len(out) == len(limits)
    for y, y0, lim in zip(out, prev, limits, strict=True):
        assert math.isfinite(y), (y, lim)
        assert lim.low <= y <= lim.high, (y, lim)
        down, up = rate_bounds(lim, dt)
        tol = math.ulp(max(abs(y), abs(y0)))
        assert down - tol - 1e-12 * abs(down) <= y - y0 <= up + tol + 1e-12 * abs(up), (y0, y, dt, lim)


# ------------------------------------------------------------------------------ limiter
@_settings(5000)
@given(scenarios())
def test_any_input_stays_within_limits_rejects_exactly_and_counts(scenario: Scenario) -> None:
    limits, initial, steps = scenario
    n = len(limits)
    lim = SaturationRateLimiter(limits, initial)
    again = SaturationRateLimiter(limits, initial)        # fed lim's outputs: idempotence
    unseen = SaturationRateLimiter(limits, initial)       # never sees the non-finite stamps
    prev = lim.output
    assert prev == tuple(clamp(x, j) for x, j in zip(initial, limits, strict=True))
    assert_step_within(prev, prev, limits, 0.0)
    last_t: float | None = None
    total, amp, rat = [0.0] * n, [0.0] * n, [0.0] * n
    bad_stamps = 0
    for t, command in steps:
        good_t = math.isfinite(t)
        dt = limiter_dt(t, last_t) if good_t else 0.0
        rejected = lim.rejected
        out = lim(t, command)
        assert out == lim.output
        assert_step_within(out, prev, limits, dt)
        assert again(t, out) == out
        if good_t:
            last_t = t
            assert unseen(t, command) == out
        else:
            bad_stamps += 1
        if not good_t or not is_valid(command, n):
            assert out == prev
            assert lim.rejected == rejected + 1
        else:
            assert lim.rejected == rejected
            for i, (c, y, y0, j) in enumerate(zip(command, out, prev, limits, strict=True)):
                yc = clamp(c, j)
                down, up = rate_bounds(j, dt)
                within_rate = down <= yc - y0 <= up
                if within_rate:
                    assert y == yc, (c, y0, y, dt, j)       # a feasible (clamped) command passes unchanged
                elif yc > y0:
                    assert y == y0 + up, (c, y0, y, dt, j)  # else it moves by exactly the rate bound
                else:
                    assert y == y0 + down, (c, y0, y, dt, j)
                total[i] += dt
                amp[i] += dt if yc != c else 0.0
                rat[i] += dt if not within_rate else 0.0
        for s, tt, a, r in zip(lim.stats, total, amp, rat, strict=True):
            assert (s.total_time, s.amplitude_time, s.rate_time) == (tt, a, r)
            if math.isfinite(s.total_time):
                assert 0.0 <= s.amplitude_fraction <= 1.0
                assert 0.0 <= s.rate_fraction <= 1.0
        prev = out
    assert lim.rejected == unseen.rejected + bad_stamps
    assert again.rejected == bad_stamps
    assert lim.stats == unseen.stats


# fractions of the rate window: inside it, on its edges, or just beyond them (1e-7 relative)
fraction = st.one_of(st.floats(-1.0, 1.0), st.sampled_from([-1.0, 1.0]),
                     st.floats(1.0 - 1e-7, 1.0 + 1e-7), st.floats(-1.0 - 1e-7, -1.0 + 1e-7))
FEASIBLE_STEPS = {n: st.lists(st.tuples(st.one_of(st.floats(0.0, 5.0), st.floats(0.0, 1e6)),
                                        st.lists(fraction, min_size=n, max_size=n)),
                              min_size=1, max_size=25)
                  for n in range(1, 5)}


@st.composite
def feasible_runs(draw: st.DrawFn) -> tuple[list[Limits], list[float], float, list[tuple[float, list[float]]]]:
    """(limits, initial, t0, [(time step, [fraction of the rate window per joint]), ...])."""
    n = draw(st.integers(1, 4))
    limits = [draw(LIMITS) for _ in range(n)]
    initial = [draw(initial_value) for _ in range(n)]
    return limits, initial, draw(st.floats(-1e3, 1e3)), draw(FEASIBLE_STEPS[n])


@_settings(2000)
@given(feasible_runs())
def test_feasible_commands_pass_unchanged_and_others_move_by_the_bound(
        run: tuple[list[Limits], list[float], float, list[tuple[float, list[float]]]]) -> None:
    """In-window commands on, inside or just beyond the rate bound of the last output: a feasible
    one is output exactly (and counts no limited time), any other moves by exactly the bound."""
    limits, initial, t, steps = run
    lim = SaturationRateLimiter(limits, initial)
    assert lim(t, lim.output) == lim.output             # the first call: Δt = 0, the held output is feasible
    for step, fractions in steps:
        t_new = t + step
        dt, t = limiter_dt(t_new, t), t_new
        prev = lim.output
        bounds = [rate_bounds(j, dt) for j in limits]
        command = [clamp(y0 + (f * up if f >= 0 else -f * down), j)
                   for y0, j, f, (down, up) in zip(prev, limits, fractions, bounds, strict=True)]
        before = [(s.amplitude_time, s.rate_time) for s in lim.stats]
        out = lim(t, command)
        for c, y, y0, (down, up), s, (amp0, rate0) in zip(command, out, prev, bounds, lim.stats, before,
                                                           strict=True):
            assert s.amplitude_time == amp0
            if down <= c - y0 <= up:   # feasible as the limiter judges it, in floats
                assert y == c
                assert s.rate_time == rate0
            else:
                assert y == y0 + (up if c > y0 else down)
                assert s.rate_time == rate0 + dt
    assert lim.rejected == 0


@_settings(500)
@given(st.lists(LIMITS, min_size=1, max_size=4), st.integers(0, 6))
def test_initial_needs_one_value_per_joint(limits: list[Limits], m: int) -> None:
    if m == len(limits):
        assert len(SaturationRateLimiter(limits, [0.0] * m).output) == m
    else:
        with pytest.raises(ValueError):
            SaturationRateLimiter(limits, [0.0] * m)


# ------------------------------------------------------------------------------ command stage
StageArgs = tuple[list[Limits], list[float], list[str], list[str], dict[str, float], tuple[float, ...] | None]


JOINTS = {n: [f'j{i}' for i in range(n)] for n in range(1, 5)}
SUBSETS = {n: st.lists(st.sampled_from(JOINTS[n]), unique=True) for n in range(1, 5)}
SAFE = {n: st.one_of(st.none(), st.lists(st.one_of(ordinary, finite), min_size=n, max_size=n).map(tuple))
        for n in range(1, 5)}


@st.composite
def stages(draw: st.DrawFn) -> StageArgs:
    """(limits, initial, joints, driven joints, fixed values, safe command or None)."""
    n = draw(st.integers(1, 4))
    limits = [draw(LIMITS) for _ in range(n)]
    initial = [draw(initial_value) for _ in range(n)]
    fixed = {name: draw(ordinary) for name in draw(SUBSETS[n])}
    return limits, initial, JOINTS[n], draw(SUBSETS[n]), fixed, draw(SAFE[n])


STAGE_STEPS = {n: st.lists(st.tuples(st.floats(0.0, 3.0), st.one_of(st.none(), COMMANDS[n])), min_size=1, max_size=25)
               for n in range(1, 5)}


@st.composite
def stage_runs(draw: st.DrawFn) -> tuple[StageArgs, list[tuple[float, tuple[float, ...] | None]], int]:
    """(stage, [(t, command or None), ...], index of the call before which the failsafe engages)."""
    args = draw(stages())
    steps = draw(STAGE_STEPS[len(args[2])])
    t, timed = 0.0, []
    for step, command in steps:
        t += step
        timed.append((t, command))
    return args, timed, draw(st.integers(0, len(timed)))


@_settings(2000)
@given(stage_runs())
def test_failsafe_ramps_to_the_safe_command_within_the_rate_limits(
        run: tuple[StageArgs, list[tuple[float, tuple[float, ...] | None]], int]) -> None:
    (limits, initial, joints, driven, fixed, safe), steps, engage_at = run
    stage = CommandStage(SaturationRateLimiter(limits, initial), joints, driven, fixed, safe)
    reference = SaturationRateLimiter(limits, initial)
    target = None if safe is None else tuple(clamp(s, j) for s, j in zip(safe, limits, strict=True))
    last_t: float | None = None
    for k, (t, command) in enumerate(steps):
        if k == engage_at:
            assert stage.engage_failsafe() is (safe is not None)
        assert stage.failsafe is (k >= engage_at)
        dt, last_t = limiter_dt(t, last_t), t
        prev = stage.limiter.output
        out = stage(t, command)
        assert_step_within(out, prev, limits, dt)
        if stage.failsafe and target is not None:
            assert out == reference(t, safe)
            for y, y0, s, j in zip(out, prev, target, limits, strict=True):
                assert min(y0, s) <= y <= max(y0, s)      # towards the safe value, no overshoot
                down, up = rate_bounds(j, dt)
                if down <= s - y0 <= up:
                    assert y == s                          # on it exactly once the rate allows
        else:
            assert out == reference(t, command if command is not None else (math.nan,))
    assert stage.limiter.rejected == reference.rejected


@_settings(500)
@given(stages(), st.data())
def test_merge_overrides_fixed_values_and_flags_non_finite(stage_args: StageArgs, data: st.DataObject) -> None:
    limits, initial, joints, driven, fixed, safe = stage_args
    stage = CommandStage(SaturationRateLimiter(limits, initial), joints, driven, fixed, safe)
    parts = {name: data.draw(element) for name in data.draw(SUBSETS[len(joints)])}
    merged = stage.merge(parts)
    expected = [parts.get(name, fixed.get(name, 0.0)) for name in joints]
    if all(map(math.isfinite, expected)):
        assert merged == expected
    else:
        assert merged is None
        before = stage.limiter.output
        assert stage(0.0, merged) == before
        assert stage.limiter.rejected == 1
