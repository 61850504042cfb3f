"""The per-step record of a closed-loop run that every metric is computed from — built from
a headless result (``auv_sim.headless``) or read back from a bag (``auv_bag.reader``), so
the launcher's summary and a bag's analysis are one implementation."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from auv_analysis.depth_metrics import DepthMetrics, depth_metrics
from auv_analysis.glider_metrics import GliderMetrics, glider_metrics
from auv_analysis.heading_metrics import HeadingMetrics, heading_metrics
from auv_analysis.navigation_metrics import NavigationMetrics, navigation_metrics
from auv_analysis.route_metrics import RouteMetrics, route_metrics
from auv_bag.series import RecordSeries, Series
from auv_msgs_py.depth_profile import DepthProfile
from auv_msgs_py.mission import Route
from auv_msgs_py.state import HORIZONTAL, SIZE, View
from auv_msgs_py.types import GuidanceOutput


@dataclass(frozen=True)
class ClosedLoopTrace:
    """Per guided control step: time (s); truth N, E (m), depth D (m), pitch θ (rad), heading ψ
    (rad), surge speed u (m/s); estimate N, E; active waypoint; mode code; along-track distance s
    (m); depth reference D_d (m); desired heading ψ_d, pitch θ_d (rad) and speed u_d (m/s; NaN
    where the guidance gives none). ``complete``: the guidance reported the last waypoint reached."""

    t: np.ndarray
    truth_ne: np.ndarray
    depth: np.ndarray
    pitch: np.ndarray
    nav_ne: np.ndarray
    waypoint: np.ndarray
    mode: np.ndarray
    along: np.ndarray
    depth_reference: np.ndarray
    heading: np.ndarray
    desired_heading: np.ndarray
    speed: np.ndarray
    desired_pitch: np.ndarray
    desired_speed: np.ndarray
    complete: bool
    nav_covariance: np.ndarray | None = None   # (P_NN, P_NE, P_EE) per step, m² (None: the navigator has none)


@dataclass(frozen=True)
class RunMetrics:
    """Horizontal and vertical figures of one run."""

    route: RouteMetrics
    depth: DepthMetrics | None   # None when the run has no depth reference (an older contract)
    heading: HeadingMetrics
    glider: GliderMetrics | None = None   # a run whose guidance flew glide / cruise / ascend phases
    navigation: NavigationMetrics | None = None

    def lines(self) -> list[str]:
        """Human-readable summary lines."""
        return [*self.route.lines(), *(self.depth.lines() if self.depth is not None else ()), *self.heading.lines(),
                *(self.glider.lines() if self.glider is not None else ()),
                *(self.navigation.lines() if self.navigation is not None else ())]


def closed_loop_trace(truth: Series, nav: Series, guidance: RecordSeries[GuidanceOutput],
                      complete: bool) -> ClosedLoopTrace:
    """The trace of the steps that have truth, estimate and guidance: ``truth`` the 6-DOF view per
    step, ``nav`` the estimate's view then its horizontal covariance (P_NN, P_NE, P_EE; all zero:
    the navigator gives none), as /nav/odom carries them."""
    stamps = np.intersect1d(np.intersect1d(guidance.t, truth.t), nav.t)
    gi, ti, ni = (np.searchsorted(s.t, stamps) for s in (guidance, truth, nav))
    tv, nv = truth.values[ti], nav.values[ni]
    cov = nv[:, SIZE:SIZE + 3]
    return ClosedLoopTrace(
        t=stamps, truth_ne=tv[:, HORIZONTAL], depth=tv[:, View.DOWN], pitch=tv[:, View.PITCH], nav_ne=nv[:, HORIZONTAL],
        waypoint=guidance['waypoint'][gi].astype(np.int32), mode=guidance['mode'][gi],
        along=guidance['along_track'][gi], depth_reference=guidance['depth'][gi],
        heading=tv[:, View.YAW], desired_heading=guidance['desired_heading'][gi], speed=tv[:, View.U],
        desired_pitch=guidance['desired_pitch'][gi], desired_speed=guidance['desired_speed'][gi],
        complete=complete, nav_covariance=cov if cov.shape[1] == 3 and np.any(cov) else None,
    )


def trace_metrics(trace: ClosedLoopTrace, route: Route, profile: DepthProfile | None) -> RunMetrics:
    """Route metrics of a closed-loop trace on ``route``, and depth metrics on ``profile``."""
    return RunMetrics(
        route=route_metrics(trace.t, trace.truth_ne, trace.nav_ne, trace.waypoint, trace.mode, route, trace.complete),
        depth=(depth_metrics(trace.t, trace.depth, trace.pitch, trace.along, trace.depth_reference, profile)
               if profile is not None else None),
        heading=heading_metrics(trace.t, trace.heading, trace.desired_heading),
        glider=glider_metrics(trace.t, trace.mode, trace.pitch, trace.desired_pitch, trace.depth,
                              trace.depth_reference, trace.speed, trace.desired_speed),
        navigation=navigation_metrics(trace.truth_ne, trace.nav_ne, trace.nav_covariance),
    )
