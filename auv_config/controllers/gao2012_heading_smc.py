"""``heading: {type: gao2012_heading_smc, lam, eta1, phi1, lam2, eta2, phi2, design_speed, singular_cos,
rate_share, rate_tau}``: the CTE/LOS sliding-mode rudder laws of Gao et al. 2012 §3.1
(``auv_control.cte_los_smc``), on the yaw model of any vehicle whose model class offers yaw
derivatives; ``rate_share`` > 0 widens the boundary layers so that the surface's fluctuation
moves the rudder at most at that share of its rate limit (the vehicle's ``rate_max_deg``).

Bounds (far beyond the paper's gains, which are 0.02-0.4): the surface rates lam, lam2 ≤ 10 1/s,
the reaching gains and boundary layers eta1, phi1, eta2, phi2 ≤ 100 (their SI units); rate_share
in [0, 1], rate_tau in (0, 600] s."""

from __future__ import annotations

from auv_config.errors import ConfigError
from auv_config.fields import Fields, shown
from auv_config.registry import BuildContext, OneJoint, design_model, one_joint_controller
from auv_control.cte_los_smc import HeadingSmc, HeadingSmcParams
from auv_control.yaw_model import YawModel
from auv_dynamics.design import YawDerivatives

NAME = 'gao2012_heading_smc'
#: the largest surface rate λ, λ₂ (1/s) and reaching gain or boundary layer η, φ (SI)
RATE_MAX, GAIN_MAX = 10.0, 100.0


def parse(f: Fields, ctx: BuildContext) -> OneJoint[HeadingSmcParams]:
    f.only(('type', 'design_speed', 'lam', 'eta1', 'phi1', 'lam2', 'eta2', 'phi2', 'singular_cos', 'rate_share',
            'rate_tau'))
    derivatives = design_model(ctx, 'yaw', f, NAME, YawDerivatives)
    if not derivatives.inertia > 0.0 or derivatives.n_delta == 0.0:
        raise ConfigError(f'{f.where("type")}: {NAME} needs a yaw model with I_z - N_ṙ > 0 and a rudder that '
                          f'turns the vehicle (N_δ ≠ 0); vehicle {shown(ctx.vehicle.name)} has '
                          f'{derivatives.inertia:g} kg m² and {derivatives.n_delta:g} kg')
    d = HeadingSmcParams(YawModel.from_derivatives(derivatives))
    limits = ctx.vehicle.actuator(derivatives.joint).limits
    design_speed = f.number('design_speed', d.design_speed, low=0.1, high=10.0)
    gains = {k: f.positive(k, getattr(d, k), ceiling=RATE_MAX if k.startswith('lam') else GAIN_MAX)
             for k in ('lam', 'eta1', 'phi1', 'lam2', 'eta2', 'phi2')}
    params = HeadingSmcParams(
        d.model,
        design_speed=design_speed,
        **gains,
        singular_cos=f.number('singular_cos', d.singular_cos, low=0.0, high=1.0, strict_low=True),
        rate_share=f.number('rate_share', d.rate_share, low=0.0, high=1.0),
        rate_tau=f.positive('rate_tau', d.rate_tau, ceiling=600.0),
        rate_limit=min(-limits.rate_low, limits.rate_high),
        period=ctx.control_period,
    )
    return OneJoint(params, derivatives.joint)


ENTRY = one_joint_controller(NAME, 'heading', parse, HeadingSmc)
