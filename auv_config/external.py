"""``external:`` — nodes of the graph that are the user's own processes, in any language.

```yaml
external:
  heading_controller: [python3, my_heading.py]   # an argv list, or one string split as a shell would
  navigator: null                                # started by hand: the launcher says how, then waits
```

Any kind of the node-kind table (``auv_msgs_py.node_kinds``) that the scenario's graph has may be
external, except the plant, which owns the simulation. The launcher then starts no node of its
own of that kind: it starts the command (with the run's environment and ROS parameters, and
supervises it as its own nodes) or, for ``null``, prints the domain and a ready-to-paste command
line and waits for the node within the start-up timeout. The CLI's ``--external KIND[=COMMAND]``
is the same as ``--set external.KIND=COMMAND``.
"""

from __future__ import annotations

import json
import shlex
from collections.abc import Sequence

from auv_config.fields import Fields, shown

#: the kind that is never external: it owns /clock and the simulation
OWNER = 'plant'


def parse_external(f: Fields, nodes: Sequence[str]) -> dict[str, tuple[str, ...] | None]:
    """The ``external`` section: kind → its command line (None: started by hand)."""
    if not f.has('external'):
        return {}
    ef = f.sub('external')
    out: dict[str, tuple[str, ...] | None] = {}
    for kind, command in ef.data.items():
        if kind == OWNER:
            raise ef.error(OWNER, 'cannot be external: it owns the simulation and /clock')
        if kind not in nodes:
            others = ', '.join(n for n in nodes if n != OWNER)
            raise ef.error(str(kind), f'is not a node of this graph; external may name {others}')
        out[kind] = _command(ef, kind, command)
    return out


def _command(ef: Fields, kind: str, command: object) -> tuple[str, ...] | None:
    if command is None:
        return None
    if isinstance(command, str):
        try:
            argv = shlex.split(command)
        except ValueError as exc:
            raise ef.error(kind, f'cannot be split into a command line ({exc}): {shown(command)}') from exc
    elif isinstance(command, list) and all(isinstance(a, str) for a in command):
        argv = list(command)
    else:
        argv = []
    if not argv or not all(argv):
        raise ef.error(kind, 'must be a command line (a non-empty list of strings, or one string), or null to '
                             f'start the node by hand; got {shown(command)}')
    return tuple(argv)


def external_set(option: str) -> str:
    """``--external KIND[=COMMAND]`` as the ``--set`` it stands for."""
    kind, sep, command = option.partition('=')
    return f'external.{kind.strip()}={json.dumps(command) if sep else "null"}'
