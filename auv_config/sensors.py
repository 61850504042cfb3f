"""Sensor specs from YAML: named suites of datasheet error terms (``config/sensors.yaml``), the
vehicle's sensors and rates, and a scenario's changes.

A vehicle file names its suite and the rate of each sensor it carries, in the order their random
streams are spawned: ``sensors: {preset: nav_grade, imu: {rate: 20}, dvl: {rate: 5}, depth: {rate: 10}}``.
A scenario may switch the suite (``sensors: {preset: low_cost}``: the error terms change, the
rates stay), tune any field of a carried sensor, add the suite's position aids
(``sensors: {usbl: {}}``, ``gps``), and inject faults: ``sensors: {depth: {until: 300}}`` silences
the depth sensor from 300 s on, ``sensors: {imu: {glitch: [20, 21]}}`` makes every IMU reading
from 20 s to 21 s NaN."""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Mapping
from typing import Any

from auv_config.errors import ConfigError
from auv_config.fields import DEPTH_M, DISTANCE_M, Fields
from auv_config.files import config_dir, read_yaml
from auv_dynamics.sensor_errors import ErrorModel
from auv_dynamics.sensors import AIDS, SENSOR_KINDS, SensorSpec

#: the slowest and fastest sample rate, Hz
RATE_MIN, RATE_MAX = 1.0e-3, 1.0e3
#: the largest value of an error term of a quantity, in its SI unit (Pa for pressure: 100 m of water)
NOISE_MAX = 1.0e6
#: the longest correlation time of a Gauss–Markov bias, s (a day)
TAU_MAX = 86_400.0
#: the largest scale-factor error
SCALE_MAX = 0.5
#: bounds of each number field of a spec: (low, high)
BOUNDS: dict[str, tuple[float, float]] = {
    'rate': (RATE_MIN, RATE_MAX),
    'heading_deviation': (0.0, 0.5),     # rad
    'misalignment': (0.0, 0.5),          # rad
    'max_altitude': (0.0, DEPTH_M),      # m
    'dropout_rate': (0.0, 10.0),         # onsets per s
    'dropout_duration': (1.0e-3, 3600.0),  # s
    'sigma': (0.0, DISTANCE_M),          # m (a fix)
    'range_fraction': (0.0, 1.0),
    'latency': (0.0, 60.0),              # s
    'max_range': (0.0, DISTANCE_M),      # m
    'loss_probability': (0.0, 1.0),
    'outlier_probability': (0.0, 1.0),
    'outlier_sigma': (0.0, DISTANCE_M),  # m
    'max_depth': (-100.0, DEPTH_M),      # m (negative: the antenna on a mast)
}
#: bounds of each error term
TERM_BOUNDS: dict[str, tuple[float, float]] = {
    'sigma': (0.0, NOISE_MAX), 'bias': (-NOISE_MAX, NOISE_MAX), 'bias_sigma': (0.0, NOISE_MAX),
    'gm_sigma': (0.0, NOISE_MAX), 'gm_tau': (1.0e-3, TAU_MAX), 'walk': (0.0, NOISE_MAX),
    'scale': (-SCALE_MAX, SCALE_MAX), 'scale_sigma': (0.0, SCALE_MAX), 'quantum': (0.0, NOISE_MAX),
}
PRESETS_FILE = 'sensors.yaml'


def _errors(f: Fields, default: ErrorModel) -> ErrorModel:
    f.only(TERM_BOUNDS)
    return ErrorModel(**{name: f.number(name, getattr(default, name), low=lo, high=hi)
                         for name, (lo, hi) in TERM_BOUNDS.items()})


def _glitch(f: Fields) -> tuple[float, float]:
    start, end = f.vector('glitch', 2)
    if start < 0.0 or end < start:
        raise f.error('glitch', f'must be [start, end] s with 0 <= start <= end, got [{start:g}, {end:g}]')
    return start, end


def _value(f: Fields, name: str, default: Any) -> Any:
    if isinstance(default, ErrorModel):
        return _errors(f.sub(name), default)
    if name == 'until':
        return f.number('until', low=0.0)
    if name == 'glitch':
        return _glitch(f)
    if name == 'transceiver':
        return f.vector(name, 3, low=(-DISTANCE_M, -DISTANCE_M, -100.0), high=(DISTANCE_M, DISTANCE_M, DEPTH_M))
    low, high = BOUNDS[name]
    return f.number(name, low=low, high=high)


def parse_sensor(f: Fields, base: SensorSpec) -> SensorSpec:
    """``base`` with the fields ``f`` sets: ``rate`` (Hz, in [0.001, 1000]), ``until`` (s, ≥ 0),
    ``glitch`` ([start, end] s, 0 ≤ start ≤ end), the error terms of each quantity (see
    ``TERM_BOUNDS``) and the sensor's other figures (see ``BOUNDS``)."""
    names = [fl.name for fl in dataclasses.fields(base)]
    f.only(names)
    values = {name: _value(f, name, getattr(base, name)) for name in names if f.has(name)}
    return dataclasses.replace(base, **values)


@functools.cache
def _preset_data() -> Mapping[str, Any]:
    path = config_dir() / PRESETS_FILE
    data = read_yaml(path, 'sensor presets')
    if not isinstance(data, Mapping):
        raise ConfigError(f'{path}: must be a mapping of preset names to sensor suites')
    return data


def list_presets() -> list[str]:
    """The names of the sensor suites in config/sensors.yaml."""
    return sorted(_preset_data())


def preset_description(name: str) -> str:
    """The description of suite ``name``, on one line."""
    return ' '.join(str(_preset_data()[name].get('description', '')).split())


def preset_spec(name: str, kind: str) -> SensorSpec:
    """The spec of sensor ``kind`` in suite ``name`` (the kind's defaults, an exact sensor, where
    the suite is silent or there is none: '')."""
    if not name:
        return SENSOR_KINDS[kind][0]()
    suite = Fields(_preset_data()[name], f'{PRESETS_FILE}: {name}')
    suite.only(('description', *SENSOR_KINDS))
    base = SENSOR_KINDS[kind][0]()
    return parse_sensor(suite.sub(kind), base) if suite.has(kind) else base


def _preset_name(f: Fields) -> str:
    return f.string('preset', choices=list_presets())


def parse_vehicle_sensors(f: Fields) -> tuple[str, tuple[SensorSpec, ...]]:
    """The suite a vehicle's sensors belong to and the sensors it carries (each kind's ``rate``);
    a vehicle without sensors has no suite ('')."""
    f.only(('preset', *SENSOR_KINDS))
    if not f.data:
        return '', ()
    preset = _preset_name(f)
    specs = []
    for kind in (k for k in f.data if k != 'preset'):
        kf = f.sub(kind)
        kf.only(('rate',))
        specs.append(parse_sensor(kf, preset_spec(preset, kind)))
    return preset, tuple(specs)


def tune_sensors(f: Fields, preset: str, carried: tuple[SensorSpec, ...],
                 control_period: float) -> tuple[str, tuple[SensorSpec, ...]]:
    """A scenario's suite and sensors: the vehicle's (in suite ``preset`` unless the scenario
    names another; the rates stay the vehicle's) with the scenario's changes, then the aids it
    adds; every rate a whole number of control periods."""
    kinds = tuple(s.kind for s in carried)
    f.only(('preset', *kinds, *(a for a in AIDS if a not in kinds)))
    if f.has('preset'):
        preset = _preset_name(f)
        carried = tuple(dataclasses.replace(preset_spec(preset, s.kind), rate=s.rate) for s in carried)
    added = tuple(preset_spec(preset, kind) for kind in f.data if kind in AIDS and kind not in kinds)
    tuned = tuple(parse_sensor(f.sub(s.kind), s) if f.has(s.kind) else s for s in (*carried, *added))
    for spec in tuned:
        ratio = 1.0 / (spec.rate * control_period)
        if not math.isfinite(ratio) or abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
            where = f.sub(spec.kind).where('rate') if f.has(spec.kind) else f'vehicle sensors.{spec.kind}.rate'
            raise ConfigError(f'{where}: period must be a whole multiple of control_period '
                              f'({control_period:g} s); got {spec.rate:g} Hz')
    return preset, tuned

