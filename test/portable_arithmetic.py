"""One arithmetic on every x86-64 machine, so that a fixture recorded on one holds bit for bit on
another: OpenBLAS's kernels (the controllers' designs go through LAPACK) and numpy's SIMD loops
are chosen by the CPU at load time, and round differently on AVX-512, AVX2 and older cores. The
tests pin both to the portable baseline. Import this before anything imports numpy."""

from __future__ import annotations

import os
import platform
import sys

if platform.machine() in ('x86_64', 'AMD64'):
    if 'numpy' in sys.modules:
        raise RuntimeError('portable_arithmetic must be imported before numpy')
    os.environ['OPENBLAS_CORETYPE'] = 'Prescott'
    os.environ['NPY_DISABLE_CPU_FEATURES'] = 'X86_V3 X86_V4 AVX512_ICL AVX512_SPR'
