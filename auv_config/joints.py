"""Joint values in YAML, by each joint's quantity: an angle as ``<joint>_deg`` in degrees, every
other quantity under the joint's own name in its SI unit (rad/s, N, m³, m), within the
joint's command limits. One parser for the open-loop table, initial actuator positions and
the closed loop's ``fixed`` and ``safe`` commands."""

from __future__ import annotations

import math
from collections.abc import Mapping

from auv_config.fields import Fields
from auv_dynamics.vehicle import ActuatorSpec, VehicleParams
from auv_msgs_py.joints import Quantity


def joint_keys(vehicle: VehicleParams, names: tuple[str, ...]) -> dict[str, ActuatorSpec]:
    """YAML key → actuator for the joints ``names``."""
    return {f'{s.name}_deg' if s.quantity is Quantity.ANGLE else s.name: s
            for s in vehicle.actuators if s.name in names}


def joint_values(f: Fields, keys: Mapping[str, ActuatorSpec]) -> dict[str, float]:
    """Joint name → command (SI, rad) for the ``keys`` present in ``f``, within the command limits."""
    out = {}
    for key, spec in keys.items():
        if not f.has(key):
            continue
        lim = spec.limits
        if spec.quantity is Quantity.ANGLE:
            out[spec.name] = math.radians(f.number(key, low=math.degrees(lim.low), high=math.degrees(lim.high)))
        else:
            out[spec.name] = f.number(key, low=lim.low, high=lim.high)
    return out


def only_joint_values(f: Fields, vehicle: VehicleParams, allowed: tuple[str, ...]) -> dict[str, float]:
    """``joint_values`` of a mapping that may name only the joints ``allowed``."""
    keys = joint_keys(vehicle, allowed)
    f.only(keys)
    return joint_values(f, keys)
