"""``heading: {type: gao2012_heading_smc, lam, eta1, phi1, lam2, eta2, phi2, design_speed, singular_cos}``:
the CTE/LOS sliding-mode rudder laws of Gao et al. 2012 §3.1 (``auv_control.heading_smc``),
on the yaw model of any vehicle whose model class offers yaw derivatives."""

from __future__ import annotations

from auv_config.fields import Fields
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.heading_smc import HeadingSmc, HeadingSmcParams
from auv_control.yaw_model import YawModel
from auv_dynamics.design import YawDerivatives

NAME = 'gao2012_heading_smc'


def parse(f: Fields, ctx: BuildContext) -> OneJoint:
    f.only(('type', 'design_speed', 'lam', 'eta1', 'phi1', 'lam2', 'eta2', 'phi2', 'singular_cos'))
    derivatives: YawDerivatives = design_model(ctx, 'yaw', f, NAME)
    d = HeadingSmcParams(YawModel.from_derivatives(derivatives))
    params = HeadingSmcParams(
        d.model,
        design_speed=f.number('design_speed', d.design_speed, low=0.1, high=10.0),
        lam=f.positive('lam', d.lam), eta1=f.positive('eta1', d.eta1), phi1=f.positive('phi1', d.phi1),
        lam2=f.positive('lam2', d.lam2), eta2=f.positive('eta2', d.eta2), phi2=f.positive('phi2', d.phi2),
        singular_cos=f.number('singular_cos', d.singular_cos, low=0.0, high=1.0, strict_low=True),
    )
    return OneJoint(params, derivatives.joint)


ENTRY = one_joint_controller(NAME, 'heading', parse, HeadingSmc)
