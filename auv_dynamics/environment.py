"""The water and the external load at a state: what the plant integrates against.

At a state (its 6-DOF view [u v w p q r N E D φ θ ψ]) and time t: the water's velocity at the
hull — the current (NED, held over a control period) plus, in waves, the particles' velocity
(``auv_dynamics.wave_loads``) — the external load on the body — the waves' τ_w plus a prescribed
disturbance τ_e (``auv_dynamics.disturbance``) — and the hull's wetted fraction (1 without waves).
One compiled kernel (``auv_dynamics.jit``), called by the plant's Python path and inside the
compiled step loops of the model kernels; an absent sea or disturbance is an empty array.
"""

from __future__ import annotations

import numpy as np

from auv_dynamics.disturbance import disturbance_body
from auv_dynamics.jit import njit
from auv_dynamics.kinematics import compiled_rotation_matrix
from auv_dynamics.wave_loads import hull_forcing
from auv_msgs_py.state import View

#: the water's velocity (NED, m/s), the external load [X Y Z K M N] (body, N and N·m) and the
#: hull's wetted fraction
Environment = tuple[float, float, float, float, float, float, float, float, float, float]
#: what the kernel takes for no waves (``WaveField.components`` with no component, no hull) and no disturbance
NO_WAVES = np.zeros((7, 0))
NOTHING = np.zeros(0)
#: the view's entries the kernel reads, as plain ints (constants to numba)
_U, _V, _W, _NORTH, _EAST, _DOWN, _ROLL, _PITCH, _YAW = map(int, (View.U, View.V, View.W, View.NORTH, View.EAST,
                                                                    View.DOWN, View.ROLL, View.PITCH, View.YAW))


@njit
def water_and_load(view: np.ndarray, t: float, current: tuple[float, float, float], components: np.ndarray,
                   hull: np.ndarray, disturbance: np.ndarray) -> Environment:
    """The environment at the 6-DOF ``view`` at time t: the current ``current`` (NED), the sea of
    ``components`` acting on ``hull`` (``WaveField.components``, ``HullInWaves.params``) and the
    disturbance ``disturbance`` (``Disturbance.array``)."""
    rot = compiled_rotation_matrix(view[_ROLL], view[_PITCH], view[_YAW])
    wn, we, wd = current
    x = y = z = k = m = n = 0.0
    wetted = 1.0
    if components.shape[1] > 0:
        u, v, w = view[_U], view[_V], view[_W]
        (r00, r01, r02), (r10, r11, r12), (r20, r21, r22) = rot
        f = hull_forcing(view[_NORTH], view[_EAST], view[_DOWN], rot, r00 * u + r01 * v + r02 * w,
                         r10 * u + r11 * v + r12 * w, r20 * u + r21 * v + r22 * w, t, components, hull)
        wn, we, wd = current[0] + f[0], current[1] + f[1], current[2] + f[2]
        x, y, z, k, m, n, wetted = f[3], f[4], f[5], f[6], f[7], f[8], f[9]
    if disturbance.size > 0:
        d = disturbance_body(t, rot, disturbance)
        x, y, z, k, m, n = x + d[0], y + d[1], z + d[2], k + d[3], m + d[4], n + d[5]
    return wn, we, wd, x, y, z, k, m, n, wetted
