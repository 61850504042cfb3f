"""``depth: {type: gao2012_depth_smc, design_speed, poles, eta, phi0, phi_max, integral}``: the
single-input multi-state sliding-mode depth controller with its dynamic boundary layer, Gao et
al. 2012 §3.2 (``auv_control.depth_smc``), designed on the diving model of the vehicle."""

from __future__ import annotations

from auv_config.fields import Fields, check_number
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.depth_smc import DepthSmc, DepthSmcParams, SurfaceDesign
from auv_control.diving_model import DivingModel
from auv_dynamics.design import DivingDerivatives

NAME = 'gao2012_depth_smc'
#: default closed-loop poles (1/s) of the depth SMC with the depth-error integral state
INTEGRAL_POLES = (0.0, -0.2, -0.3, -0.4, -0.5)


def parse(f: Fields, ctx: BuildContext) -> OneJoint:
    f.only(('type', 'design_speed', 'poles', 'eta', 'phi0', 'phi_max', 'integral'))
    derivatives: DivingDerivatives = design_model(ctx, 'diving', f, NAME)
    joint = derivatives.joint
    integral = f.boolean('integral', False)
    model = DivingModel.from_derivatives(derivatives, f.number('design_speed', 1.5, low=0.1, high=10.0), integral)
    d = DepthSmcParams(model)
    raw_poles = f.raw('poles', list(INTEGRAL_POLES if integral else d.poles))
    if not isinstance(raw_poles, list):
        raise f.error('poles', f'must be a list of {len(d.poles)} numbers (1/s), got {raw_poles!r}')
    poles = tuple(check_number(p, f'{f.where("poles")}[{i}]') for i, p in enumerate(raw_poles))
    try:
        SurfaceDesign.place(model, poles)
    except ValueError as exc:
        raise f.error('poles', str(exc)) from exc
    phi0 = f.positive('phi0', d.phi0)
    vehicle = ctx.vehicle
    initial = ctx.initial.actuators
    params = DepthSmcParams(
        model=model,
        poles=poles,
        eta=f.positive('eta', d.eta),
        phi0=phi0,
        phi_max=f.number('phi_max', d.phi_max, low=phi0),
        limits=vehicle.actuator(joint).limits,
        period=ctx.control_period,
        initial=initial[vehicle.actuator_names.index(joint)] if initial else 0.0,
    )
    return OneJoint(params, joint)


ENTRY = one_joint_controller(NAME, 'depth', parse, DepthSmc, diagnostics=True)
