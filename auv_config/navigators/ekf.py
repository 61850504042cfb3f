"""``navigation: {type: ekf, initial_sigma: 0.5, gate_probability: 0.999, aids: [usbl]}``: the
extended Kalman filter of ``auv_guidance.ekf``, fusing IMU, DVL, depth and the scenario's position
aids (all of them unless ``aids`` names fewer).

The filter's noise model comes from the error terms of the scenario's sensors
(``config/sensors.yaml``), so a change of suite retunes it: white terms as measurement noise,
the slow ones (turn-on, Gauss–Markov and walk terms) as the bias states' priors and walks, and
what the state does not hold (accelerometer bias, gravity seen through the attitude error, DVL
offsets and misalignment) as inflation of the process or measurement noise.

Bounds: initial_sigma in [0, 10000] m, gate_probability in [0.5, 1 - 1e-9].
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from auv_config.errors import ConfigError
from auv_config.fields import Fields, shown
from auv_config.navigators.dead_reckoning import SIGMA_MAX
from auv_config.registry import BuildContext, NavigatorEntry
from auv_dynamics.sensor_errors import ErrorModel
from auv_dynamics.sensors import AIDS, DepthSpec, DvlSpec, GpsSpec, ImuSpec, SensorSpec, UsblSpec
from auv_guidance.ekf import EkfParams, ExtendedKalmanFilter

#: the carried sensors the filter needs
NEEDS = ('imu', 'dvl', 'depth')
#: the time (s) over which an unmodelled acceleration error is taken to persist: a DVL dropout's
#: typical length, over which it integrates into velocity error
BRIDGE_S = 5.0
#: the speed (m/s) at which a DVL misalignment's velocity error is reckoned: an AUV's cruise
MISALIGNED_SPEED = 2.0
#: the least measurement σ the filter takes (an exact sensor would make its innovation covariance singular)
FLOOR = 1.0e-6


def _white(m: ErrorModel) -> float:
    """White σ of a quantity, quantisation (LSB²/12) included."""
    return math.sqrt(m.sigma ** 2 + m.quantum ** 2 / 12.0)


def _slow(m: ErrorModel) -> float:
    """1σ of the slow terms: fixed, turn-on and Gauss–Markov bias."""
    return math.sqrt(m.bias ** 2 + m.bias_sigma ** 2 + m.gm_sigma ** 2)


def _spec(sensors: Sequence[SensorSpec], kind: type) -> object | None:
    return next((s for s in sensors if isinstance(s, kind)), None)


def noise_model(sensors: Sequence[SensorSpec], gravity: float, rho_g: float) -> dict[str, float]:
    """The EkfParams noise fields of a sensor suite (gravity m/s², water ρ g Pa/m)."""
    imu, dvl, depth = _spec(sensors, ImuSpec), _spec(sensors, DvlSpec), _spec(sensors, DepthSpec)
    assert isinstance(imu, ImuSpec) and isinstance(dvl, DvlSpec) and isinstance(depth, DepthSpec)
    usbl, gps = _spec(sensors, UsblSpec), _spec(sensors, GpsSpec)
    att, head, gyro = imu.attitude, imu.heading, imu.gyro
    accel_error = math.hypot(_slow(imu.accel), gravity * _slow(att))   # the white tilt: the filter's own term
    return {
        'accel_sigma': _white(imu.accel),
        'velocity_process_sigma': accel_error * math.sqrt(BRIDGE_S),
        'gyro_sigma': _white(gyro),
        'gyro_bias_sigma': _slow(gyro),
        'gyro_bias_walk': max(gyro.walk, gyro.gm_sigma * math.sqrt(2.0 / gyro.gm_tau)),
        'heading_sigma': max(_white(head), FLOOR),
        'attitude_sigma': _white(att),
        # the DVL's yaw misalignment acts as a heading bias
        'heading_bias_sigma': math.sqrt(_slow(head) ** 2 + dvl.misalignment ** 2),
        'heading_deviation_sigma': imu.heading_deviation,
        'heading_bias_tau': head.gm_tau if head.gm_sigma > 0.0 else math.inf,
        'dvl_sigma': max(_white(dvl.velocity), FLOOR),
        # the DVL's Gauss–Markov bias, which R cannot hold (it is not white), as a position walk
        'position_process_sigma': dvl.velocity.gm_sigma * math.sqrt(2.0 * dvl.velocity.gm_tau),
        # the offsets, and the velocity a roll/pitch misalignment turns across the beams at speed
        'dvl_bias_sigma': math.hypot(dvl.velocity.bias, dvl.velocity.bias_sigma, MISALIGNED_SPEED * dvl.misalignment),
        'dvl_scale_sigma': math.hypot(dvl.velocity.scale, dvl.velocity.scale_sigma),
        'depth_sigma': max(math.sqrt(depth.pressure.variance() + depth.pressure.quantum ** 2 / 12.0) / rho_g, FLOOR),
        'usbl_latency': usbl.latency if isinstance(usbl, UsblSpec) else 0.0,
        'gps_latency': gps.latency if isinstance(gps, GpsSpec) else 0.0,
    }


def parse(f: Fields, ctx: BuildContext) -> EkfParams:
    f.only(('type', 'stale_timeout', 'initial_sigma', 'gate_probability', 'aids'))
    kinds = tuple(s.kind for s in ctx.sensors)
    missing = [s for s in NEEDS if s not in kinds]
    if missing:
        raise ConfigError(f'{f.where("type")}: ekf reads {", ".join(NEEDS)}; vehicle {shown(ctx.vehicle.name)} '
                          f'carries no {", ".join(missing)}')
    present = tuple(a for a in AIDS if a in kinds)
    aids = f.raw('aids', list(present))
    if not isinstance(aids, list) or not all(a in present for a in aids):
        raise f.error('aids', f'must be a list of the aids the scenario adds to its sensors '
                              f'([{", ".join(present)}]); got {shown(aids)}')
    body = ctx.vehicle.rigid_body
    return EkfParams(
        initial_position=ctx.initial.position,
        initial_sigma=f.number('initial_sigma', 0.5, low=0.0, ceiling=SIGMA_MAX),
        rho_g=body.rho * body.g,
        gravity=body.g,
        gate_probability=f.number('gate_probability', 0.999, low=0.5, high=1.0 - 1e-9),
        aids=tuple(aids),
        **noise_model(ctx.sensors, body.g, body.rho * body.g),
    )


ENTRY = NavigatorEntry(
    name='ekf',
    parse=parse,
    build=lambda params, ctx: ExtendedKalmanFilter(params, ctx.control_period),
    reads=lambda params: ('imu', 'dvl', 'depth', *params.aids),
)
