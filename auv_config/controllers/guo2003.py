"""The heading laws of Guo et al. 2003 (``auv_control.moment_heading``), two registry entries:

``heading: {type: guo2003_smflc, lam, g_psi_deg, g_u, sets, input: {partition, factor},
output: {partition, factor}, uncertainty, eta, allow_unstable, design_speed}``: the
sliding-mode fuzzy controller, eqs. (4)-(14). ``sets`` is m (2m + 1 membership functions),
``partition`` ``shrinking`` (8) or ``dilating`` (9) with its factor in (0, 1]. The design is
checked when the scenario is read: the slope at the origin against the balance bound (23) and
the gain against the stability and robustness bound (21) for the uncertainty bound F
(``uncertainty``, N·m) and reaching rate η (``eta``, 1/s², default the largest G_u affords by
(24)); a design that fails either is refused, naming the bound, unless ``allow_unstable: true``.

``heading: {type: guo2003_boundary_layer, lam, gain, layer_deg, design_speed}``: the crisp
law (20), u = -K sat(SE/Φ), that the fuzzy one approximates.

Both command a yaw moment. On a vehicle that offers a ``thrust_yaw`` design model (two
thrusters, Guo's AUV-HM1) it becomes differential thrust, the common thrust holding
``cruise_speed`` (m/s, default 0.8, the paper's) with the proportional gain ``k_speed`` (N per m/s,
default 200); otherwise it goes to the rudder through the vehicle's yaw design model at
``design_speed`` (m/s, default 1.5), N = n_δ U² δ.

Bounds: lam in (0, 1); g_psi_deg and layer_deg in (0, 180]; g_u and gain in (0, 10⁶] N·m;
sets in [1, 10]; uncertainty in [0, 10⁶] N·m; eta in (0, 10⁴]; design_speed in [0.1, 10] m/s,
cruise_speed in [0, 10] m/s, k_speed in [0, 10⁶] N per m/s.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from auv_config.errors import ConfigError
from auv_config.fields import Fields, shown
from auv_config.registry import BuildContext, ControllerEntry, design_model
from auv_control.moment_heading import BoundaryLayerHeading, BoundaryLayerParams, SmflcHeading, SmflcParams
from auv_control.smflc import DesignModel, FuzzyMap, Partition, check_design, make_partition
from auv_control.yaw_allocation import DifferentialThrust, RudderAllocation
from auv_dynamics.design import ThrustYawModel, YawDerivatives
from auv_dynamics.models import model_class
from auv_pipeline.closed_loop import Controller

SMFLC, CRISP = 'guo2003_smflc', 'guo2003_boundary_layer'
#: the largest yaw-moment scale or gain (N·m), uncertainty bound (N·m) and reaching rate η (1/s²)
MOMENT_MAX, ETA_MAX = 1.0e6, 1.0e4
SETS_MAX = 10
#: the allocation's fields: the rudder's design speed, or the thrusters' cruise speed and speed gain
ALLOCATION_KEYS = ('design_speed', 'cruise_speed', 'k_speed')


def _allocation(f: Fields, ctx: BuildContext, name: str) -> tuple[RudderAllocation | DifferentialThrust, float]:
    """The yaw-moment allocation the vehicle offers (a rudder, or two thrusters) and its yaw inertia."""
    design = model_class(ctx.vehicle).design
    if 'thrust_yaw' in design:
        model = design_model(ctx, 'thrust_yaw', f, name, ThrustYawModel)
        spec = {a.name: a.limits for a in ctx.vehicle.actuators}
        port, starboard = (spec[j] for j in model.joints)
        return DifferentialThrust(model, f.number('cruise_speed', 0.8, low=0.0, high=10.0),
                                  f.number('k_speed', 200.0, low=0.0, ceiling=MOMENT_MAX),
                                  ((port.low, port.high), (starboard.low, starboard.high))), model.inertia
    derivatives = design_model(ctx, 'yaw', f, name, YawDerivatives)
    if not derivatives.inertia > 0.0 or derivatives.n_delta == 0.0:
        raise ConfigError(f'{f.where("type")}: {name} needs a yaw model with I_z - N_ṙ > 0 and a rudder that '
                          f'turns the vehicle; vehicle {shown(ctx.vehicle.name)} has none')
    speed = f.number('design_speed', 1.5, low=0.1, high=10.0)
    return RudderAllocation(derivatives, speed), derivatives.inertia


def _allocation_design(allocation: RudderAllocation | DifferentialThrust) -> dict[str, Any]:
    """The allocation as the analysis rebuilds it (``auv_analysis.heading_uncertainty``)."""
    if isinstance(allocation, DifferentialThrust):
        m = allocation.model
        return {'kind': 'differential_thrust', 'inertia': m.inertia, 'damping': m.damping, 'arm': m.arm,
                'surge_drag': m.surge_drag, 'joints': list(m.joints),
                'cruise_speed': allocation.cruise_speed, 'k_speed': allocation.k_speed,
                'limits': [list(x) for x in allocation.limits] if allocation.limits is not None else None}
    d = allocation.derivatives
    return {'kind': 'rudder', 'inertia': d.inertia, 'n_r': d.n_r, 'n_delta': d.n_delta, 'joints': [d.joint],
            'design_speed': allocation.design_speed}


@dataclass(frozen=True)
class Setup:
    """A law's parameters, the allocation of its yaw moment, and the design as the recorder
    stores it (``ControllerEntry.design``)."""

    params: SmflcParams | BoundaryLayerParams
    allocation: RudderAllocation | DifferentialThrust
    design: Mapping[str, Any]


def _lam(f: Fields) -> float:
    lam = f.number('lam', 0.7, low=0.0, high=1.0, strict_low=True)
    if lam >= 1.0:
        raise f.error('lam', 'must be in (0, 1) (SE = (1 - λ) r_e + λ ψ_e, eq. (4)), got 1')
    return lam


def _partition(f: Fields, sets: int) -> tuple[Partition, dict[str, Any]]:
    """The partition and its design record (kind, factor, core values)."""
    f.only(('partition', 'factor'))
    kind = f.string('partition', 'shrinking', choices=('shrinking', 'dilating'))
    factor = f.number('factor', 1.0, low=0.0, high=1.0, strict_low=True)
    try:
        partition = make_partition(kind, sets, factor)
    except ValueError as exc:
        raise f.error('factor', f'{factor:g} with {sets} sets: {exc}') from exc
    return partition, {'partition': kind, 'factor': factor, 'cores': list(partition.cores)}


def parse_smflc(f: Fields, ctx: BuildContext) -> Setup:
    f.only(('type', 'lam', 'g_psi_deg', 'g_u', 'sets', 'input', 'output', 'uncertainty', 'eta',
            'allow_unstable', *ALLOCATION_KEYS))
    allocation, inertia = _allocation(f, ctx, SMFLC)
    sets = f.integer('sets', 2, low=1, high=SETS_MAX)
    (inputs, input_design), (outputs, output_design) = (_partition(f.sub(k, {}), sets) for k in ('input', 'output'))
    fuzzy = FuzzyMap(inputs, outputs)
    params = SmflcParams(fuzzy, _lam(f), f.angle('g_psi_deg', 16.2, low=0.0, high=180.0, strict_low=True),
                         f.positive('g_u', 93.2, ceiling=MOMENT_MAX))
    model = DesignModel(inertia, f.number('uncertainty', 0.0, low=0.0, ceiling=MOMENT_MAX),
                        params.lam, params.g_psi, params.g_u,
                        f.positive('eta', ceiling=ETA_MAX) if f.has('eta') else None)
    problems = check_design(fuzzy, model).problems()
    if problems and not f.boolean('allow_unstable', False):
        raise ConfigError(f'{f.where("type")}: {SMFLC} design refused: {"; ".join(problems)} '
                          '(set allow_unstable: true to fly it anyway)')
    design = {'law': 'smflc', 'lam': params.lam, 'g_psi': params.g_psi, 'g_u': params.g_u, 'sets': sets,
              'uncertainty': model.uncertainty, 'eta': model.eta, 'input': input_design, 'output': output_design,
              'allocation': _allocation_design(allocation)}
    return Setup(params, allocation, design)


def parse_crisp(f: Fields, ctx: BuildContext) -> Setup:
    f.only(('type', 'lam', 'gain', 'layer_deg', *ALLOCATION_KEYS))
    allocation, _ = _allocation(f, ctx, CRISP)
    params = BoundaryLayerParams(_lam(f), f.positive('gain', 93.2, ceiling=MOMENT_MAX),
                                 f.angle('layer_deg', 4.6, low=0.0, high=180.0, strict_low=True))
    design = {'law': 'boundary_layer', 'lam': params.lam, 'gain': params.gain, 'layer': params.layer,
              'allocation': _allocation_design(allocation)}
    return Setup(params, allocation, design)


def _entry(name: str, parse: Callable[[Fields, BuildContext], Setup],
           law: Callable[[Any, Any], Controller]) -> ControllerEntry[Setup]:
    return ControllerEntry(name=name, planes=('heading',), parse=parse,
                           build=lambda s, _ctx: law(s.params, s.allocation),
                           drives=lambda s, _ctx: s.allocation.joints, diagnostics=True,
                           design=lambda s: s.design)


SMFLC_ENTRY = _entry(SMFLC, parse_smflc, SmflcHeading)
CRISP_ENTRY = _entry(CRISP, parse_crisp, BoundaryLayerHeading)
