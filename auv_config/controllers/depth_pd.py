"""``depth: {type: depth_pd, k_z, max_pitch_deg, k_theta, k_q}``: the pitch-command PD baseline on the
stern plane (``auv_control.depth_pd``), for any vehicle whose model class offers diving derivatives
(they name the plane)."""

from __future__ import annotations

import math

from auv_config.fields import Fields
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.depth_pd import DepthPd, DepthPdParams
from auv_dynamics.design import DivingDerivatives

NAME = 'depth_pd'


def parse(f: Fields, ctx: BuildContext) -> OneJoint:
    f.only(('type', 'k_z', 'max_pitch_deg', 'k_theta', 'k_q'))
    derivatives: DivingDerivatives = design_model(ctx, 'diving', f, NAME)
    d = DepthPdParams()
    params = DepthPdParams(
        k_z=f.positive('k_z', d.k_z),
        max_pitch=math.radians(f.number('max_pitch_deg', math.degrees(d.max_pitch), low=0.0, high=80.0,
                                        strict_low=True)),
        k_theta=f.positive('k_theta', d.k_theta),
        k_q=f.number('k_q', d.k_q, low=0.0),
    )
    return OneJoint(params, derivatives.joint)


ENTRY = one_joint_controller(NAME, 'depth', parse, DepthPd)
