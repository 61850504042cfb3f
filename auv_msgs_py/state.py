"""The contract's 6-DOF view of a vehicle's state: x = [u v w p q r N E D φ θ ψ].

ν = (u, v, w, p, q, r) is the body velocity (FRD, m/s and rad/s), η = (N, E, D, φ, θ, ψ) the
position (NED, m) and the zyx Euler angles (rad) — Fossen 2021 §2.2, in the ν-then-η order of
Healey & Lienard 1993. Every model class maps its own state to this view (a 3-DOF model fills
w, p, q, φ and θ with zeros), and every core reads the view through these names, never by a bare
index. Indexing with a member costs an attribute lookup: code that runs every step binds the
members it needs to module constants (``_YAW = View.YAW``) or unpacks the view whole.
"""

from __future__ import annotations

from enum import IntEnum


class View(IntEnum):
    """Index of each quantity in the 6-DOF view."""

    U = 0        # surge velocity, m/s
    V = 1        # sway velocity, m/s
    W = 2        # heave velocity, m/s
    P = 3        # roll rate, rad/s
    Q = 4        # pitch rate, rad/s
    R = 5        # yaw rate, rad/s
    NORTH = 6    # m
    EAST = 7     # m
    DOWN = 8     # depth, m
    ROLL = 9     # φ, rad
    PITCH = 10   # θ, rad
    YAW = 11     # ψ, rad (NED heading)


#: the view's length
SIZE = len(View)
#: names of the view's entries, in order
NAMES: tuple[str, ...] = tuple(m.name.lower() for m in View)
#: slices of the view: the body velocity ν, the pose η, its position and its horizontal position
NU = slice(View.U, View.R + 1)
ETA = slice(View.NORTH, View.YAW + 1)
POSITION = slice(View.NORTH, View.DOWN + 1)
HORIZONTAL = slice(View.NORTH, View.EAST + 1)
