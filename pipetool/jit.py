"""numba, started lean: every module with kernels imports numba from here.

numba loads all its typing registries on the first kernel it compiles or loads from its cache, and one of
them imports scipy.linalg (about 0.15 s, a fifth of `pipetool route`'s start-up) only to learn whether BLAS
is there, for np.convolve and np.correlate, which pipetool's kernels never call. Here the registries are
loaded once with that probe answered "no"; scipy.linalg stays importable, and np.dot and numba's linalg
still find BLAS themselves when some other code compiles them.
"""

from __future__ import annotations

import sys

import numba

_PROBE = "scipy.linalg.cython_blas"


def _start() -> None:
    if "scipy.linalg" in sys.modules:  # already paid for: nothing to save
        return
    from numba.core.registry import cpu_target

    sys.modules[_PROBE] = None  # type: ignore[assignment]  # `import` of it raises ImportError
    try:
        cpu_target.target_context.refresh()
    finally:
        if sys.modules.get(_PROBE, 0) is None:
            del sys.modules[_PROBE]


_start()

__all__ = ["numba"]
