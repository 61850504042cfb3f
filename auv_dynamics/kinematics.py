"""Rigid-body kinematics in the marine convention: NED world, FRD body, zyx Euler angles.

Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control* (2nd ed., 2021):
rotation matrix R(Θ) eq. (2.18), Euler-rate matrix T(Θ) eq. (2.41), and the 6-DOF
kinematic equation η̇ = J(η) ν eq. (2.53). Written with scalar ``math`` calls: for
3-vectors numpy's per-call overhead is larger than the arithmetic; ``compiled_rotation_matrix``
is the same function compiled (``auv_dynamics.jit``), for the plant's kernels.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from auv_dynamics.jit import njit

Vector3 = tuple[float, float, float]
Matrix3 = tuple[Vector3, Vector3, Vector3]


def matrix3(rows: Sequence[Sequence[float]]) -> Matrix3:
    """A 3×3 matrix (a list, an array) as three rows of three floats, as the kernels take it."""
    (a, b, c), (d, e, f), (g, h, i) = rows
    return (float(a), float(b), float(c)), (float(d), float(e), float(f)), (float(g), float(h), float(i))


def rotation_matrix(phi: float, theta: float, psi: float) -> Matrix3:
    """R_b^n(Θ): body FRD → world NED rotation, Fossen (2021) eq. (2.18), as rows."""
    cphi, sphi = math.cos(phi), math.sin(phi)
    cth, sth = math.cos(theta), math.sin(theta)
    cpsi, spsi = math.cos(psi), math.sin(psi)
    return (
        (cpsi * cth, -spsi * cphi + cpsi * sth * sphi, spsi * sphi + cpsi * cphi * sth),
        (spsi * cth, cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi),
        (-sth, cth * sphi, cth * cphi),
    )


compiled_rotation_matrix = njit(rotation_matrix)
