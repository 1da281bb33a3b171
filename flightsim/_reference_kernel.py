"""The reference prefilter of flightsim.reference for a block of ticks, compiled with numba.

:func:`reference_block` evaluates :meth:`flightsim.reference.PiecewiseReference.__call__` at the
times ``(k0 + i) dt`` of ``n`` consecutive ticks into the rows of ``out``, with the same operations
in the same order (the same closed forms, ``math.exp``, no fast-math), so every float is the same as
the Python method's; tests/test_log_rows.py (``test_reference_block_is_the_reference_at_every_tick``)
compares them over the shipped scenarios. The loop calls it once per block of ticks
(flightsim.sim, ``_Tick.reference_at``); the Python method's cost is in docs/performance.md.

Importing this module imports numba; compilation happens at the first call (``cache=True``: later
processes load it from __pycache__).
"""

from __future__ import annotations

import math

import numba
import numpy as np

#: the columns of a row of :func:`reference_block`: the value, its first and second derivative of the
#: 4 channels (V, phi, theta, psi), then the step value: REFERENCE_FIELDS' order
ROW_SIZE = 16


@numba.njit(cache=True, nogil=True)
def reference_block(
    t0: np.ndarray,
    first: np.ndarray,
    chan: np.ndarray,
    d: np.ndarray,
    wn: np.ndarray,
    rate: np.ndarray,
    initial: np.ndarray,
    times: np.ndarray,
    values: np.ndarray,
    k0: int,
    n: int,
    dt: float,
    out: np.ndarray,
) -> None:
    """Rows ``out[i]`` = the reference at t = (k0 + i) dt, i < n.

    Step s starts at ``t0[s]`` and moves the terms ``first[s] <= j < first[s + 1]``: channel
    ``chan[j]`` by ``d[j]`` with natural frequency ``wn[j]`` (rad/s) and rate limit ``rate[j]``
    (<= 0: none). ``initial`` is the prefilter's start (4 channels), ``times``/``values`` the segments
    (start s, value per channel) for the step value."""
    n_steps = t0.shape[0]
    n_seg = times.shape[0]
    x = np.empty(4)
    xd = np.empty(4)
    xdd = np.empty(4)
    for i in range(n):
        t = (k0 + i) * dt
        for c in range(4):
            x[c] = initial[c]
            xd[c] = 0.0
            xdd[c] = 0.0
        for s in range(n_steps):
            tau = t - t0[s]
            if tau < 0.0:
                break
            for j in range(first[s], first[s + 1]):
                c = chan[j]
                dc = d[j]
                w = wn[j]
                R = rate[j]
                if R <= 0.0:
                    e = math.exp(-w * tau)
                    x[c] += dc * (1.0 - (1.0 + w * tau) * e)
                    xd[c] += dc * w * w * tau * e
                    xdd[c] += dc * w * w * (1.0 - w * tau) * e
                    continue
                slope = math.copysign(R, dc)
                T = abs(dc) / R
                for h in range(2):
                    if h == 0:
                        sgn, tt = 1.0, tau
                    else:
                        sgn, tt = -1.0, tau - T
                    if tt < 0.0:
                        continue
                    e = math.exp(-w * tt)
                    x[c] += sgn * slope * (tt - 2.0 / w + (tt + 2.0 / w) * e)
                    xd[c] += sgn * slope * (1.0 - (1.0 + w * tt) * e)
                    xdd[c] += sgn * slope * w * w * tt * e
        # the step value: segment bisect_left(times, t) - 1, the first one also at t = 0
        m = 0
        while m < n_seg and times[m] < t:
            m += 1
        k = m - 1
        if k < 0:
            k = 0
        for c in range(4):
            out[i, c] = x[c]
            out[i, 4 + c] = xd[c]
            out[i, 8 + c] = xdd[c]
            out[i, 12 + c] = values[k, c]
