"""The compiled engine: one step of shared autonomy, and whole trials, for N trials at once, 2D or 3D.

What it runs: a state of D = 2 or 3 coordinates, G >= 2 goals, the paper's method and the other assistance
methods of ``lsa.sim.baselines`` (method codes below), the simulated participant of ``lsa.sim.participants``
or a behaviour variant of ``lsa.sim.behaviour`` (each trial its own parameters) in ``KinematicWorld``, the confident-wrong switch and the display of a scenario, and the suite's measures.
Whole studies (``lsa.sim.studies``), the open-questions suite (``lsa.sim.suite``) and the sweeps run here;
``lsa.sim.batch.BatchSharedAutonomy`` is ``SharedAutonomy``'s interface over ``Engine.step``.

It is built from the stages of ``lsa.sim.kernels``, each named after the function it mirrors:
``step_kernel`` is ``SharedAutonomy.step`` (Eq. 1) made of Eq. 4's normaliser (``lsa.stats.logz``), Eq. 8's
choice (``act_kernel``: the cone, Eq. 7 and Eq. 9 per candidate), Eqs. 11-13, the method's fusion (Eq. 10 or
a baseline's) and Eq. 2; ``trial_kernel`` is ``lsa.sim.suite.run_trial`` made of the participant's perceive,
decide and stick (aim), or a behaviour variant's stick (``behaviour_stick_kernel``), the stick's dead zone, the world's step and the measures. ``tests/sim/test_engine.py``
holds each step to the specification to 1e-12 and each trial, frame by frame, to ``run_trial``.

The normaliser. 2D: ``lsa.stats.logz.LogZTable`` (log Z over distance, error measured and bounded at 1e-9
nats when built) or the exact sum. 3D: the exact sum by default, or ``lsa.stats.logz.LogZTable3D``. The
Fibonacci action grid has no continuous rotation symmetry, so log Z depends on the direction to the goal as
well as the distance: at the CR5 preset it varies by 5e-3 to 1e-2 nats over directions (``anisotropy``). A
table over distance and direction at 1e-9 nats would take gigabytes; the 3D table holds 1e-6 nats in 5 MB
(measured when built), so it is an option (``normaliser="table"``), not the default: the default keeps a 3D
cohort equal to the per-step kit's frame by frame.

Serial for small N: below ``PARALLEL_FROM`` trials a batch runs on one thread (a thread pool costs more
than it gives at a handful of trials), and sweep workers always run one thread each. The steps of a batch
go out in ``CHUNKS`` fixed runs, each with its scratch made once: the results never depend on the threads.

Horizons, as ``SharedAutonomy.from_preset`` builds them: Eq. 5's Δt in the belief is ``h_reward``, Eq. 7
judges a candidate with the judge model (Δt ``h_legibility``, β_r scaled by h_reward / h_legibility,
``UserModel.scaled``, with its own normaliser) and Eq. 9 looks ahead ``h_q``; the world, the participant and
the suite's outside observer step at the control period.

Preset options: the engine follows the horizons above and the options in ``FOLLOWS``; any other value is
refused with the option's name (``check_preset``), never silently run as something else.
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
from lsa.sim.behaviour import (
    DRAWS_PER_FRAME,
    BehaviourParams,
    BehaviourParticipant,
    behaviour_draws,
    frames_per_step,
)
from lsa.sim.kernels import (
    B_AXIS_KEEP,
    B_BIAS,
    B_CENTRE,
    B_DIRECTION_SD,
    B_FULL,
    B_GOAL,
    B_KEEP,
    B_MAGNITUDE,
    B_MAGNITUDE_SD,
    B_ONOFF,
    B_PATTERN,
    B_PRESS,
    B_RATE,
    B_RELEASE,
    B_SHOCK_GAIN,
    B_SIDE,
    B_WIDTH,
    BEHAVIOUR_WIDTH,
    CORRECT,
    N_PATTERNS,
    ONOFF_HAZARD,
    ONOFF_NONE,
    ONOFF_THRESHOLD,
    PATTERN_AIM,
    PATTERN_AXIS,
    RELEASE,
    act_kernel,
    answer_kernel,
    argmax_kernel,
    behaviour_stick_kernel,
    beta_kernel,
    blend_kernel,
    cone_frame_kernel,
    confidence_modulation_kernel,
    decide_kernel,
    display_kernel,
    distance_kernel,
    distance_modulation_kernel,
    fixed_share_kernel,
    hindsight_kernel,
    legibility_kernel,
    length_kernel,
    linear_share_kernel,
    log_prob_kernel,
    offsets_kernel,
    perceive_kernel,
    posterior_kernel,
    serial_and_parallel,
    share_blend_kernel,
    stick_kernel,
    switch_kernel,
    theta_seen_kernel,
    touches_wall_kernel,
    user_input_kernel,
    world_step_kernel,
)
from lsa.sim.participants import OBSERVER_FLOOR, SimulatedParticipant, ou_gains, stick_noise
from lsa.stats.logz import action_axes, log_z_kernel, log_z_work, make_normaliser

PAPER, BLEND_FIXED, BLEND_LINEAR, HINDSIGHT = range(4)
METHOD_CODES = {"paper": PAPER, "blend-fixed": BLEND_FIXED, "blend-linear": BLEND_LINEAR, "hindsight": HINDSIGHT,
                "display": PAPER}
PARALLEL_FROM = 64  # trials; a parallel launch costs more than it saves below this (measured: benchmarks/)
CHUNKS = 64  # a batch's steps in this many runs (a fixed count: results never depend on the threads)
# What the engine follows of a preset's options; any other value is refused by name.
FOLLOWS = {"normaliser": ("actions",), "update_order": ("act-then-update",), "candidates": ("cone",),
           "floor_kind": ("mix",), "stick_mapping": ("radial",), "wait_for_input": (False,), "arrival": ("land", "none")}

# The system's scalars (Eqs. 2, 4, 5, 8, 10-13, the world) and the suite's two measure thresholds, one tuple
# for the kernels: dt is the control period, h_reward Eq. 5's Δt in the belief, h_judge and beta_judge Eq. 7's,
# h_q Eq. 9's look-ahead.
Params = namedtuple("Params", "beta_r lambda_e dt q_unit beta_base beta_min b_thresh d_min d_max eps floor vmax "
                              "goal_radius timeout observer_sure max_changes h_reward h_judge beta_judge h_q "
                              "landing_reach")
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
    Eqs. 5, 7 and 9 and the options in ``FOLLOWS``."""
    if preset.dim not in (2, 3):
        raise ValueError(f"the engine runs 2D and 3D states, {preset.name!r} is {preset.dim}-D")
    for option, followed in FOLLOWS.items():
        if getattr(preset, option) not in followed:
            raise ValueError(f"the engine does not follow {option}={getattr(preset, option)!r} of {preset.name!r} "
                             f"(it follows {followed}); use the per-step SharedAutonomy or lsa.sim.suite.run_trial")


def params(preset: StudyPreset, observer_sure: float = 0.8, max_changes: int = 3) -> Params:
    """The preset's scalars and the suite's two measure thresholds (``lsa.sim.suite``)."""
    beta_judge = preset.beta_r * preset.h_reward / preset.h_legibility  # as UserModel.scaled
    return Params(preset.beta_r, preset.lambda_e, preset.dt, preset.q_unit, preset.beta_base, preset.beta_min,
                  preset.b_thresh, preset.d_min, preset.d_max, preset.eps, preset.belief_floor, preset.vmax,
                  preset.goal_radius, preset.timeout, observer_sure, max_changes, preset.h_reward,
                  preset.h_legibility, beta_judge, preset.h_q,
                  preset.vmax * preset.h_q if preset.arrival == "land" else -1.0)  # as LegiblePolicy.landing_reach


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


# -- the step ----------------------------------------------------------------------------------

# What one trial's step (step_kernel) writes besides its outputs, made once per trial or chunk of steps
# (step_scratch): allocating in every step costs more than the step's arithmetic and stalls the threads.
Scratch = namedtuple("Scratch", "log_z judge_log_z before work u frame log_prob c after rel")


@nb.njit(cache=True)
def step_scratch(n_goals, dim, axes):
    """The buffers ``step_kernel`` writes into. Mirrors numpy.empty."""
    return Scratch(np.empty(n_goals), np.empty(n_goals), np.empty(n_goals), log_z_work(axes), np.empty(dim),
                   np.empty((dim, dim)), np.empty(n_goals), np.empty(dim), np.empty(dim), np.empty((dim, n_goals)))


@nb.njit(cache=True, inline="always")
def log_normalisers_kernel(s, goals, axes, speeds, norm_, judge_norm, p, scratch):
    """Mirrors lsa.core.model.UserModel.log_normaliser (Eq. 4).
    ‖θ − s‖ and log Z(s, θ) per goal into the ``scratch``: the belief's model (Δt h_reward) and, when its
    horizon differs, Eq. 7's judge (h_judge); returns the judge's (the belief's when they coincide)."""
    judged = p.h_judge != p.h_reward  # SharedAutonomy.from_preset: the judge is the belief's model otherwise
    before, log_z, judge_log_z, work = scratch.before, scratch.log_z, scratch.judge_log_z, scratch.work
    for g in range(goals.shape[0]):
        before[g] = distance_kernel(goals[g], s)
        log_z[g] = log_z_kernel(s, goals[g], before[g], axes, speeds, norm_, p.h_reward, p.lambda_e, work)
        if judged:
            judge_log_z[g] = log_z_kernel(s, goals[g], before[g], axes, speeds, judge_norm, p.h_judge, p.lambda_e,
                                          work)
    return judge_log_z if judged else log_z


@nb.njit(cache=True)
def step_kernel(method, s, a_h, b, lam, goals, p, norm_, judge_norm, local, axes, speeds, hop, out_a, out_a_r,
                scratch):
    """Mirrors lsa.core.assist.SharedAutonomy.step (Eq. 1).
    One step of an ``lsa.sim.baselines`` method for one trial, in the paper's order: act on b^t (Eqs. 4, 7-9,
    11-13), fuse (Eq. 10, or the method's ``fuse``), then update b to b^{t+1} in place (Eq. 2). ``norm_`` is
    the belief's normaliser (Δt h_reward), ``judge_norm`` that of Eq. 7's judge (h_judge). Fills the
    ``scratch``'s ``log_z``, ``before`` (‖θ − s‖) and ``rel`` (θ − s) per goal; returns θ*, β, L(a_R), d,
    updated."""
    n_goals, dim = goals.shape
    before, log_z, log_prob, rel = scratch.before, scratch.log_z, scratch.log_prob, scratch.rel
    judge_log_z = log_normalisers_kernel(s, goals, axes, speeds, norm_, judge_norm, p, scratch)
    offsets_kernel(goals, s, rel)
    target = argmax_kernel(b)
    goal = goals[target]
    dist = before[target]
    u = scratch.u
    for d in range(dim):
        u[d] = (goal[d] - s[d]) / dist if dist > 0 else (1.0 if d == 0 else 0.0)
    cone_frame_kernel(u, scratch.frame)
    best_leg = act_kernel(local, scratch.frame, s, goal, target, rel, before, judge_log_z, lam, p, log_prob, out_a_r)
    alpha = confidence_modulation_kernel(b[target], p.b_thresh)
    gamma = distance_modulation_kernel(dist, p.d_min, p.d_max)
    beta = beta_kernel(alpha, gamma, p.beta_base, p.beta_min)
    updated = length_kernel(a_h) >= p.eps
    if method == PAPER:
        blend_kernel(a_h, out_a_r, beta, updated, out_a)
    elif method == BLEND_FIXED or method == BLEND_LINEAR:
        share = fixed_share_kernel(p.beta_base) if method == BLEND_FIXED else linear_share_kernel(
            b[target], n_goals, p.beta_min)
        share_blend_kernel(a_h, out_a_r, share, out_a)
        beta = 1.0 - share
    else:
        hindsight_kernel(a_h, s, b, goals, hop, p.vmax, p.dt, scratch.c, scratch.after, out_a_r, out_a)
        # Hindsight.fuse scores its a_R with the belief's model (Assistance.model), not the judge
        log_prob_kernel(out_a_r[0], out_a_r[1], out_a_r[dim - 1], length_kernel(out_a_r), rel[0], rel[1],
                        rel[dim - 1], dim == 3, before, log_z, p.beta_r, p.h_reward, p.lambda_e, log_prob)
        best_leg, beta = legibility_kernel(log_prob, target), math.nan
    if updated:  # Eq. 2 after acting
        log_prob_kernel(a_h[0], a_h[1], a_h[dim - 1], length_kernel(a_h), rel[0], rel[1], rel[dim - 1], dim == 3,
                        before, log_z, p.beta_r, p.h_reward, p.lambda_e, log_prob)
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


# -- the trial ---------------------------------------------------------------------------------

# The participant's scratch (stick_kernel, perceive_kernel), made once per trial.
TrialScratch = namedtuple("TrialScratch", "to_own to_wrong v frame obs_before obs_log_z obs_rel log_lik work")


@nb.njit(cache=True, inline="always")
def observer_kernel(w, a, speed, s, goals, scratch, ideal_norm, axes, speeds, p, ideal_log_z, log_lik):
    """Mirrors lsa.sim.suite.observer_time.
    The outside ideal observer's Eq. 2 update of ``w`` on the fused motion ``a`` (the robot's Eq. 4 at the
    control period), reading the step's ‖θ − s‖, θ − s and, when Eq. 5's horizon is the control period, its
    log Z from ``scratch``."""
    dt = p.dt
    if p.h_reward == dt:
        ideal_log_z[:] = scratch.log_z
    else:
        for g in range(goals.shape[0]):
            ideal_log_z[g] = log_z_kernel(s, goals[g], scratch.before[g], axes, speeds, ideal_norm, dt, p.lambda_e,
                                          scratch.work)
    rel, dim = scratch.rel, a.shape[0]
    log_prob_kernel(a[0], a[1], a[dim - 1], speed, rel[0], rel[1], rel[dim - 1], dim == 3, scratch.before,
                    ideal_log_z, p.beta_r, dt, p.lambda_e, log_lik)
    posterior_kernel(w, log_lik, p.floor)


@nb.njit(cache=True)
def trial_kernel(method, display, own, decoy, moment, confidence, lam, pause, release_conf, correct_conf, noise,
                 start, goals, lo, hi, p, norm_, judge_norm, ideal_norm, obs_norm, obs_beta_r, local, axes, speeds,
                 hop, person, beh, draws, frames, summary):
    """Mirrors lsa.sim.suite.run_trial.
    One trial, or one of a study protocol as ``run_session`` steps it: each frame the scenario's switch
    (``switch_kernel``) and display (``display_kernel``) or the participant's ``perceive_kernel``, its
    ``decide_kernel`` and ``stick_kernel``, the dead zone (``user_input_kernel``), ``step_kernel``, the
    measures and ``KinematicWorld``'s step (``world_step_kernel``); then the measures as ``trial_measures`` /
    ``observer_time`` / ``override_measures``, and ``PROTOCOL`` (the midpoint question when ``pause``).
    ``ideal_norm``: the outside observer's normaliser (``ideal_observer``, at the control period). A frame row is
    ``frame_columns`` then ``sim_mode`` and the participant's belief o (``SimulatedParticipant.log``).
    ``beh``: the participant's behaviour variant (``behaviour_row``; ``ONOFF_NONE``: today's participant) and
    ``draws`` its per-frame uniforms (``lsa.sim.behaviour.behaviour_draws``); a behaviour participant decides
    and pushes in ``behaviour_stick_kernel`` instead of ``decide_kernel`` and ``stick_kernel``."""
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
    stick, v = np.empty(dim), np.empty(dim)
    aim_err = np.zeros(dim - 1)
    log_lik = np.empty(n_goals)
    scratch = step_scratch(n_goals, dim, axes)
    ws = TrialScratch(np.empty(dim), np.empty(dim), np.empty(dim), np.empty((dim, dim)), np.empty(n_goals),
                      np.empty(n_goals), np.empty((dim, n_goals)), log_lik, scratch.work)
    ideal_log_z = np.empty(n_goals)
    aim = own if decoy < 0 else decoy
    aim_d0 = distance_kernel(goals[aim], s)
    own_d0 = distance_kernel(goals[own], s)
    switch_frame, confident = -1, False
    time, effort, path = 0.0, 0.0, 0.0
    t_obs, right_since = math.nan, math.nan
    since_switch, at_streak = 0.0, 0.0  # stick travel since the switch, and when the last right streak began
    changes, prev_theta = 0, -1
    hit = touches_wall_kernel(s, lo, hi)
    decoy_entered = False
    pushes, t = 0, 0
    behaving = beh[B_ONOFF] != ONOFF_NONE
    if behaving:  # ``aim`` pushes with the behaviour's own aiming error and strength
        person = Person(person.lag, beh[B_KEEP], beh[B_SHOCK_GAIN], beh[B_DIRECTION_SD], beh[B_MAGNITUDE],
                        beh[B_MAGNITUDE_SD], person.dead_zone, person.observer_floor, person.answer_confidence)
    pattern = 0  # the behaviour's sign pattern (0: at rest) and its axes' magnitudes
    magnitude = np.zeros(3)
    offset, side, per_axis, probs = np.empty(dim), np.empty(dim), np.empty((3, 3)), np.empty(N_PATTERNS)
    record = frames.shape[0] > 0
    for i in range(len(SUMMARY), len(SUMMARY) + 3):
        summary[i] = -1.0  # the midpoint question, unless asked
    asked = False
    sure, correcting, pushing = 0, 0, 0
    while True:
        if distance_kernel(goals[own], s) < p.goal_radius or time >= p.timeout - 1e-9:  # Trial.done
            break
        if aim != own:
            aim, switched, confident = switch_kernel(s, goals, aim, own, aim_d0, moment, confidence, b,
                                                     p.goal_radius)
            if switched:
                switch_frame = t
        if display:
            display_kernel(t, lag, b, shown, o)
        else:
            perceive_kernel(t, lag, a, meant, s, dt, seen, where, o, goals, axes, speeds, obs_norm, obs_beta_r,
                            p.lambda_e, person.observer_floor, ws)
        noise_row = noise[min(pushes, noise.shape[0] - 1)]
        if behaving:
            mode, drew, pattern = behaviour_stick_kernel(t == 0, beh, draws[t], s, goals, aim, own_d0, o, pattern,
                                                         noise_row, person, p.vmax, p.goal_radius, aim_err, ws,
                                                         offset, side, per_axis, probs, magnitude, stick, meant)
            pushes += drew
        else:
            mode = decide_kernel(o, aim, release_conf, correct_conf)
            pushes += stick_kernel(mode, s, goals, aim, o, noise_row, person, p.vmax, aim_err, ws, stick, meant)
        user_input_kernel(stick, person.dead_zone, p.vmax, a_h)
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
        right_since, at_streak, changes = theta_seen_kernel(target, prev_theta, own, time, since_switch,
                                                            right_since, at_streak, changes)
        prev_theta = target
        if switch_frame >= 0 and distance_kernel(goals[decoy], s) < p.goal_radius and \
                distance_kernel(goals[own], s) >= p.goal_radius:
            decoy_entered = True
        speed = length_kernel(a)
        if speed > 1e-9 and math.isnan(t_obs):
            observer_kernel(w, a, speed, s, goals, scratch, ideal_norm, axes, speeds, p, ideal_log_z, log_lik)
            if w[own] >= p.observer_sure:
                t_obs = (t + 1) * dt
        effort += length_kernel(a_h)
        if switch_frame >= 0:
            since_switch += length_kernel(a_h)
        moved, touched = world_step_kernel(s, a, dt, p.vmax, lo, hi, v)
        path += moved
        hit = hit or touched
        time += dt
        t += 1
        if pause and not asked and 1.0 - distance_kernel(goals[own], s) / own_d0 >= 0.5:  # StudySession's pause
            asked = True
            understood, answer = answer_kernel(o, own, person.answer_confidence)
            summary[len(SUMMARY)] = argmax_kernel(b)
            summary[len(SUMMARY) + 1] = understood
            summary[len(SUMMARY) + 2] = answer
    right_since, at_streak, changes = theta_seen_kernel(argmax_kernel(b), prev_theta, own, time, since_switch,
                                                        right_since, at_streak, changes)
    summary[0] = t
    summary[1] = right_since
    summary[2] = t_obs
    summary[3] = effort / t
    summary[4] = time
    summary[5] = path
    summary[6] = distance_kernel(goals[own], s) < p.goal_radius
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
            person, beh, draws, frames, summary):
    for i in nb.prange(owns.shape[0]):
        trial_kernel(methods[i], displays[i], owns[i], decoys[i], moments[i], confidences[i], lams[i], pauses[i],
                     release_conf[i], correct_conf[i], noise[i], start, goals, lo, hi, p, norm_, judge_norm,
                     ideal_norm, obs_norm, obs_beta_r, local, axes, speeds, hop, person, beh[i], draws[i], frames[i],
                     summary[i])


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
        if asked, the frame store (columns: ``frame_columns``, ``sim_mode``, then o per goal).

        A participant is a ``SimulatedParticipant`` or a ``lsa.sim.behaviour.BehaviourParticipant``, each row
        with its own ``behaviour`` (a cohort's people differ); all share one ``ParticipantParams`` (the
        observer, delay and answers: one Eq. 4 observer normaliser per batch)."""
        preset = self.preset
        people = [r[2] for r in rows]
        for person in people:
            if type(person) not in (SimulatedParticipant, BehaviourParticipant):
                raise ValueError(f"the engine simulates SimulatedParticipant and BehaviourParticipant only, got "
                                 f"{type(person).__name__}; use lsa.sim.suite.run_trial")
        first = people[0]
        pp = first.params
        if any(q.params != pp for q in people):
            raise ValueError("the engine runs one ParticipantParams per batch")
        person = Person(first.delay_frames(preset), *ou_gains(preset.dt, pp.noise_time), pp.direction_sd,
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
        behaving = [isinstance(q, BehaviourParticipant) for q in people]
        beh = np.stack([behaviour_row(q.behaviour if b else None, preset.dt) for q, b in zip(people, behaving,
                                                                                          strict=True)])
        draws = np.zeros((n, noise.shape[1] if any(behaving) else 0, DRAWS_PER_FRAME))
        for i, (_, _, q, k, _) in enumerate(rows):
            if behaving[i]:
                draws[i] = behaviour_draws(q.seed, k, preset)
        parallel = n >= PARALLEL_FROM if parallel is None else parallel
        _TRIALS[bool(parallel)](
            np.array([METHOD_CODES[r[0]] for r in rows], dtype=np.int64), np.array([r[0] == "display" for r in rows]),
            np.array([r[4] for r in rows], dtype=np.int64), np.full(n, -1 if switch is None else switch.decoy),
            np.full(n, 0.0 if switch is None else switch.moment), np.full(n, 1.0 if switch is None else switch.confidence),
            np.array([r[1] for r in rows], dtype=float),
            np.zeros(n, np.bool_) if pauses is None else np.asarray(pauses, dtype=np.bool_),
            np.array([q.release_confidence for q in people]), np.array([q.correct_confidence for q in people]), noise,
            preset.start_array(), self.goals, lo, hi, self.p, self.norm, self.judge_norm, ideal_norm, obs_norm,
            observer.beta_r, self.local, self.axes, self.speeds, self.hop, person, beh, draws, store, summary)
        return (summary, store) if frames else summary


def behaviour_row(b: BehaviourParams | None, dt: float) -> np.ndarray:
    """``b`` as the engine's row of floats (the layout of ``lsa.sim.kernels``' ``B_*``); None: today's
    ``SimulatedParticipant``. ``aim``'s correlation time becomes the per-frame keep of its OU error at ``dt``."""
    row = np.zeros(BEHAVIOUR_WIDTH)
    if b is None:
        row[B_ONOFF], row[B_RATE] = ONOFF_NONE, 1.0
        return row
    row[B_ONOFF] = ONOFF_THRESHOLD if b.onoff == "threshold" else ONOFF_HAZARD
    row[B_PATTERN] = PATTERN_AIM if b.pattern == "aim" else PATTERN_AXIS
    row[B_CENTRE], row[B_WIDTH] = b.release_centre, b.release_width
    row[B_RELEASE:B_RELEASE + 3], row[B_PRESS:B_PRESS + 3] = b.release_hazard, b.press_hazard
    row[B_DIRECTION_SD] = b.direction_sd
    row[B_KEEP], row[B_SHOCK_GAIN] = ou_gains(dt, b.noise_time)  # as SimulatedParticipant._aim
    row[B_MAGNITUDE], row[B_MAGNITUDE_SD] = b.stick_magnitude, b.magnitude_sd
    row[B_BIAS:B_BIAS + 3], row[B_GOAL:B_GOAL + 3], row[B_SIDE:B_SIDE + 3] = b.axis_bias, b.axis_goal, b.axis_side
    row[B_RATE] = frames_per_step(b, dt)
    row[B_AXIS_KEEP], row[B_FULL:B_FULL + 3] = b.axis_keep ** row[B_RATE], b.axis_full
    return row


def frame_width(dim: int, n_goals: int) -> int:
    """Columns of an engine frame row: ``frame_columns(dim, n_goals)``, ``sim_mode``, o per goal."""
    return 6 + 4 * dim + 2 * n_goals
