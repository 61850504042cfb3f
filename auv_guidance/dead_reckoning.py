"""Dead-reckoning navigator: horizontal position from DVL velocity rotated by IMU attitude.

Gao et al. 2012 §3.1: "the displacement of the new AUV on the horizontal plane cannot be
measured directly, which could be got through the dead reckoning". Per control step k:

* attitude and body rates are the latest IMU reading; body velocity the latest DVL
  reading (bottom lock: velocity over ground, so currents need no model);
* the NED velocity v_k = R(Θ_k) ν_k (Fossen 2021 eq. (2.18)) is integrated by the
  trapezoidal rule, p_k = p_{k-1} + T (v_{k-1} + v_k)/2;
* depth comes from pressure, D = (p - p_atm)/(ρ g), not from integration;
* optionally the velocity the estimate reports is the DVL's smoothed by a first-order
  low-pass of time constant τ, ν̂_k = ν̂_{k-1} + (1 - e^{-T/τ})(ν_DVL - ν̂_{k-1}): a stiff
  controller fed w and v directly (the depth SMC's k_w w, the CTE law's β) otherwise passes
  the DVL noise straight to the fins' rate limit. The position integrates the raw DVL
  velocity (the lag would otherwise add drift at every turn).

The horizontal standard deviation grows with the distance travelled d,
σ(d) = √(σ_0² + (f d)²), f the drift fraction (DVL-aided DR is typically 0.2–1 % of
distance travelled; Paull et al. 2014, IEEE J. Ocean. Eng. 39(1)). The estimate is a
12-state in the plant's layout [u v w p q r N E D φ θ ψ].
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.sensors import ATMOSPHERE_PA
from auv_guidance.pose_covariance import POSE_SIZE, pose_cell
from auv_msgs_py.state import View
from auv_msgs_py.types import DepthReading, DvlReading, ImuReading

#: the diagonal of the pose covariance: horizontal position, depth, attitude
_HORIZONTAL_CELLS = tuple(pose_cell(m, m) for m in (View.NORTH, View.EAST))
_DEPTH_CELL = pose_cell(View.DOWN, View.DOWN)
_ATTITUDE_CELLS = tuple(pose_cell(m, m) for m in (View.ROLL, View.PITCH, View.YAW))


@dataclass(frozen=True)
class DeadReckoningParams:
    """Initial fix (NED, m) and its σ_0 (m), drift fraction f, water ρ g (Pa/m), DVL
    smoothing time constant τ (s, 0 = none)."""

    initial_position: tuple[float, float, float]
    initial_sigma: float = 0.5
    drift_fraction: float = 0.005
    rho_g: float = 1025.0 * 9.81
    velocity_tau: float = 0.0


class DeadReckoning:
    """Integrates the sensor stream into a navigation estimate."""

    reads = ('imu', 'dvl', 'depth')

    def __init__(self, params: DeadReckoningParams, control_period: float) -> None:
        self.params = params
        self._period = control_period
        self._pos = list(params.initial_position)
        self._attitude = (0.0, 0.0, 0.0)
        self._rates = (0.0, 0.0, 0.0)
        self._smoothed = (0.0, 0.0, 0.0)
        self._gain = 1.0 - math.exp(-control_period / params.velocity_tau) if params.velocity_tau > 0.0 else 1.0
        self._dvl: tuple[float, float, float] | None = None  # latest raw DVL velocity
        self._v_ned: tuple[float, float, float] | None = None
        self.distance = 0.0

    def update(self, readings: Mapping[str, Any]) -> list[float]:
        """Fold in the readings of one control step (absent or None: not due) and return x̂_k."""
        imu: ImuReading | None = readings.get('imu')
        dvl: DvlReading | None = readings.get('dvl')
        depth: DepthReading | None = readings.get('depth')
        if imu is not None:
            self._attitude, self._rates = imu.attitude, imu.rates
        if dvl is not None and dvl.valid:   # without bottom lock: on the last good velocity
            if self._dvl is None or self._gain == 1.0:
                self._smoothed = dvl.velocity
            self._dvl = dvl.velocity
        if self._gain < 1.0 and self._dvl is not None:
            g, (a0, a1, a2), (b0, b1, b2) = self._gain, self._smoothed, self._dvl
            self._smoothed = (a0 + g * (b0 - a0), a1 + g * (b1 - a1), a2 + g * (b2 - a2))
        if depth is not None:
            self._pos[2] = (depth.pressure - ATMOSPHERE_PA) / self.params.rho_g
        rot = rotation_matrix(*self._attitude)
        v = self._dvl or (0.0, 0.0, 0.0)
        v_ned = (
            rot[0][0] * v[0] + rot[0][1] * v[1] + rot[0][2] * v[2],
            rot[1][0] * v[0] + rot[1][1] * v[1] + rot[1][2] * v[2],
        )
        if self._v_ned is not None:
            dn = 0.5 * self._period * (self._v_ned[0] + v_ned[0])
            de = 0.5 * self._period * (self._v_ned[1] + v_ned[1])
            self._pos[0] += dn
            self._pos[1] += de
            self.distance += math.hypot(dn, de)
        self._v_ned = (v_ned[0], v_ned[1], 0.0)
        return [*self._smoothed, *self._rates, *self._pos, *self._attitude]

    @property
    def sigma(self) -> float:
        """Horizontal position standard deviation σ(d), m."""
        p = self.params
        return math.hypot(p.initial_sigma, p.drift_fraction * self.distance)

    def status(self) -> dict[str, str]:
        """What /nav/status reports besides the source and counters."""
        return {'distance': f'{self.distance:.2f}', 'sigma': f'{self.sigma:.3f}'}

    def position_covariance(self) -> tuple[float, float, float]:
        """(P_NN, P_NE, P_EE): σ(d)² on each axis, uncorrelated."""
        var = self.sigma ** 2
        return var, 0.0, var

    def covariance(self) -> Sequence[float]:
        """6×6 pose covariance (row-major, NED/FRD order N E D φ θ ψ)."""
        cov = [0.0] * POSE_SIZE**2
        var = self.sigma**2
        for cell in _HORIZONTAL_CELLS:
            cov[cell] = var
        cov[_DEPTH_CELL] = 0.01  # depth from pressure, ~0.1 m
        for cell in _ATTITUDE_CELLS:
            cov[cell] = 0.002**2
        return cov
