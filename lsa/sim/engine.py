"""The compiled engine of the open-questions suite: 2D and 3D, any number of goals, every method.

``lsa.sim.batch`` compiles the paper's 2D study. This module compiles what the suite
(``lsa.sim.suite``) runs per step: a state of D = 2 or 3 coordinates, G >= 2 goals,
the assistance methods of ``lsa.sim.baselines`` (method codes below), the simulated
participant of ``lsa.sim.participants`` in ``KinematicWorld``, the confident-wrong
switch and the display of a scenario, and the suite's measures. Each compiled function
names the numpy kernel it mirrors; ``tests/test_engine.py`` holds each step to the
specification to 1e-12 and each trial, frame by frame, to ``lsa.sim.suite.run_trial``.

The normaliser. 2D: ``lsa.sim.batch.LogZTable`` (log Z over distance, error measured
and bounded at 1e-9 nats when built) or the exact sum. 3D: the exact sum by default, or
``lsa.sim.batch.LogZTable3D``. The Fibonacci action grid has no continuous rotation
symmetry, so log Z depends on the direction to the goal as well as the distance: at the
CR5 preset it varies by 5e-3 to 1e-2 nats over directions (``anisotropy``). A table over
distance and direction at 1e-9 nats would take gigabytes; the 3D table holds 1e-6 nats in
5 MB (measured when built), so it is an option (``normaliser="table"``), not the default:
the default keeps a 3D cohort equal to the per-step kit's frame by frame.

Serial for small N: below ``PARALLEL_FROM`` trials a batch runs on one thread (a
thread pool costs more than it gives at a handful of trials), and sweep workers
always run one thread each.

Horizons, as ``SharedAutonomy.from_preset`` builds them: Eq. 5's Δt in the belief is
``h_reward``, Eq. 7 judges a candidate with the judge model (Δt ``h_legibility``, β_r scaled by
h_reward / h_legibility, ``UserModel.scaled``, with its own normaliser) and Eq. 9 looks ahead
``h_q``; the world, the participant and the suite's outside observer step at the control period.

Preset options: the engine follows the horizons above and what ``lsa.sim.batch`` follows
(``FOLLOWS``); any other value is refused with the option's name (``check_preset``), never
silently run as something else.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numba as nb
import numpy as np

from lsa.core.assist import SharedAutonomy
from lsa.core.model import UserModel, action_grid
from lsa.core.presets import StudyPreset
from lsa.sim.baselines import Hindsight
from lsa.sim.batch import FOLLOWS, make_normaliser, system_scalars
from lsa.sim.kernels import (
    CORRECT,
    RELEASE,
    action_axes,
    argmax_kernel,
    log_z_work,
    posterior_kernel,
    serial_and_parallel,
)
from lsa.sim.kernels import decide_kernel as _decide
from lsa.sim.kernels import log_z_kernel as _log_z
from lsa.sim.kernels import progress_kernel as _progress
from lsa.sim.kernels import reward_kernel as _reward
from lsa.sim.kernels import rival_kernel as _rival
from lsa.sim.participants import OBSERVER_FLOOR, SimulatedParticipant, stick_noise

PAPER, BLEND_FIXED, BLEND_LINEAR, HINDSIGHT = range(4)
METHOD_CODES = {"paper": PAPER, "blend-fixed": BLEND_FIXED, "blend-linear": BLEND_LINEAR, "hindsight": HINDSIGHT,
                "display": PAPER}
PARALLEL_FROM = 64
CHUNKS = 64  # a batch's steps in this many runs (a fixed count: results never depend on the threads)

# System scalars (Eqs. 2, 4, 5, 8, 10-13, the world), one tuple for the kernels: dt is the control period,
# h_reward Eq. 5's Δt in the belief, h_judge and beta_judge Eq. 7's, h_q Eq. 9's look-ahead (lsa.sim.batch.System).
Params = namedtuple("Params", "beta_r lambda_e dt q_unit beta_base beta_min b_thresh d_min d_max eps floor vmax "
                              "goal_radius timeout observer_sure max_changes h_reward h_judge beta_judge h_q")
# Participant scalars (lsa.sim.participants.SimulatedParticipant).
Person = namedtuple("Person", "lag keep shock_gain direction_sd magnitude magnitude_sd dead_zone observer_floor "
                              "answer_confidence")
# Suite measures written per trial, in this order.
SUMMARY = ("frames", "t_theta_right", "t_observer_80", "control_effort", "duration", "path_length", "reached",
           "oscillating", "hit_wall", "switch_frame", "switch_confident", "t_override", "effort_override",
           "entered_decoy", "wrong_at_end")
# What a study protocol (``lsa.data.protocol``) reads of a trial, written after SUMMARY: the midpoint question
# (θ* after the step that passed 50 % progress, the participant's answer; -1 when not asked) and the frames in
# which the participant was sure, corrected and pushed at all (``SimulatedParticipant.experience``).
PROTOCOL = ("robot_goal_at_pause", "understood", "inferred_goal", "frames_sure", "frames_correcting",
            "frames_pushing")


def check_preset(preset: StudyPreset) -> None:
    """Refuse, by name, a preset option the engine does not follow: it follows the horizons of
    Eqs. 5, 7 and 9 and what ``lsa.sim.batch`` follows (``FOLLOWS``)."""
    if preset.dim not in (2, 3):
        raise ValueError(f"the engine runs 2D and 3D states, {preset.name!r} is {preset.dim}-D")
    for option, followed in FOLLOWS.items():
        if getattr(preset, option) not in followed:
            raise ValueError(f"the engine does not follow {option}={getattr(preset, option)!r} of {preset.name!r} "
                             f"(it follows {followed}); use lsa.sim.suite.run_trial (the per-step kit)")


def params(preset: StudyPreset, observer_sure: float, max_changes: int) -> Params:
    """The preset's scalars and the suite's two measure thresholds (``lsa.sim.suite``)."""
    sys_ = system_scalars(preset)
    return Params(preset.beta_r, preset.lambda_e, preset.dt, preset.q_unit, preset.beta_base, preset.beta_min,
                  preset.b_thresh, preset.d_min, preset.d_max, preset.eps, preset.belief_floor, preset.vmax,
                  preset.goal_radius, preset.timeout, observer_sure, max_changes, sys_.h_reward, sys_.h_judge,
                  sys_.beta_judge, sys_.h_q)


def ideal_observer(preset: StudyPreset) -> UserModel:
    """The suite's outside observer (``lsa.sim.suite.observer_time``): the robot's Eq. 4 model at the
    control period, reading the fused motion only."""
    return UserModel(preset.beta_r, preset.lambda_e, preset.dt,
                     action_grid(preset.vmax, preset.dim, preset.n_directions, preset.n_speeds))


def anisotropy(model, distances, n_directions: int = 2000, seed: int = 0) -> np.ndarray:
    """Range (max − min, nats) of log Z over random directions at each distance: a table over
    distance alone is off by at least half of it."""
    rng = np.random.default_rng(seed)
    u = rng.standard_normal((n_directions, model.dim))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    out = []
    for d in np.atleast_1d(distances):
        lz = model.log_normaliser_kernel(-d * u, np.zeros((1, model.dim)))[:, 0]
        out.append(lz.max() - lz.min())
    return np.array(out)


# -- compiled kernels -------------------------------------------------------------------------

# What one trial's step (step_kernel) writes besides its outputs, made once per trial or chunk of steps
# (step_scratch): allocating in every step costs more than the step's arithmetic and stalls the threads.
Scratch = namedtuple("Scratch", "log_z judge_log_z before work u frame log_prob c after rel")


@nb.njit(cache=True)
def step_scratch(n_goals, dim, axes):
    return Scratch(np.empty(n_goals), np.empty(n_goals), np.empty(n_goals), log_z_work(axes), np.empty(dim),
                   np.empty((dim, dim)), np.empty(n_goals), np.empty(dim), np.empty(dim), np.empty((dim, n_goals)))


@nb.njit(cache=True)
def _dist(x, y):
    acc = 0.0
    for d in range(x.shape[0]):
        acc += (x[d] - y[d]) ** 2
    return math.sqrt(acc)


@nb.njit(cache=True)
def _length(x):
    acc = 0.0
    for d in range(x.shape[0]):
        acc += x[d] * x[d]
    return math.sqrt(acc)


@nb.njit(cache=True)
def _frame(u, out):
    """``cone_frame(u)``: rows u and an orthonormal completion (2D: the left normal)."""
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


@nb.njit(cache=True)
def _log_probs(a, speed, s, goals, before, log_z, beta_r, dt, lambda_e, out):
    """log π_H(a | s, θ) over goals, as ``UserModel.log_prob_kernel``."""
    for g in range(goals.shape[0]):
        out[g] = beta_r * _reward(a, speed, s, goals[g], before[g], dt, lambda_e) - log_z[g]


@nb.njit(cache=True)
def _legibility(log_prob, target):
    """Eq. 7 as ``legibility_kernel``."""
    rival = -math.inf
    for g in range(log_prob.shape[0]):
        if g != target:
            rival = max(rival, log_prob[g])
    return log_prob[target] - rival


@nb.njit(cache=True)
def step_kernel(method, s, a_h, b, lam, goals, p, norm_, judge_norm, local, axes, speeds, hop, out_a, out_a_r,
                scratch):
    """One step of an ``lsa.sim.baselines`` method for one trial: ``SharedAutonomy.step``
    (Eqs. 2, 4, 5, 7-13; ``LegiblePolicy.evaluate_kernel``, ``Authority.beta_kernel``,
    ``Authority.blend_kernel``, ``update_belief_kernel``) with the method's ``fuse``.
    ``norm_`` is the belief's normaliser (Δt h_reward), ``judge_norm`` that of Eq. 7's judge (h_judge).
    Updates b in place, fills the ``scratch``'s ``log_z`` (Eq. 4 at s, the belief's model), ``judge_log_z`` (the
    judge's, when its horizon differs) and ``before`` (‖θ − s‖) per goal; returns θ*, β, L(a_R), d, updated."""
    n_goals, dim = goals.shape
    log_z, judge_log_z, before, work = scratch.log_z, scratch.judge_log_z, scratch.before, scratch.work
    judged = p.h_judge != p.h_reward  # SharedAutonomy.from_preset: the judge is the belief's model otherwise
    for g in range(n_goals):
        before[g] = _dist(goals[g], s)
        log_z[g] = _log_z(s, goals[g], before[g], axes, speeds, norm_, p.h_reward, p.lambda_e, work)
        if judged:
            judge_log_z[g] = _log_z(s, goals[g], before[g], axes, speeds, judge_norm, p.h_judge, p.lambda_e,
                                    work)
    jlz = judge_log_z if judged else log_z
    target = argmax_kernel(b)
    goal = goals[target]
    dist = before[target]
    u, frame, log_prob, c, after, rel = scratch.u, scratch.frame, scratch.log_prob, scratch.c, scratch.after, scratch.rel
    for d in range(dim):
        u[d] = (goal[d] - s[d]) / dist if dist > 0 else (1.0 if d == 0 else 0.0)
    _frame(u, frame)
    for g in range(n_goals):  # θ − s per goal, as _reward forms it, one row per axis
        for d in range(dim):
            rel[d, g] = goals[g, d] - s[d]
    best_score, best_leg = -math.inf, 0.0
    for k in range(local.shape[0]):  # Eq. 8 over the cone (LegiblePolicy.evaluate_kernel)
        for d in range(dim):
            acc = 0.0
            for e in range(dim):
                acc += local[k, e] * frame[e, d]
            c[d] = acc
        speed = _length(c)
        # Eq. 7 (legibility_kernel) over the judge's log π_H: the goals in one pass the compiler vectorises
        # (most of a step with many goals), then the target's against its best rival
        cx, cy, cz, rx, ry, rz = c[0], c[1], c[dim - 1], rel[0], rel[1], rel[dim - 1]
        for g in range(n_goals):
            dot = cx * rx[g] + cy * ry[g]  # the sum _reward forms, unrolled
            if dim == 3:
                dot += cz * rz[g]
            log_prob[g] = p.beta_judge * _progress(dot, speed, before[g], p.h_judge, p.lambda_e) - jlz[g]
        rival = -math.inf
        for g in range(n_goals):
            if g != target and log_prob[g] > rival:
                rival = log_prob[g]
        leg = log_prob[target] - rival
        for d in range(dim):
            after[d] = s[d] + p.h_q * c[d]
        score = lam * leg + -_dist(goal, after) / p.q_unit  # Eq. 9 in Eq. 8
        if score > best_score:
            best_score, best_leg = score, leg
            for d in range(dim):
                out_a_r[d] = c[d]
    alpha = min(max((b[target] - p.b_thresh) / (1.0 - p.b_thresh), 0.0), 1.0)  # Eq. 12
    gamma = min(max((p.d_max - dist) / (p.d_max - p.d_min), 0.0), 1.0)  # Eq. 13
    beta = p.beta_base - alpha * gamma * (p.beta_base - p.beta_min)  # Eq. 11
    updated = _length(a_h) >= p.eps
    if method == PAPER:  # Eq. 10
        for d in range(dim):
            out_a[d] = beta * a_h[d] + (1.0 - beta) * out_a_r[d] if updated else out_a_r[d]
    elif method == BLEND_FIXED or method == BLEND_LINEAR:  # BlendFixed / BlendLinear.fuse
        if method == BLEND_FIXED:
            share = 1.0 - p.beta_base
        else:
            conf = (b[target] - 1.0 / n_goals) / (1.0 - 1.0 / n_goals)
            share = (1.0 - p.beta_min) * min(max(conf, 0.0), 1.0)
        for d in range(dim):
            out_a[d] = share * out_a_r[d] + (1.0 - share) * a_h[d]
        beta = 1.0 - share
    else:  # Hindsight.fuse: argmin over hop of Σ_θ b(θ) ‖θ − s − Δt clip(a_H + a_R)‖
        best_cost, best = math.inf, 0
        for k in range(hop.shape[0]):
            for d in range(dim):
                c[d] = a_h[d] + hop[k, d]
            speed = _length(c)
            scale = p.vmax / speed if speed > p.vmax else 1.0
            for d in range(dim):
                after[d] = s[d] + p.dt * (c[d] * scale)
            cost = 0.0
            for g in range(n_goals):
                cost += _dist(goals[g], after) * b[g]
            if cost < best_cost:
                best_cost, best = cost, k
        for d in range(dim):
            out_a_r[d] = hop[best, d]
            c[d] = a_h[d] + hop[best, d]
        speed = _length(c)
        scale = p.vmax / speed if speed > p.vmax else 1.0
        for d in range(dim):
            out_a[d] = c[d] * scale
        # Hindsight.fuse scores its a_R with the belief's model (Assistance.model), not the judge
        _log_probs(out_a_r, _length(out_a_r), s, goals, before, log_z, p.beta_r, p.h_reward, p.lambda_e, log_prob)
        best_leg, beta = _legibility(log_prob, target), math.nan
    if updated:  # Eq. 2 after acting
        _log_probs(a_h, _length(a_h), s, goals, before, log_z, p.beta_r, p.h_reward, p.lambda_e, log_prob)
        posterior_kernel(b, log_prob, p.floor)
    return target, beta, best_leg, dist, updated


def _step_all(methods, states, a_h, beliefs, lams, goals, p, norm_, judge_norm, local, axes, speeds, hop,
              out_a, out_a_r, out_target, out_beta, out_leg, out_dist, out_updated):
    n = states.shape[0]
    for c in nb.prange(CHUNKS):  # scratch once per chunk: allocating in every step stalls the threads
        scratch = step_scratch(goals.shape[0], goals.shape[1], axes)
        for i in range(c * n // CHUNKS, (c + 1) * n // CHUNKS):
            out_target[i], out_beta[i], out_leg[i], out_dist[i], out_updated[i] = step_kernel(
                methods[i], states[i], a_h[i], beliefs[i], lams[i], goals, p, norm_, judge_norm, local, axes,
                speeds, hop, out_a[i], out_a_r[i], scratch)


# N steps over all cores, or on one thread (small N; sweep workers).
_STEPS = serial_and_parallel(_step_all)


@nb.njit(cache=True)
def _unit(v, out):
    r = max(_length(v), 1e-12)
    for d in range(v.shape[0]):
        out[d] = v[d] / r


@nb.njit(cache=True)
def _user_input(stick, dead_zone, vmax, out):
    """``lsa.sim.stick.user_input`` with the radial dead zone: a_H for a stick deflection, into ``out``."""
    deflection = _length(stick)
    if deflection <= dead_zone:
        for d in range(stick.shape[0]):
            out[d] = 0.0
        return
    gain = min(1.0, (deflection - dead_zone) / (1.0 - dead_zone))
    for d in range(stick.shape[0]):
        out[d] = vmax * (stick[d] / deflection * gain)


@nb.njit(cache=True)
def _theta_seen(theta, prev_theta, own, time, since_switch, right_since, at_streak, changes):
    """θ* at ``time``: when it became right for good (NaN while wrong), the stick travel since the
    switch at that moment, and the count of θ* changes."""
    if theta != own:
        right_since = math.nan
    elif math.isnan(right_since):
        right_since, at_streak = time, since_switch
    return right_since, at_streak, changes + (prev_theta >= 0 and theta != prev_theta)


@nb.njit(cache=True)
def trial_kernel(method, display, own, decoy, moment, confidence, lam, pause, release_conf, correct_conf, noise,
                 start, goals, lo, hi, p, norm_, judge_norm, ideal_norm, obs_norm, obs_beta_r, local, axes, speeds,
                 hop, person, frames, summary):
    """One trial of ``lsa.sim.suite.run_trial``, or of a study protocol as ``run_session`` steps it:
    ``SimulatedParticipant`` (perceive, decide, stick, ``_aim``, ``answer``), the switch and display of the
    scenario, ``lsa.sim.stick.user_input`` (radial), ``step_kernel``, ``KinematicWorld``; measures as
    ``trial_measures`` / ``observer_time`` / ``override_measures``, then ``PROTOCOL`` (the midpoint question
    when ``pause``). ``ideal_norm``: the outside observer's normaliser (``ideal_observer``, at the control period).
    A frame row is ``frame_columns`` then ``sim_mode`` and the participant's belief o (``SimulatedParticipant.log``)."""
    n_goals, dim = goals.shape
    dt = p.dt
    s = start.copy()
    b = np.full(n_goals, 1.0 / n_goals)
    o = np.full(n_goals, 1.0 / n_goals)  # the participant's belief about the robot
    w = np.full(n_goals, 1.0 / n_goals)  # the outside ideal observer's
    lag = person.lag
    seen = np.zeros((lag, dim))
    where = np.zeros((lag, dim))
    shown = np.zeros((lag, n_goals))
    a_h, a, a_r = np.zeros(dim), np.zeros(dim), np.zeros(dim)
    meant = np.zeros(dim)  # the command the participant meant (SimulatedParticipant.meant)
    to_own, to_wrong, v, stick = np.empty(dim), np.empty(dim), np.empty(dim), np.empty(dim)
    frame_r = np.empty((dim, dim))
    aim_err = np.zeros(dim - 1)
    log_lik = np.empty(n_goals)
    scratch = step_scratch(n_goals, dim, axes)
    log_z, before, work = scratch.log_z, scratch.before, scratch.work
    ideal_log_z = np.empty(n_goals)
    obs_before = np.empty(n_goals)
    obs_log_z = np.empty(n_goals)
    aim = own if decoy < 0 else decoy
    aim_d0 = _dist(goals[aim], s)
    own_d0 = _dist(goals[own], s)
    switch_frame, confident = -1, False
    time, effort, path = 0.0, 0.0, 0.0
    t_obs, right_since = math.nan, math.nan
    since_switch, at_streak = 0.0, 0.0  # stick travel since the switch, and when the last right streak began
    changes, prev_theta = 0, -1
    hit = False
    for d in range(dim):
        hit = hit or s[d] <= lo[d] + 1e-9 or s[d] >= hi[d] - 1e-9
    decoy_entered = False
    pushes, t = 0, 0
    record = frames.shape[0] > 0
    for i in range(len(SUMMARY), len(SUMMARY) + 3):
        summary[i] = -1.0  # the midpoint question, unless asked
    asked = False
    sure, correcting, pushing = 0, 0, 0
    while True:
        # Trial.done
        if _dist(goals[own], s) < p.goal_radius or time >= p.timeout - 1e-9:
            break
        # the confident-wrong switch (run_trial)
        if aim != own:
            d_aim = _dist(goals[aim], s)
            confident = 1.0 - d_aim / aim_d0 >= moment and b[aim] >= confidence
            if confident or d_aim < p.goal_radius:
                aim, switch_frame = own, t
        if display:  # the robot's belief, reaction_delay late, replaces o
            k = t % lag
            for g in range(n_goals):
                shown[k, g] = b[g]
            if t >= lag - 1:
                k = (t - lag + 1) % lag
                for g in range(n_goals):
                    o[g] = shown[k, g]
        else:  # SimulatedParticipant._perceive
            if t >= 1:
                k = (t - 1) % lag
                for d in range(dim):
                    seen[k, d] = a[d] - meant[d]  # c = a − m
                    where[k, d] = s[d] - dt * a[d]
            if t >= lag:
                k = (t - lag) % lag
                if _length(seen[k]) > 1e-9:
                    for g in range(n_goals):
                        obs_before[g] = _dist(goals[g], where[k])
                        obs_log_z[g] = _log_z(where[k], goals[g], obs_before[g], axes, speeds, obs_norm, dt,
                                              p.lambda_e, work)
                    _log_probs(seen[k], _length(seen[k]), where[k], goals, obs_before, obs_log_z, obs_beta_r, dt,
                               p.lambda_e, log_lik)
                    posterior_kernel(o, log_lik, person.observer_floor)
        # SimulatedParticipant._decide, toward aim
        mode = _decide(o, aim, release_conf, correct_conf)
        for d in range(dim):
            stick[d] = 0.0
            meant[d] = 0.0
        if mode != RELEASE:
            for d in range(dim):
                v[d] = goals[aim, d] - s[d]
            _unit(v, to_own)
            if mode == CORRECT:
                wrong = _rival(o, aim)
                for d in range(dim):
                    v[d] = goals[wrong, d] - s[d]
                _unit(v, to_wrong)
                for d in range(dim):
                    v[d] = to_own[d] + (to_own[d] - to_wrong[d])
                _unit(v, stick)
                _user_input(stick, person.dead_zone, p.vmax, meant)  # a full push
            else:  # SimulatedParticipant._aim: OU drift of the D − 1 perpendicular angles
                for d in range(dim):
                    v[d] = person.magnitude * to_own[d]
                _user_input(v, person.dead_zone, p.vmax, meant)
                _frame(to_own, frame_r)
                for j in range(dim - 1):
                    aim_err[j] = person.keep * aim_err[j] + person.shock_gain * (person.direction_sd * noise[pushes, j])
                for d in range(dim):
                    acc = 0.0
                    for j in range(dim - 1):
                        acc += math.tan(aim_err[j]) * frame_r[j + 1, d]
                    v[d] = to_own[d] + acc
                _unit(v, stick)
                magnitude = min(max(person.magnitude + person.magnitude_sd * noise[pushes, dim - 1], 0.0), 1.0)
                for d in range(dim):
                    stick[d] = magnitude * stick[d]
                pushes += 1
        _user_input(stick, person.dead_zone, p.vmax, a_h)  # lsa.sim.stick.user_input, radial
        if record:
            row = frames[t]
            row[0], row[1] = time, 0.0
            for d in range(dim):
                row[2 + d], row[2 + dim + d] = s[d], a_h[d]
            for g in range(n_goals):
                row[2 + 4 * dim + g] = b[g]
                row[6 + 4 * dim + n_goals + g] = o[g]
            row[5 + 4 * dim + n_goals] = mode
        sure += o[own] >= release_conf
        correcting += mode == CORRECT
        pushing += mode != RELEASE
        target, beta, leg, _, _ = step_kernel(method, s, a_h, b, lam, goals, p, norm_, judge_norm, local, axes,
                                              speeds, hop, a, a_r, scratch)
        if record:
            for d in range(dim):
                row[2 + 2 * dim + d], row[2 + 3 * dim + d] = a_r[d], a[d]
            row[2 + 4 * dim + n_goals], row[3 + 4 * dim + n_goals], row[4 + 4 * dim + n_goals] = target, beta, leg
        # measures that read this frame
        right_since, at_streak, changes = _theta_seen(target, prev_theta, own, time, since_switch, right_since,
                                                      at_streak, changes)
        prev_theta = target
        if switch_frame >= 0 and _dist(goals[decoy], s) < p.goal_radius and _dist(goals[own], s) >= p.goal_radius:
            decoy_entered = True
        speed = _length(a)
        if speed > 1e-9 and math.isnan(t_obs):  # observer_time: the robot's Eq. 4, at dt, on the fused motion
            if p.h_reward == dt:
                ideal_log_z[:] = log_z
            else:
                for g in range(n_goals):
                    ideal_log_z[g] = _log_z(s, goals[g], before[g], axes, speeds, ideal_norm, dt, p.lambda_e, work)
            _log_probs(a, speed, s, goals, before, ideal_log_z, p.beta_r, dt, p.lambda_e, log_lik)
            posterior_kernel(w, log_lik, p.floor)
            if w[own] >= p.observer_sure:
                t_obs = (t + 1) * dt
        effort += _length(a_h)
        if switch_frame >= 0:
            since_switch += _length(a_h)
        # KinematicWorld.step
        scale = p.vmax / speed if speed > p.vmax else 1.0
        for d in range(dim):
            x = s[d] + dt * (a[d] * scale)
            v[d] = min(max(x, lo[d]), hi[d])
        path += _dist(v, s)
        for d in range(dim):
            s[d] = v[d]
            hit = hit or s[d] <= lo[d] + 1e-9 or s[d] >= hi[d] - 1e-9
        time += dt
        t += 1
        if pause and not asked and 1.0 - _dist(goals[own], s) / own_d0 >= 0.5:  # StudySession's midpoint pause
            asked = True
            answer = argmax_kernel(o)  # SimulatedParticipant.answer
            summary[len(SUMMARY)] = argmax_kernel(b)
            summary[len(SUMMARY) + 1] = answer == own and o[answer] >= person.answer_confidence
            summary[len(SUMMARY) + 2] = answer
    right_since, at_streak, changes = _theta_seen(argmax_kernel(b), prev_theta, own, time, since_switch, right_since,
                                                  at_streak, changes)
    summary[0] = t
    summary[1] = right_since
    summary[2] = t_obs
    summary[3] = effort / t
    summary[4] = time
    summary[5] = path
    summary[6] = _dist(goals[own], s) < p.goal_radius
    summary[7] = changes > p.max_changes
    summary[8] = hit
    summary[9] = switch_frame
    summary[10] = confident
    if switch_frame >= 0:
        t_switch = switch_frame * dt
        summary[11] = math.nan if math.isnan(right_since) else max(right_since - t_switch, 0.0)
        summary[12] = (since_switch if math.isnan(right_since) else at_streak) * dt
    else:
        summary[11], summary[12] = math.nan, math.nan
    summary[13] = decoy_entered
    summary[14] = not summary[6] and math.isnan(summary[1])
    summary[len(SUMMARY) + 3], summary[len(SUMMARY) + 4], summary[len(SUMMARY) + 5] = sure, correcting, pushing


def _trials(methods, displays, owns, decoys, moments, confidences, lams, pauses, release_conf, correct_conf, noise,
            start, goals, lo, hi, p, norm_, judge_norm, ideal_norm, obs_norm, obs_beta_r, local, axes, speeds, hop,
            person, frames, summary):
    for i in nb.prange(owns.shape[0]):
        trial_kernel(methods[i], displays[i], owns[i], decoys[i], moments[i], confidences[i], lams[i], pauses[i],
                     release_conf[i], correct_conf[i], noise[i], start, goals, lo, hi, p, norm_, judge_norm,
                     ideal_norm, obs_norm, obs_beta_r, local, axes, speeds, hop, person, frames[i], summary[i])


_TRIALS = serial_and_parallel(_trials)


class Engine:
    """The compiled suite for one preset: steps of any method (``step``) and whole trials (``trials``).

    Parameters
    ----------
    preset : StudyPreset
        2D or 3D, any number of goals (checked by ``check_preset``).
    normaliser : {"auto", "table", "exact"}
        log Z of Eq. 4: "auto" is the table in 2D and the exact sum in 3D.
    observer_sure, max_changes :
        The suite's thresholds (``lsa.sim.suite.OBSERVER_SURE``, ``OSCILLATION_CHANGES``).
    """

    def __init__(self, preset: StudyPreset, normaliser: str = "auto", *, observer_sure: float = 0.8,
                 max_changes: int = 3):
        check_preset(preset)
        kind = ("table" if preset.dim == 2 else "exact") if normaliser == "auto" else normaliser
        if kind not in ("table", "exact"):
            raise ValueError(f"normaliser must be 'auto', 'table' or 'exact', got {normaliser!r}")
        spec = SharedAutonomy.from_preset(preset, lam=0.0)  # the specification's constructors check every value
        self.preset, self.kind = preset, kind
        self.goals, self.model = spec.goals, spec.model
        self.norm = make_normaliser(self.model, kind)
        self.judge_norm = make_normaliser(spec.policy.model, kind)  # Eq. 7's judge
        self.p = params(preset, observer_sure, max_changes)
        self.local = spec.policy.local_candidates
        self.axes, self.speeds = action_axes(self.model.actions), self.model.action_speeds
        self.hop = Hindsight(preset).candidates

    def step(self, methods, states, a_h, beliefs, lams, *, parallel: bool | None = None) -> dict:
        """One step of N trials (method names per trial); updates ``beliefs`` (N, G) in place.
        ``parallel``: over all cores (default from ``PARALLEL_FROM`` trials on)."""
        n, dim = np.shape(states)
        parallel = n >= PARALLEL_FROM if parallel is None else parallel
        codes = np.array([METHOD_CODES[m] for m in methods], dtype=np.int64)
        out = dict(action=np.empty((n, dim)), a_r=np.empty((n, dim)), theta_star=np.empty(n, np.int64),
                   beta=np.empty(n), legibility=np.empty(n), distance=np.empty(n), updated=np.empty(n, np.bool_))
        _STEPS[bool(parallel)](codes, np.ascontiguousarray(states, dtype=float), np.ascontiguousarray(a_h, dtype=float), beliefs,
                  np.asarray(lams, dtype=float), self.goals, self.p, self.norm, self.judge_norm, self.local,
                  self.axes, self.speeds, self.hop, out["action"], out["a_r"], out["theta_star"], out["beta"],
                  out["legibility"], out["distance"], out["updated"])
        return out

    def trials(self, rows, *, switch=None, pauses=None, frames: bool = False, parallel: bool | None = None):
        """Whole trials on this engine's preset: ``rows`` of (method, λ, participant, trial index, goal);
        ``switch`` a scenario's confident-wrong switch (``Scenario.switch``), ``pauses`` per row whether the
        protocol asks its midpoint question. Returns the summary array (N, len(SUMMARY) + len(PROTOCOL)) and,
        if asked, the frame store (columns: ``frame_columns``, ``sim_mode``, then o per goal)."""
        preset = self.preset
        people = [r[2] for r in rows]
        for person in people:
            if type(person) is not SimulatedParticipant:
                raise ValueError(f"the engine simulates SimulatedParticipant only, got {type(person).__name__}; "
                                 "use lsa.sim.suite.run_trial")
        first = people[0]
        pp = first.params
        if any(q.params != pp for q in people):
            raise ValueError("the engine runs one ParticipantParams per batch")
        keep = float(np.exp(-preset.dt / pp.noise_time))
        person = Person(first.delay_frames(preset), keep, float(np.sqrt(1 - keep**2)), pp.direction_sd,
                        pp.stick_magnitude, pp.magnitude_sd, preset.dead_zone, OBSERVER_FLOOR, pp.answer_confidence)
        observer = first.observer_model(preset)
        obs_norm = make_normaliser(observer, self.kind)
        ideal_norm = make_normaliser(ideal_observer(preset), self.kind)
        n = len(rows)
        noise = np.stack([stick_noise(q.seed, k, preset) for (_, _, q, k, _) in rows])
        lo = np.asarray(preset.workspace_lo, dtype=float) + preset.agent_radius
        hi = np.asarray(preset.workspace_hi, dtype=float) - preset.agent_radius
        store = np.zeros((n, noise.shape[1] if frames else 0, frame_width(preset.dim, len(self.goals))))
        summary = np.zeros((n, len(SUMMARY) + len(PROTOCOL)))
        parallel = n >= PARALLEL_FROM if parallel is None else parallel
        _TRIALS[bool(parallel)](
            np.array([METHOD_CODES[r[0]] for r in rows], dtype=np.int64), np.array([r[0] == "display" for r in rows]),
            np.array([r[4] for r in rows], dtype=np.int64), np.full(n, -1 if switch is None else switch.decoy),
            np.full(n, 0.0 if switch is None else switch.moment), np.full(n, 1.0 if switch is None else switch.confidence),
            np.array([r[1] for r in rows], dtype=float),
            np.zeros(n, np.bool_) if pauses is None else np.asarray(pauses, dtype=np.bool_),
            np.array([q.release_confidence for q in people]), np.array([q.correct_confidence for q in people]), noise,
            preset.start_array(), self.goals, lo, hi, self.p, self.norm, self.judge_norm, ideal_norm, obs_norm,
            observer.beta_r, self.local, self.axes, self.speeds, self.hop, person, store, summary)
        return (summary, store) if frames else summary


def frame_width(dim: int, n_goals: int) -> int:
    """Columns of an engine frame row: ``frame_columns(dim, n_goals)``, ``sim_mode``, o per goal."""
    return 6 + 4 * dim + 2 * n_goals
