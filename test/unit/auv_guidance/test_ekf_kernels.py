"""The EKF's compiled covariance kernels (``auv_guidance.ekf_kernels``): compiled and interpreted
runs of the same source agree to 1e-12, each kernel equals the textbook matrix expression it
replaces (numpy's products), and a gate refuses a reading without changing the filter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from auv_dynamics.jit import interpreted
from auv_guidance import ekf_kernels as ek
from auv_guidance.ekf import State

N = 12


def _spd(rng: np.random.Generator) -> np.ndarray:
    a = rng.normal(size=(N, N))
    return a @ a.T + N * np.eye(N)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(7)


def test_the_prediction_is_f_p_ft_plus_q(rng: np.random.Generator) -> None:
    P, Q = _spd(rng), np.diag(rng.uniform(0.0, 1e-3, N))
    F = np.eye(N) + 0.05 * rng.normal(size=(N, N))
    want = F @ P @ F.T + Q
    for kernel in (ek.propagate, interpreted(ek.propagate)):
        got = P.copy()
        kernel(got, F, Q, np.empty((N, N)))
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)


def _scratch() -> dict[str, np.ndarray]:
    return {'K': np.zeros((N, 1)), 'H': np.zeros((1, N)), 'A': np.empty((N, N)), 'T': np.empty((N, N))}


def test_a_scalar_update_is_josephs_form(rng: np.random.Generator) -> None:
    P, x = _spd(rng), rng.normal(size=N)
    h, y, r = rng.normal(size=N), 0.3, 0.04
    s = h @ P @ h + r
    k = P @ h / s
    a = np.eye(N) - np.outer(k, h)
    want_p, want_x = a @ P @ a.T + r * np.outer(k, k), x + k * y
    results = []
    for kernel in (ek.scalar_update, interpreted(ek.scalar_update)):
        got_p, got_x = P.copy(), x.copy()
        assert kernel(got_p, got_x, h, y, r, np.inf, **_scratch())
        np.testing.assert_allclose(got_p, want_p, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got_x, want_x, rtol=1e-12, atol=1e-12)
        results.append((got_p, got_x))
    np.testing.assert_allclose(results[0][0], results[1][0], rtol=0.0, atol=1e-12)   # compiled = interpreted


def test_a_vector_update_is_josephs_form_with_its_gate(rng: np.random.Generator) -> None:
    P, x = _spd(rng), rng.normal(size=N)
    H, y, r = rng.normal(size=(3, N)), np.array([0.1, -0.2, 0.05]), 0.01
    S = H @ P @ H.T + r * np.eye(3)
    K = P @ H.T @ np.linalg.inv(S)
    a = np.eye(N) - K @ H
    want_p, want_x = a @ P @ a.T + r * K @ K.T, x + K @ y
    scratch = {'PHt': np.zeros((N, 3)), 'K': np.zeros((N, 3)), 'A': np.empty((N, N)), 'T': np.empty((N, N))}
    nis = float(y @ np.linalg.solve(S, y))
    for kernel in (ek.vector_update, interpreted(ek.vector_update)):
        got_p, got_x = P.copy(), x.copy()
        assert not kernel(got_p, got_x, H, y, r, 0.5 * nis, **scratch)      # over the gate: untouched
        assert np.array_equal(got_p, P) and np.array_equal(got_x, x)
        assert kernel(got_p, got_x, H, y, r, 2.0 * nis, **scratch)
        np.testing.assert_allclose(got_p, want_p, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(got_x, want_x, rtol=1e-12, atol=1e-12)


def test_a_scalar_gate_refuses_without_changing_anything(rng: np.random.Generator) -> None:
    P, x, h = _spd(rng), rng.normal(size=N), rng.normal(size=N)
    s = h @ P @ h + 0.04
    got_p, got_x = P.copy(), x.copy()
    assert not ek.scalar_update(got_p, got_x, h, 2.0, 0.04, 3.9 / s, **_scratch())   # y² = 4 > 3.9
    assert np.array_equal(got_p, P) and np.array_equal(got_x, x)


def test_symmetrize_averages_the_two_triangles(rng: np.random.Generator) -> None:
    P = rng.normal(size=(N, N))
    want = 0.5 * (P + P.T)
    for kernel in (ek.symmetrize, interpreted(ek.symmetrize)):
        got = P.copy()
        kernel(got)
        assert np.array_equal(got, want)


def test_the_kernels_index_the_state_in_the_filters_order() -> None:
    assert [s.name for s in State] == ['NORTH', 'EAST', 'DOWN', 'U', 'V', 'W', 'YAW', 'GYRO_BIAS', 'HEADING_BIAS',
                                       'DVL_SCALE', 'DEVIATION_B', 'DEVIATION_C']
    assert [int(s) for s in State] == list(range(N))


def test_a_prediction_compiled_is_the_prediction_interpreted(rng: np.random.Generator) -> None:
    x0 = np.array([10.0, -5.0, 6.0, 1.5, 0.02, -0.01, 0.4, 1e-4, 2e-3, 0.01, 0.0, 0.0])
    P0, Q0 = _spd(rng), np.diag(rng.uniform(0.0, 1e-4, N))
    F0 = np.eye(N)
    F0[8, 8] = 0.999
    args = ((0.01, -0.02), (0.012, -0.018), (0.001, -0.002, 0.03), (0.05, -0.1, -9.8), 0.05, 9.81, 1e-6, 2e-7, 3e-8)
    results = []
    for kernel in (ek.predict, interpreted(ek.predict)):
        x, P, F, Q = x0.copy(), P0.copy(), F0.copy(), Q0.copy()
        distance = kernel(x, P, F, Q, np.empty((N, N)), *args)
        results.append((x, P, F, Q, distance))
    for a, b in zip(results[0], results[1], strict=True):
        np.testing.assert_allclose(a, b, rtol=0.0, atol=1e-12)
    x, P, F, Q, distance = results[0]
    assert distance == pytest.approx(0.5 * 0.05 * 2 * 1.5, rel=0.01)   # ~u dt along the heading
    assert x[8] == 0.999 * 2e-3 and F[6, 7] == pytest.approx(-0.05 * np.cos(0.012) / np.cos(-0.018))


def test_an_imu_update_is_the_prediction_then_the_heading_update(rng: np.random.Generator) -> None:
    """``imu_update`` = ``predict`` then the gated heading row h = ψ + b_ψ + B sin ψ + C cos ψ,
    compiled and interpreted alike."""
    x0 = np.array([10.0, -5.0, 6.0, 1.5, 0.02, -0.01, 3.1, 1e-4, 2e-3, 0.01, 0.02, -0.01])
    P0, Q0 = _spd(rng), np.diag(rng.uniform(0.0, 1e-4, N))
    F0 = np.eye(N)
    F0[8, 8] = 0.999
    args = ((0.01, -0.02), (0.012, -0.018), (0.001, -0.002, 0.03), (0.05, -0.1, -9.8), 0.05, 9.81, 1e-6, 2e-7, 3e-8)
    measured, r = -3.1, 4e-6
    x, P, F, Q = x0.copy(), P0.copy(), F0.copy(), Q0.copy()
    s = _scratch()
    distance = ek.predict(x, P, F, Q, s['T'], *args)
    psi, bias, b, c = x[6], x[8], x[10], x[11]
    h = np.zeros(N)
    h[6], h[8], h[10], h[11] = 1.0 + b * np.cos(psi) - c * np.sin(psi), 1.0, np.sin(psi), np.cos(psi)
    y = ek._wrap(measured - psi - bias - b * np.sin(psi) - c * np.cos(psi))
    assert ek.scalar_update(P, x, h, y, r, math.inf, s['K'], s['H'], s['A'], s['T'])
    x[6] = ek._wrap(x[6])
    for kernel in (ek.imu_update, interpreted(ek.imu_update)):
        xk, Pk, Fk, Qk = x0.copy(), P0.copy(), F0.copy(), Q0.copy()
        hk = np.zeros(N)
        hk[8] = 1.0
        sk = _scratch()
        got = kernel(xk, Pk, Fk, Qk, sk['T'], *args, measured, hk, r, math.inf, sk['K'], sk['H'], sk['A'])
        assert got[0] == pytest.approx(distance, abs=1e-12) and got[1]
        np.testing.assert_allclose(xk, x, rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(Pk, P, rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(hk, h, rtol=0.0, atol=1e-12)
    assert -math.pi < x[6] <= math.pi
