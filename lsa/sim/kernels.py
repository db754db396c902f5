"""Compiled helpers shared by the batched engines (``lsa.sim.batch``, ``lsa.sim.engine``)."""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from lsa.sim.participants import MODES

TINY = float(np.finfo(float).tiny)
PUSH, RELEASE, CORRECT = (MODES.index(m) for m in ("push", "release", "correct"))


@nb.njit(cache=True)
def catmull_rom_kernel(table, x):
    """Catmull-Rom through table[i-1..i+2] at fractional index x (``LogZTable``'s interpolation)."""
    i = min(max(int(x), 1), table.shape[0] - 3)
    t = x - i
    p0, p1, p2, p3 = table[i - 1], table[i], table[i + 1], table[i + 2]
    return p1 + 0.5 * t * (p2 - p0 + t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)))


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


@nb.njit(cache=True)
def log_z_kernel(s, g, before, actions, speeds, norm_, dt, lambda_e):
    """Eq. 4's log Z(s, θ) for one goal at ‖θ − s‖ = ``before``, in D dimensions.
    Mirrors ``lsa.core.model.UserModel.log_normaliser_kernel``: read from ``norm_``'s table at and beyond
    its ``d_exact`` (2D, ``lsa.sim.batch.LogZTable``), else a streaming logsumexp over the action set."""
    beta_r, table, w_step, d_exact = norm_
    if before >= d_exact:
        return catmull_rom_kernel(table, 1.0 / before / w_step)
    m, acc = -math.inf, 0.0
    for j in range(actions.shape[0]):
        dot = 0.0  # a_j·(θ − s), indexed in place: a row view per action costs more than the sum
        for d in range(s.shape[0]):
            dot += actions[j, d] * (g[d] - s[d])
        x = beta_r * progress_kernel(dot, speeds[j], before, dt, lambda_e)
        if x > m:
            acc, m = acc * math.exp(m - x) + 1.0, x
        else:
            acc += math.exp(x - m)
    return m + math.log(acc)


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
