"""``guidance: {type: underactuated_trajectory, reference: {north: motion, east: motion}, depth_profile}``: track a
reference point moving in time (``auv_guidance.trajectory_tracking``; motions as in
``auv_config.motion``). The mission is timed: it completes when ``duration`` is spent, and the
route, if the scenario gives none, is the reference's path sampled every second (it only draws
the reference). ``approach_speed`` (U_a, m/s, default 1, in [0, 10]) and ``approach_distance``
(Δ, m, default 1) shape the constant-bearing velocity a heading-and-speed law flies to the point."""

from __future__ import annotations

from auv_config.fields import DISTANCE_M, Fields
from auv_config.guidance.gao2012_los_cte import depth_profile
from auv_config.motion import parse_planar_motion
from auv_config.registry import BuildContext, GuidanceEntry
from auv_guidance.trajectory_tracking import TrajectoryGuidance, TrajectoryParams, sampled_path

NAME = 'underactuated_trajectory'
#: the fastest approach speed U_a, m/s
SPEED_MAX = 10.0


def parse(f: Fields, ctx: BuildContext) -> TrajectoryParams:
    f.only(('type', 'reference', 'depth_profile', 'approach_speed', 'approach_distance'))
    return TrajectoryParams(parse_planar_motion(f.sub('reference')), depth_profile(f, ctx.initial.position[2]),
                            f.number('approach_speed', 1.0, low=0.0, high=SPEED_MAX),
                            f.positive('approach_distance', 1.0, ceiling=DISTANCE_M))


ENTRY = GuidanceEntry(name=NAME, parse=parse, build=lambda params, _ctx: TrajectoryGuidance(params),
                      depth_profile=lambda params: params.depth_profile, reads=('estimate', 'leg', 'time'),
                      path=lambda params, duration: sampled_path(params.reference, duration),
                      provides=('desired_speed', 'reference_velocity', 'reference_acceleration'))
