"""The adaptive pitch and speed laws of Nguyen et al. 2020 (``auv_control.backstepping_pitch``, eqs.
(12)-(22); ``auv_control.adaptive_speed``, eqs. (23)-(36)): their Lyapunov derivatives against an
exact model, closed loops with unknown parameters, disturbances and noise, the buoyancy engine's
phases and the gain conditions (22), (35)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from auv_control.adaptive import (
    CommandFilter,
    CommandFilterParams,
    FilteredCommand,
    adaptation_rate,
    sat,
    switching_gain_holds,
)
from auv_control.adaptive_speed import NguyenSpeed, NguyenSpeedParams, speed_terms
from auv_control.backstepping_pitch import NguyenPitch, NguyenPitchParams, pitch_terms
from auv_msgs_py.types import AdaptiveState, GuidanceOutput, Mode

PERIOD = 0.05
G = 9.81
#: a glider like the paper's Table 1: m = 70 kg, z_g = 1 cm, W = B, M_ẇ = Z_q̇ = -1.93, Z_ẇ = -35.5,
#: X_u̇ = -0.93, M_|q|q = -188, I_yy - M_q̇ = 1.29 + 4.88; a₂ in the order of (18)
A2 = (0.7, 1.93, -1.93, -34.57, 0.7, 188.0, 70.0 * G * 0.01, 0.0, 6.17)
#: a₃ of (29): m z_g, -(m x_g + Z_q̇), m - Z_ẇ, -X_|u|u, W - B, m - X_u̇
A3 = (0.7, 1.93, 105.5, 3.9, 0.0, 70.93)
#: the moving mass's moment per metre: its weight, 1.5 kg; forward is nose down
K_M = -1.5 * G
PITCH = NguyenPitchParams('moving_mass', 'buoyancy_engine', A2, K_M, 50.0)
SPEED = NguyenSpeedParams('propeller', A3)


def _guidance(mode: Mode = Mode.GLIDE, pitch: float = math.nan, speed: float = math.nan) -> GuidanceOutput:
    return GuidanceOutput(1, mode, 0.0, 0.0, 0.0, 0.0, 100.0, (0.0, 0.0), 0.0, 50.0, 0.0, pitch, speed)


def _x(u: float = 1.0, w: float = 0.0, q: float = 0.0, theta: float = 0.0) -> list[float]:
    return [u, 0.0, w, 0.0, q, 0.0, 0.0, 0.0, 50.0, 0.0, theta, 0.0]


def _box(nominal: tuple[float, ...], relative: float, absolute: float) -> tuple[np.ndarray, np.ndarray]:
    a0 = np.asarray(nominal)
    half = relative * np.abs(a0) + absolute
    return a0 - half, a0 + half


# (a) the Lyapunov derivatives (19)-(22) and (31)-(34), exact parameters a, |τ_e - τ̂_e| ≤ F < k_Δ

def test_pitch_lyapunov_derivative_is_negative_outside_the_layer() -> None:
    """V̇₂ = e₁ė₁ + m33 e₂ė₂ + ã₂ᵀP₂⁻¹â̇₂ on the exact pitch row m33 q̇ = τ_q + τ_eq + f₂, f₂ =
    m33 q̇_d - Y₂a₂: equal to (22), -k₁e₁² - k₂e₂² - k_Δ e₂ sat(e₂/Δ) + e₂(τ_eq - τ̂_eq), so ≤ the
    same with |e₂|F everywhere, and < 0 (in fact ≤ -k₁e₁² - k₂e₂²) outside the layer."""
    p = NguyenPitchParams('mm', 'be', A2, K_M, 50.0, adaptation=(0.5, 1.0, 2.0, 1.0, 0.3, 1.0, 1.0, 4.0, 1.0),
                          disturbance_estimate=0.4)
    rng = np.random.default_rng(1)
    lo, hi = _box(A2, p.box_relative, p.box_absolute)
    rates = np.asarray(p.adaptation)
    outside = 0
    for _ in range(2000):
        theta, q = rng.uniform(-0.8, 0.8), rng.uniform(-0.6, 0.6)
        u, w, u_dot, w_dot = rng.uniform(0.0, 2.0), rng.uniform(-0.3, 0.3), rng.normal(0, 0.2), rng.normal(0, 0.2)
        ref = FilteredCommand(rng.uniform(-0.8, 0.8), rng.uniform(-0.2, 0.2), rng.uniform(-0.3, 0.3))
        a, a_hat = rng.uniform(lo, hi), rng.uniform(lo, hi)
        tau_eq = p.disturbance_estimate + rng.uniform(-p.disturbance_bound, p.disturbance_bound)
        t = pitch_terms(p, a_hat, ref, theta, q, u, w, u_dot, w_dot)
        # the exact model, written here: f₂ from the true parameters, θ̇ = q
        m33 = a[8]
        e1_dot = q - ref.rate
        qd_dot = ref.accel - p.k1 * e1_dot
        y8 = np.array([u_dot, w_dot, q * u, w * u, q * w, abs(q) * q, math.sin(theta), math.cos(theta)])
        f2 = -(a[:8] @ y8)
        q_dot = (t.effort + tau_eq + f2) / m33
        e2_dot = q_dot - qd_dot
        a_hat_dot = adaptation_rate(rates, t.regressor, t.e2)
        v_dot = t.e1 * e1_dot + m33 * t.e2 * e2_dot + (a_hat - a) @ (a_hat_dot / rates)
        assert t.qd_dot == pytest.approx(qd_dot)
        reaching = -p.k1 * t.e1 ** 2 - p.k2 * t.e2 ** 2 - p.k_delta * t.e2 * sat(t.e2 / p.delta)
        assert v_dot == pytest.approx(reaching + t.e2 * (tau_eq - p.disturbance_estimate), abs=1e-9)   # (22)
        assert v_dot <= reaching + abs(t.e2) * p.disturbance_bound + 1e-9
        if abs(t.e2) >= p.delta:
            outside += 1
            assert v_dot <= -p.k1 * t.e1 ** 2 - p.k2 * t.e2 ** 2 + 1e-9 < 0.0
    assert outside >= 1000


def test_speed_lyapunov_derivative_is_negative_outside_the_layer() -> None:
    """V̇₃ = m11 e₃ė₃ + ã₃ᵀP₃⁻¹â̇₃ on m11 u̇ = τ_u + τ_eu + f₃, f₃ = m11 u̇_d - Y₃a₃: equal to (34),
    ≤ the bound with |e₃|F, and < 0 outside the layer (35)-(36)."""
    p = NguyenSpeedParams('prop', A3, adaptation=(1.0, 0.5, 2.0, 3.0, 1.0, 0.2), disturbance_estimate=-0.3)
    rng = np.random.default_rng(2)
    lo, hi = _box(A3, p.box_relative, p.box_absolute)
    rates = np.asarray(p.adaptation)
    outside = 0
    for _ in range(2000):
        theta, q, u, w, q_dot = (rng.uniform(-0.6, 0.6), rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 2.0),
                                 rng.uniform(-0.3, 0.3), rng.normal(0.0, 0.1))
        ref = FilteredCommand(rng.uniform(0.0, 1.5), rng.uniform(-0.1, 0.1), 0.0)
        a, a_hat = rng.uniform(lo, hi), rng.uniform(lo, hi)
        tau_eu = p.disturbance_estimate + rng.uniform(-p.disturbance_bound, p.disturbance_bound)
        t = speed_terms(p, a_hat, ref, theta, q, u, w, q_dot)
        m11 = a[5]
        f3 = -(a[:5] @ np.array([q_dot, q * q, w * q, abs(u) * u, math.sin(theta)]))
        e3_dot = (t.effort + tau_eu + f3) / m11 - ref.rate
        v_dot = m11 * t.e3 * e3_dot + (a_hat - a) @ (adaptation_rate(rates, t.regressor, t.e3) / rates)
        reaching = -p.k3 * t.e3 ** 2 - p.k_delta * t.e3 * sat(t.e3 / p.delta)
        assert v_dot == pytest.approx(reaching + t.e3 * (tau_eu - p.disturbance_estimate), abs=1e-9)   # (34)
        assert v_dot <= reaching + abs(t.e3) * p.disturbance_bound + 1e-9
        if abs(t.e3) >= p.delta:
            outside += 1
            assert v_dot <= -p.k3 * t.e3 ** 2 + 1e-9 < 0.0
    assert outside >= 1000


# (b) the pitch closed loop: unknown parameters, a disturbance, measurement noise, 2000 s

#: the true a₂ the plant has (inside the projection box, not the nominal A2)
A2_TRUE = np.array([0.9, 1.4, -2.4, -27.0, 0.5, 240.0, 0.7 * A2[6], 0.5, 7.4])


def _pitch_command(t: float) -> float:
    """θ_c (rad), a 400 s cycle: glide at -30°, ramp to 0, level, step to +30°, ramp back."""
    s = t % 400.0
    deg = (-30.0 if s < 100.0 else -30.0 + 0.6 * (s - 100.0) if s < 150.0 else 0.0 if s < 250.0
           else 30.0 if s < 350.0 else 30.0 - 1.2 * (s - 350.0))
    return math.radians(deg)


def _surge(t: float) -> tuple[float, float, float, float]:
    """The prescribed u, w (m/s) and their derivatives."""
    return (1.0 + 0.2 * math.sin(0.05 * t), 0.05 * math.sin(0.1 * t), 0.01 * math.cos(0.05 * t),
            0.005 * math.cos(0.1 * t))


def _pitch_rates(t: float, theta: float, q: float, mass: float) -> tuple[float, float]:
    """θ̇ = q, m33 q̇ = τ_q + d + f₂ with τ_q = k_m cos θ u_m and f₂ = -a₂[:8]·Y₂[:8] (true a₂)."""
    u, w, u_dot, w_dot = _surge(t)
    y8 = (u_dot, w_dot, q * u, w * u, q * w, abs(q) * q, math.sin(theta), math.cos(theta))
    f2 = -sum(a * y for a, y in zip(A2_TRUE[:8].tolist(), y8, strict=True))
    d = 1.5 * math.sin(0.05 * t) + 0.4 * math.sin(0.31 * t)            # |d| ≤ 1.9 < F_eq = 2 N·m
    return q, (K_M * math.cos(theta) * mass + d + f2) / A2_TRUE[8]


@pytest.mark.slow
def test_pitch_closed_loop_tracks_with_bounded_estimates() -> None:
    """2000 s on the exact 1-DOF pitch model (RK4, the mass held over each period) with noise on
    θ, q, u, w, the default gains and a faster adaptation of the restoring terms (P₂,₇ = P₂,₈ =
    10, which absorb the slow disturbance): after the first 20 s θ stays within 1.5° of the
    filtered reference θ_d (the worst just after the 30° step), and within 1° of the command from
    30 s after each change; â₂ never leaves its box (it reaches its edges: the projection acts)."""
    params = replace(PITCH, adaptation=(1.0,) * 6 + (10.0, 10.0, 1.0))
    law = NguyenPitch(params, PERIOD)
    lo, hi = _box(A2, params.box_relative, params.box_absolute)
    assert np.all(A2_TRUE >= lo) and np.all(A2_TRUE <= hi) and not np.allclose(A2_TRUE, A2)
    projected = 0
    rng = np.random.default_rng(7)
    theta, q, h = 0.0, 0.0, PERIOD / 2.0
    worst_reference = worst_command = 0.0
    for k in range(int(2000.0 / PERIOD)):
        t = k * PERIOD
        u, w, _, _ = _surge(t)
        noise = rng.normal(0.0, (0.005, 0.005, 0.002, 0.001))
        theta_m = theta + noise[3]
        out = law(_x(u + noise[0], w + noise[1], q + noise[2], theta_m), _guidance(pitch=_pitch_command(t)))
        assert np.all(law.estimates >= lo) and np.all(law.estimates <= hi)
        projected += law.projected
        theta_d = theta_m - out.diagnostics.errors[0]
        if t >= 20.0:
            worst_reference = max(worst_reference, abs(theta - theta_d))
        s = t % 400.0
        if 30.0 <= s < 100.0 or 180.0 <= s < 250.0 or 280.0 <= s < 350.0:
            worst_command = max(worst_command, abs(theta - _pitch_command(t)))
        mass = out.commands['moving_mass']
        for _ in range(2):
            k1 = _pitch_rates(t, theta, q, mass)
            k2 = _pitch_rates(t + h / 2, theta + h / 2 * k1[0], q + h / 2 * k1[1], mass)
            k3 = _pitch_rates(t + h / 2, theta + h / 2 * k2[0], q + h / 2 * k2[1], mass)
            k4 = _pitch_rates(t + h, theta + h * k3[0], q + h * k3[1], mass)
            theta += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
            q += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
            t += h
    assert math.degrees(worst_reference) < 1.5
    assert math.degrees(worst_command) < 1.0
    assert projected > 0


# (c) the speed law holds 1 m/s

def test_speed_closed_loop_holds_one_metre_per_second() -> None:
    """m11 u̇ = τ_u - 3.9|u|u + d(t) (true m11 = 80 kg, â₃ starting at 60 kg and 3.0 kg/m), from
    0.3 m/s: within 0.03 m/s of 1 m/s after 60 s, over 600 s, with noise on u."""
    law = NguyenSpeed(NguyenSpeedParams('propeller', (0.7, 1.93, 105.5, 3.0, 0.0, 60.0)), PERIOD)
    rng = np.random.default_rng(3)
    u, worst, m11 = 0.3, 0.0, 80.0
    for k in range(int(600.0 / PERIOD)):
        t = k * PERIOD
        out = law(_x(u + rng.normal(0.0, 0.005)), _guidance(Mode.CRUISE, pitch=0.0, speed=1.0))
        thrust = out.commands['propeller']
        assert thrust >= 0.0
        if t >= 60.0:
            worst = max(worst, abs(u - 1.0))
        d = 1.5 * math.sin(0.1 * t) + 0.3
        for _ in range(5):                                                   # Euler, 0.01 s
            u += 0.01 * (thrust - 3.9 * abs(u) * u + d) / m11
    assert worst < 0.03
    lo, hi = _box(law.params.a3, 0.5, 1.0)
    assert np.all(law.estimates >= lo) and np.all(law.estimates <= hi)


def test_speed_law_is_off_without_a_desired_speed() -> None:
    """NaN desired speed: 0 N, estimates held, error NaN; on activation u_d starts at the measured u."""
    law = NguyenSpeed(SPEED, PERIOD)
    held = law.estimates.copy()
    for _ in range(20):
        out = law(_x(u=0.6, q=0.01), _guidance(Mode.GLIDE, pitch=-0.5))
        assert out.commands == {'propeller': 0.0}
        assert isinstance(out.diagnostics, AdaptiveState) and not out.diagnostics.active
        assert math.isnan(out.diagnostics.errors[0])
    assert np.array_equal(law.estimates, held)
    on = law(_x(u=0.6), _guidance(Mode.CRUISE, speed=1.0))
    assert on.diagnostics.active and on.diagnostics.errors == (0.0,)
    assert on.commands['propeller'] > 0.0 and np.array_equal(law.estimates, held)     # e₃ = 0: no adaptation
    law(_x(u=0.5), _guidance(Mode.CRUISE, speed=1.0))
    assert not np.array_equal(law.estimates, held)


def test_speed_law_does_not_reverse_and_then_holds_its_estimates() -> None:
    """Far above u_d the effort is negative: held at 0 N, flagged, the estimates frozen."""
    law = NguyenSpeed(SPEED, PERIOD)
    law(_x(u=0.5), _guidance(Mode.CRUISE, speed=0.5))
    held = law.estimates.copy()
    out = law(_x(u=1.5), _guidance(Mode.CRUISE, speed=0.5))
    assert out.commands['propeller'] == 0.0 and law.saturated and not out.diagnostics.active
    assert np.array_equal(law.estimates, held)
    reversible = NguyenSpeed(NguyenSpeedParams('propeller', A3, min_thrust=-math.inf), PERIOD)
    reversible(_x(u=0.5), _guidance(Mode.CRUISE, speed=0.5))
    assert reversible(_x(u=1.5), _guidance(Mode.CRUISE, speed=0.5)).commands['propeller'] < 0.0


# (d) the buoyancy engine by phase, and the moving mass

@pytest.mark.parametrize(('mode', 'net'), [(Mode.GLIDE, -2.0), (Mode.ASCEND, 2.0), (Mode.CRUISE, 0.0),
                                           (Mode.LOS, 0.0)])
def test_buoyancy_engine_is_on_and_off_by_phase(mode: Mode, net: float) -> None:
    """GLIDE sinks, ASCEND rises, CRUISE (or any other mode) is neutral; piston = net/(N per m)."""
    out = NguyenPitch(PITCH, PERIOD)(_x(), _guidance(mode, pitch=0.0))
    assert out.commands['buoyancy_engine'] == pytest.approx(net / 50.0)
    custom = NguyenPitchParams('mm', 'be', A2, K_M, -20.0, sink_buoyancy=-6.9, rise_buoyancy=4.0)
    expected = {Mode.GLIDE: -6.9, Mode.ASCEND: 4.0}.get(mode, 0.0) / -20.0
    assert NguyenPitch(custom, PERIOD)(_x(), _guidance(mode, pitch=0.0)).commands['be'] == pytest.approx(expected)


def test_moving_mass_gives_the_law_s_moment() -> None:
    """u_m k_m cos θ = τ_q (20) on the first step: the filter starts at θ, q (e₁ = e₂ = 0) with
    θ̈_d = ω_n²(θ_c - θ) - 2ζω_n q (ω_n = ζ = 1); cos θ held near 90°."""
    theta, q, command = -0.4, 0.02, -0.5
    law = NguyenPitch(PITCH, PERIOD)
    out = law(_x(theta=theta, q=q), _guidance(pitch=command))
    first = FilteredCommand(theta, q, (command - theta) - 2.0 * q)
    t = pitch_terms(PITCH, np.asarray(A2), first, theta, q, 1.0, 0.0, 0.0, 0.0)
    assert out.diagnostics.errors == (0.0, 0.0)
    assert t.effort != 0.0
    assert out.commands['moving_mass'] * K_M * math.cos(theta) == pytest.approx(t.effort)
    assert not law.saturated
    steep = NguyenPitch(PITCH, PERIOD)
    command = steep(_x(theta=1.5), _guidance(pitch=1.5)).commands['moving_mass']
    assert steep.saturated and math.isfinite(command)


# (e) the gain conditions (22), (35)

def test_gain_condition() -> None:
    assert switching_gain_holds(3.0, 2.0)
    assert not switching_gain_holds(2.0, 2.0)
    assert not switching_gain_holds(3.0, -1.0)
    with pytest.raises(ValueError, match=r'\(22\)'):
        NguyenPitchParams('mm', 'be', A2, K_M, 50.0, k_delta=1.5, disturbance_bound=2.0)
    with pytest.raises(ValueError, match=r'\(35\)'):
        NguyenSpeedParams('prop', A3, k_delta=2.0, disturbance_bound=2.5)
    NguyenSpeedParams('prop', A3, k_delta=2.6, disturbance_bound=2.5)


def test_parameters_are_checked() -> None:
    with pytest.raises(ValueError, match='9 nominal'):
        NguyenPitchParams('mm', 'be', A2[:8], K_M, 50.0)
    with pytest.raises(ValueError, match='non-zero'):
        NguyenPitchParams('mm', 'be', A2, 0.0, 50.0)
    with pytest.raises(ValueError, match='sink'):
        NguyenPitchParams('mm', 'be', A2, K_M, 50.0, sink_buoyancy=1.0)
    with pytest.raises(ValueError, match='adaptation rates'):
        NguyenSpeedParams('prop', A3, adaptation=(1.0, 1.0, 1.0, 1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match='ω_n Δt'):
        NguyenPitch(NguyenPitchParams('mm', 'be', A2, K_M, 50.0, command_filter=CommandFilterParams(20.0)), PERIOD)
    assert PITCH.m33 == A2[8] and SPEED.m11 == A3[5]


def test_command_filter_gives_the_reference_and_its_derivatives() -> None:
    """A step through the filter: x_d settles on it, ẋ_d and ẍ_d are the derivatives of x_d,
    the rate limit holds, a NaN command holds the last one."""
    f = CommandFilter(CommandFilterParams(1.0, 1.0, rate_limit=0.2), PERIOD)
    f.start(0.0)
    out = [f(1.0 if k < 400 else math.nan) for k in range(800)]
    values, rates, accels = (np.array([getattr(o, n) for o in out]) for n in ('value', 'rate', 'accel'))
    assert values[-1] == pytest.approx(1.0, abs=1e-6)
    assert np.max(np.abs(rates)) <= 0.2 + 1e-9
    assert np.allclose(np.diff(values) / PERIOD, rates[1:], atol=1e-12)
    assert np.allclose(np.diff(rates) / PERIOD, accels[:-1], atol=1e-12)
