"""Registries of the pluggable parts of a closed loop: navigators, guidance laws, controllers.

An entry declares, beside its own code (one module per entry under ``auv_config/navigators``,
``auv_config/guidance`` and ``auv_config/controllers``): its name (the scenario's ``type:``),
its config schema (``parse``: YAML fields → its parameter dataclass, failing with the same
one-line errors as every other field), its constructor (``build``: parameters → the core
object), what it reads, and — for a controller — the planes it can fill and the joints it
drives. Adding one is a new module plus one ``register`` line in its package's ``__init__``.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from auv_config.errors import ConfigError
from auv_config.fields import Fields, shown
from auv_dynamics.models import model_class
from auv_dynamics.plant import InitialState
from auv_dynamics.sensors import SensorSpec
from auv_dynamics.vehicle import VehicleParams
from auv_msgs_py.depth_profile import DepthProfile
from auv_pipeline.closed_loop import Controller, Guidance
from auv_pipeline.navigation import Navigator

#: an entry's parameters: what its ``parse`` makes of the YAML and its ``build`` takes
P = TypeVar('P')
#: a design model's type
D = TypeVar('D')


@dataclass(frozen=True)
class BuildContext:
    """What an entry may use to validate and build itself: the vehicle, its initial state, the
    control period (s), the scenario's seed (for a law with a random source of its own) and the
    sensors as the scenario tuned them (a navigator's noise model)."""

    vehicle: VehicleParams
    initial: InitialState
    control_period: float
    seed: int = 0
    sensors: tuple[SensorSpec, ...] = ()


@dataclass(frozen=True)
class NavigatorEntry(Generic[P]):
    """A navigator: ``reads`` the sensor names (or ``truth``) it takes each step."""

    name: str
    parse: Callable[[Fields, BuildContext], P]
    build: Callable[[P, BuildContext], Navigator]
    reads: Callable[[P], tuple[str, ...]]


@dataclass(frozen=True)
class GuidanceEntry(Generic[P]):
    """A guidance law: reads the estimate and the active leg (and ``time`` for a law of time),
    outputs the guidance state; ``depth_profile`` gives the vertical reference it follows along
    the route, if any (the recorder stores it, the analysis measures against it). ``path``: a law
    that tracks a reference in time gives its path over the mission's duration (params, s →
    (N, E) points); its mission is timed (complete when the duration is spent) and that path is
    its route unless the scenario gives one. ``provides``: the optional references
    (``auv_msgs_py.types.OPTIONAL_REFERENCES``) it gives beside the fields every law gives."""

    name: str
    parse: Callable[[Fields, BuildContext], P]
    build: Callable[[P, BuildContext], Guidance]
    depth_profile: Callable[[P], DepthProfile | None]
    reads: tuple[str, ...] = ('estimate', 'leg')
    path: Callable[[P, float], list[tuple[float, float]]] | None = None
    provides: tuple[str, ...] = ()


@dataclass(frozen=True)
class ControllerEntry(Generic[P]):
    """A controller ``law(estimate, reference) -> ControlOutput`` for one of ``planes``, driving
    ``drives(params, context)`` joints; ``diagnostics`` if it publishes a sliding surface;
    ``design``: its design as JSON-ready data (gains, bounds, the model it was designed on) for
    the recorder's metadata, so that a bag's analysis can redraw the design figures; ``needs``:
    the optional references of the guidance (``auv_msgs_py.types.OPTIONAL_REFERENCES``) it cannot
    fly without (a scenario pairing it with a guidance law that does not give them is refused)."""

    name: str
    planes: tuple[str, ...]
    parse: Callable[[Fields, BuildContext], P]
    build: Callable[[P, BuildContext], Controller]
    drives: Callable[[P, BuildContext], tuple[str, ...]]
    reads: tuple[str, ...] | Callable[[P], tuple[str, ...]] = ('estimate', 'guidance')
    diagnostics: bool = False
    design: Callable[[P], Mapping[str, Any]] | None = None
    needs: tuple[str, ...] = ()

    def inputs(self, params: P) -> tuple[str, ...]:
        """What the law of ``params`` reads (``reads``, or what it gives for these parameters)."""
        return self.reads(params) if callable(self.reads) else self.reads


@dataclass(frozen=True)
class OneJoint(Generic[P]):
    """The parameters of a law that drives one joint, and that joint."""

    params: P
    joint: str


def one_joint_controller(name: str, plane: str, parse: Callable[[Fields, BuildContext], OneJoint[P]],
                         law: Callable[[P, str], Controller],
                         diagnostics: bool = False) -> ControllerEntry[OneJoint[P]]:
    """The entry of a controller ``law(params, joint)`` of one plane that drives one joint."""
    return ControllerEntry(name=name, planes=(plane,), parse=parse,
                           build=lambda p, _ctx: law(p.params, p.joint), drives=lambda p, _ctx: (p.joint,),
                           diagnostics=diagnostics)


E = TypeVar('E', NavigatorEntry[Any], GuidanceEntry[Any], ControllerEntry[Any])


class Registry(Generic[E]):
    """Entries by name."""

    def __init__(self, what: str) -> None:
        self.what = what
        self._entries: dict[str, E] = {}

    def register(self, entry: E) -> E:
        """Add ``entry`` (a name may be registered once)."""
        if entry.name in self._entries:
            msg = f'{self.what} {entry.name!r} is registered twice'
            raise ValueError(msg)
        self._entries[entry.name] = entry
        return entry

    def unregister(self, name: str) -> None:
        """Remove an entry (for entries registered by a test)."""
        del self._entries[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __getitem__(self, name: str) -> E:
        return self._entries[name]

    def choose(self, f: Fields, key: str = 'type') -> E:
        """The entry named by ``f[key]``, or one error listing the known ones."""
        name = f.string(key, choices=self._entries)
        return self._entries[name]


def design_model(ctx: BuildContext, which: str, f: Fields, controller: str, kind: type[D]) -> D:
    """The vehicle model class's design model ``which`` ('yaw', 'diving', …) of type ``kind``, or a
    ConfigError saying that ``controller`` does not fit the vehicle."""
    provider = model_class(ctx.vehicle).design.get(which)
    if provider is None:
        raise ConfigError(f'{f.where("type")}: {controller} needs a {which} design model, which vehicle '
                          f'{shown(ctx.vehicle.name)} (model {ctx.vehicle.model}) does not provide')
    model = provider(ctx.vehicle)
    if not isinstance(model, kind):
        msg = (f'model {ctx.vehicle.model}: its {which} design model is a {type(model).__name__}, '
               f'not a {kind.__name__}')
        raise TypeError(msg)
    return model
