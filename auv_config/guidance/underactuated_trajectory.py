"""``guidance: {type: underactuated_trajectory, reference: {north: motion, east: motion}, depth_profile}``: track a
reference point moving in time (``auv_guidance.trajectory_tracking``; motions as in
``auv_config.motion``). The mission is timed: it completes when ``duration`` is spent, and the
route, if the scenario gives none, is the reference's path sampled every second (it only draws
the reference)."""

from __future__ import annotations

from auv_config.fields import Fields
from auv_config.guidance.gao2012_los_cte import depth_profile
from auv_config.motion import parse_planar_motion
from auv_config.registry import BuildContext, GuidanceEntry
from auv_guidance.trajectory_tracking import TrajectoryGuidance, TrajectoryParams, sampled_path

NAME = 'underactuated_trajectory'


def parse(f: Fields, ctx: BuildContext) -> TrajectoryParams:
    f.only(('type', 'reference', 'depth_profile'))
    return TrajectoryParams(parse_planar_motion(f.sub('reference')), depth_profile(f, ctx.initial.position[2]))


ENTRY = GuidanceEntry(name=NAME, parse=parse, build=lambda params, _ctx: TrajectoryGuidance(params),
                      depth_profile=lambda params: params.depth_profile, reads=('estimate', 'leg', 'time'),
                      path=lambda params, duration: sampled_path(params.reference, duration))
