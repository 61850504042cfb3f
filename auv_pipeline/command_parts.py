"""The limiter's input side on a node graph: command messages → each stamp's complete set of the
planes' parts, and the faults of those messages, counted.

Each plane's controller commands the joints it drives, stamped with the plant step it answers;
a stamp is complete once every driven joint has its part. The faults, each warned of once (the
first one, with what it was) and then only counted:

* ``incomplete``: a stamp whose parts never all arrive — a later stamp completed first (the
  plant moved on: a controller slow, hung or gone). Counted once per stamp; a part arriving for
  it afterwards is dropped.
* ``duplicate``: a joint commanded again for a stamp that already has its part (two publishers
  commanding one joint, or one publishing twice); the first part is kept, a stamp already
  answered is not answered again.
* ``undriven``: a command for a joint no plane drives (open loop: for a joint the vehicle does
  not have); dropped, one count per joint named.
* ``off_step``: a command stamped at no plant step (the steps are k · control period, from 0 to
  the time limit); dropped: the plant would ignore it in lockstep, and its stamp would upset the
  rate limits' Δt (one far ahead would freeze every later output).

Without driven joints (open loop) every message is a whole command: only ``undriven`` and
``off_step`` apply, and ``add`` is not used.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

#: how many stamps, answered or given up, are remembered to tell a late or duplicate part
REMEMBERED = 64


@dataclass
class PartCounts:
    """How many of each fault of the command messages (``command_parts``)."""

    incomplete: int = 0
    duplicate: int = 0
    undriven: int = 0
    off_step: int = 0


def _s(t_ns: int) -> str:
    return f't = {t_ns / 1e9:.3f} s'


class CommandParts:
    """Gathers the planes' parts per stamp and counts the faults; ``warn`` gets the first of each kind."""

    def __init__(self, planes: Mapping[str, Sequence[str]], joints: Sequence[str], step_ns: int,
                 last_step_ns: int, warn: Callable[[str], None]) -> None:
        """``planes``: plane → the joints its controller commands (none: open loop); ``joints``:
        the vehicle's; the plant steps every ``step_ns`` from 0 to ``last_step_ns``."""
        self._plane_of = {j: plane for plane, js in planes.items() for j in js}
        self._accepted = frozenset(self._plane_of or joints)
        self._step_ns, self._last_step_ns = step_ns, last_step_ns
        self._warn = warn
        self._warned: set[str] = set()
        self._pending: dict[int, dict[str, float]] = {}
        self._done: dict[int, bool] = {}       # recent stamps: answered (True) or given up (False)
        self._newest = -1                      # the latest of them
        self.counts = PartCounts()

    def _fault(self, kind: str, text: str) -> None:
        setattr(self.counts, kind, getattr(self.counts, kind) + 1)
        if kind not in self._warned:
            self._warned.add(kind)
            self._warn(f'{text}; counting such faults in /control/limiter_status {kind!r}, warned of only once')

    def check(self, t_ns: int, names: Sequence[str]) -> bool:
        """Whether a message of stamp ``t_ns`` is at a plant step (else counted); counts each
        joint of ``names`` that nothing takes."""
        on_step = 0 <= t_ns <= self._last_step_ns and t_ns % self._step_ns == 0
        if not on_step:
            self._fault('off_step', f'command stamped {t_ns} ns ({_s(t_ns)}) dropped: at no plant step '
                                    f'(every {self._step_ns / 1e9:g} s from 0 to {self._last_step_ns / 1e9:g} s)')
        for name in names:
            if name not in self._accepted:
                what = ('no plane drives it; driven: ' + ', '.join(f'{j} ({p})' for j, p in self._plane_of.items())
                        if self._plane_of else 'the vehicle has no such joint')
                self._fault('undriven', f'command for joint {name!r} at {_s(t_ns)} dropped: {what}')
        return on_step

    def add(self, t_ns: int, names: Sequence[str], values: Sequence[float]) -> dict[str, float] | None:
        """A message of stamp ``t_ns``: joints ``names`` at ``values`` (``check`` included); the
        stamp's driven joints and their values once this completes it, else None."""
        if not self.check(t_ns, names):
            return None
        done = self._done.get(t_ns)
        if done is None and t_ns not in self._pending and t_ns < self._newest:
            self._give_up(t_ns, {})      # too late: a later stamp has completed already
            return None
        got = self._pending.setdefault(t_ns, {}) if done is None else None
        for name, value in zip(names, values, strict=True):
            if name not in self._plane_of:
                continue
            if done or (got is not None and name in got):
                self._fault('duplicate', f'joint {name!r} commanded twice for {_s(t_ns)} (two publishers '
                                         f'commanding it?); the first command is kept')
            elif got is not None:
                got[name] = value
        if got is None or len(got) < len(self._plane_of):
            return None
        del self._pending[t_ns]
        for t in [t for t in self._pending if t < t_ns]:
            self._give_up(t, self._pending.pop(t))
        self._remember(t_ns, True)
        return got

    def _give_up(self, t_ns: int, got: Mapping[str, float]) -> None:
        missing = [f'{j} ({p})' for j, p in self._plane_of.items() if j not in got]
        self._fault('incomplete', f'{_s(t_ns)} never got all its parts (no command for '
                                  f'{", ".join(missing)}) before a later step was complete')
        self._remember(t_ns, False)

    def _remember(self, t_ns: int, answered: bool) -> None:
        self._done[t_ns] = answered
        self._newest = max(self._newest, t_ns)
        if len(self._done) > REMEMBERED:
            del self._done[next(iter(self._done))]


def nan_if_missing(command: Sequence[float] | None, index: Mapping[str, int], names: Sequence[str]) -> list[float]:
    """The values of joints ``names`` of a parsed ``command`` (None: invalid), NaN for every joint
    of an invalid command or one the vehicle does not have."""
    return [command[index[n]] if command is not None and n in index else math.nan for n in names]
