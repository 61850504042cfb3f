"""``depth: {type: depth_pd, k_z, max_pitch_deg, k_theta, k_q}``: the pitch-command PD baseline on the
stern plane (``auv_control.depth_pd``), for any vehicle whose model class offers diving derivatives
(they name the plane).

Bounds: k_z ≤ 10 rad/m, max_pitch_deg in (0, 80], k_theta ≤ 100, k_q ≤ 100 s (the defaults are
0.15, 20, 2 and 2)."""

from __future__ import annotations

import math

from auv_config.fields import Fields
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.depth_pd import DepthPd, DepthPdParams
from auv_dynamics.design import DivingDerivatives

NAME = 'depth_pd'
#: the largest depth gain k_z (rad/m) and the largest pitch and pitch-rate gains k_θ (-), k_q (s)
K_Z_MAX, K_MAX = 10.0, 100.0


def parse(f: Fields, ctx: BuildContext) -> OneJoint[DepthPdParams]:
    f.only(('type', 'k_z', 'max_pitch_deg', 'k_theta', 'k_q'))
    derivatives = design_model(ctx, 'diving', f, NAME, DivingDerivatives)
    d = DepthPdParams()
    params = DepthPdParams(
        k_z=f.positive('k_z', d.k_z, ceiling=K_Z_MAX),
        max_pitch=f.angle('max_pitch_deg', math.degrees(d.max_pitch), low=0.0, high=80.0, strict_low=True),
        k_theta=f.positive('k_theta', d.k_theta, ceiling=K_MAX),
        k_q=f.number('k_q', d.k_q, low=0.0, ceiling=K_MAX),
    )
    return OneJoint(params, derivatives.joint)


ENTRY = one_joint_controller(NAME, 'depth', parse, DepthPd)
