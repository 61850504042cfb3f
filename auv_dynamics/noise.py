"""Seeded standard-normal draws for per-step use, without numpy's per-call overhead.

Drawing three normals from a ``numpy.random.Generator`` costs microseconds, most of it call
overhead; a stream draws a block at once and hands out Python floats. The sequence depends
only on the generator's seed, so the same seed gives the same draws.
"""

from __future__ import annotations

import numpy as np

_BLOCK = 4096


class GaussianStream:
    """Standard-normal variates from one generator, drawn in blocks."""

    __slots__ = ('_block', '_i', '_rng')

    def __init__(self, rng: np.random.Generator) -> None:
        self._rng = rng
        self._block: list[float] = []
        self._i = 0

    def take(self, n: int) -> list[float]:
        """The next ``n`` draws."""
        i = self._i
        if i + n > len(self._block):
            self._block = self._block[i:] + self._rng.standard_normal(max(_BLOCK, n)).tolist()
            i = 0
        self._i = i + n
        return self._block[i:i + n]
