"""The batched 2D engine: N independent trials per call, compiled with numba.

The per-equation functions (``lsa.core.model``, ``lsa.core.legibility``, ``lsa.core.authority``,
``lsa.core.assist``) are the specification. This module fuses one shared-autonomy
step (Eq. 1: Eqs. 2, 4, 5, 7-13 in the order of ``SharedAutonomy.step``) into a
compiled loop over 2D trials. ``tests/test_batch.py`` holds it to the specification,
each step to 1e-12 on random inputs. It also holds the normalisers the compiled
engine (``lsa.sim.engine``) reads; whole studies run there (``lsa.sim.cohort``).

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

from lsa.core import checks
from lsa.core.assist import SharedAutonomy
from lsa.core.model import UserModel
from lsa.core.presets import StudyPreset
from lsa.sim.kernels import action_axes, log_z_work, serial_and_parallel
from lsa.sim.kernels import argmax_kernel as _argmax
from lsa.sim.kernels import catmull_rom_kernel as _interpolate
from lsa.sim.kernels import log_z_kernel as _log_z
from lsa.sim.kernels import posterior_kernel as _posterior
from lsa.sim.kernels import progress_kernel as _progress

TABLE_SIZE = 4096  # points over 1/d; at the 2D preset the measured error is 5.5e-14 nats
TABLE_TOLERANCE = 1e-9  # nats: largest log Z error a table may have (|Δ Eq. 7| <= 2x, |Δ log b| <= 2x per step)
TABLE_CHECKS = 2000  # random (d, angle) points each table is checked at when built
FAR = 1e12  # length standing for d = ∞ (w = 1/d = 0) in the table
TINY = float(np.finfo(float).tiny)

# Scalars of one system (Eqs. 4, 5, 8, 10-13 and the Eq. 2 floor), in one tuple for the kernels: dt is the
# control period, h_reward Eq. 5's Δt in the belief, h_judge and beta_judge Eq. 7's, h_q Eq. 9's look-ahead.
System = namedtuple("System", "beta_r lambda_e dt q_unit beta_base beta_min b_thresh d_min d_max eps floor "
                              "h_reward h_judge beta_judge h_q")
# What the engine follows of a preset's options; any other value is refused by name.
FOLLOWS = {"normaliser": ("actions",), "update_order": ("act-then-update",), "candidates": ("cone",),
           "floor_kind": ("mix",), "stick_mapping": ("radial",), "wait_for_input": (False,)}
CHUNKS = 64  # a batch's steps in this many runs (a fixed count: results never depend on the threads)
SERIAL_BELOW = 64  # trials; a parallel launch costs more than it saves below this (measured: benchmarks/)
TABLE_TOLERANCE_3D = 1e-6  # nats, for LogZTable3D: what a table of a few MB reaches (see its doc)
DIRECTION_STEPS = 96  # polar steps over [0, π] of LogZTable3D (twice as many in azimuth)
DIRECTION_W_POINTS = 32  # points over w = 1/d of LogZTable3D's direction table
NO_DIRECTIONS = np.zeros((4, 4, 4))  # the direction table of a normaliser that has none (angle_step 0)
# A normaliser: its table over w = 1/d (empty = exact everywhere), the table's step in w, and the
# distance below which log Z is summed exactly; in 3D, what the direction adds (LogZTable3D: its
# table over w, polar angle and azimuth, its step in w and in angle; angle_step 0 when there is none).
Normaliser = namedtuple("Normaliser", "beta_r table w_step d_exact directions a_step angle_step")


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
        return Normaliser(self.model.beta_r, self.values, self.w_step, self.d_exact, NO_DIRECTIONS, 1.0, 0.0)


class LogZTable3D:
    """log Z(s, θ) of Eq. 4 tabulated over distance and direction, for a 3D action set.

    The 3D Fibonacci grid has no rotation symmetry: log Z depends on the direction û of θ − s as
    well as on d = ‖θ − s‖ (by 5e-3 to 1e-2 nats at the CR5 preset, ``lsa.sim.engine.anisotropy``).
    It is tabulated in two parts: log Z along one reference direction (0, 0, 1) over w = 1/d, as
    ``LogZTable`` does, and the difference the direction makes over (w, polar angle, azimuth), a
    coarser grid read by tricubic Catmull-Rom (``lsa.sim.kernels.direction_kernel``). Closer than
    d_exact = 2 Δt max‖a‖ it is summed exactly. The bound is looser than 2D's: Catmull-Rom's error
    falls as the cube of the angular step, so 1e-9 nats would need a table of gigabytes; the default
    grid (96 polar steps, 32 points over w: 5 MB) measures 4e-7 nats at the CR5 preset, against
    ``TABLE_TOLERANCE_3D`` = 1e-6. That moves Eq. 7 and each belief update's log-likelihoods by at most
    2e-6 nats a step.

    Attributes
    ----------
    max_error : float
        Largest |table − exact| in nats over ``TABLE_CHECKS`` random (d, direction) points against the
        numpy specification, measured at construction; a ValueError is raised above ``TABLE_TOLERANCE_3D``.
    """

    def __init__(self, model: UserModel, size: int = TABLE_SIZE, steps: int = DIRECTION_STEPS,
                 w_points: int = DIRECTION_W_POINTS):
        if model.dim != 3:
            raise ValueError(f"LogZTable3D needs a 3D model, got {model.dim}-D")
        self.model = model
        self.d_exact = 2.0 * model.dt * float(np.max(model.action_speeds))
        self.w_step = 1.0 / self.d_exact / (int(size) - 3)
        self.a_step = 1.0 / self.d_exact / (int(w_points) - 3)
        self.angle_step = math.pi / int(steps)
        axes, speeds, exact = action_axes(model.actions), model.action_speeds, exact_normaliser(model)
        w = np.arange(int(size)) * self.w_step
        along = np.empty((w.size, 1, 1))
        _tabulate(w, np.zeros(1), np.zeros(1), axes, speeds, exact, model.dt, model.lambda_e, along)
        self.values = along[:, 0, 0]
        # angles run two steps past [0, π] and [0, 2π]: the formula continues them, Catmull-Rom reads them
        angles = (np.arange(2 * int(steps) + 5) - 2) * self.angle_step
        w_dir = np.arange(int(w_points)) * self.a_step
        self.directions = np.empty((w_dir.size, int(steps) + 5, angles.size))
        _tabulate(w_dir, angles[: int(steps) + 5], angles, axes, speeds, exact, model.dt, model.lambda_e,
                  self.directions)
        self.directions -= np.array([_interpolate(self.values, x / self.w_step) for x in w_dir])[:, None, None]
        rng = np.random.default_rng(0)
        d = self.d_exact / rng.uniform(1e-9, 1.0, TABLE_CHECKS)
        u = rng.standard_normal((TABLE_CHECKS, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        want = model.log_normaliser_kernel(-(d[:, None] * u), np.zeros((1, 3)))[:, 0]
        norm_, work = self.normaliser(), log_z_work(axes)
        got = [_log_z(np.zeros(3), d[m] * u[m], d[m], axes, speeds, norm_, model.dt, model.lambda_e, work)
               for m in range(TABLE_CHECKS)]
        self.max_error = float(np.max(np.abs(np.array(got) - want)))
        if not self.max_error <= TABLE_TOLERANCE_3D:
            raise ValueError(f"tabulated 3D log Z is off by {self.max_error:.3g} nats (> {TABLE_TOLERANCE_3D:g}) "
                             f"for beta_r={model.beta_r!r}; use more steps or normaliser='exact'")

    def normaliser(self) -> Normaliser:
        return Normaliser(self.model.beta_r, self.values, self.w_step, self.d_exact, self.directions, self.a_step,
                          self.angle_step)


@nb.njit(cache=True)
def _tabulate(ws, polar, azimuth, axes, speeds, norm_, dt, lambda_e, out):
    """log Z summed exactly at s = 0 for θ at distance 1/w (w = 0: ``FAR``) in each direction (polar, azimuth)."""
    s, g, work = np.zeros(3), np.empty(3), log_z_work(axes)
    for i in range(ws.shape[0]):
        d = 1.0 / ws[i] if ws[i] > 0 else FAR
        for j in range(polar.shape[0]):
            for k in range(azimuth.shape[0]):
                g[0] = d * math.sin(polar[j]) * math.cos(azimuth[k])
                g[1] = d * math.sin(polar[j]) * math.sin(azimuth[k])
                g[2] = d * math.cos(polar[j])
                out[i, j, k] = _log_z(s, g, d, axes, speeds, norm_, dt, lambda_e, work)


def exact_normaliser(model: UserModel) -> Normaliser:
    """Eq. 4's normaliser summed over the action set at every distance."""
    # d >= ∞ never holds: the tables are never read
    return Normaliser(model.beta_r, np.zeros(4), 1.0, math.inf, NO_DIRECTIONS, 1.0, 0.0)


def make_normaliser(model: UserModel, kind: str) -> Normaliser:
    """The normaliser of ``kind`` for ``model``; tables are cached (a what-if redraw reuses them)."""
    if kind not in ("table", "exact"):
        raise ValueError(f"normaliser must be 'table' or 'exact', got {kind!r}")
    return _normaliser(kind, model.beta_r, model.lambda_e, model.dt, model.actions.tobytes(), model.actions.shape)


@functools.lru_cache(maxsize=32)
def _normaliser(kind, beta_r, lambda_e, dt, actions: bytes, shape) -> Normaliser:
    model = UserModel(beta_r, lambda_e, dt, np.frombuffer(actions).reshape(shape))
    if kind == "exact":
        return exact_normaliser(model)
    return (LogZTable(model) if model.dim == 2 else LogZTable3D(model)).normaliser()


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
def _step(s, a_h, b, lam, goals, sys_, norm_, judge_norm, local, axes, speeds, out_a, out_a_r, work):
    """Mirrors ``lsa.core.assist.SharedAutonomy.step`` for one trial (the paper's order): act on b^t (Eqs. 3, 7-9, 11-13),
    fuse (Eq. 10), then update b to b^{t+1} in place (Eq. 2). Writes a and a_R; returns θ*, β, L(a_R),
    d, updated. ``norm_`` is the belief's normaliser, ``judge_norm`` that of Eq. 7's judge."""
    n_goals = goals.shape[0]
    sx, sy = s[0], s[1]
    before, log_z = np.empty(n_goals), np.empty(n_goals)  # ‖θ − s‖ and the belief's log Z per goal
    for g in range(n_goals):
        before[g] = _norm(goals[g, 0] - sx, goals[g, 1] - sy)
        log_z[g] = _log_z(s, goals[g], before[g], axes, speeds, norm_, sys_.h_reward, sys_.lambda_e, work)
    judge_log_z = log_z
    if sys_.h_judge != sys_.h_reward:  # Eq. 7 over its own horizon (SharedAutonomy.from_preset's judge)
        judge_log_z = np.empty(n_goals)
        for g in range(n_goals):
            judge_log_z[g] = _log_z(s, goals[g], before[g], axes, speeds, judge_norm, sys_.h_judge, sys_.lambda_e,
                                    work)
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


def _step_all(states, a_h, beliefs, lams, goals, sys_, norm_, judge_norm, local, axes, speeds,
              out_a, out_a_r, out_target, out_beta, out_leg, out_dist, out_updated):
    n = states.shape[0]
    for c in nb.prange(CHUNKS):  # scratch once per chunk: allocating in every step stalls the threads
        work = log_z_work(axes)
        for i in range(c * n // CHUNKS, (c + 1) * n // CHUNKS):
            out_target[i], out_beta[i], out_leg[i], out_dist[i], out_updated[i] = _step(
                states[i], a_h[i], beliefs[i], lams[i], goals, sys_, norm_, judge_norm, local, axes, speeds, out_a[i],
                out_a_r[i], work)


# Over all cores, and on one thread: for a few trials the parallel launch costs more than the steps.
_STEP_ALL = serial_and_parallel(_step_all)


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
        self.axes = action_axes(self.model.actions)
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
                  self.system, self.normaliser, self.judge_normaliser, self.local, self.axes,
                  self.model.action_speeds, out["action"], out["a_r"],
                  out["theta_star"], out["beta"], out["legibility"], out["distance"], out["updated"])
        return BatchStep(belief=before, **out)
