"""The compiled stages the engine (``lsa.sim.engine``) is built from, each named after the function it mirrors.

A stage does one function's arithmetic on one trial, unchecked and allocation-free (the caller's scratch):
the core's equations (``lsa.core``), the methods of ``lsa.sim.baselines``, the simulated participant
(``lsa.sim.participants``), the stick, the kinematic world and the suite's measures. Its docstring's first
line says ``Mirrors <the Python twin>``, with the equation when there is one; ``tests/sim/test_kernels.py``
checks that every twin named exists. Eq. 4's normaliser is ``lsa.stats.logz`` (the fit reads it too).
The stages are inlined where they are called (``inline="always"``), so the step compiles as one function
and runs as fast as the written-out steps it replaced (measured, benchmarks/README.md); results are the
same bits as before.

numba's on-disk cache does not notice an edit here in the engine that calls these stages; the cache
folder's name hashes this module with the engine (``lsa.sim.cache``), so an edit here starts a new,
empty folder.
"""

from __future__ import annotations

import math
import types

import numba as nb
import numpy as np

from lsa.sim import cache
from lsa.sim.behaviour import LAPSE, N_PATTERNS
from lsa.sim.participants import MODES
from lsa.stats.logz import log_z_kernel

cache.announce()  # the one line saying the engines compile here, when the shared cache cannot serve them

TINY = float(np.finfo(float).tiny)
PUSH, RELEASE, CORRECT = (MODES.index(m) for m in ("push", "release", "correct"))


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


# -- vectors ------------------------------------------------------------------------------------

@nb.njit(cache=True, inline="always")
def length_kernel(x):
    """‖x‖ of one vector. Mirrors lsa.core.model.norm."""
    acc = 0.0
    for d in range(x.shape[0]):
        acc += x[d] * x[d]
    return math.sqrt(acc)


@nb.njit(cache=True, inline="always")
def distance_kernel(x, y):
    """‖x − y‖. Mirrors numpy.linalg.norm (of x − y)."""
    acc = 0.0
    for d in range(x.shape[0]):
        acc += (x[d] - y[d]) ** 2
    return math.sqrt(acc)


@nb.njit(cache=True, inline="always")
def unit_kernel(v, out):
    """v / ‖v‖ into ``out``. Mirrors lsa.sim.participants.unit (at least 1e-12 below)."""
    r = max(length_kernel(v), 1e-12)
    for d in range(v.shape[0]):
        out[d] = v[d] / r


@nb.njit(cache=True, inline="always")
def argmax_kernel(x):
    """Mirrors numpy.argmax: the first largest."""
    best = 0
    for i in range(1, x.shape[0]):
        if x[i] > x[best]:
            best = i
    return best


@nb.njit(cache=True, inline="always")
def offsets_kernel(goals, s, rel):
    """θ − s for every goal, one row per axis (D, G): the form the goal loops below vectorise over.
    Mirrors numpy.subtract (``(goals - s).T``)."""
    for g in range(goals.shape[0]):
        for d in range(goals.shape[1]):
            rel[d, g] = goals[g, d] - s[d]


# -- the user model (Eqs. 2, 4, 5) --------------------------------------------------------------

@nb.njit(cache=True, inline="always")
def progress_kernel(dot, speed, before, dt, lambda_e):
    """Mirrors lsa.core.model.UserModel.reward (Eq. 5).
    From a·(θ − s), ‖a‖ and ‖θ − s‖, in the stable form of ``UserModel.reward_kernel``."""
    gain = 2.0 * dt * dot - (dt * speed) ** 2
    after = math.sqrt(max(before * before - gain, 0.0))
    return gain / max(before + after, TINY) - lambda_e * speed


@nb.njit(cache=True, inline="always")
def log_prob_kernel(ax, ay, az, speed, rx, ry, rz, three, before, log_z, beta_r, dt, lambda_e, out):
    """Mirrors lsa.core.model.UserModel.log_prob (Eq. 4).
    log π_H(a | s, θ) over the goals for the action (ax, ay[, az]) of length ``speed``, from the rows of θ − s
    as ``offsets_kernel`` lays them out (rz read in 3D only), ‖θ − s‖ and log Z per goal: one pass the compiler
    vectorises. The caller takes the rows out of its loops."""
    for g in range(out.shape[0]):
        dot = ax * rx[g] + ay * ry[g]
        if three:
            dot += az * rz[g]
        out[g] = beta_r * progress_kernel(dot, speed, before[g], dt, lambda_e) - log_z[g]


@nb.njit(cache=True, inline="always")
def posterior_kernel(b, log_lik, floor):
    """Mirrors lsa.core.model.update_belief (Eq. 2).
    Floor kind "mix": b·π_H in log space, exponentiated against its largest term and divided by the sum,
    then the floor; in place (``log_lik`` is overwritten)."""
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


# -- the legible policy (Eqs. 7-9) --------------------------------------------------------------

@nb.njit(cache=True, inline="always")
def cone_frame_kernel(u, out):
    """Mirrors lsa.core.legibility.cone_frame (Eq. 8).
    Rows u and an orthonormal completion (2D: the left normal), into ``out``."""
    dim = u.shape[0]
    for d in range(dim):
        out[0, d] = u[d]
    if dim == 2:
        out[1, 0], out[1, 1] = -u[1], u[0]
        return
    k = 0  # np.argmin(|u|): the first smallest
    for d in range(1, 3):
        if abs(u[d]) < abs(u[k]):
            k = d
    h0, h1, h2 = 1.0 if k == 0 else 0.0, 1.0 if k == 1 else 0.0, 1.0 if k == 2 else 0.0  # the unit vector e_k
    x, y, z = u[1] * h2 - u[2] * h1, u[2] * h0 - u[0] * h2, u[0] * h1 - u[1] * h0  # u × e_k
    r = math.sqrt(x ** 2 + y ** 2 + z ** 2)
    out[1, 0], out[1, 1], out[1, 2] = x / r, y / r, z / r
    e1 = out[1]
    out[2, 0] = u[1] * e1[2] - u[2] * e1[1]
    out[2, 1] = u[2] * e1[0] - u[0] * e1[2]
    out[2, 2] = u[0] * e1[1] - u[1] * e1[0]


@nb.njit(cache=True, inline="always")
def candidate_kernel(local, k, frame, three):
    """Mirrors lsa.core.legibility.LegiblePolicy.candidates (Eq. 8).
    Candidate k of the cone, ``local[k] @ frame``, as scalars (z = 0 in 2D), and its length: loops over D
    here cost the 2D step half its speed (measured, benchmarks/README.md)."""
    l0, l1 = local[k, 0], local[k, 1]
    cx = 0.0 + l0 * frame[0, 0]
    cx += l1 * frame[1, 0]
    cy = 0.0 + l0 * frame[0, 1]
    cy += l1 * frame[1, 1]
    cz = 0.0
    if three:
        l2 = local[k, 2]
        cx += l2 * frame[2, 0]
        cy += l2 * frame[2, 1]
        cz = 0.0 + l0 * frame[0, 2]
        cz += l1 * frame[1, 2]
        cz += l2 * frame[2, 2]
    speed = 0.0 + cx * cx
    speed += cy * cy
    if three:
        speed += cz * cz
    return cx, cy, cz, math.sqrt(speed)


@nb.njit(cache=True, inline="always")
def legibility_kernel(log_prob, target):
    """Mirrors lsa.core.legibility.legibility (Eq. 7).
    The target's log π_H against its best rival's."""
    rival = -math.inf
    for g in range(log_prob.shape[0]):
        if g != target and log_prob[g] > rival:
            rival = log_prob[g]
    return log_prob[target] - rival


@nb.njit(cache=True, inline="always")
def task_value_kernel(cx, cy, cz, s, goal, dt, three):
    """Mirrors lsa.core.legibility.task_value (Eq. 9).
    −‖θ* − (s + Δt·a)‖ for the action (cx, cy[, cz])."""
    left = 0.0 + (goal[0] - (s[0] + dt * cx)) ** 2
    left += (goal[1] - (s[1] + dt * cy)) ** 2
    if three:
        left += (goal[2] - (s[2] + dt * cz)) ** 2
    return -math.sqrt(left)


@nb.njit(cache=True, inline="always")
def act_kernel(local, frame, s, goal, target, rel, before, judge_log_z, lam, p, log_prob, out_a_r):
    """Mirrors lsa.core.legibility.LegiblePolicy.act (Eq. 8).
    The candidate of largest λ L + Q / q_unit into ``out_a_r``, L over the judge's log π_H (Eq. 7's horizon
    and β); returns its L. The judge's log π_H is ``log_prob_kernel``'s pass written out: through the call,
    inlined, the 2D step ran 15 % slower and the 3D one 10 % (measured, benchmarks/README.md)."""
    three = s.shape[0] == 3
    best_score, best_leg = -math.inf, 0.0
    rx, ry, rz = rel[0], rel[1], rel[rel.shape[0] - 1]
    landing = before[target] <= p.landing_reach  # θ* within one look-ahead: A_R is the one move onto it
    for k in range(1 if landing else local.shape[0]):
        if landing:
            h = p.h_q
            cx, cy, cz = rx[target] / h, ry[target] / h, rz[target] / h
            speed = math.sqrt(cx * cx + cy * cy + (cz * cz if three else 0.0))
        else:
            cx, cy, cz, speed = candidate_kernel(local, k, frame, three)
        for g in range(log_prob.shape[0]):  # log_prob_kernel's pass, written out (see the docstring)
            dot = cx * rx[g] + cy * ry[g]
            if three:
                dot += cz * rz[g]
            log_prob[g] = p.beta_judge * progress_kernel(dot, speed, before[g], p.h_judge, p.lambda_e) - judge_log_z[g]
        leg = legibility_kernel(log_prob, target)
        score = lam * leg + task_value_kernel(cx, cy, cz, s, goal, p.h_q, three) / p.q_unit
        if score > best_score:
            best_score, best_leg = score, leg
            out_a_r[0], out_a_r[1] = cx, cy
            if three:
                out_a_r[2] = cz
    return best_leg


# -- authority (Eqs. 10-13) and the methods of lsa.sim.baselines -----------------------------------

@nb.njit(cache=True, inline="always")
def confidence_modulation_kernel(b, b_thresh):
    """Mirrors lsa.core.authority.Authority.confidence_modulation (Eq. 12)."""
    return min(max((b - b_thresh) / (1.0 - b_thresh), 0.0), 1.0)


@nb.njit(cache=True, inline="always")
def distance_modulation_kernel(d, d_min, d_max):
    """Mirrors lsa.core.authority.Authority.distance_modulation (Eq. 13)."""
    return min(max((d_max - d) / (d_max - d_min), 0.0), 1.0)


@nb.njit(cache=True, inline="always")
def beta_kernel(alpha, gamma, beta_base, beta_min):
    """Mirrors lsa.core.authority.Authority.beta (Eq. 11)."""
    return beta_base - alpha * gamma * (beta_base - beta_min)


@nb.njit(cache=True, inline="always")
def blend_kernel(a_h, a_r, beta, updated, out):
    """Mirrors lsa.core.authority.Authority.blend (Eq. 10).
    a_R alone when the user is idle (not ``updated``), else β a_H + (1 − β) a_R, into ``out``."""
    for d in range(out.shape[0]):
        out[d] = beta * a_h[d] + (1.0 - beta) * a_r[d] if updated else a_r[d]


@nb.njit(cache=True, inline="always")
def fixed_share_kernel(beta_base):
    """Mirrors lsa.sim.baselines.BlendFixed.fuse.
    The robot's share of a fixed blend."""
    return 1.0 - beta_base


@nb.njit(cache=True, inline="always")
def linear_share_kernel(b_target, n_goals, beta_min):
    """Mirrors lsa.sim.baselines.BlendLinear.fuse.
    The robot's share, linear in the confidence above uniform."""
    conf = (b_target - 1.0 / n_goals) / (1.0 - 1.0 / n_goals)
    return (1.0 - beta_min) * min(max(conf, 0.0), 1.0)


@nb.njit(cache=True, inline="always")
def share_blend_kernel(a_h, a_r, share, out):
    """Mirrors lsa.sim.baselines.BlendFixed.fuse.
    share a_R + (1 − share) a_H into ``out`` (both fixed and linear blends)."""
    for d in range(out.shape[0]):
        out[d] = share * a_r[d] + (1.0 - share) * a_h[d]


@nb.njit(cache=True, inline="always")
def hindsight_kernel(a_h, s, b, goals, hop, vmax, dt, c, after, out_a_r, out_a):
    """Mirrors lsa.sim.baselines.Hindsight.fuse.
    The hop a_R minimising Σ_θ b(θ) ‖θ − s − Δt clip(a_H + a_R)‖ into ``out_a_r``, and clip(a_H + a_R) into
    ``out_a``."""
    dim = s.shape[0]
    best_cost, best = math.inf, 0
    for k in range(hop.shape[0]):
        for d in range(dim):
            c[d] = a_h[d] + hop[k, d]
        speed = length_kernel(c)
        scale = vmax / speed if speed > vmax else 1.0
        for d in range(dim):
            after[d] = s[d] + dt * (c[d] * scale)
        cost = 0.0
        for g in range(goals.shape[0]):
            cost += distance_kernel(goals[g], after) * b[g]
        if cost < best_cost:
            best_cost, best = cost, k
    for d in range(dim):
        out_a_r[d] = hop[best, d]
        c[d] = a_h[d] + hop[best, d]
    speed = length_kernel(c)
    scale = vmax / speed if speed > vmax else 1.0
    for d in range(dim):
        out_a[d] = c[d] * scale


# -- the simulated participant, the stick and the world ------------------------------------------

@nb.njit(cache=True, inline="always")
def decide_kernel(o, aim, release_conf, correct_conf):
    """Mirrors lsa.sim.participants.SimulatedParticipant.decide.
    The mode (an index of ``MODES``) toward goal ``aim`` from the participant's belief ``o`` about the robot."""
    rival = o[rival_kernel(o, aim)]
    return CORRECT if rival >= correct_conf else RELEASE if o[aim] >= release_conf else PUSH


@nb.njit(cache=True, inline="always")
def rival_kernel(o, aim):
    """Mirrors lsa.sim.participants.SimulatedParticipant.stick.
    The goal other than ``aim`` the participant believes most (the first such): the one a correcting
    participant steers away from."""
    wrong, top = 0, -math.inf
    for g in range(o.shape[0]):
        x = -1.0 if g == aim else o[g]
        if x > top:
            wrong, top = g, x
    return wrong


@nb.njit(cache=True, inline="always")
def user_input_kernel(stick, dead_zone, vmax, out):
    """Mirrors lsa.sim.stick.user_input.
    a_H for a stick deflection with the radial dead zone, into ``out``."""
    deflection = length_kernel(stick)
    if deflection <= dead_zone:
        for d in range(stick.shape[0]):
            out[d] = 0.0
        return
    gain = min(1.0, (deflection - dead_zone) / (1.0 - dead_zone))
    for d in range(stick.shape[0]):
        out[d] = vmax * (stick[d] / deflection * gain)


@nb.njit(cache=True, inline="always")
def aim_kernel(to_own, aim_err, shock, person, frame, v, out):
    """Mirrors lsa.sim.participants.SimulatedParticipant._aim.
    The unit direction ``to_own`` off by the Ornstein-Uhlenbeck error of the D − 1 perpendicular angles,
    ``aim_err`` moved on by ``shock`` (standard normal draws) in place; into ``out``."""
    dim = to_own.shape[0]
    cone_frame_kernel(to_own, frame)
    for j in range(dim - 1):
        aim_err[j] = person.keep * aim_err[j] + person.shock_gain * (person.direction_sd * shock[j])
    for d in range(dim):
        acc = 0.0
        for j in range(dim - 1):
            acc += math.tan(aim_err[j]) * frame[j + 1, d]
        v[d] = to_own[d] + acc
    unit_kernel(v, out)


@nb.njit(cache=True, inline="always")
def stick_kernel(mode, s, goals, aim, o, noise_row, person, vmax, aim_err, ws, stick, meant):
    """Mirrors lsa.sim.participants.SimulatedParticipant.stick.
    The stick deflection of a frame in ``mode`` toward goal ``aim`` into ``stick``, and the command the
    participant meant into ``meant``; returns whether it drew from its noise (a push)."""
    dim = s.shape[0]
    to_own, to_wrong, v, frame = ws.to_own, ws.to_wrong, ws.v, ws.frame
    for d in range(dim):
        stick[d] = 0.0
        meant[d] = 0.0
    if mode == RELEASE:
        return False
    for d in range(dim):
        v[d] = goals[aim, d] - s[d]
    unit_kernel(v, to_own)
    if mode == CORRECT:
        wrong = rival_kernel(o, aim)
        for d in range(dim):
            v[d] = goals[wrong, d] - s[d]
        unit_kernel(v, to_wrong)
        for d in range(dim):
            v[d] = to_own[d] + (to_own[d] - to_wrong[d])
        unit_kernel(v, stick)
        user_input_kernel(stick, person.dead_zone, vmax, meant)  # a full push
        return False
    for d in range(dim):
        v[d] = person.magnitude * to_own[d]
    user_input_kernel(v, person.dead_zone, vmax, meant)
    aim_kernel(to_own, aim_err, noise_row, person, frame, v, stick)
    magnitude = min(max(person.magnitude + person.magnitude_sd * noise_row[dim - 1], 0.0), 1.0)
    for d in range(dim):
        stick[d] = magnitude * stick[d]
    return True


@nb.njit(cache=True, inline="always")
def perceive_kernel(t, lag, a, meant, s, dt, seen, where, o, goals, axes, speeds, obs_norm, obs_beta_r,
                    lambda_e, floor, ws):
    """Mirrors lsa.sim.participants.SimulatedParticipant.perceive.
    Queue the robot's visible share of the last motion, c = a − m, and update the belief ``o`` with what the
    participant saw ``lag`` frames ago (its Eq. 4 observer, its Eq. 2 floor)."""
    dim = s.shape[0]
    if t >= 1:
        k = (t - 1) % lag
        for d in range(dim):
            seen[k, d] = a[d] - meant[d]
            where[k, d] = s[d] - dt * a[d]
    if t >= lag:
        k = (t - lag) % lag
        c = seen[k]
        if length_kernel(c) > 1e-9:
            for g in range(goals.shape[0]):
                ws.obs_before[g] = distance_kernel(goals[g], where[k])
                ws.obs_log_z[g] = log_z_kernel(where[k], goals[g], ws.obs_before[g], axes, speeds, obs_norm, dt,
                                               lambda_e, ws.work)
            rel = ws.obs_rel
            offsets_kernel(goals, where[k], rel)
            log_prob_kernel(c[0], c[1], c[dim - 1], length_kernel(c), rel[0], rel[1], rel[dim - 1], dim == 3,
                            ws.obs_before, ws.obs_log_z, obs_beta_r, dt, lambda_e, ws.log_lik)
            posterior_kernel(o, ws.log_lik, floor)


@nb.njit(cache=True, inline="always")
def display_kernel(t, lag, b, shown, o):
    """Mirrors lsa.sim.suite.run_trial.
    The ``display`` method: the robot's belief, ``lag`` − 1 frames late, replaces the participant's own."""
    k = t % lag
    for g in range(b.shape[0]):
        shown[k, g] = b[g]
    if t >= lag - 1:
        k = (t - lag + 1) % lag
        for g in range(b.shape[0]):
            o[g] = shown[k, g]


@nb.njit(cache=True, inline="always")
def switch_kernel(s, goals, aim, own, aim_d0, moment, confidence, b, goal_radius):
    """Mirrors lsa.sim.suite.run_trial.
    The confident-wrong switch: the participant heading for the decoy ``aim`` turns to its own goal once the
    robot is confidently wrong (``moment`` of the way there, b(aim) >= ``confidence``) or the decoy is
    reached; returns (aim, switched, confident)."""
    d_aim = distance_kernel(goals[aim], s)
    confident = 1.0 - d_aim / aim_d0 >= moment and b[aim] >= confidence
    if confident or d_aim < goal_radius:
        return own, True, confident
    return aim, False, confident


@nb.njit(cache=True, inline="always")
def world_step_kernel(s, a, dt, vmax, lo, hi, v):
    """Mirrors lsa.sim.worlds.KinematicWorld.step.
    s + Δt·clip_speed(a, vmax), clipped to the box [lo, hi], in place; returns the distance moved and whether
    the new state touches a wall."""
    speed = length_kernel(a)
    scale = vmax / speed if speed > vmax else 1.0
    for d in range(s.shape[0]):
        x = s[d] + dt * (a[d] * scale)
        v[d] = min(max(x, lo[d]), hi[d])
    moved = distance_kernel(v, s)
    for d in range(s.shape[0]):
        s[d] = v[d]
    return moved, touches_wall_kernel(s, lo, hi)


@nb.njit(cache=True, inline="always")
def touches_wall_kernel(s, lo, hi):
    """Mirrors lsa.sim.suite.trial_measures.
    Whether ``s`` lies within 1e-9 of the box's walls (``hit_wall``)."""
    hit = False
    for d in range(s.shape[0]):
        hit = hit or s[d] <= lo[d] + 1e-9 or s[d] >= hi[d] - 1e-9
    return hit


@nb.njit(cache=True, inline="always")
def theta_seen_kernel(theta, prev_theta, own, time, since_switch, right_since, at_streak, changes):
    """Mirrors lsa.sim.suite.trial_measures.
    θ* at ``time``: when it became right for good (NaN while wrong), the stick travel since the switch at
    that moment, and the count of θ* changes."""
    if theta != own:
        right_since = math.nan
    elif math.isnan(right_since):
        right_since, at_streak = time, since_switch
    return right_since, at_streak, changes + (prev_theta >= 0 and theta != prev_theta)


@nb.njit(cache=True, inline="always")
def answer_kernel(o, own, answer_confidence):
    """Mirrors lsa.sim.participants.SimulatedParticipant.answer.
    (whether the participant says the robot understood, the goal it believes the robot inferred)."""
    seen = argmax_kernel(o)
    return seen == own and o[seen] >= answer_confidence, seen



# -- the behaviour variants (lsa.sim.behaviour.BehaviourParticipant) -----------------------------

# One participant's ``BehaviourParams`` as a row of floats (``lsa.sim.engine.behaviour_row``): the layout.
ONOFF_NONE, ONOFF_THRESHOLD, ONOFF_HAZARD = 0, 1, 2  # none: today's SimulatedParticipant decides
PATTERN_AIM, PATTERN_AXIS = 0, 1
B_ONOFF, B_PATTERN, B_CENTRE, B_WIDTH, B_RELEASE, B_PRESS = 0, 1, 2, 3, 4, 7  # hazards: 3 coefficients each
B_DIRECTION_SD, B_KEEP, B_SHOCK_GAIN, B_MAGNITUDE, B_MAGNITUDE_SD = 10, 11, 12, 13, 14  # ``aim``'s Person fields
B_BIAS, B_GOAL, B_SIDE, B_AXIS_KEEP, B_FULL = 15, 18, 21, 24, 25  # ``axis``: 3 per axis but κ (at the step)
B_RATE = 28  # the step in the hazards' frames (lsa.sim.behaviour.frames_per_step)
BEHAVIOUR_WIDTH = 29
SQRT_HALF = math.sqrt(0.5)


@nb.njit(cache=True, inline="always")
def normal_cdf_kernel(x):
    """Mirrors scipy.stats.norm.cdf.
    Φ(x) with cephes' ``ndtr`` split (erf near 0, erfc in the tails); libm's erf may differ by a rounding."""
    z = x * SQRT_HALF
    a = abs(z)
    if a < SQRT_HALF:
        return 0.5 + 0.5 * math.erf(z)
    y = 0.5 * math.erfc(a)
    return 1.0 - y if z > 0 else y


@nb.njit(cache=True, inline="always")
def expit_kernel(x):
    """Mirrors scipy.special.expit.
    1 / (1 + e^−x)."""
    return 1.0 / (1.0 + math.exp(-x))


@nb.njit(cache=True, inline="always")
def pairwise_sum_kernel(x):
    """Mirrors numpy.sum.
    numpy's pairwise sum of up to 128 doubles (eight running sums, then the rest), so that a pattern drawn
    against the total falls on the same side of a boundary as numpy's."""
    n = x.shape[0]
    if n < 8:
        acc = 0.0
        for i in range(n):
            acc += x[i]
        return acc
    r0, r1, r2, r3, r4, r5, r6, r7 = x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]
    i = 8
    while i < n - n % 8:
        r0, r1, r2, r3 = r0 + x[i], r1 + x[i + 1], r2 + x[i + 2], r3 + x[i + 3]
        r4, r5, r6, r7 = r4 + x[i + 4], r5 + x[i + 5], r6 + x[i + 6], r7 + x[i + 7]
        i += 8
    acc = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        acc += x[i]
        i += 1
    return acc


@nb.njit(cache=True, inline="always")
def rest_probability_kernel(beh, o_own, remaining, was_on):
    """Mirrors lsa.sim.behaviour.rest_probability.
    P(stick at rest) of one frame: ``threshold`` Φ((o − c) / σ); ``hazard`` σ(r·x) from on, 1 − σ(p·x) from off,
    x = (1, o − ½, d/d₀)."""
    if beh[B_ONOFF] == ONOFF_THRESHOLD:
        return normal_cdf_kernel((o_own - beh[B_CENTRE]) / beh[B_WIDTH])
    k = B_RELEASE if was_on else B_PRESS
    eta = beh[k] + (o_own - 0.5) * beh[k + 1] + remaining * beh[k + 2]
    leave = expit_kernel(eta)
    if beh[B_RATE] != 1.0:  # the same hazard per second
        leave = -math.expm1(beh[B_RATE] * math.log1p(-leave))
    return leave if was_on else 1.0 - leave


@nb.njit(cache=True, inline="always")
def axis_pattern_kernel(beh, offset, side, prev, per_axis, out):
    """Mirrors lsa.sim.behaviour.axis_pattern_probabilities.
    P(pattern | on) of one frame into ``out`` (27), before the lapse: per axis k < D a softmax of
    (0, a_k + pull, a_k − pull), pull = b_k tanh(Δ_k) + c_k side_k (axes beyond D stay zero); the product over
    axes without the resting pattern, normalised; the previous pattern ``prev`` kept with κ (not from rest)."""
    dim = offset.shape[0]
    for k in range(3):
        per_axis[k, 0], per_axis[k, 1], per_axis[k, 2] = 1.0, 0.0, 0.0
    for k in range(dim):
        pull = beh[B_GOAL + k] * math.tanh(offset[k]) + beh[B_SIDE + k] * side[k]
        u1, u2 = beh[B_BIAS + k] + pull, beh[B_BIAS + k] - pull
        top = max(0.0, max(u1, u2))
        e0, e1, e2 = math.exp(0.0 - top), math.exp(u1 - top), math.exp(u2 - top)
        total = e0 + e1 + e2
        per_axis[k, 0], per_axis[k, 1], per_axis[k, 2] = e0 / total, e1 / total, e2 / total
    for q in range(out.shape[0]):  # category of axis k in pattern q: (q // 3^k) % 3 (zero, +, −)
        out[q] = per_axis[0, q % 3] * per_axis[1, (q // 3) % 3] * per_axis[2, (q // 9) % 3]
    out[0] = 0.0
    total = pairwise_sum_kernel(out)
    for q in range(out.shape[0]):
        out[q] /= total
    kappa = beh[B_AXIS_KEEP] if prev != 0 else 0.0
    for q in range(out.shape[0]):
        out[q] = kappa * (1.0 if q == prev else 0.0) + (1 - kappa) * out[q]


@nb.njit(cache=True, inline="always")
def lapse_kernel(moving):
    """Mirrors lsa.sim.behaviour.with_lapse.
    P(pattern | on) mixed with the lapse spread over the 26 moving patterns, in place."""
    for q in range(moving.shape[0]):
        moving[q] = (1 - LAPSE) * moving[q]
    for q in range(1, moving.shape[0]):
        moving[q] += LAPSE / (N_PATTERNS - 1)


@nb.njit(cache=True, inline="always")
def choose_pattern_kernel(probs, u):
    """Mirrors numpy.searchsorted.
    With side='right': the pattern drawn by the inverse CDF as ``BehaviourParticipant.stick`` draws it: the number of cumulative
    probabilities at or below u·Σp, at most the last pattern."""
    bound = u * pairwise_sum_kernel(probs)
    acc, count = 0.0, 0
    for q in range(probs.shape[0]):
        acc += probs[q]
        count += acc <= bound
    return min(count, probs.shape[0] - 1)


@nb.njit(cache=True, inline="always")
def axis_magnitude_kernel(beh, z, dead_zone, magnitude):
    """Mirrors lsa.sim.behaviour.BehaviourParticipant.stick.
    Each axis's magnitude, drawn when the pattern changes (``z[2:]``): full deflection with its full share,
    else uniform above the dead zone."""
    for k in range(3):
        full, u = beh[B_FULL + k], z[2 + k]
        partial = dead_zone + (1 - dead_zone) * min(max((u - full) / max(1 - full, 1e-12), 0.0), 1.0)
        magnitude[k] = 1.0 if u < full else max(partial, dead_zone + 1e-9)


@nb.njit(cache=True, inline="always")
def behaviour_stick_kernel(first, beh, z, s, goals, aim, own_d0, o, pattern, noise_row, person, vmax, goal_radius,
                           aim_err, ws, offset, side, per_axis, probs, magnitude, stick, meant):
    """Mirrors lsa.sim.behaviour.BehaviourParticipant.stick.
    One frame of a behaviour variant toward goal ``aim`` (its offsets, and the distance left as a fraction of
    the start's ``own_d0``) after perceiving: at rest with ``rest_probability_kernel`` (never on a trial's
    ``first`` frame) against ``z[0]``, else ``aim`` pushes as ``stick_kernel`` does (``person`` holds the
    behaviour's aiming fields) and ``axis`` draws a sign pattern with ``z[1]``, its magnitudes with ``z[2:]``
    when it changes. Writes ``stick`` and ``meant``; returns (mode, whether it drew from the stick noise, the
    pattern: 0 at rest, −1 on under ``aim``)."""
    dim = s.shape[0]
    remaining = distance_kernel(goals[aim], s) / max(own_d0, 1e-12)
    rest = 0.0 if first else rest_probability_kernel(beh, o[aim], remaining, pattern != 0)
    if z[0] < rest:
        for d in range(dim):
            stick[d] = 0.0
            meant[d] = 0.0
        return RELEASE, False, 0
    if beh[B_PATTERN] == PATTERN_AIM:
        return PUSH, stick_kernel(PUSH, s, goals, aim, o, noise_row, person, vmax, aim_err, ws, stick, meant), -1
    other = 1 - aim if goals.shape[0] == 2 else aim
    for d in range(dim):
        offset[d] = (goals[aim, d] - s[d]) / goal_radius
        gap = goals[aim, d] - goals[other, d]
        side[d] = 1.0 if gap > 0 else (-1.0 if gap < 0 else 0.0)
    axis_pattern_kernel(beh, offset, side, max(pattern, 0), per_axis, probs)
    lapse_kernel(probs)
    chosen = choose_pattern_kernel(probs, z[1])
    if chosen != pattern:
        axis_magnitude_kernel(beh, z, person.dead_zone, magnitude)
    for d in range(dim):
        code = (chosen // 3 ** d) % 3
        stick[d] = (1.0 if code == 1 else (-1.0 if code == 2 else 0.0)) * magnitude[d]
    user_input_kernel(stick, person.dead_zone, vmax, meant)
    return PUSH, False, chosen
