"""The numba build of the fixed-time law (``fixed-time-ftc``, implementation ``numba``).

The law is written once, in controllers/_ftc_law.py. This module compiles each of its functions
marked ``kernel`` (``_ftc_law.KERNEL_FUNCTIONS``) with ``numba.njit(cache=True, nogil=True)``: each is a
copy of the law's function (the same code object) whose globals are the law module's, except that
the kernel's functions are their compiled dispatchers, so that a compiled function calls compiled
callees. numba keys its on-disk cache on the file of the code, controllers/_ftc_law.py (``cache=True``:
later processes load the machine code from ``controllers/__pycache__``; flightsim/precompile.py fills
it ahead of a first run). Importing this module imports numba; compilation happens at the first call.

Everything else of the law's module (the layout's packers, ``TEL_KEYS``, ``ERR_NAMES``, ...) is
re-exported as it is.
"""

from __future__ import annotations

import types

import numba

from flightsim.controllers import _ftc_law

_jit = numba.njit(cache=True, nogil=True)
#: the compiled build's globals: the law module's, with every kernel function replaced by its dispatcher
_GLOBALS = dict(vars(_ftc_law))
for _name in _ftc_law.KERNEL_FUNCTIONS:
    _f = getattr(_ftc_law, _name)
    _g = types.FunctionType(_f.__code__, _GLOBALS, _name, _f.__defaults__, _f.__closure__)
    _g.__qualname__, _g.__doc__ = _f.__qualname__, _f.__doc__
    _GLOBALS[_name] = _jit(_g)
del _name, _f, _g
globals().update({k: v for k, v in _GLOBALS.items() if not k.startswith("__")})
