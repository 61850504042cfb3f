"""``model_error:`` of a scenario: the plant's vehicle differs from the one the controllers were
designed on.

```yaml
model_error:                 # section of the vehicle's model data → coefficient → factor
  hydrodynamics: {Nr: 1.07, Mq: 0.94}
  cross_flow: {cdy: 1.1}
```

Each listed coefficient of the plant's vehicle is multiplied by its factor, in [0.5, 1.5]; the
controllers, the guidance and the navigator keep the nominal vehicle (their design models come
from it, ``auv_config.registry.BuildContext``). This is how a robustness campaign (``auv_campaign``)
draws model error, and how one of its runs is reproduced alone with ``--set
model_error.hydrodynamics.Nr=1.07``. The perturbed vehicle is checked as a vehicle file is
(finite derivatives, positive-definite inertia).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from auv_config.fields import Fields
from auv_config.vehicles import check_dynamics
from auv_dynamics.models import model_class
from auv_dynamics.vehicle import VehicleParams

#: the range of a model-error factor
FACTOR = (0.5, 1.5)


def parse_model_error(f: Fields, vehicle: VehicleParams) -> tuple[dict[str, dict[str, float]], VehicleParams]:
    """The validated factors (section → key → factor) and the plant's vehicle they make."""
    f.only(vehicle.data)
    factors: dict[str, dict[str, float]] = {}
    for section in f.data:
        sf = f.sub(section)
        sf.only(vehicle.data[section])
        factors[section] = {key: sf.number(key, low=FACTOR[0], high=FACTOR[1]) for key in sf.data}
    plant = scaled(vehicle, factors)
    check_dynamics(plant, model_class(plant), f.path)
    return factors, plant


def scaled(vehicle: VehicleParams, factors: Mapping[str, Mapping[str, float]]) -> VehicleParams:
    """``vehicle`` with each listed model-data coefficient multiplied by its factor."""
    data = {section: {key: value * factors.get(section, {}).get(key, 1.0) for key, value in values.items()}
            for section, values in vehicle.data.items()}
    return replace(vehicle, data=data)
