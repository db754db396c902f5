"""The batched 2D engine: N independent trials per call, compiled with numba.

The per-equation functions (``lsa.core.model``, ``lsa.core.legibility``, ``lsa.core.authority``,
``lsa.core.assist``) are the specification. This module fuses one shared-autonomy
step (Eq. 1: Eqs. 2, 4, 5, 7-13 in the order of ``SharedAutonomy.step``) into a
compiled loop over trials, and runs whole synthetic 2D studies on it: the
simulated participant of ``lsa.sim.participants``, the kinematic world and the
§IV-A protocol, every trial of a cohort at once. ``tests/test_batch.py`` holds it
to the specification: each step to 1e-12 on random inputs, each simulated trial
frame by frame against the per-step kit.

Where it is used: the live what-if notebook (07) and ``lsa.sim.sweep``. Where the
pymunk world is still needed: ``make data`` and the live studies keep
``PlaneWorld``, whose walls stop the agent by contact; the engine's world is
``KinematicWorld``'s box clip, which agrees with pymunk in free space, where the
2D study's trials stay (``tests/test_batch.py`` compares the two cohorts).

The normaliser. log Z(s, θ) of Eq. 4 is a sum over the 289 user actions per goal,
most of a step's cost. The 2D action grid is symmetric under rotation by its
direction step, so beyond two full-speed steps from a goal log Z depends on the
distance alone, up to terms below 1e-15 (the angular Fourier terms of an analytic
function at order 72). ``LogZTable`` tabulates it over 1/d and interpolates
(Catmull-Rom); closer than that it is computed exactly. Each table measures its
own error against the exact sum when built and refuses to serve above
``TABLE_TOLERANCE``. ``normaliser="exact"`` skips the table altogether.
"""

from __future__ import annotations

import functools
import math
from collections import namedtuple
from dataclasses import dataclass

import numba as nb
import numpy as np
import pandas as pd

from lsa.core import checks
from lsa.core.assist import SharedAutonomy
from lsa.core.model import UserModel
from lsa.core.presets import PAPER_2D, StudyPreset
from lsa.data import __version__
from lsa.data.logs import TRIAL_FIELDS, coerce_trials, frame_columns
from lsa.data.protocol import plane_protocol
from lsa.sim.kernels import CORRECT, PUSH, RELEASE
from lsa.sim.kernels import argmax_kernel as _argmax
from lsa.sim.kernels import catmull_rom_kernel as _interpolate
from lsa.sim.kernels import decide_kernel as _decide
from lsa.sim.kernels import log_z_kernel as _log_z
from lsa.sim.kernels import posterior_kernel as _posterior
from lsa.sim.kernels import progress_kernel as _progress
from lsa.sim.kernels import rival_kernel as _rival
from lsa.sim.participants import (
    MODES,
    OBSERVER_FLOOR,
    ParticipantParams,
    SimulatedParticipant,
    stick_noise,
)
from lsa.sim.stick import apply_dead_zone

TABLE_SIZE = 4096  # points over 1/d; at the 2D preset the measured error is 5.5e-14 nats
TABLE_TOLERANCE = 1e-9  # nats: largest log Z error a table may have (|Δ Eq. 7| <= 2x, |Δ log b| <= 2x per step)
TABLE_CHECKS = 2000  # random (d, angle) points each table is checked at when built
FAR = 1e12  # length standing for d = ∞ (w = 1/d = 0) in the table
TINY = float(np.finfo(float).tiny)
NO_GOAL = -1

# Scalars of one system (Eqs. 4, 5, 8, 10-13 and the Eq. 2 floor), in one tuple for the kernels: dt is the
# control period, h_reward Eq. 5's Δt in the belief, h_judge and beta_judge Eq. 7's, h_q Eq. 9's look-ahead.
System = namedtuple("System", "beta_r lambda_e dt q_unit beta_base beta_min b_thresh d_min d_max eps floor "
                              "h_reward h_judge beta_judge h_q")
# What the engine follows of a preset's options; any other value is refused by name.
FOLLOWS = {"normaliser": ("actions",), "update_order": ("act-then-update",), "candidates": ("cone",),
           "floor_kind": ("mix",), "stick_mapping": ("radial",), "wait_for_input": (False,)}
SERIAL_BELOW = 64  # trials; a parallel launch costs more than it saves below this (measured: benchmarks/)
# A normaliser: its table over w = 1/d (empty = exact everywhere), the table's step in w, and the
# distance below which log Z is summed exactly.
Normaliser = namedtuple("Normaliser", "beta_r table w_step d_exact")


class LogZTable:
    """log Z(s, θ) of Eq. 4 tabulated over d = ‖θ − s‖, for a 2D rotation-symmetric action set.

    Parameters
    ----------
    model : UserModel
        A 2D model whose actions come from ``action_grid`` (symmetric under rotation).
    size : int
        Table points over w = 1/d in [0, 1/d_exact], d_exact = 2 Δt max‖a‖.

    Attributes
    ----------
    max_error : float
        Largest |table − exact| in nats over ``TABLE_CHECKS`` random (d, angle) points,
        measured at construction; a ValueError is raised above ``TABLE_TOLERANCE``.

    Examples
    --------
    >>> import lsa
    >>> from lsa.sim.batch import LogZTable
    >>> m = lsa.UserModel(3.0, 0.01, 1 / 30, lsa.action_grid(50.0, 2))
    >>> LogZTable(m).max_error < 1e-9
    True
    """

    def __init__(self, model: UserModel, size: int = TABLE_SIZE):
        if model.dim != 2:
            raise ValueError(f"LogZTable needs a 2D model (the 3D grid is not rotation-symmetric), got {model.dim}-D")
        if int(size) < 8:
            raise ValueError(f"size must be >= 8, got {size!r}")
        self.model = model
        self.d_exact = 2.0 * model.dt * float(np.max(model.action_speeds))
        # Catmull-Rom reads points i-1..i+2, so the table runs two steps past 1/d_exact.
        self.w_step = 1.0 / self.d_exact / (int(size) - 3)
        w = np.arange(int(size)) * self.w_step
        self.values = self._exact(np.where(w > 0, 1.0 / np.maximum(w, TINY), FAR), np.zeros(w.size))
        rng = np.random.default_rng(0)
        d = self.d_exact / rng.uniform(1e-9, 1.0, TABLE_CHECKS)
        angle = rng.uniform(0.0, 2 * np.pi, TABLE_CHECKS)
        self.max_error = float(np.max(np.abs(self(d) - self._exact(d, angle))))
        if not self.max_error <= TABLE_TOLERANCE:
            raise ValueError(f"tabulated log Z is off by {self.max_error:.3g} nats (> {TABLE_TOLERANCE:g}) for "
                             f"beta_r={model.beta_r!r}; use a larger size or normaliser='exact'")

    def __call__(self, d) -> np.ndarray:
        """Interpolated log Z at distances ``d`` >= d_exact."""
        d = np.asarray(d, dtype=float)
        if np.any(d < self.d_exact):
            raise ValueError(f"the table holds d >= {self.d_exact:g} only, got min {d.min():g}")
        return np.array([_interpolate(self.values, 1.0 / x / self.w_step) for x in d.ravel()]).reshape(d.shape)

    def _exact(self, d, angle):
        s = -np.column_stack([d * np.cos(angle), d * np.sin(angle)])
        return self.model.log_normaliser_kernel(s, np.zeros((1, 2)))[:, 0]

    def normaliser(self) -> Normaliser:
        return Normaliser(self.model.beta_r, self.values, self.w_step, self.d_exact)


def exact_normaliser(model: UserModel) -> Normaliser:
    """Eq. 4's normaliser summed over the action set at every distance."""
    return Normaliser(model.beta_r, np.zeros(4), 1.0, math.inf)  # d >= ∞ never holds: the table is never read


def make_normaliser(model: UserModel, kind: str) -> Normaliser:
    """The normaliser of ``kind`` for ``model``; tables are cached (a what-if redraw reuses them)."""
    if kind not in ("table", "exact"):
        raise ValueError(f"normaliser must be 'table' or 'exact', got {kind!r}")
    return _normaliser(kind, model.beta_r, model.lambda_e, model.dt, model.actions.tobytes(), model.actions.shape)


@functools.lru_cache(maxsize=32)
def _normaliser(kind, beta_r, lambda_e, dt, actions: bytes, shape) -> Normaliser:
    model = UserModel(beta_r, lambda_e, dt, np.frombuffer(actions).reshape(shape))
    return LogZTable(model).normaliser() if kind == "table" else exact_normaliser(model)


def system_scalars(preset: StudyPreset) -> System:
    beta_judge = preset.beta_r * preset.h_reward / preset.h_legibility  # as UserModel.scaled
    return System(preset.beta_r, preset.lambda_e, preset.dt, preset.q_unit, preset.beta_base, preset.beta_min,
                  preset.b_thresh, preset.d_min, preset.d_max, preset.eps, preset.belief_floor,
                  preset.h_reward, preset.h_legibility, beta_judge, preset.h_q)


def check_followed(preset: StudyPreset) -> None:
    """Refuse, by name, any preset option the compiled engine does not follow."""
    if preset.dim != 2:
        raise ValueError(f"the batched engine is 2D; {preset.name!r} is {preset.dim}-D")
    for option, followed in FOLLOWS.items():
        if getattr(preset, option) not in followed:
            raise ValueError(f"the batched engine does not follow {option}={getattr(preset, option)!r} of "
                             f"{preset.name!r} (it follows {followed}); use the per-step SharedAutonomy")


# -- compiled kernels: each mirrors the named kernel of the specification ---------------------

@nb.njit(cache=True)
def _norm(x, y):
    return math.sqrt(x * x + y * y)


@nb.njit(cache=True)
def _step(s, a_h, b, lam, goals, sys_, norm_, judge_norm, local, actions, speeds, out_a, out_a_r):
    """Mirrors ``lsa.core.assist.SharedAutonomy.step`` for one trial (the paper's order): act on b^t (Eqs. 3, 7-9, 11-13),
    fuse (Eq. 10), then update b to b^{t+1} in place (Eq. 2). Writes a and a_R; returns θ*, β, L(a_R),
    d, updated. ``norm_`` is the belief's normaliser, ``judge_norm`` that of Eq. 7's judge."""
    n_goals = goals.shape[0]
    sx, sy = s[0], s[1]
    before, log_z = np.empty(n_goals), np.empty(n_goals)  # ‖θ − s‖ and the belief's log Z per goal
    for g in range(n_goals):
        before[g] = _norm(goals[g, 0] - sx, goals[g, 1] - sy)
        log_z[g] = _log_z(s, goals[g], before[g], actions, speeds, norm_, sys_.h_reward, sys_.lambda_e)
    judge_log_z = log_z
    if sys_.h_judge != sys_.h_reward:  # Eq. 7 over its own horizon (SharedAutonomy.from_preset's judge)
        judge_log_z = np.empty(n_goals)
        for g in range(n_goals):
            judge_log_z[g] = _log_z(s, goals[g], before[g], actions, speeds, judge_norm, sys_.h_judge, sys_.lambda_e)
    target = _argmax(b)
    tx, ty = goals[target, 0], goals[target, 1]
    dist = _norm(tx - sx, ty - sy)
    ux, uy = ((tx - sx) / dist, (ty - sy) / dist) if dist > 0 else (1.0, 0.0)
    log_prob = np.empty(n_goals)
    best_score, best_leg = -math.inf, 0.0
    for k in range(local.shape[0]):
        # candidate = local @ cone_frame(u), rows u and its left normal (−u_y, u_x)
        cx = local[k, 0] * ux + local[k, 1] * -uy
        cy = local[k, 0] * uy + local[k, 1] * ux
        speed = _norm(cx, cy)
        for g in range(n_goals):
            dot = cx * (goals[g, 0] - sx) + cy * (goals[g, 1] - sy)
            log_prob[g] = sys_.beta_judge * _progress(dot, speed, before[g], sys_.h_judge,
                                                      sys_.lambda_e) - judge_log_z[g]
        rival = -math.inf
        for g in range(n_goals):
            if g != target:
                rival = max(rival, log_prob[g])
        leg = log_prob[target] - rival  # Eq. 7
        q = -_norm(tx - (sx + sys_.h_q * cx), ty - (sy + sys_.h_q * cy))  # Eq. 9
        score = lam * leg + q / sys_.q_unit  # Eq. 8
        if score > best_score:
            best_score, best_leg, out_a_r[0], out_a_r[1] = score, leg, cx, cy
    alpha = min(max((b[target] - sys_.b_thresh) / (1.0 - sys_.b_thresh), 0.0), 1.0)  # Eq. 12
    gamma = min(max((sys_.d_max - dist) / (sys_.d_max - sys_.d_min), 0.0), 1.0)  # Eq. 13
    beta = sys_.beta_base - alpha * gamma * (sys_.beta_base - sys_.beta_min)  # Eq. 11
    updated = _norm(a_h[0], a_h[1]) >= sys_.eps
    for i in range(2):  # Eq. 10
        out_a[i] = beta * a_h[i] + (1.0 - beta) * out_a_r[i] if updated else out_a_r[i]
    if updated:
        speed = _norm(a_h[0], a_h[1])
        for g in range(n_goals):
            dot = a_h[0] * (goals[g, 0] - sx) + a_h[1] * (goals[g, 1] - sy)
            log_prob[g] = sys_.beta_r * _progress(dot, speed, before[g], sys_.h_reward, sys_.lambda_e) - log_z[g]
        _posterior(b, log_prob, sys_.floor)
    return target, beta, best_leg, dist, updated


def _step_all(states, a_h, beliefs, lams, goals, sys_, norm_, judge_norm, local, actions, speeds,
              out_a, out_a_r, out_target, out_beta, out_leg, out_dist, out_updated):
    for i in nb.prange(states.shape[0]):
        out_target[i], out_beta[i], out_leg[i], out_dist[i], out_updated[i] = _step(
            states[i], a_h[i], beliefs[i], lams[i], goals, sys_, norm_, judge_norm, local, actions, speeds, out_a[i],
            out_a_r[i])


# Over all cores, and on one thread: for a few trials the parallel launch costs more than the steps.
_STEP_ALL = {True: nb.njit(cache=True, parallel=True)(_step_all), False: nb.njit(cache=True)(_step_all)}


@dataclass(frozen=True)
class BatchStep:
    """One step of N trials: row i is what ``StepRecord`` holds for trial i."""

    action: np.ndarray  # (N, 2) fused a^t (Eq. 10)
    a_r: np.ndarray  # (N, 2) robot action (Eq. 8)
    beta: np.ndarray  # (N,) user authority (Eq. 11)
    belief: np.ndarray  # (N, G) b^t the robot acted on
    theta_star: np.ndarray  # (N,) argmax b^t
    legibility: np.ndarray  # (N,) L(a_R | s, θ*) (Eq. 7), nats
    distance: np.ndarray  # (N,) ‖θ* − s‖
    updated: np.ndarray  # (N,) whether a_H updated the belief


class BatchSharedAutonomy:
    """``SharedAutonomy`` over N independent 2D trials at once, compiled.

    Parameters
    ----------
    preset : StudyPreset
        A 2D preset (the system's scalars, goals and action sets).
    lams : array (N,)
        Legibility weight λ of each trial (conditions may be mixed in one batch).
    normaliser : {"table", "exact"}
        How log Z of Eq. 4 is computed (see the module doc and ``LogZTable``).

    Examples
    --------
    >>> import numpy as np, lsa
    >>> from lsa.sim.batch import BatchSharedAutonomy
    >>> sa = BatchSharedAutonomy(lsa.PAPER_2D, lams=[0.0, 5.0, 10.0])
    >>> out = sa.step(np.tile([100.0, 300.0], (3, 1)), np.tile([50.0, 0.0], (3, 1)))
    >>> out.action.shape, sa.belief.shape
    ((3, 2), (3, 2))
    """

    def __init__(self, preset: StudyPreset, lams, *, normaliser: str = "table"):
        check_followed(preset)
        self.preset = preset
        self.lams = checks.finite_array("lams", np.atleast_1d(np.asarray(lams, dtype=float)), ndim=1)
        if np.any(self.lams < 0):
            raise ValueError(f"lams must be >= 0, got {self.lams[self.lams < 0]!r}")
        # the specification's own constructors check every parameter and build the action sets
        spec = SharedAutonomy.from_preset(preset, lam=0.0)
        self.goals, self.model = spec.goals, spec.model
        self.normaliser = make_normaliser(self.model, normaliser)
        self.judge_normaliser = make_normaliser(spec.policy.model, normaliser)
        self.system = system_scalars(preset)
        self.local = spec.policy.local_candidates
        self.reset()

    @property
    def n(self) -> int:
        return self.lams.shape[0]

    def reset(self, belief=None) -> None:
        """Uniform beliefs, or ``belief`` (G,) or (N, G) for every trial."""
        g = self.goals.shape[0]
        if belief is None:
            self.belief = np.full((self.n, g), 1.0 / g)
            return
        b = np.broadcast_to(np.asarray(belief, dtype=float), (self.n, g)).copy()
        for row in b:
            checks.distribution("belief", row, g)
        self.belief = b

    def step(self, states, a_h) -> BatchStep:
        """Act on b^t, fuse with a_H^t, update to b^{t+1}, for every trial; shapes (N, 2)."""
        states = checks.finite_array("states", states, dim=2, ndim=2)
        a_h = checks.finite_array("a_h", a_h, dim=2, ndim=2)
        if states.shape[0] != self.n or a_h.shape[0] != self.n:
            raise ValueError(f"states and a_h need {self.n} rows, got {states.shape[0]} and {a_h.shape[0]}")
        before = self.belief.copy()
        n = self.n
        out = dict(action=np.empty((n, 2)), a_r=np.empty((n, 2)), theta_star=np.empty(n, np.int64),
                   beta=np.empty(n), legibility=np.empty(n), distance=np.empty(n), updated=np.empty(n, np.bool_))
        _STEP_ALL[n >= SERIAL_BELOW](np.ascontiguousarray(states), np.ascontiguousarray(a_h), self.belief, self.lams, self.goals,
                  self.system, self.normaliser, self.judge_normaliser, self.local, self.model.actions,
                  self.model.action_speeds, out["action"], out["a_r"],
                  out["theta_star"], out["beta"], out["legibility"], out["distance"], out["updated"])
        return BatchStep(belief=before, **out)


# -- whole trials: the simulated participant of lsa.sim.participants in the kinematic world -------

# Participant scalars: delay in frames, OU coefficients, noise scales, the fraction of vmax its intended
# push commands, dead zone, answer threshold, the observer's Eq. 2 floor.
Person = namedtuple("Person", "lag keep shock_gain direction_sd magnitude magnitude_sd meant_gain dead_zone "
                              "answer_confidence observer_floor")
# World scalars: the box the agent's centre stays in, goal radius, timeout, vmax.
Arena = namedtuple("Arena", "lo_x lo_y hi_x hi_y goal_radius timeout vmax")
# Positions in a frame row of the per-frame table (``lsa.data.logs.frame_columns`` plus the participant's columns):
# the first column of each vector or per-goal group.
Columns = namedtuple("Columns", "t lateness s a_h a_r a belief theta_star beta legibility sim_mode sim_observer")



def frame_layout(n_goals: int) -> tuple[list[str], Columns]:
    """The engine's frame columns (2D) and where each field starts, from ``frame_columns``, once."""
    columns = frame_columns(2, n_goals) + ["sim_mode"] + [f"sim_observer_{g}" for g in range(n_goals)]
    first = {"s": "s_x", "a_h": "a_h_x", "a_r": "a_r_x", "a": "a_x", "belief": "belief_0",
             "sim_observer": "sim_observer_0"}
    return columns, Columns(*(columns.index(first.get(f, f)) for f in Columns._fields))


@nb.njit(cache=True)
def _unit(x, y):
    r = max(_norm(x, y), 1e-12)
    return x / r, y / r


@nb.njit(cache=True)
def _perceive(t, o, seen, where, a, meant, s, goals, dt, lambda_e, obs_norm, actions, speeds, person, log_lik):
    """Mirrors ``lsa.sim.participants.SimulatedParticipant.perceive``: queue c = a − m (the motion beyond the command it meant) with the
    state it was seen in, and update the observer o with what it saw ``reaction_delay`` ago (Eqs. 4, 2)."""
    lag = person.lag
    if t >= 1:
        k = (t - 1) % lag
        seen[k, 0], seen[k, 1] = a[0] - meant[0], a[1] - meant[1]
        where[k, 0], where[k, 1] = s[0] - dt * a[0], s[1] - dt * a[1]
    if t >= lag:
        k = (t - lag) % lag
        speed = _norm(seen[k, 0], seen[k, 1])
        if speed > 1e-9:
            for g in range(goals.shape[0]):
                rx, ry = goals[g, 0] - where[k, 0], goals[g, 1] - where[k, 1]
                d = _norm(rx, ry)
                dot = seen[k, 0] * rx + seen[k, 1] * ry
                log_lik[g] = obs_norm.beta_r * _progress(dot, speed, d, dt, lambda_e) - _log_z(
                    where[k], goals[g], d, actions, speeds, obs_norm, dt, lambda_e)
            _posterior(o, log_lik, person.observer_floor)


@nb.njit(cache=True)
def _stick(mode, own, o, s, goals, person, vmax, z, aim, a_h, meant):
    """Mirrors ``lsa.sim.participants.SimulatedParticipant.stick`` after its decision, through the radial dead zone
    and vmax (``lsa.sim.stick.user_input``): writes a_H and the command it meant, m; returns the aim error."""
    sx, sy = 0.0, 0.0
    meant[0], meant[1] = 0.0, 0.0
    if mode != RELEASE:
        ux, uy = _unit(goals[own, 0] - s[0], goals[own, 1] - s[1])
        if mode == CORRECT:
            wrong = _rival(o, own)
            wx, wy = _unit(goals[wrong, 0] - s[0], goals[wrong, 1] - s[1])
            sx, sy = _unit(ux + (ux - wx), uy + (uy - wy))
            meant[0], meant[1] = vmax * sx, vmax * sy  # a full push: gain 1
        else:
            meant[0], meant[1] = vmax * person.meant_gain * ux, vmax * person.meant_gain * uy
            aim = person.keep * aim + person.shock_gain * (person.direction_sd * z[0])
            tan = math.tan(aim)
            dx, dy = _unit(ux + tan * -uy, uy + tan * ux)
            magnitude = min(max(person.magnitude + person.magnitude_sd * z[1], 0.0), 1.0)
            sx, sy = magnitude * dx, magnitude * dy
    deflection = _norm(sx, sy)
    if deflection <= person.dead_zone:
        a_h[0], a_h[1] = 0.0, 0.0
    else:
        gain = min(1.0, (deflection - person.dead_zone) / (1.0 - person.dead_zone))
        a_h[0], a_h[1] = vmax * (sx / deflection * gain), vmax * (sy / deflection * gain)
    return aim


@nb.njit(cache=True)
def _trial(own, lam, pause, release_conf, correct_conf, noise, start, goals, sys_, norm_, judge_norm, obs_norm,
           local, actions, speeds, person, arena, cols, frames, summary, counts):
    """One §IV-A trial with a simulated participant, as ``run_session`` steps it with
    ``SimulatedParticipant`` in ``KinematicWorld``. Fills ``summary`` (frames, duration,
    effort, reached goal, θ* at pause, understood, inferred goal) and ``counts`` (frames
    sure, correcting, pushing: the participant's experience); ``frames`` (columns at ``cols``) if it has rows."""
    n_goals = goals.shape[0]
    dt = sys_.dt
    s = start.copy()
    b = np.full(n_goals, 1.0 / n_goals)
    o = np.full(n_goals, 1.0 / n_goals)
    seen = np.zeros((person.lag, 2))
    where = np.zeros((person.lag, 2))
    a_h, a, a_r, meant = np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2)
    log_lik = np.empty(n_goals)
    gx, gy = goals[own, 0], goals[own, 1]
    d0 = _norm(gx - s[0], gy - s[1])
    time, effort, aim = 0.0, 0.0, 0.0
    pushes, t = 0, 0
    summary[4], summary[5], summary[6] = NO_GOAL, NO_GOAL, NO_GOAL
    asked = False
    record = frames.shape[0] > 0
    while True:
        _perceive(t, o, seen, where, a, meant, s, goals, dt, sys_.lambda_e, obs_norm, actions, speeds, person, log_lik)
        mode = _decide(o, own, release_conf, correct_conf)
        aim = _stick(mode, own, o, s, goals, person, arena.vmax, noise[pushes], aim, a_h, meant)
        pushes += mode == PUSH
        if record:
            row = frames[t]
            row[cols.t], row[cols.lateness] = time, 0.0
            for i in range(2):
                row[cols.s + i], row[cols.a_h + i] = s[i], a_h[i]
            for g in range(n_goals):
                row[cols.belief + g] = b[g]
                row[cols.sim_observer + g] = o[g]
            row[cols.sim_mode] = mode
        counts[0] += o[own] >= release_conf
        counts[1] += mode == CORRECT
        counts[2] += mode != RELEASE
        # the robot's step (SharedAutonomy.step), then the world
        target, beta, leg, _, _ = _step(s, a_h, b, lam, goals, sys_, norm_, judge_norm, local, actions, speeds, a, a_r)
        if record:
            for i in range(2):
                row[cols.a_r + i], row[cols.a + i] = a_r[i], a[i]
            row[cols.theta_star], row[cols.beta], row[cols.legibility] = target, beta, leg
        effort += _norm(a_h[0], a_h[1])
        speed = _norm(a[0], a[1])
        vx, vy = (a[0] * (arena.vmax / speed), a[1] * (arena.vmax / speed)) if speed > arena.vmax else (a[0], a[1])
        s[0] = min(max(s[0] + dt * vx, arena.lo_x), arena.hi_x)
        s[1] = min(max(s[1] + dt * vy, arena.lo_y), arena.hi_y)
        time += dt
        t += 1
        d = _norm(gx - s[0], gy - s[1])
        if pause and not asked and 1.0 - d / d0 >= 0.5:
            asked = True
            summary[4] = _argmax(b)
            seen_goal = _argmax(o)
            summary[5] = 1.0 if seen_goal == own and o[seen_goal] >= person.answer_confidence else 0.0
            summary[6] = seen_goal
        if d < arena.goal_radius or time >= arena.timeout - 1e-9:
            summary[0], summary[1], summary[2] = t, time, effort / t
            summary[3] = own if d < arena.goal_radius else NO_GOAL
            return


def _trials(owns, lams, pauses, release_conf, correct_conf, noise, start, goals, sys_, norm_, judge_norm,
            obs_norm, local, actions, speeds, person, arena, cols, frames, summary, counts):
    for i in nb.prange(owns.shape[0]):
        _trial(owns[i], lams[i], pauses[i], release_conf[i], correct_conf[i], noise[i], start, goals, sys_, norm_,
               judge_norm, obs_norm, local, actions, speeds, person, arena, cols, frames[i], summary[i], counts[i])


# Trials over all cores; and on one thread, for callers that parallelise themselves (lsa.sim.sweep's
# workers: numba's thread pools must not be entered from several threads at once).
_TRIALS = {True: nb.njit(cache=True, parallel=True)(_trials), False: nb.njit(cache=True)(_trials)}


SOURCE = f"lsa {__version__} batched engine, simulated participant (synthetic)"


@dataclass(frozen=True)
class CohortRun:
    """A synthetic 2D study run on the batched engine. SYNTHETIC, never the paper's data.

    ``trials`` is a kit trial table (``lsa.data.logs.TRIAL_FIELDS``, ``synthetic`` true), so
    ``lsa.stats.analysis`` reads it as it reads logs; ``frames`` (if asked for) has the
    columns of a logged frame table plus ``participant`` and ``trial``.
    """

    trials: pd.DataFrame
    frames: pd.DataFrame | None


def simulate_plane_study(preset: StudyPreset = PAPER_2D, *, participants: int = 20, seed: int = 2026,
                         params: ParticipantParams | None = None, per_condition: int = 5,
                         phases=(1, 2), normaliser: str = "table", frames: bool = False,
                         parallel: bool = True) -> CohortRun:
    """Simulate the §IV-A study of ``participants`` simulated participants, all trials at once.

    The participants, seeds and protocol are those of ``make data`` (``lsa.study.cohorts``):
    participant k gets session seed ``seed·1000 + k`` and participant seed
    ``seed·1000 + 500 + k``; only the world differs (the kinematic box, not pymunk).

    Parameters
    ----------
    preset : StudyPreset
        2D preset; vary it with ``preset.replace(beta_base=...)`` and the like.
    participants, seed, per_condition : int
        Cohort size, base seed, Phase-1 trials per λ.
    params : ParticipantParams
        The simulated participants' parameters (default: ``ParticipantParams()``).
    phases : tuple of int
        Protocol phases to run: 1 (midpoint questions), 2 (ratings).
    normaliser : {"table", "exact"}
        log Z of Eq. 4 (see ``LogZTable``).
    frames : bool
        Also return every frame (memory: about 150 bytes per frame).
    parallel : bool
        Spread the trials over all cores (False: one thread, for sweep workers).

    Examples
    --------
    >>> from lsa.sim.batch import simulate_plane_study
    >>> run = simulate_plane_study(participants=2, phases=(1,))
    >>> run.trials.groupby("lam").size().to_dict()
    {0.0: 10, 5.0: 10, 10.0: 10}
    """
    check_followed(preset)
    if int(participants) < 1:
        raise ValueError(f"participants must be >= 1, got {participants!r}")
    unknown = set(phases) - {1, 2}
    if unknown or not phases:
        raise ValueError(f"phases must be a non-empty subset of (1, 2), got {phases!r}")
    params = params or ParticipantParams()
    people, specs = [], []
    for k in range(int(participants)):
        person = SimulatedParticipant(seed=seed * 1000 + 500 + k, params=params)
        session_seed = seed * 1000 + k
        for spec in plane_protocol(session_seed, preset, per_condition=per_condition):
            if spec.phase in phases:
                people.append((f"S{k + 1:02d}", person, session_seed))
                specs.append(spec)
    n, n_goals = len(specs), len(preset.goals)
    first = people[0][1]
    system = BatchSharedAutonomy(preset, lams=[sp.lam for sp in specs], normaliser=normaliser)
    obs_norm = make_normaliser(first.observer_model(preset), normaliser)
    keep = float(np.exp(-preset.dt / params.noise_time))
    person_scalars = Person(first.delay_frames(preset), keep, float(np.sqrt(1 - keep**2)), params.direction_sd,
                            params.stick_magnitude, params.magnitude_sd,
                            float(np.linalg.norm(apply_dead_zone([params.stick_magnitude, 0.0], preset.dead_zone))),
                            preset.dead_zone,
                            params.answer_confidence, OBSERVER_FLOOR)
    lo = np.asarray(preset.workspace_lo, dtype=float) + preset.agent_radius
    hi = np.asarray(preset.workspace_hi, dtype=float) - preset.agent_radius
    arena = Arena(lo[0], lo[1], hi[0], hi[1], preset.goal_radius, preset.timeout, preset.vmax)
    noise = np.stack([stick_noise(p.seed, sp.trial, preset) for (_, p, _), sp in zip(people, specs, strict=True)])
    columns, cols = frame_layout(n_goals)
    frame_store = np.zeros((n, noise.shape[1] if frames else 0, len(columns)))
    summary, counts = np.zeros((n, 7)), np.zeros((n, 3))
    _TRIALS[bool(parallel)](np.array([sp.goal for sp in specs]), system.lams, np.array([sp.pause for sp in specs]),
            np.array([p.release_confidence for _, p, _ in people]),
            np.array([p.correct_confidence for _, p, _ in people]), noise, preset.start_array(), system.goals,
            system.system, system.normaliser, system.judge_normaliser, obs_norm, system.local, system.model.actions,
            system.model.action_speeds, person_scalars, arena, cols, frame_store, summary, counts)
    rows = [_record(pid, person, session_seed, spec, summary[i], counts[i], preset.length_unit)
            for i, ((pid, person, session_seed), spec) in enumerate(zip(people, specs, strict=True))]
    trials = coerce_trials(pd.DataFrame(rows)[list(TRIAL_FIELDS)],
                           [f"batched {r['participant']} trial {r['trial']}" for r in rows])
    return CohortRun(trials, _frame_table(frame_store, summary, columns, rows) if frames else None)


def _record(pid, person, session_seed, spec, summary, counts, length_unit) -> dict:
    frames, duration, effort, reached, at_pause, understood, inferred = summary
    ratings = {"intuitiveness": None, "collaboration": None}
    if spec.rate:  # from the participant's stream of this trial, as in run_session
        e = {"clarity": counts[0] / frames, "correcting": counts[1] / frames, "pushing": counts[2] / frames}
        ratings["intuitiveness"], ratings["collaboration"] = person.rate_experience(e, spec.trial)
    asked = spec.pause and at_pause != NO_GOAL
    return {"study": "plane", "participant": pid, "phase": spec.phase, "trial": spec.trial, "lam": spec.lam,
            "true_goal": spec.goal, "reached_goal": None if reached == NO_GOAL else int(reached),
            "duration": duration, "control_effort": effort,
            "understood": bool(understood) if asked else None,
            "inferred_goal_answer": int(inferred) if asked else None,
            "robot_goal_at_pause": int(at_pause) if asked else None, **ratings, "length_unit": length_unit,
            "seed": session_seed * 1000 + spec.trial, "synthetic": True, "source": SOURCE}


def _frame_table(store, summary, columns, rows) -> pd.DataFrame:
    parts = []
    for i, row in enumerate(rows):
        part = pd.DataFrame(store[i, : int(summary[i, 0])], columns=columns)
        part["theta_star"] = part["theta_star"].astype(int)
        part["sim_mode"] = np.asarray(MODES)[part["sim_mode"].to_numpy(int)]
        part.insert(0, "trial", row["trial"])
        part.insert(0, "participant", row["participant"])
        parts.append(part)
    return pd.concat(parts, ignore_index=True)
