"""Elementary functions of whole arrays in one vectorisable pass, for the wave kernel.

libm's ``sin``, ``cos`` and ``exp`` are calls the compiler cannot vectorise, and the wave loads
take one sine-cosine pair and one exponential per wave component, station and integration step —
most of their cost. These are the fdlibm algorithms (Sun Microsystems 1993; FreeBSD msun
``k_sin.c``, ``k_cos.c``, ``e_exp.c``) without branches, so that the compiler vectorises them:

* ``sincos``: Cody & Waite's (1980) reduction x = n π/2 + y with π/2 in two parts (the first of
  33 bits, so n·(π/2)₁ is exact for |n| < 2²⁰) and the tail of y carried, the minimax polynomials
  of ``__kernel_sin`` and ``__kernel_cos`` on [-π/4, π/4] (error below 2⁻⁵⁸ there), the quadrant
  n mod 4;
* ``exp``: x = k ln 2 + r (ln 2 in two parts), |r| ≤ ln 2 / 2, fdlibm's rational approximation
  of e^r (error below 2⁻⁵⁹), scaled by 2^k.

Each result lies within one unit in the last place of the correctly rounded value (tested
against ``math``) where the reduction is exact, |x| < 2²⁰ π/2 for the sine and cosine and
|x| ≤ 700 for the exponential; an array reaching beyond (or not finite) goes to ``math`` whole,
NaN for the sine and cosine of ±inf and inf for an exponential's overflow, as compiled code gives
them. The same operations run interpreted and compiled (``auv_dynamics.jit``), so the two agree
exactly.
"""

from __future__ import annotations

import math

import numpy as np

from auv_dynamics.jit import njit

#: |x| up to which the sine and cosine's two-part reduction is exact (n·(π/2)₁ needs at most 53 bits)
REDUCTION_LIMIT = 2.0**20 * math.pi / 2.0
#: |x| up to which ``exp`` stays within the normal numbers
EXP_LIMIT = 700.0
_TWO_OVER_PI = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00     # the first 33 bits of π/2
_PIO2_1T = 6.07710050650619224932e-11    # π/2 - _PIO2_1
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11
_INV_LN2 = 1.44269504088896338700e+00
_LN2_HI, _LN2_LO = 6.93147180369123816490e-01, 1.90821492927058770002e-10   # ln 2 = HI (32 bits) + LO
_P1, _P2, _P3 = 1.66666666666666019037e-01, -2.77777777770155933842e-03, 6.61375632143793436117e-05
_P4, _P5 = -1.65339022054652515390e-06, 4.13813679705723846039e-08
_EXP_OVERFLOW = math.log(np.finfo(float).max)
#: 2^k for the exponents of the normal numbers, k = -1022 … 1023 (index k + 1022)
_POW2 = np.ldexp(1.0, np.arange(-1022, 1024))


@njit
def sincos(x: np.ndarray, sin: np.ndarray, cos: np.ndarray) -> None:
    """sin x and cos x of every element of the 1-D array x, written to ``sin`` and ``cos``."""
    for i in range(x.size):
        if not abs(x[i]) <= REDUCTION_LIMIT:
            for j in range(x.size):
                finite = math.isfinite(x[j])
                sin[j] = math.sin(x[j]) if finite else math.nan
                cos[j] = math.cos(x[j]) if finite else math.nan
            return
    for i in range(x.size):
        n = math.floor(x[i] * _TWO_OVER_PI + 0.5)
        r = x[i] - n * _PIO2_1
        w = n * _PIO2_1T
        y = r - w                  # y + tail = x - n π/2
        tail = (r - y) - w
        z = y * y
        v = z * y
        zz = z * z
        s = y - ((z * (0.5 * tail - v * (_S2 + z * (_S3 + z * _S4) + z * zz * (_S5 + z * _S6))) - tail) - v * _S1)
        hz = 0.5 * z
        h = 1.0 - hz
        c = h + (((1.0 - h) - hz) + (z * (z * (_C1 + z * (_C2 + z * _C3)) + zz * zz * (_C4 + z * (_C5 + z * _C6)))
                                      - y * tail))
        quadrant = n - 4.0 * math.floor(0.25 * n)     # n mod 4
        sin_y, cos_y = (c, s) if n - 2.0 * math.floor(0.5 * n) == 1.0 else (s, c)
        sin[i] = -sin_y if quadrant >= 2.0 else sin_y
        cos[i] = -cos_y if 1.0 <= quadrant <= 2.0 else cos_y


@njit
def exp(x: np.ndarray, out: np.ndarray) -> None:
    """e^x of every element of the 1-D array x, written to ``out``."""
    for i in range(x.size):
        if not abs(x[i]) <= EXP_LIMIT:
            for j in range(x.size):
                out[j] = math.inf if x[j] > _EXP_OVERFLOW else math.exp(x[j])
            return
    for i in range(x.size):
        k = math.floor(x[i] * _INV_LN2 + 0.5)
        hi = x[i] - k * _LN2_HI      # exact: k has at most 11 bits, _LN2_HI 32
        lo = k * _LN2_LO
        r = hi - lo
        t = r * r
        c = r - t * (_P1 + t * (_P2 + t * (_P3 + t * (_P4 + t * _P5))))
        out[i] = (1.0 - ((lo - (r * c) / (2.0 - c)) - hi)) * _POW2[int(k) + 1022]
