"""Guo 2003's sliding-mode fuzzy controller: partitions (8)-(9), firing (10), centre-of-area
defuzzification (11)-(14), the slope at the origin and the design bounds (21), (23), (24)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from auv_control.smflc import (
    DesignModel,
    FuzzyMap,
    Partition,
    balance_rate,
    boundary_layer_law,
    check_design,
    make_partition,
    sliding_error,
)

KGF = 9.80665
#: Guo §5.3: I = 24.13 kgf·m·s², F = 4.5 kgf·m, G_u = 9.5 kgf·m, λ = 0.7
PAPER = DesignModel(inertia=24.13 * KGF, uncertainty=4.5 * KGF, lam=0.7, g_psi=0.2834, g_u=9.5 * KGF)


def test_unit_factors_give_equal_spans() -> None:
    assert Partition.shrinking(2, 1.0).cores == (-1.0, -0.5, 0.0, 0.5, 1.0)
    assert Partition.dilating(2, 1.0).cores == (-1.0, -0.5, 0.0, 0.5, 1.0)
    assert Partition.shrinking(3, 1.0).cores == pytest.approx((-1, -2 / 3, -1 / 3, 0, 1 / 3, 2 / 3, 1))


def test_shrinking_and_dilating_cores() -> None:
    assert Partition.shrinking(2, 0.5).cores[3] == 0.25          # Guo §4: sf 0.5 → ε* = S_1 = 0.25
    assert Partition.dilating(2, 0.5).cores == (-1.0, -0.75, 0.0, 0.75, 1.0)
    assert Partition.shrinking(3, 0.5).cores[4:] == pytest.approx((1 / 3 * 0.25, 2 / 3 * 0.5, 1.0))
    with pytest.raises(ValueError, match=r'shrinking factor sf must be in \(0, 1\], got 1.5'):
        Partition.shrinking(2, 1.5)
    with pytest.raises(ValueError, match="partition kind must be 'shrinking' or 'dilating'"):
        make_partition('linear', 2, 0.5)
    with pytest.raises(ValueError, match='the membership functions collapse: the narrowest span is 0 '):
        Partition.dilating(2, 1e-24)
    with pytest.raises(ValueError, match='collapse'):
        Partition.shrinking(10, 0.1)                     # X_1 = 0.1⁹/10


@pytest.mark.parametrize('x', [-1.3, -0.9, -0.3, 0.0, 0.1, 0.62, 1.0])
def test_two_rules_fire_and_their_degrees_sum_to_one(x: float) -> None:
    p = Partition.shrinking(2, 0.6)
    degrees = [p.degree(i, x) for i in range(-2, 3)]
    assert sum(degrees) == pytest.approx(1.0)
    assert sum(d > 0.0 for d in degrees) <= 2
    assert all(0.0 <= d <= 1.0 for d in degrees)


def test_defuzzification_by_hand() -> None:
    """Equal spans, SE* = 0.1: input sets 0 (0.8) and 1 (0.2) fire; output set 0 clipped at 0.8 on
    [-0.5, 0.5] (area 0.48, centroid 0), set -1 clipped at 0.2 on [-1, 0] (area 0.18, centroid -0.5):
    u* = -0.5·0.18 / 0.66."""
    fuzzy = FuzzyMap(Partition.shrinking(2, 1.0), Partition.shrinking(2, 1.0))
    assert fuzzy(0.1) == pytest.approx(-0.09 / 0.66, rel=1e-12)
    assert fuzzy(0.0) == pytest.approx(0.0, abs=1e-15)
    assert fuzzy(1.0) == pytest.approx(-1.0) and fuzzy(-2.0) == pytest.approx(1.0)   # saturated


def _clipped_moments(lo: float, core: float, hi: float, h: float) -> tuple[float, float]:
    x = np.linspace(lo, hi, 400_001)
    mu = np.minimum(np.where(x < core, (x - lo) / (core - lo), (hi - x) / (hi - core)), h)
    return np.trapezoid(mu, x), np.trapezoid(mu * x, x)


def test_centre_of_area_against_quadrature_on_uneven_sets() -> None:
    """Shrinking inputs, dilating outputs: every clipped triangle is lopsided; (12)-(14) against a
    numerical integration of each clipped set."""
    inputs, outputs = Partition.shrinking(2, 0.4), Partition.dilating(2, 0.6)
    fuzzy = FuzzyMap(inputs, outputs)
    u = outputs.cores
    for se in (0.05, 0.13, 0.3, 0.55, 0.9):
        k, mu = inputs.fire(se)
        num = den = 0.0
        for i, h in ((k, 1.0 - mu), (k + 1, mu)):
            j = 2 - i                                  # index of set -i in the cores
            lo, hi = (u[j - 1], u[j + 1]) if 0 < j < 4 else ((u[j - 1], 2.0 - u[1]) if j == 4 else (-2.0 + u[3], u[1]))
            area, moment = _clipped_moments(lo, u[j], hi, h)
            num += moment
            den += area
        assert fuzzy(se) == pytest.approx(num / den, abs=1e-6), se


@pytest.mark.parametrize(('sf', 'kind', 'factor'), [(1.0, 'shrinking', 1.0), (0.5, 'shrinking', 1.0),
                                                   (0.25, 'dilating', 0.545), (0.4, 'shrinking', 0.7),
                                                   (0.3, 'dilating', 0.3)])
def test_slope_at_origin_is_the_derivative_of_the_controller(sf: float, kind: str, factor: float) -> None:
    fuzzy = FuzzyMap(Partition.shrinking(2, sf), make_partition(kind, 2, factor))
    h = 1e-7
    assert fuzzy.slope_at_origin() == pytest.approx(-(fuzzy(h) - fuzzy(-h)) / (2 * h), rel=1e-5)


def test_paper_design_numbers() -> None:
    """G_u = Iη/(1 - λ) + F (24) round trip; the slope bound (23) of 5.6 in §5.3 with this G_ψ.
    At the layer's edge (21) asks K*(ε*) ≥ F/G_u whatever η; beyond it, at the largest η this G_u
    affords, K* ≥ 1 - (1 - F/G_u) ε*/|SE*|, which no five-set controller of slope ≈ 5.5 meets (the
    best misses by 0.03). With η at half that (the paper does not print its η) a slope-5.35
    controller meets (21) and (23); a slope-1 one meets (21) at the largest η."""
    eta = PAPER.eta
    assert eta == pytest.approx((9.5 - 4.5) * 0.3 / 24.13)
    assert PAPER.inertia * eta / (1 - PAPER.lam) + PAPER.uncertainty == pytest.approx(PAPER.g_u)
    assert PAPER.slope_bound == pytest.approx(5.6, abs=0.01)
    near = FuzzyMap(Partition.shrinking(2, 0.5375), Partition.shrinking(2, 0.6875))
    at_max = check_design(near, PAPER)
    assert at_max.slope == pytest.approx(5.41, abs=0.01)
    assert at_max.balanced and not at_max.robust and -0.04 < at_max.worst_margin < 0.0
    steep = FuzzyMap(Partition.shrinking(2, 0.325), Partition.dilating(2, 0.85))
    check = check_design(steep, dataclasses.replace(PAPER, reaching=0.5 * eta))
    assert check.slope == pytest.approx(5.35, abs=0.01)
    assert check.balanced and check.robust and check.balance_ratio == pytest.approx(5.35 / 5.6, abs=0.01)
    flat = FuzzyMap(Partition.dilating(2, 0.4), Partition.dilating(2, 0.75))
    assert flat.slope_at_origin() == pytest.approx(1.0, abs=0.01)
    assert check_design(flat, PAPER).robust


def test_a_steeper_slope_than_the_bound_is_refused_and_said_why() -> None:
    steep = FuzzyMap(Partition.shrinking(2, 0.1), Partition.dilating(2, 0.3))
    check = check_design(steep, PAPER)
    assert not check.balanced
    assert check.problems()[0].startswith(f'slope at the origin {check.slope:.3g} exceeds the balance bound (23) 5.6')


def test_a_gain_too_small_for_the_uncertainty_fails_the_robustness_bound() -> None:
    fuzzy = FuzzyMap(Partition.shrinking(2, 0.5), Partition.shrinking(2, 0.3))
    weak = DesignModel(inertia=PAPER.inertia, uncertainty=PAPER.uncertainty, lam=0.7, g_psi=0.2834,
                       g_u=PAPER.uncertainty * 0.9)
    assert weak.eta < 0 and not check_design(fuzzy, weak).robust
    assert 'no reaching gain' in check_design(fuzzy, weak).problems()[-1]


def test_sliding_error_and_the_crisp_law() -> None:
    assert sliding_error(0.3, 0.1, 0.05, 0.0, 0.7) == pytest.approx(0.3 * 0.05 + 0.7 * 0.2)
    assert sliding_error(math.radians(179), math.radians(-179), 0.0, 0.0, 0.5) == pytest.approx(
        0.5 * math.radians(-2))                                    # the short way round
    assert boundary_layer_law(0.05, 90.0, 0.1) == pytest.approx(-45.0)
    assert boundary_layer_law(-3.0, 90.0, 0.1) == 90.0
    assert balance_rate(12.5) == pytest.approx(2.5 / 3.5)           # λ/(1-λ) = 12.5/5
