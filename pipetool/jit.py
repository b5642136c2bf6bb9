"""numba, started lean: every module with kernels imports numba from here.

Loading a kernel from numba's cache starts with a refresh of the target context: numba imports and installs
all its typing and lowering registries (numba.np.*, numba.cpython.*, and scipy.linalg to probe for BLAS), about
0.2-0.3 s, a fifth of `pipetool route`'s start-up. A cached kernel is machine code with its signature; rebuilding
it needs none of those registries, only numba's runtime started. So here a cache load skips the refresh, and a cache miss is compiled as usual:
numba's compiler refreshes both contexts itself before it compiles (numba.core.compiler.CompilerBase). That
refresh answers "no BLAS" to the probe, which pipetool's kernels never use (np.convolve and np.correlate need
it); scipy.linalg stays importable, and np.dot and numba's linalg still find BLAS when some other code compiles
them.
"""

from __future__ import annotations

import sys

import numba
from numba.core import caching
from numba.core.registry import cpu_target
from numba.core.runtime import rtsys

_PROBE = "scipy.linalg.cython_blas"


def _load_overload(self, sig, target_context):
    """numba's Cache.load_overload without its refresh of `target_context` (see the module's docstring), but
    with the one step of that refresh that cached code needs: numba's runtime (NRT: allocation, reference
    counts), which the refresh would start before the first kernel runs."""
    rtsys.initialize(target_context)
    with self._guard_against_spurious_io_errors():
        return self._load_overload(sig, target_context)


def _lean_refresh(refresh):
    def wrapped(self) -> None:
        if "scipy.linalg" in sys.modules:  # already paid for: nothing to save
            return refresh(self)
        sys.modules[_PROBE] = None  # type: ignore[assignment]  # `import` of it raises ImportError
        try:
            refresh(self)
        finally:
            if sys.modules.get(_PROBE, 0) is None:
                del sys.modules[_PROBE]

    return wrapped


def _start() -> None:
    caching.Cache.load_overload = _load_overload
    context = type(cpu_target.target_context)
    context.refresh = _lean_refresh(context.refresh)


_start()

__all__ = ["numba"]
