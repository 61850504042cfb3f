"""Process plumbing without rclpy, shared by the nodes, the launcher and the campaign engine:
signals that only note a stop (the run loop then stops in order) and the watch on the process
that started this one."""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import time
from typing import Any

#: prctl option: deliver a signal when the parent dies
_PR_SET_PDEATHSIG = 1


class StopSignals:
    """While active (``with``), SIGINT, SIGTERM and SIGHUP only note that the process must stop
    (its run loop then stops in order); the previous handlers come back on exit. Outside the
    main thread it does nothing (the caller handles its own signals)."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)

    def __init__(self) -> None:
        self.received: int | None = None
        self._previous: dict[int, Any] = {}

    def __enter__(self) -> StopSignals:
        try:
            for sig in self.SIGNALS:
                self._previous[sig] = signal.signal(sig, self._note)
        except ValueError:
            self._previous.clear()
        return self

    def __exit__(self, *exc: object) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)

    def _note(self, signum: int, frame: object) -> None:
        self.received = signum

    @property
    def name(self) -> str | None:
        """The signal that came (``SIGTERM``), if one did."""
        return None if self.received is None else signal.Signals(self.received).name


class LauncherWatch:
    """Whether the launcher that started this node (``$AUV_SIM_LAUNCHER_PID``) is gone: told at
    once by PR_SET_PDEATHSIG (Linux, a SIGTERM) when it is our parent, and found by polling it
    in any case (``ros2 run`` puts a process between us)."""

    def __init__(self, pid: str) -> None:
        self._launcher = int(pid) if pid.isdigit() else 0
        self._parent = os.getppid()
        self._next_check = 0.0
        self.reason: str | None = None
        if self._launcher and self._parent == self._launcher and sys.platform.startswith('linux'):
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
        self.gone()   # it may have died before the prctl

    def gone(self) -> bool:
        """Whether the launcher has exited (checked at most twice a second)."""
        if self._launcher and self.reason is None and time.monotonic() >= self._next_check:
            self._next_check = time.monotonic() + 0.5
            reparented = self._parent == self._launcher and os.getppid() != self._parent
            try:
                os.kill(self._launcher, 0)
                alive = not reparented
            except ProcessLookupError:
                alive = False
            except PermissionError:   # alive, another user's (pid reused)
                alive = not reparented
            if not alive:
                self.reason = f'launcher (pid {self._launcher}) is gone'
        return self.reason is not None
