"""Mission stage: the waypoint switcher plus the mission's state (running, complete, aborted).

Each step the estimate gives the active leg, or — after the last waypoint — completes the
mission. The mission is aborted when the navigator reports a fault, when its estimate
stops for longer than the stale timeout (judged on the sim clock), or when the scenario's
sim-time budget (``command_source.duration``) is spent before the last waypoint: the one
stop rule of the node graph and the headless runner alike. A timed mission (a guidance law that
tracks a trajectory in time) instead completes when its duration is spent; its route only draws
the reference path, and past its last waypoint the last leg stays active.
"""

from __future__ import annotations

from collections.abc import Sequence

from auv_guidance.waypoint_switcher import WaypointSwitcher
from auv_msgs_py.state import View
from auv_msgs_py.topics import ABORTED, COMPLETE, RUNNING
from auv_msgs_py.types import Leg

#: the entries of the 6-DOF view read each step, as plain ints (an exact int indexes fastest)
_NORTH, _EAST = map(int, (View.NORTH, View.EAST))


class MissionStage:
    """Route following as a mission."""

    def __init__(self, switcher: WaypointSwitcher, stale_timeout_ns: int, duration_ns: int,
                 timed: bool = False) -> None:
        self.switcher = switcher
        self._duration_ns = duration_ns
        self._timed = timed
        self._leg: Leg | None = None
        self.state = RUNNING
        self.reason = 'following the route'
        self._stale_ns = stale_timeout_ns
        self._last_nav_ns = 0

    def step(self, t_ns: int, estimate: Sequence[float]) -> Leg | None:
        """The active leg for the estimate of stamp ``t_ns``; None once the mission is over
        (``state`` says why)."""
        if self.state != RUNNING:
            return None
        self._last_nav_ns = t_ns
        if t_ns >= self._duration_ns:
            if self._timed:
                self.state, self.reason = COMPLETE, f'trajectory tracked for {self._duration_ns / 1e9:g} s'
                return None
            reached = len(self.switcher.reached_at)
            self.abort(f'duration {self._duration_ns / 1e9:g} s spent with {reached} of '
                       f'{len(self.switcher.params.route.segments)} waypoints reached')
            return None
        leg = self.switcher.update((estimate[_NORTH], estimate[_EAST]))
        if leg is None and self._timed:
            return self._leg
        if leg is None:
            self.state = COMPLETE
            self.reason = f'last waypoint reached at t = {t_ns / 1e9:.2f} s'
        self._leg = leg
        return leg

    def abort(self, reason: str) -> bool:
        """Abort the mission (once); whether this call aborted it."""
        if self.state != RUNNING:
            return False
        self.state, self.reason = ABORTED, reason
        return True

    def clock(self, t_ns: int) -> bool:
        """Abort if the estimate has been silent for longer than the stale timeout at ``t_ns``."""
        gap = t_ns - self._last_nav_ns
        if gap > self._stale_ns:
            return self.abort(f'/nav/odom stale: none for {gap / 1e9:.2f} s at t = {t_ns / 1e9:.2f} s')
        return False
