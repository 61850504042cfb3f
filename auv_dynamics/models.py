"""Registry of vehicle model classes: the "model class" half of a vehicle.

A model class declares its actuators (name, kind, quantity, in the order its dynamics take
them), the data sections and keys it reads from the vehicle YAML (and the optional ones with
their defaults), its state layout and the 6-DOF pose/twist view it gives the contract, the
design models it can offer to controllers, and ``make_dynamics(params)``. A new vehicle model
is a new module plus one line in ``MODELS``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from auv_dynamics import hybrid_glider, nps_auv2, planar_twin_thruster
from auv_dynamics.dynamics import Dynamics
from auv_dynamics.vehicle import VehicleParams
from auv_msgs_py.joints import QUANTITIES, ActuatorKind, Quantity
from auv_msgs_py.state import NAMES, SIZE, View


@dataclass(frozen=True)
class StateLayout:
    """A model's state vector: its names, and the map from a state (or its time derivative,
    the map is linear) to the contract's 6-DOF view (``auv_msgs_py.state``) and back from a view
    (initial conditions). ``None`` maps mean the state *is* the view (a 6-DOF model)."""

    names: tuple[str, ...]
    view: Callable[[Sequence[float]], Sequence[float]] | None = None
    from_view: Callable[[Sequence[float]], list[float]] | None = None

    def to_view(self, x: Sequence[float]) -> Sequence[float]:
        """The 6-DOF view of state x (x itself for a 6-DOF model)."""
        return x if self.view is None else self.view(x)

    def initial(self, view: Sequence[float]) -> list[float]:
        """The state of a 6-DOF view."""
        return list(view) if self.from_view is None else self.from_view(view)

    @classmethod
    def of(cls, state: type[IntEnum], view: Callable[[Sequence[float]], Sequence[float]]) -> StateLayout:
        """The layout of a state made of some of the view's entries, each member of ``state`` named
        as the ``auv_msgs_py.state.View`` member it is: the names, ``view`` and the map back (the
        view's other entries dropped). ValueError unless ``view`` puts every entry where its name
        says and zeros elsewhere."""
        in_view = tuple(View[m.name] for m in state)
        probe = [float(m + 1) for m in state]
        placed = [0.0] * SIZE
        for i, value in zip(in_view, probe, strict=True):
            placed[i] = value
        if list(view(probe)) != placed:
            raise ValueError(f'{state.__qualname__}: the view map does not follow the names {[m.name for m in state]}')

        def from_view(six_dof: Sequence[float]) -> list[float]:
            return [six_dof[i] for i in in_view]

        return cls(tuple(m.name.lower() for m in state), view, from_view)


SIX_DOF = StateLayout(NAMES)


@dataclass(frozen=True)
class ModelClass:
    """What the plant and the configuration need to know about a model."""

    name: str
    actuators: tuple[tuple[str, ActuatorKind, Quantity], ...]
    required_data: Mapping[str, tuple[str, ...]]
    make_dynamics: Callable[[VehicleParams], Dynamics]
    state: StateLayout = SIX_DOF
    #: design models offered to controllers ('yaw', 'diving', 'thrust_yaw', 'planar', 'glider'), see
    #: ``auv_dynamics.design``
    design: Mapping[str, Callable[[VehicleParams], object]] = field(default_factory=dict)
    #: the 6×6 added-mass matrix M_A in the 6-DOF view: the diffraction part of the wave loads
    #: (``auv_dynamics.wave_loads``); a model without one feels the Froude-Krylov part only
    added_mass: Callable[[VehicleParams], np.ndarray] | None = None
    #: data keys the vehicle may leave out: section → key → the value it then has
    optional_data: Mapping[str, Mapping[str, float]] = field(default_factory=dict)

    def added_mass_matrix(self, vehicle: VehicleParams) -> np.ndarray:
        """M_A of ``vehicle`` (zeros for a model that declares none)."""
        return self.added_mass(vehicle) if self.added_mass is not None else np.zeros((6, 6))

    def __post_init__(self) -> None:
        for name, kind, quantity in self.actuators:
            if quantity not in QUANTITIES[kind]:
                msg = (f'model {self.name}: actuator {name} is a {kind.value}, which commands '
                       f'{", ".join(q.value for q in QUANTITIES[kind])}, not {quantity.value}')
                raise ValueError(msg)


MODELS: dict[str, ModelClass] = {
    'nps_auv2': ModelClass(
        name='nps_auv2',
        actuators=nps_auv2.ACTUATORS,
        required_data=nps_auv2.REQUIRED_DATA,
        make_dynamics=nps_auv2.make_dynamics,
        design={'yaw': nps_auv2.yaw_derivatives, 'diving': nps_auv2.diving_derivatives},
        added_mass=nps_auv2.added_mass,
    ),
    'planar_twin_thruster': ModelClass(
        name='planar_twin_thruster',
        actuators=planar_twin_thruster.ACTUATORS,
        required_data=planar_twin_thruster.REQUIRED_DATA,
        optional_data=planar_twin_thruster.OPTIONAL_DATA,
        make_dynamics=planar_twin_thruster.make_dynamics,
        state=StateLayout.of(planar_twin_thruster.State, planar_twin_thruster.view),
        design={'thrust_yaw': planar_twin_thruster.thrust_yaw_design, 'planar': planar_twin_thruster.planar_design},
        added_mass=planar_twin_thruster.added_mass,
    ),
    'hybrid_glider': ModelClass(
        name='hybrid_glider',
        actuators=hybrid_glider.ACTUATORS,
        required_data=hybrid_glider.REQUIRED_DATA,
        make_dynamics=hybrid_glider.make_dynamics,
        state=StateLayout.of(hybrid_glider.State, hybrid_glider.view),
        design={'glider': hybrid_glider.glider_design},
        added_mass=hybrid_glider.added_mass,
    ),
}


def model_class(vehicle: VehicleParams) -> ModelClass:
    """The model class of ``vehicle``."""
    return MODELS[vehicle.model]


def register(model: ModelClass) -> None:
    """Add a model class (for models defined outside this package, e.g. in a test)."""
    MODELS[model.name] = model
