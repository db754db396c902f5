"""Compiled helpers shared by the batched engines (``lsa.sim.batch``, ``lsa.sim.engine``)."""

from __future__ import annotations

import math

import numba as nb


@nb.njit(cache=True)
def catmull_rom_kernel(table, x):
    """Catmull-Rom through table[i-1..i+2] at fractional index x (``LogZTable``'s interpolation)."""
    i = min(max(int(x), 1), table.shape[0] - 3)
    t = x - i
    p0, p1, p2, p3 = table[i - 1], table[i], table[i + 1], table[i + 2]
    return p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)))


@nb.njit(cache=True)
def posterior_kernel(b, log_lik, floor):
    """Eq. 2. Mirrors ``lsa.core.model.update_belief_kernel`` (floor kind "mix"): b·π_H in log space,
    exponentiated against its largest term and divided by the sum, then the floor; in place
    (``log_lik`` is overwritten)."""
    n = b.shape[0]
    m = -math.inf
    for g in range(n):
        log_lik[g] += math.log(b[g]) if b[g] > 0 else -math.inf
        m = max(m, log_lik[g])
    acc = 0.0
    for g in range(n):
        log_lik[g] = math.exp(log_lik[g] - m)
        acc += log_lik[g]
    for g in range(n):
        b[g] = (1.0 - n * floor) * (log_lik[g] / acc) + floor


@nb.njit(cache=True)
def argmax_kernel(x):
    """``np.argmax``: the first largest."""
    best = 0
    for i in range(1, x.shape[0]):
        if x[i] > x[best]:
            best = i
    return best
