"""Navigation error and filter consistency of one run: the horizontal position error of the
estimate against the truth, and — for a navigator that reports its covariance — the normalised
estimation error squared (Bar-Shalom, Li & Kirubarajan 2001, *Estimation with Applications to
Tracking and Navigation*, §5.4.2, eq. (5.4.2-1)):

    ε_k = ẽ_kᵀ P_k⁻¹ ẽ_k,   ẽ_k = p̂_k - p_k (N, E),

χ²-distributed with 2 degrees of freedom for a consistent filter: mean 2, and below
χ²₂(0.95) = 5.991 95 % of the time. A run's time average is one sample of that mean; a Monte
Carlo over seeds (a campaign) averages it across runs, whose bounds are χ²_{2M}/M.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: the 95 % quantile of χ² with 2 degrees of freedom: -2 ln 0.05
CHI2_2_95 = -2.0 * math.log(0.05)


@dataclass(frozen=True)
class NavigationMetrics:
    """Horizontal position error RMS and max (m); NEES mean and the fraction of steps within the
    95 % bound (NaN for a navigator without a covariance)."""

    error_rms: float
    error_max: float
    nees_mean: float
    nees_within_95: float

    def lines(self) -> list[str]:
        """Human-readable summary lines."""
        line = f'navigation: horizontal error RMS {self.error_rms:.2f} m, max {self.error_max:.2f} m'
        if math.isfinite(self.nees_mean):
            line += (f'; NEES mean {self.nees_mean:.2f} (consistent: 2), {100.0 * self.nees_within_95:.0f} % of '
                     'steps within the 95 % bound')
        return [line]


def nees(truth_ne: np.ndarray, nav_ne: np.ndarray, covariance: np.ndarray) -> np.ndarray:
    """ε_k of each step; ``covariance`` rows (P_NN, P_NE, P_EE)."""
    e = nav_ne - truth_ne
    pnn, pne, pee = covariance[:, 0], covariance[:, 1], covariance[:, 2]
    det = pnn * pee - pne * pne
    with np.errstate(divide='ignore', invalid='ignore'):
        return (pee * e[:, 0] ** 2 - 2.0 * pne * e[:, 0] * e[:, 1] + pnn * e[:, 1] ** 2) / det


def navigation_metrics(truth_ne: np.ndarray, nav_ne: np.ndarray, covariance: np.ndarray | None) -> NavigationMetrics:
    """The metrics of one run's per-step truth and estimate (N, E) and covariance (or None)."""
    err = np.hypot(*(nav_ne - truth_ne).T)
    eps = nees(truth_ne, nav_ne, covariance) if covariance is not None else np.empty(0)
    eps = eps[np.isfinite(eps)]
    return NavigationMetrics(
        error_rms=float(np.sqrt(np.mean(err ** 2))) if len(err) else math.nan,
        error_max=float(err.max()) if len(err) else math.nan,
        nees_mean=float(eps.mean()) if len(eps) else math.nan,
        nees_within_95=float(np.mean(eps <= CHI2_2_95)) if len(eps) else math.nan,
    )
