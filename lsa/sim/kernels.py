"""Compiled helpers shared by the batched engines (``lsa.sim.batch``, ``lsa.sim.engine``).

numba's on-disk cache does not notice an edit here in the engines that call these helpers; the
cache folder's name hashes this module with the engines (``lsa.sim.cache``), so an edit here
starts a new, empty folder.
"""

from __future__ import annotations

import math
import types

import numba as nb
import numpy as np

from lsa.sim import cache
from lsa.sim.participants import MODES

cache.announce()  # the one line saying the engines compile here, when the shared cache cannot serve them

TINY = float(np.finfo(float).tiny)
PUSH, RELEASE, CORRECT = (MODES.index(m) for m in ("push", "release", "correct"))


@nb.njit(cache=True)
def log_z_work(axes):
    """Scratch for ``log_z_kernel`` over the action set ``axes``."""
    return np.empty((3, axes.shape[1]))


def serial_and_parallel(loop):
    """``loop`` (a ``prange`` loop over trials) compiled twice: {True: over all cores, False: on one thread}.

    numba names a function's cache file by its qualified name and line, not by its options, so two
    dispatchers of one function would share it and the second to load would run the first's code
    (a "serial" loop on every core, or the reverse). The serial twin is the same code under its own name.
    """
    serial = types.FunctionType(loop.__code__, loop.__globals__, loop.__name__ + "_serial", loop.__defaults__,
                                loop.__closure__)
    serial.__qualname__ = loop.__qualname__ + "_serial"
    return {True: nb.njit(cache=True, parallel=True)(loop), False: nb.njit(cache=True)(serial)}


def action_axes(actions: np.ndarray) -> np.ndarray:
    """An action set (n, D) as ``log_z_kernel`` reads it: one contiguous row per axis, (D, n)."""
    return np.ascontiguousarray(np.asarray(actions, dtype=float).T)


@nb.njit(cache=True)
def catmull_rom_kernel(table, x):
    """Catmull-Rom through table[i-1..i+2] at fractional index x (``LogZTable``'s interpolation)."""
    i = min(max(int(x), 1), table.shape[0] - 3)
    return _catmull_rom(table[i - 1], table[i], table[i + 1], table[i + 2], x - i)


@nb.njit(cache=True)
def _catmull_rom(p0, p1, p2, p3, t):
    return p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)))


@nb.njit(cache=True)
def _direction_slice(plane, j, k, ty, tz):
    """Catmull-Rom over the polar angle of Catmull-Rom over the azimuth, in one w-slice."""
    rows = plane[j - 1], plane[j], plane[j + 1], plane[j + 2]
    return _catmull_rom(_catmull_rom(rows[0][k - 1], rows[0][k], rows[0][k + 1], rows[0][k + 2], tz),
                        _catmull_rom(rows[1][k - 1], rows[1][k], rows[1][k + 1], rows[1][k + 2], tz),
                        _catmull_rom(rows[2][k - 1], rows[2][k], rows[2][k + 1], rows[2][k + 2], tz),
                        _catmull_rom(rows[3][k - 1], rows[3][k], rows[3][k + 1], rows[3][k + 2], tz), ty)


@nb.njit(cache=True)
def direction_kernel(directions, a_step, angle_step, w, ux, uy, uz):
    """Tricubic Catmull-Rom in ``LogZTable3D``'s direction table at w = 1/d and the unit vector u:
    polar angle and azimuth of u, each table axis padded by two steps (so no index wraps)."""
    x = w / a_step
    i = min(max(int(x), 1), directions.shape[0] - 3)
    y = math.acos(min(max(uz, -1.0), 1.0)) / angle_step + 2.0
    azimuth = math.atan2(uy, ux)
    z = (azimuth + 2.0 * math.pi if azimuth < 0.0 else azimuth) / angle_step + 2.0
    j, k = int(y), int(z)
    ty, tz = y - j, z - k
    return _catmull_rom(_direction_slice(directions[i - 1], j, k, ty, tz), _direction_slice(directions[i], j, k, ty, tz),
                        _direction_slice(directions[i + 1], j, k, ty, tz),
                        _direction_slice(directions[i + 2], j, k, ty, tz), x - i)


@nb.njit(cache=True)
def progress_kernel(dot, speed, before, dt, lambda_e):
    """Eq. 5 from a·(θ − s), ‖a‖ and ‖θ − s‖, which callers compute in their own form (2D scalars, or
    D-vectors). Mirrors ``lsa.core.model.UserModel.reward_kernel`` (the same stable form of the progress)."""
    gain = 2.0 * dt * dot - (dt * speed) ** 2
    after = math.sqrt(max(before * before - gain, 0.0))
    return gain / max(before + after, TINY) - lambda_e * speed


@nb.njit(cache=True)
def reward_kernel(a, speed, s, g, before, dt, lambda_e):
    """Eq. 5 for one action and goal in D dimensions, given ‖a‖ and ‖θ − s‖.
    Mirrors ``lsa.core.model.UserModel.reward_kernel`` (through ``progress_kernel``)."""
    dot = 0.0
    for d in range(a.shape[0]):
        dot += a[d] * (g[d] - s[d])
    return progress_kernel(dot, speed, before, dt, lambda_e)


# exp by range reduction, y = k ln 2 + r with |r| <= ln 2 / 2 (ln 2 split in two so k ln 2 is exact), and
# Taylor to r^13 (remainder below 2e-16 of the result): arithmetic only, so the compiler vectorises it.
LN2_HI, LN2_LO = 6.93147180369123816490e-01, 1.90821492927058770002e-10
LOG2E = 1.44269504088896338700e+00
EXP_FLOOR = -708.0  # below it 2^k is no longer a normal double; such terms are under e^-708 of the largest
_C = tuple(1.0 / math.factorial(i) for i in range(14))


@nb.njit(cache=True)
def exp_kernel(y, shift, mantissa, bits):
    """exp(y − shift) for y <= shift as mantissa·2^k: ``mantissa`` gets exp(r) and ``bits`` the float64 bits
    of 2^k, so ``mantissa * bits.view(np.float64)`` is the exponential within 2.3e-16 relative
    (``tests/test_kernels.py``) down to EXP_FLOOR (less is taken as EXP_FLOOR). Mirrors ``numpy.exp``;
    vectorised over y."""
    for j in range(y.shape[0]):
        v = max(y[j] - shift, EXP_FLOOR)
        k = math.floor(v * LOG2E + 0.5)
        r = (v - k * LN2_HI) - k * LN2_LO
        p = _C[13]
        for i in range(12, -1, -1):  # Horner; the compiler unrolls it
            p = p * r + _C[i]
        mantissa[j] = p
        bits[j] = (np.int64(k) + 1023) << 52


@nb.njit(cache=True)
def log_z_kernel(s, g, before, axes, speeds, norm_, dt, lambda_e, work):
    """Eq. 4's log Z(s, θ) for one goal at ‖θ − s‖ = ``before``, in D = 2 or 3 dimensions.
    Mirrors ``lsa.core.model.UserModel.log_normaliser_kernel``: read from ``norm_``'s table at and beyond
    its ``d_exact`` (2D, ``lsa.sim.batch.LogZTable``), else the log-sum-exp over the action set, whose
    coordinates ``axes`` (D, n) are stored one axis per row so that the passes below vectorise.
    ``work``: scratch of shape (3, n) (``log_z_work``), the caller's, so that threads allocate nothing."""
    beta_r, table, w_step, d_exact, directions, a_step, angle_step = norm_
    if before >= d_exact:
        value = catmull_rom_kernel(table, 1.0 / before / w_step)
        if angle_step > 0.0:  # 3D (lsa.sim.batch.LogZTable3D): what the direction of θ − s adds
            value += direction_kernel(directions, a_step, angle_step, 1.0 / before, (g[0] - s[0]) / before,
                                      (g[1] - s[1]) / before, (g[2] - s[2]) / before)
        return value
    n = speeds.shape[0]
    x = work[0]
    rx, ry = g[0] - s[0], g[1] - s[1]
    ax, ay = axes[0], axes[1]
    if s.shape[0] == 3:
        rz, az = g[2] - s[2], axes[2]
        for j in range(n):  # Eq. 5 (progress_kernel, with a·(θ − s) summed in the same order)
            speed = speeds[j]
            gain = 2.0 * dt * (ax[j] * rx + ay[j] * ry + az[j] * rz) - (dt * speed) ** 2
            after = math.sqrt(max(before * before - gain, 0.0))
            x[j] = beta_r * (gain / max(before + after, TINY) - lambda_e * speed)
    else:
        for j in range(n):
            speed = speeds[j]
            gain = 2.0 * dt * (ax[j] * rx + ay[j] * ry) - (dt * speed) ** 2
            after = math.sqrt(max(before * before - gain, 0.0))
            x[j] = beta_r * (gain / max(before + after, TINY) - lambda_e * speed)
    m = x[0]
    for j in range(1, n):
        if x[j] > m:
            m = x[j]
    mantissa, scale = work[1], work[2]  # not x again: an output aliasing the input stops vectorising
    exp_kernel(x, m, mantissa, scale.view(np.int64))
    # four running sums in a fixed order: the same bits on any vector width
    a0 = a1 = a2 = a3 = 0.0
    j = 0
    while j + 4 <= n:
        a0 += mantissa[j] * scale[j]
        a1 += mantissa[j + 1] * scale[j + 1]
        a2 += mantissa[j + 2] * scale[j + 2]
        a3 += mantissa[j + 3] * scale[j + 3]
        j += 4
    for i in range(j, n):
        a0 += mantissa[i] * scale[i]
    return m + math.log((a0 + a1) + (a2 + a3))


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


@nb.njit(cache=True)
def decide_kernel(o, aim, release_conf, correct_conf):
    """The simulated participant's mode (an index of ``MODES``) toward goal ``aim`` from its belief ``o``
    about the robot. Mirrors ``lsa.sim.participants.SimulatedParticipant.decide``."""
    rival = o[rival_kernel(o, aim)]
    return CORRECT if rival >= correct_conf else RELEASE if o[aim] >= release_conf else PUSH


@nb.njit(cache=True)
def rival_kernel(o, aim):
    """The goal other than ``aim`` the participant believes most (the first such): the one a correcting
    participant steers away from (``SimulatedParticipant.stick``)."""
    wrong, top = 0, -math.inf
    for g in range(o.shape[0]):
        x = -1.0 if g == aim else o[g]
        if x > top:
            wrong, top = g, x
    return wrong
