"""``guidance: {type: gao2012_los_cte, los_enter_deg: 40, los_exit_deg: 30, lookahead: 15,
cte_lookahead: 15, integral_gain: 0, depth_profile: [[s, D], ...]}``: Gao et al. 2012 §3.1 CTE/LOS
guidance with the §4.2 depth profile, and the CTE mode's line-of-sight desired heading (its
look-ahead Δ_cte, default ``lookahead``, and integral gain κ, default 0: plain LOS;
``auv_guidance.los_cte``)."""

from __future__ import annotations

import math

from auv_config.fields import DEPTH_M, DISTANCE_M, Fields, points
from auv_config.registry import BuildContext, GuidanceEntry
from auv_guidance.los_cte import GuidanceParams, LosCteGuidance
from auv_msgs_py.depth_profile import DepthProfile

#: the longest lookahead distance Δ, m
LOOKAHEAD_M = 10_000.0
#: the largest integral LOS gain κ (Fossen 2021 eq. (12.108): κ > 0, of order 1)
INTEGRAL_GAIN_MAX = 10.0


def depth_profile(f: Fields, initial_depth: float) -> DepthProfile:
    """The ``depth_profile`` field (a constant depth at the initial one when absent)."""
    if not f.has('depth_profile'):
        return DepthProfile.constant(max(0.0, initial_depth))
    try:
        return DepthProfile.from_points(points(f, 'depth_profile', 'along-track distance, depth', 1,
                                               ((-DISTANCE_M, DISTANCE_M), (None, DEPTH_M))))
    except ValueError as exc:
        raise f.error('depth_profile', str(exc)) from exc


def parse(f: Fields, ctx: BuildContext) -> GuidanceParams:
    f.only(('type', 'los_enter_deg', 'los_exit_deg', 'lookahead', 'cte_lookahead', 'integral_gain', 'depth_profile'))
    enter = f.number('los_enter_deg', 40.0, low=0.0, high=180.0, strict_low=True)
    exit_ = f.angle('los_exit_deg', 30.0, low=0.0, high=enter, strict_low=True)
    lookahead = f.positive('lookahead', 15.0, ceiling=LOOKAHEAD_M)
    return GuidanceParams(depth_profile(f, ctx.initial.position[2]), math.radians(enter), exit_, lookahead,
                          f.positive('cte_lookahead', lookahead, ceiling=LOOKAHEAD_M),
                          f.number('integral_gain', 0.0, low=0.0, high=INTEGRAL_GAIN_MAX), ctx.control_period)


ENTRY = GuidanceEntry(name='gao2012_los_cte', parse=parse, build=lambda params, _ctx: LosCteGuidance(params),
                      depth_profile=lambda params: params.depth_profile, provides=('desired_heading_rate',))
