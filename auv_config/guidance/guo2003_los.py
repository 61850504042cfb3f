"""``guidance: {type: guo2003_los, depth_profile: [[s, D], ...]}``: Guo et al. 2003 §3 line-of-sight
guidance at the active waypoint (``auv_guidance.waypoint_los``); pair it with the circle switching rule
``route.switching: {rule: circle, threshold: x_o}`` (Guo eq. (25))."""

from __future__ import annotations

from auv_config.fields import Fields
from auv_config.guidance.gao2012_los_cte import depth_profile
from auv_config.registry import BuildContext, GuidanceEntry
from auv_guidance.waypoint_los import GuoLosGuidance, GuoLosParams


def parse(f: Fields, ctx: BuildContext) -> GuoLosParams:
    f.only(('type', 'depth_profile'))
    return GuoLosParams(depth_profile(f, ctx.initial.position[2]))


ENTRY = GuidanceEntry(name='guo2003_los', parse=parse, build=lambda params, _ctx: GuoLosGuidance(params),
                      depth_profile=lambda params: params.depth_profile)
