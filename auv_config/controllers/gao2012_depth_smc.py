"""``depth: {type: gao2012_depth_smc, design_speed, poles, eta, phi0, phi_max, integral}``: the
single-input multi-state sliding-mode depth controller with its dynamic boundary layer, Gao et
al. 2012 §3.2 (``auv_control.depth_smc``), designed on the diving model of the vehicle.

Bounds: design_speed in [0.1, 10] m/s, every pole in [-100, 0] 1/s (one at 0), eta ≤ 10 m/s,
phi0 ≤ 1000 m; phi_max ≥ phi0, any finite value (a thicker layer only weakens the switching
term)."""

from __future__ import annotations

import numpy as np

from auv_config.errors import ConfigError
from auv_config.fields import Fields, check_number, shown
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.depth_smc import DepthSmc, DepthSmcParams, SurfaceDesign
from auv_control.diving_model import DivingModel
from auv_dynamics.design import DivingDerivatives

NAME = 'gao2012_depth_smc'
#: default closed-loop poles (1/s) of the depth SMC with the depth-error integral state
INTEGRAL_POLES = (0.0, -0.2, -0.3, -0.4, -0.5)
#: the fastest pole (1/s), the largest reaching gain η (m/s) and nominal boundary layer φ₀ (m)
POLE_MIN, ETA_MAX, PHI0_MAX = -100.0, 10.0, 1000.0


def parse(f: Fields, ctx: BuildContext) -> OneJoint[DepthSmcParams]:
    f.only(('type', 'design_speed', 'poles', 'eta', 'phi0', 'phi_max', 'integral'))
    derivatives = design_model(ctx, 'diving', f, NAME, DivingDerivatives)
    joint = derivatives.joint
    integral = f.boolean('integral', False)
    speed = f.number('design_speed', 1.5, low=0.1, high=10.0)
    try:
        model = DivingModel.from_derivatives(derivatives, speed, integral)
    except np.linalg.LinAlgError as exc:
        raise ConfigError(f'{f.where("type")}: {NAME} needs an invertible heave/pitch inertia; vehicle '
                          f'{shown(ctx.vehicle.name)} has {derivatives.inertia.tolist()}') from exc
    d = DepthSmcParams(model)
    raw_poles = f.raw('poles', list(INTEGRAL_POLES if integral else d.poles))
    if not isinstance(raw_poles, list):
        raise f.error('poles', f'must be a list of {len(model.b)} numbers (1/s), got {shown(raw_poles)}')
    poles = tuple(check_number(p, f'{f.where("poles")}[{i}]', low=POLE_MIN) for i, p in enumerate(raw_poles))
    try:
        SurfaceDesign.place(model, poles)
    except (ValueError, np.linalg.LinAlgError) as exc:
        raise f.error('poles', str(exc)) from exc
    f.note('poles', list(poles), f'a list of {len(model.b)} finite numbers >= {POLE_MIN:g} (1/s), one of them 0')
    phi0 = f.positive('phi0', d.phi0, ceiling=PHI0_MAX)
    vehicle = ctx.vehicle
    initial = ctx.initial.actuators
    params = DepthSmcParams(
        model=model,
        poles=poles,
        eta=f.positive('eta', d.eta, ceiling=ETA_MAX),
        phi0=phi0,
        phi_max=f.number('phi_max', d.phi_max, low=phi0),
        limits=vehicle.actuator(joint).limits,
        period=ctx.control_period,
        initial=initial[vehicle.actuator_names.index(joint)] if initial else 0.0,
    )
    return OneJoint(params, joint)


ENTRY = one_joint_controller(NAME, 'depth', parse, DepthSmc, diagnostics=True)
