"""Vehicles from config/vehicles/<name>.yaml: rigid body, actuators (kind, command limits and
physical hard limits, asymmetric windows allowed), the sensors it carries, and the data
sections its model class declares (``auv_dynamics.models``)."""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from auv_config.errors import ConfigError
from auv_config.fields import Fields
from auv_config.files import config_dir, read_yaml
from auv_config.sensors import parse_vehicle_sensors
from auv_dynamics.models import MODELS
from auv_dynamics.vehicle import ActuatorSpec, Limits, RigidBody, VehicleParams
from auv_msgs_py.joints import ActuatorKind, Quantity


def _identity(value: float) -> float:
    return value


def _window(f: Fields, low_key: str, high_key: str, to_si: Callable[[float], float],
            high_max: float | None, low_max: float | None) -> tuple[float, float]:
    """[low, high] from ``high_key`` (> 0, ≤ high_max) and ``low_key`` (default -high, < low_max)."""
    high = f.number(high_key, low=0.0, high=high_max, strict_low=True)
    if not f.has(low_key):
        return -to_si(high), to_si(high)
    top = high if low_max is None else min(high, low_max)
    low = f.number(low_key, low=-high_max if high_max is not None else None, high=top)
    if low >= top:
        raise f.error(low_key, f'must be < {top:g}, got {low:g}')
    return to_si(low), to_si(high)


def _limits(f: Fields, quantity: Quantity) -> Limits:
    """Amplitude [min, max] and rate [rate_min < 0, rate_max > 0] (each min defaults to -max);
    an angle in degrees (``*_deg``), every other quantity in its SI unit."""
    if quantity is Quantity.ANGLE:
        f.only(('min_deg', 'max_deg', 'rate_min_deg', 'rate_max_deg'))
        low, high = _window(f, 'min_deg', 'max_deg', math.radians, 90.0, None)
        rate_low, rate_high = _window(f, 'rate_min_deg', 'rate_max_deg', math.radians, None, 0.0)
    else:
        f.only(('min', 'max', 'rate_min', 'rate_max'))
        low, high = _window(f, 'min', 'max', _identity, None, None)
        rate_low, rate_high = _window(f, 'rate_min', 'rate_max', _identity, None, 0.0)
    return Limits(low, high, rate_low, rate_high)


def _actuator(name: str, kind: ActuatorKind, quantity: Quantity, f: Fields) -> ActuatorSpec:
    f.only(('kind', 'time_constant', 'limits', 'hard_limits'))
    f.string('kind', choices=(kind.value,))
    limits = _limits(f.sub('limits'), quantity)
    hard = _limits(f.sub('hard_limits'), quantity)
    if not hard.contains(limits):
        raise f.error('limits', 'must lie within hard_limits (amplitude and rate)')
    return ActuatorSpec(name, kind, quantity, f.positive('time_constant'), limits, hard)


def _rigid_body(f: Fields) -> RigidBody:
    f.only(('length', 'mass', 'buoyancy', 'rho', 'g', 'r_g', 'r_b', 'inertia'))
    inf = f.sub('inertia')
    inf.only(('ixx', 'iyy', 'izz', 'ixy', 'iyz', 'ixz'))
    return RigidBody(
        length=f.positive('length'),
        mass=f.positive('mass'),
        buoyancy=f.positive('buoyancy'),
        rho=f.positive('rho'),
        g=f.positive('g'),
        r_g=f.vector('r_g', 3),  # type: ignore[arg-type]
        r_b=f.vector('r_b', 3),  # type: ignore[arg-type]
        inertia=(
            inf.positive('ixx'), inf.positive('iyy'), inf.positive('izz'),
            inf.number('ixy'), inf.number('iyz'), inf.number('ixz'),
        ),
    )


def parse_vehicle(data: Any, where: str) -> VehicleParams:
    """Validate a vehicle mapping (see config/vehicles/)."""
    f = Fields(data, where)
    model = MODELS[f.string('model', choices=MODELS)]
    f.only(('name', 'model', 'rigid_body', 'actuators', 'sensors', *model.required_data))
    acf = f.sub('actuators')
    acf.only(name for name, _, _ in model.actuators)
    actuators = tuple(_actuator(name, kind, quantity, acf.sub(name)) for name, kind, quantity in model.actuators)
    data_sections: dict[str, Mapping[str, float]] = {}
    for section, keys in model.required_data.items():
        sf = f.sub(section)
        sf.only(keys)
        data_sections[section] = {k: sf.number(k) for k in keys}
    return VehicleParams(f.string('name'), model.name, _rigid_body(f.sub('rigid_body')), actuators,
                         parse_vehicle_sensors(f.sub('sensors', {})), data_sections)


def list_vehicles() -> list[str]:
    """Names of the vehicles under config/vehicles/."""
    return sorted(p.stem for p in (config_dir() / 'vehicles').glob('*.yaml'))


def load_vehicle(name: str) -> VehicleParams:
    """The vehicle config/vehicles/<name>.yaml, or a vehicle file (a path ending in .yaml)."""
    path = Path(name) if name.endswith(('.yaml', '.yml')) else config_dir() / 'vehicles' / f'{name}.yaml'
    if not path.is_file():
        raise ConfigError(f'scenario.vehicle: unknown vehicle {name!r}; known: {", ".join(list_vehicles())}')
    return parse_vehicle(read_yaml(path, f'vehicle {name}'), f'vehicle {name}')
