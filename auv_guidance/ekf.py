"""Extended Kalman filter navigator: IMU strapdown aided by DVL, AHRS heading, depth and
position fixes.

A direct (total-state), discrete-time EKF with the IMU as its process model (Fossen 2021 ch. 13-14):
the IMU drives the prediction once per IMU sample, the other sensors correct it when they report.
The Jacobians, the process-noise terms and the initialisation are derived in docs/navigation.md.
State (12), NED / body FRD, SI and radians:

    x = [N, E, D, u, v, w, ψ, b_g, b_ψ, s, B, C]

position p, body velocity over ground ν, heading ψ, the heading-rate gyro's bias b_g (random walk),
the AHRS heading bias b_ψ (first-order Gauss–Markov, time constant τ_ψ), the DVL scale-factor error
s (the DVL measures (1+s)ν), and B, C the amplitudes of a magnetic compass's one-cycle deviation
δψ = B sin ψ + C cos ψ (Bowditch 2019 §6). Roll φ and pitch θ are inputs: the AHRS's values of the
latest IMU reading.

Prediction over one IMU interval T (F = I + A T, P⁻ = F P Fᵀ + Q):
ν̇ = f + Rᵀ(Θ) gⁿ − ω_c × ν, ω_c = (p, q, r − b_g) (Euler step); ṗ = R(Θ) ν (Fossen eq. (2.18),
trapezoidal); ψ̇ = (q sin φ + (r − b_g) cos φ)/cos θ (Fossen eq. (2.41), singular at θ = ±90°);
b_ψ ← e^{−T/τ} b_ψ, the other biases constant.

Measurements, sequentially, one corrector per sensor: heading h = ψ + b_ψ + B sin ψ + C cos ψ
(innovation wrapped to (−π, π]); DVL with bottom lock h = (1+s)ν (a ping without lock is skipped);
depth h = D from z = (p − p_atm)/(ρ g); USBL / GPS fixes of the position at t − L, to first order
h = p − L R(Θ) ν. Each is gated on its normalised innovation squared d² = yᵀ S⁻¹ y against the χ²
quantile at ``gate_probability`` (Bar-Shalom, Li & Kirubarajan 2001 §5.4.2): a reading over the
gate is rejected and counted. Covariance update in Joseph's form P⁺ = (I − KH) P (I − KH)ᵀ + K R Kᵀ,
P symmetrised once per step.

The first IMU reading initialises ψ (nothing is propagated or corrected before it); the first DVL
and depth readings are taken without the gate. ``distance`` is the horizontal path length of the
prediction steps. The output is the plant's 12-state [u v w p q r N E D φ θ ψ]: ν̂, the IMU rates
with r − b̂_g, p̂, the AHRS φ θ and ψ̂ in (−π, π].
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from enum import IntEnum
from typing import Any

import numpy as np
from scipy.stats import chi2

from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.sensors import ATMOSPHERE_PA
from auv_guidance.ekf_kernels import imu_update, scalar_update, symmetrize, vector_update
from auv_guidance.pose_covariance import POSE_SIZE, pose_index
from auv_msgs_py.state import View
from auv_msgs_py.types import DepthReading, DvlReading, FixReading, ImuReading

#: the absolute-position aids the filter can read
AIDS = ('usbl', 'gps')
#: 1σ of the velocity until the first DVL reading, m/s
INITIAL_VELOCITY_SIGMA = 0.5
_TAU = 2.0 * math.pi


class State(IntEnum):
    """Index of each entry of the filter's state x̂ (module docstring), and of P's, F's and Q's rows
    and columns."""

    NORTH = 0          # m
    EAST = 1           # m
    DOWN = 2           # m
    U = 3              # m/s, body, over ground
    V = 4              # m/s
    W = 5              # m/s
    YAW = 6            # ψ, rad
    GYRO_BIAS = 7      # b_g, rad/s
    HEADING_BIAS = 8   # b_ψ, rad
    DVL_SCALE = 9      # s
    DEVIATION_B = 10   # B, the amplitude of sin ψ in the compass deviation, rad
    DEVIATION_C = 11   # C, the amplitude of cos ψ, rad


_N = len(State)  # state dimension
#: the members as plain ints, for the per-step code (an exact int indexes fastest)
(_NORTH, _EAST, _DOWN, _U, _V, _W, _YAW, _GYRO_BIAS, _HEADING_BIAS, _DVL_SCALE, _DEVIATION_B,
 _DEVIATION_C) = map(int, State)
#: the position p and the body velocity ν in x̂
_POSITION = slice(_NORTH, _DOWN + 1)
_VELOCITY = slice(_U, _W + 1)


# pose covariance [N E D φ θ ψ] ← P rows/columns [N E D ψ]
_POSE_FROM = np.ix_((_NORTH, _EAST, _DOWN, _YAW), (_NORTH, _EAST, _DOWN, _YAW))
_POSE_ROWS = tuple(pose_index(m) for m in (View.NORTH, View.EAST, View.DOWN, View.YAW))
_POSE_TO = np.ix_(_POSE_ROWS, _POSE_ROWS)
#: the AHRS's roll and pitch in the pose covariance
_POSE_ROLL, _POSE_PITCH = pose_index(View.ROLL), pose_index(View.PITCH)


def wrap(angle: float) -> float:
    """``angle`` in (−π, π]."""
    return math.pi - (math.pi - angle) % _TAU


@dataclass(frozen=True)
class EkfParams:
    """Initial fix and noise of the sensors the filter reads (SI, rad; white σ per sample)."""

    initial_position: tuple[float, float, float]   # NED, m
    initial_sigma: float = 0.5                     # m, 1σ of the initial fix (every axis)
    rho_g: float = 1025.0 * 9.81                   # Pa/m
    gravity: float = 9.81                          # m/s²
    accel_sigma: float = 0.02                      # m/s², white, per IMU sample
    velocity_process_sigma: float = 0.01           # m/s²/√Hz, model inflation on ν̇
    position_process_sigma: float = 0.0            # m/√s, horizontal, unmodelled slow velocity errors
    gyro_sigma: float = 0.001                      # rad/s, white, per IMU sample
    gyro_bias_sigma: float = 0.0005                # rad/s, initial 1σ of b_g
    gyro_bias_walk: float = 1e-5                   # rad/s/√s
    heading_sigma: float = 0.002                   # rad, AHRS heading white noise
    attitude_sigma: float = 0.002                  # rad, AHRS roll and pitch white noise
    heading_bias_sigma: float = 0.0                # rad, steady 1σ of b_ψ
    heading_bias_tau: float = math.inf             # s
    heading_deviation_sigma: float = 0.0           # rad, prior 1σ of each compass deviation amplitude B, C
    dvl_sigma: float = 0.01                        # m/s, white
    dvl_bias_sigma: float = 0.0                    # m/s, unmodelled offset, added to R
    dvl_scale_sigma: float = 0.0                   # 1σ of s
    depth_sigma: float = 0.05                      # m
    usbl_latency: float = 0.0                      # s
    gps_latency: float = 0.0                       # s
    gate_probability: float = 0.999
    aids: tuple[str, ...] = ()                     # subset of ('usbl', 'gps') the scenario carries


class ExtendedKalmanFilter:
    """IMU-driven EKF over [N E D u v w ψ b_g b_ψ s B C] (module docstring). ``reads`` the inputs,
    ``rejected`` the readings over the gate per sensor ('heading', 'dvl', 'depth', each aid),
    ``fixes`` the fixes accepted per aid, ``distance`` the path length of the estimate (m)."""

    def __init__(self, params: EkfParams, control_period: float) -> None:
        unknown = [a for a in params.aids if a not in AIDS]
        if unknown:
            raise ValueError(f'EKF aids {unknown} unknown: expected a subset of {AIDS}')
        noises = (params.heading_sigma, params.depth_sigma, params.dvl_sigma + params.dvl_bias_sigma)
        if not min(noises) > 0.0:
            raise ValueError('EKF: heading_sigma, depth_sigma and dvl_sigma (or dvl_bias_sigma) must be > 0 '
                             '(a measurement without noise makes its innovation covariance singular)')
        if not (control_period > 0.0 and 0.0 < params.gate_probability <= 1.0):
            raise ValueError(f'EKF: control_period {control_period} must be > 0 and gate_probability '
                             f'{params.gate_probability} in (0, 1]')
        self.params = params
        self.reads = ('imu', 'dvl', 'depth', *params.aids)
        self._latency = {'usbl': params.usbl_latency, 'gps': params.gps_latency}
        self._period = control_period
        self._gate1 = float(chi2.ppf(params.gate_probability, 1))
        self._gate3 = float(chi2.ppf(params.gate_probability, 3))
        self._r_dvl = params.dvl_sigma**2 + params.dvl_bias_sigma**2
        self._r_heading = params.heading_sigma**2
        self._x = np.zeros(_N)
        self._x[_POSITION] = params.initial_position
        self._P = np.zeros((_N, _N))
        self._F = np.eye(_N)
        self._Q = np.zeros((_N, _N))
        self._A = np.empty((_N, _N))      # I − KH of an update
        self._T = np.empty((_N, _N))      # scratch product
        self._H3 = np.zeros((3, _N))
        self._y3 = np.zeros(3)
        self._K1, self._H1 = np.zeros((_N, 1)), np.zeros((1, _N))   # a scalar update's K and H
        self._PHt, self._K3 = np.zeros((_N, 3)), np.zeros((_N, 3))   # a vector update's P Hᵀ and K
        self._h_heading = np.zeros(_N)
        self._h_heading[_YAW] = self._h_heading[_HEADING_BIAS] = 1.0
        self._h_depth = np.zeros(_N)
        self._h_depth[_DOWN] = 1.0
        self._step = math.nan             # T of the constants in F and Q
        self._q_nu = self._q_psi = self._q_tilt = 0.0
        self._started = False
        self._steps = 0                   # control steps since the last IMU reading
        self._tilt = (0.0, 0.0)           # (φ, θ) of the latest IMU reading
        self._rates = (0.0, 0.0, 0.0)
        self._ungated = {'dvl', 'depth'}
        self.rejected = dict.fromkeys(('heading', 'dvl', 'depth', *params.aids), 0)
        self.fixes = dict.fromkeys(params.aids, 0)
        self.distance = 0.0

    def update(self, readings: Mapping[str, Any]) -> list[float]:
        """Fold in the readings of one control step (absent or None: not due) and return x̂_k."""
        imu: ImuReading | None = readings.get('imu')
        self._steps += 1
        if imu is not None:
            if self._started:
                self._imu(imu, self._steps * self._period)
            else:
                self._start(imu)
            self._steps = 0
        if self._started:
            dvl: DvlReading | None = readings.get('dvl')
            if dvl is not None and dvl.valid:
                self._dvl(dvl.velocity)
            depth: DepthReading | None = readings.get('depth')
            if depth is not None:
                self._depth((depth.pressure - ATMOSPHERE_PA) / self.params.rho_g)
            for name in self.params.aids:
                fix: FixReading | None = readings.get(name)
                if fix is not None and fix.valid:
                    self._fix(name, fix)
            symmetrize(self._P)
        n, e, d, u, v, w, psi, bg, _, _, _, _ = self._x.tolist()   # State's order
        p, q, r = self._rates
        return [u, v, w, p, q, r - bg, n, e, d, *self._tilt, wrap(psi)]

    # -- prediction ---------------------------------------------------------------------------

    def _start(self, imu: ImuReading) -> None:
        """Initialise ψ and P from the first IMU reading."""
        pr = self.params
        self._started = True
        self._tilt = (imu.attitude[0], imu.attitude[1])
        self._rates = imu.rates
        self._x[_YAW] = wrap(imu.attitude[2])
        sb2 = pr.heading_bias_sigma**2
        variance = np.empty(_N)
        variance[_POSITION] = pr.initial_sigma**2
        variance[_VELOCITY] = INITIAL_VELOCITY_SIGMA**2
        variance[_YAW] = pr.heading_sigma**2 + sb2
        variance[_GYRO_BIAS] = pr.gyro_bias_sigma**2
        variance[_HEADING_BIAS] = sb2
        variance[_DVL_SCALE] = pr.dvl_scale_sigma**2
        variance[_DEVIATION_B] = variance[_DEVIATION_C] = pr.heading_deviation_sigma**2
        self._P[:] = np.diag(variance)
        self._P[_YAW, _HEADING_BIAS] = self._P[_HEADING_BIAS, _YAW] = -sb2

    def _set_step(self, dt: float) -> None:
        """The constants of F and Q for an IMU interval ``dt``."""
        pr = self.params
        self._step = dt
        decay = math.exp(-dt / pr.heading_bias_tau)
        self._F[_HEADING_BIAS, _HEADING_BIAS] = decay
        self._Q[_NORTH, _NORTH] = self._Q[_EAST, _EAST] = pr.position_process_sigma**2 * dt
        self._Q[_GYRO_BIAS, _GYRO_BIAS] = pr.gyro_bias_walk**2 * dt
        self._Q[_HEADING_BIAS, _HEADING_BIAS] = pr.heading_bias_sigma**2 * (1.0 - decay * decay)
        self._q_nu = (pr.accel_sigma * dt) ** 2 + pr.velocity_process_sigma**2 * dt
        self._q_tilt = (pr.gravity * pr.attitude_sigma * dt) ** 2
        self._q_psi = (pr.gyro_sigma * dt) ** 2

    def _imu(self, imu: ImuReading, dt: float) -> None:
        """Propagate x and P over ``dt`` with one IMU reading (module docstring), then fold in its
        AHRS heading, h = ψ + b_ψ + B sin ψ + C cos ψ (``ekf_kernels.imu_update``)."""
        if dt != self._step:
            self._set_step(dt)
        tilt0 = self._tilt
        self._tilt, self._rates = (imu.attitude[0], imu.attitude[1]), imu.rates
        gate = math.inf if 'heading' in self._ungated else self._gate1
        distance, accepted = imu_update(self._x, self._P, self._F, self._Q, self._T, tilt0, self._tilt, imu.rates,
                                        imu.specific_force, dt, self.params.gravity, self._q_nu, self._q_tilt,
                                        self._q_psi, imu.attitude[2], self._h_heading, self._r_heading, gate,
                                        self._K1, self._H1, self._A)
        self.distance += distance
        if accepted:
            self._ungated.discard('heading')
        else:
            self.rejected['heading'] += 1

    # -- measurement updates ------------------------------------------------------------------

    def _scalar(self, name: str, y: float, h: np.ndarray, r: float) -> bool:
        """Gate and apply a one-row measurement: innovation ``y``, H = ``h``, variance ``r``
        (``ekf_kernels.scalar_update``; the first reading of an ungated sensor passes)."""
        gate = math.inf if name in self._ungated else self._gate1
        if not scalar_update(self._P, self._x, h, y, r, gate, self._K1, self._H1, self._A, self._T):
            self.rejected[name] += 1
            return False
        self._ungated.discard(name)
        return True

    def _vector(self, name: str, y: tuple[float, float, float], r: float) -> bool:
        """Gate and apply a three-row measurement: innovation ``y``, H = ``_H3``, R = ``r`` I₃
        (``ekf_kernels.vector_update``)."""
        gate = math.inf if name in self._ungated else self._gate3
        self._y3[:] = y
        if not vector_update(self._P, self._x, self._H3, self._y3, r, gate, self._PHt, self._K3, self._A, self._T):
            self.rejected[name] += 1
            return False
        self._ungated.discard(name)
        return True

    def _dvl(self, z: tuple[float, float, float]) -> None:
        """Bottom-lock velocity: h = (1+s)ν."""
        x, H = self._x, self._H3
        u, v, w, s = x[_U], x[_V], x[_W], x[_DVL_SCALE]
        H.fill(0.0)
        H[0, _U] = H[1, _V] = H[2, _W] = 1.0 + s   # rows: the DVL's axes
        H[:, _DVL_SCALE] = u, v, w
        self._vector('dvl', (z[0] - (1.0 + s) * u, z[1] - (1.0 + s) * v, z[2] - (1.0 + s) * w), self._r_dvl)

    def _depth(self, z: float) -> None:
        """Pressure depth: h = D."""
        self._scalar('depth', z - self._x[_DOWN], self._h_depth, self.params.depth_sigma**2)

    def _fix(self, name: str, fix: FixReading) -> None:
        """Position fix of latency L: h = p − L R ν."""
        n, e, d, u, v, w, psi, _, _, _, _, _ = self._x.tolist()   # State's order
        lat = self._latency[name]
        rot = rotation_matrix(*self._tilt, psi)
        vn = [row[0] * u + row[1] * v + row[2] * w for row in rot]
        H = self._H3
        H.fill(0.0)
        H[0, _NORTH] = H[1, _EAST] = H[2, _DOWN] = 1.0   # rows: the fix's N, E, D
        H[:, _VELOCITY] = rot
        H[:, _VELOCITY] *= -lat
        H[0:2, _YAW] = lat * vn[1], -lat * vn[0]
        fn, fe, fd = fix.position
        innovation = (fn - n + lat * vn[0], fe - e + lat * vn[1], fd - d + lat * vn[2])
        if self._vector(name, innovation, fix.sigma**2):
            self.fixes[name] += 1

    # -- outputs ------------------------------------------------------------------------------

    def state(self) -> np.ndarray:
        """A copy of x̂ = [N E D u v w ψ b_g b_ψ s B C]."""
        return self._x.copy()

    def state_covariance(self) -> np.ndarray:
        """A copy of the 12×12 P, in x̂'s order."""
        return self._P.copy()

    def position_covariance(self) -> tuple[float, float, float]:
        """(P_NN, P_NE, P_EE) of the horizontal position, m² (for NEES)."""
        P = self._P
        return float(P[_NORTH, _NORTH]), float(P[_NORTH, _EAST]), float(P[_EAST, _EAST])

    def covariance(self) -> list[float]:
        """6×6 pose covariance, row-major, NED/FRD order [N E D φ θ ψ]: position and heading
        blocks from P; φ and θ (inputs, not states) with the AHRS's roll/pitch σ², no cross terms."""
        cov = np.zeros((POSE_SIZE, POSE_SIZE))
        cov[_POSE_TO] = self._P[_POSE_FROM]
        cov[_POSE_ROLL, _POSE_ROLL] = cov[_POSE_PITCH, _POSE_PITCH] = self.params.attitude_sigma**2
        return cov.ravel().tolist()

    def status(self) -> dict[str, str]:
        """What /nav/status reports besides the source and counters: horizontal σ (m), distance
        travelled by the estimate (m), b̂_ψ (deg), ŝ, b̂_g (rad/s), and the readings rejected at
        the gate (and the fixes accepted) per sensor."""
        P, x = self._P, self._x
        out = {
            'sigma': f'{math.sqrt(P[_NORTH, _NORTH] + P[_EAST, _EAST]):.3f}',
            'distance': f'{self.distance:.2f}',
            'heading_bias_deg': f'{math.degrees(x[_HEADING_BIAS]):.3f}',
            'dvl_scale': f'{x[_DVL_SCALE]:.5f}',
            'gyro_bias': f'{x[_GYRO_BIAS]:.2e}',
        }
        for name, count in self.rejected.items():
            out[f'rejected_{name}'] = str(count)
        for name, count in self.fixes.items():
            out[f'fixes_{name}'] = str(count)
        return out
