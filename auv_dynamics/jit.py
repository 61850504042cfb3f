"""The one switch for the plant's compiled kernels: numba's ``njit`` where numba is installed and
enabled, the plain function otherwise.

The hot kernels (the NPS AUV II right-hand side and its RK4 step loop, the servos, the wave loads)
are written once, in the subset of Python that numba compiles; the same source runs interpreted
when numba is absent or ``NUMBA_DISABLE_JIT=1``. Compiled without fastmath: no reassociation and no
contraction into fused multiply-adds, so the compiled code performs the same IEEE operations in
the same order as the interpreter and calls the same elementary functions (libm's, or
``auv_dynamics.vecmath``'s), and the two agree to rounding. ``error_model='numpy'``: a division
by zero gives ±inf or NaN, as numpy does (the plant's divergence check then stops the run),
instead of a check per division.

Compiled code is cached (``cache=True``), so a node process or a campaign worker loads the machine
code instead of recompiling: in the package's ``__pycache__`` (or under ``NUMBA_CACHE_DIR``, or
numba's user-wide cache directory when neither is writable). numba stamps a cached function with
its own source file only, but a kernel inlines the kernels it calls from other modules; here every
kernel's stamp is the hash of all the package's modules, so any change to one recompiles them all.

Starting numba costs a process about 0.3 s at its first compiled call. ``interpreted`` gives a
kernel's source run by the interpreter, the kernels it calls included, for one-off evaluations
(the vehicle check every node of a graph runs when it loads its scenario) in processes that run
no plant and so never start numba.
"""

from __future__ import annotations

import hashlib
import os
import types
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar, cast

try:
    import numba
    from numba.core import caching
    from numba.core.registry import CPUDispatcher
    from numba.misc.appdirs import AppDirs
except ImportError:   # the kernels then run as plain Python
    numba = None

F = TypeVar('F', bound=Callable[..., Any])

_PACKAGE = Path(__file__).resolve().parent
#: whether the kernels run compiled (numba installed and not disabled by NUMBA_DISABLE_JIT)
COMPILED = numba is not None and not numba.config.DISABLE_JIT


def _package_stamp() -> str:
    """sha256 of every module of the package, in name order."""
    digest = hashlib.sha256()
    for path in sorted(_PACKAGE.glob('*.py')):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


if COMPILED:
    class _PackageCacheLocator(caching.InTreeCacheLocator):
        """Caches this package's kernels, stamped with the whole package's source hash."""

        _stamp = _package_stamp()
        _cache_path: str

        def __init__(self, py_func: Callable[..., Any], py_file: str) -> None:
            super().__init__(py_func, py_file)
            subpath = self.get_suitable_cache_subpath(py_file)
            candidates = [os.path.join(numba.config.CACHE_DIR, subpath)] if numba.config.CACHE_DIR else []
            candidates += [self._cache_path,
                           os.path.join(AppDirs(appname='numba', appauthor=False).user_cache_dir, subpath)]
            self._candidates = candidates

        def ensure_cache_path(self) -> None:
            """Take the first writable candidate directory (OSError when none is)."""
            for path in self._candidates:
                self._cache_path = path
                try:
                    super().ensure_cache_path()
                except OSError:
                    continue
                return
            raise OSError(f'no writable numba cache directory among {self._candidates}')

        def get_source_stamp(self) -> str:
            return self._stamp

        @classmethod
        def from_function(cls, py_func: Callable[..., Any], py_file: str) -> _PackageCacheLocator | None:
            if Path(py_file).resolve().parent != _PACKAGE:
                return None
            located: _PackageCacheLocator | None = super().from_function(py_func, py_file)
            return located

    caching.CacheImpl._locator_classes.insert(0, _PackageCacheLocator)


def njit(fn: F) -> F:
    """``fn`` compiled in nopython mode (cached, no fastmath), or ``fn`` itself without numba."""
    if not COMPILED:
        return fn
    return cast(F, numba.njit(cache=True, error_model='numpy')(fn))


_INTERPRETED: dict[Any, Callable[..., Any]] = {}


def interpreted(fn: F) -> F:
    """The kernel ``fn`` run by the interpreter: its Python source, with the kernels it calls
    replaced by theirs (the same operations as compiled, so the same results)."""
    if not COMPILED:
        return fn
    clone = _INTERPRETED.get(fn)
    if clone is None:
        py = cast(Any, fn).py_func   # the Dispatcher's Python function
        namespace = dict(py.__globals__)
        clone = _INTERPRETED[fn] = types.FunctionType(py.__code__, namespace, py.__name__, py.__defaults__,
                                                      py.__closure__)
        for name, value in namespace.items():   # after registering: a module's kernels call each other
            if isinstance(value, CPUDispatcher):
                namespace[name] = interpreted(value)
    return cast(F, clone)
