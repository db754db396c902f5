"""Maximum-likelihood user-model parameters (β_r, λ_e of Eqs. 4, 5) from logged frames.

The paper says the user model's parameters "can alternatively be learned from
demonstration data when available". Logged frames give (s, a_H, true goal θ_u).
What the robot does with Eq. 4 is infer the goal (Eq. 2), so the fit maximises
the likelihood of the true goal given each frame's input:

    log P(θ_u | s, a_H) = ℓ(θ_u) − log Σ_θ exp ℓ(θ),   ℓ(θ) = β_r R(a_H, s, θ) − log Z(s, θ),

the update of Eq. 2 from a uniform prior, one frame at a time. Idle frames
(‖a_H‖ < ε) are left out, as the belief update leaves them out.

Two forms of Eq. 4 (``ModelForm``, read from a preset by ``form_of``):

* **paper** (PAPER_CR5): with the normaliser Z over the preset's action set, reward step
  s + Δt·a (Eq. 5). λ_e enters only through Z, whose goal dependence is small
  away from the goals, so it is weakly identified: its interval says so.
* **authors** (AUTHORS_CR5): the authors' code, without Z and with the velocity as a one-second
  displacement, s + h·a with h = 1 s. Then
  ℓ(θ) = β_r (‖θ − s‖ − ‖θ − s − h a‖) − β_r λ_e ‖a‖, and the last term is the
  same for every goal: it cancels in the sum above, so λ_e is not identifiable
  (``effort_cancels`` shows it numerically). Only β_r is fitted.

Intervals are profile-likelihood 95 % intervals (the set where twice the
log-likelihood drop stays below χ²₁(0.95) = 3.84). They treat frames as
independent; consecutive frames of a trial are not, so on real logs they are
narrower than a trial-level bootstrap would give. The held-out log-likelihood
per frame (5 folds by trial) is the honest comparison.

Same bits on every CPU (issue 29): the optimisers' stopping points turn a last-bit change of the likelihood
into a change of the estimates (up to 6e-8 of β_r), which the recovery figure's PDF shows. So the likelihood
is computed and summed in loop order in compiled code without ``fastmath`` (whose reassociation follows the
CPU's SIMD width and FMA), and every exp and log is the C library's (``math``), not numpy's, whose loops are
its own on AVX-512 CPUs. glibc picks its exp and log by CPU as well, one for every x86-64 CPU with FMA; on
a CPU without FMA some interval ends move by 2e-14 of themselves, far below what a figure draws.

Command line::

    python -m lsa.fit cr5 --data DIR --out FILE.csv
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numba as nb
import numpy as np
import pandas as pd
import scipy.optimize

from lsa.core.assist import user_model
from lsa.core.model import UserModel, norm
from lsa.core.presets import StudyPreset
from lsa.stats.logz import log_z_moments

# the profile-likelihood 95 % threshold (twice the drop): scipy.stats.chi2.ppf(0.95, 1), whose import costs the command 1 s
CHI2_95 = 3.841458820694124
MIN_FRAMES = 30  # non-idle frames a participant needs before its parameters are fitted
FOLDS = 5
LOG_BETA_RANGE = 12.0  # search β_r within e^±12 of the model's current value
LAMBDA_E_MAX = 10.0  # s: the λ_e search range is [0, LAMBDA_E_MAX]
GTOL = 1e-6  # nats: |d ll / d log β_r| where the β_r search stops
XTOL = 1e-4  # the β_r search's last step in log β_r: the error after it is of order 1e-8 (Newton's is quadratic)
NEWTON_STEPS = 100


class FitError(ValueError):
    """Data that cannot be fitted (e.g. too few non-idle frames), naming the participant."""


@dataclass(frozen=True)
class ModelForm:
    """The form of Eq. 4 a preset uses, with its current β_r and λ_e (``form_of``).

    ``model`` is the preset's user model (``lsa.core.assist.user_model``): its reward horizon h
    (s + h·a), its normaliser or none, its action set; ``eps`` the idle threshold, ``length_unit``
    the unit the frames must be in.
    """

    name: str
    model: UserModel
    eps: float
    length_unit: str

    @property
    def normalised(self) -> bool:
        return self.model.normalised

    @property
    def beta_r(self) -> float:
        return self.model.beta_r

    @property
    def lambda_e(self) -> float:
        return self.model.lambda_e

    @property
    def horizon(self) -> float:
        return self.model.dt

    @property
    def source(self) -> str:
        z = "Z over the action set" if self.normalised else "no Z"
        return f"{self.name}: {z}, s + {self.horizon:.4g} s·a, current β_r = {self.beta_r:g} /{self.length_unit}"

    def at(self, beta_r: float, lambda_e: float) -> UserModel:
        """The same form at other parameter values."""
        m = self.model
        return UserModel(beta_r, lambda_e, m.dt, m.actions, normalised=m.normalised)


def form_of(preset: StudyPreset) -> ModelForm:
    """The form of Eq. 4 ``preset`` uses (PAPER_*: Z and s + Δt·a; AUTHORS_*: no Z and s + 1 s·a)."""
    return ModelForm(preset.name, user_model(preset), preset.eps, preset.length_unit)


@dataclass(frozen=True)
class Frames:
    """Non-idle frames to fit: state, input, index of the true goal, trial key (for folds), participant.

    ``rows`` and ``shared`` tie a subset to the table it was cut from (``subset``): what ``GoalLikelihood``
    computes once per table (every action's progress, most of a fit's cost) is kept in ``shared``, and a
    participant or a fold reads its ``rows`` of it instead of computing them again.
    """

    s: np.ndarray
    a: np.ndarray
    goal: np.ndarray
    trial: np.ndarray
    participant: np.ndarray
    rows: np.ndarray | None = field(default=None, repr=False, compare=False)  # None: the whole table
    shared: dict = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self):
        if self.rows is None:
            self.shared.setdefault("table", (self.s, self.a))

    def __len__(self) -> int:
        return self.goal.shape[0]

    def subset(self, keep) -> Frames:
        rows = np.arange(len(self))[keep] if self.rows is None else self.rows[keep]
        return Frames(self.s[keep], self.a[keep], self.goal[keep], self.trial[keep], self.participant[keep],
                      rows, self.shared)


def frames_to_fit(frames: pd.DataFrame, trials: pd.DataFrame, eps: float) -> Frames:
    """The non-idle frames (‖a_H‖ ≥ ``eps``) of a frame table, each with its trial's true goal."""
    axes = [c[-1] for c in frames.columns if c.startswith("s_")]
    goals = trials.set_index(["participant", "trial"])["true_goal"]
    key = pd.MultiIndex.from_arrays([frames["participant"], frames["trial"]])
    missing = ~key.isin(goals.index)
    if missing.any():
        p, t = key[np.flatnonzero(missing)[0]]
        raise FitError(f"participant {p} trial {t} has frames but no trial record (true goal unknown)")
    a = frames[[f"a_h_{c}" for c in axes]].to_numpy(float)
    moving = norm(a) >= eps
    codes = pd.factorize(key)[0]
    return Frames(frames[[f"s_{c}" for c in axes]].to_numpy(float)[moving], a[moving],
                  goals.loc[key].to_numpy(int)[moving], codes[moving], frames["participant"].to_numpy()[moving])


class GoalLikelihood:
    """log P(θ_u | s, a_H) per frame for one form of Eq. 4 (see the module doc).

    The progress terms do not depend on β_r or λ_e, so they are computed once per table of frames (``Frames``)
    and each evaluation is then one pass of ``log_z_moments``; an evaluation the optimisers ask for again
    (the same β_r and λ_e) is read back, not recomputed.
    """

    def __init__(self, form: ModelForm, data: Frames, goals):
        self.form, self.data = form, data
        self.goals = np.asarray(goals, dtype=float)
        self.model = form.at(1.0, 0.0)  # λ_e = 0: reward_kernel gives the progress alone
        self.speed = norm(data.a)
        self.progress, self.action_progress = _progress(self.model, data, self.goals)
        self._seen = {}
        self._parent, self._rows = None, None

    def subset(self, keep) -> GoalLikelihood:
        """The likelihood of ``data.subset(keep)`` (a fold), reading this one's evaluations where it has them:
        the terms are per frame, so a row of the whole is the same bits as the row alone."""
        child = GoalLikelihood(self.form, self.data.subset(keep), self.goals)
        child._parent, child._rows = self, np.arange(len(self.data))[keep]
        return child

    def log_normaliser(self, beta_r: float, lambda_e: float) -> np.ndarray:
        """log Z(s, θ) of Eq. 4 at every frame, (N, G)."""
        return log_z_moments(self.action_progress, self.model.action_speeds, beta_r, lambda_e)[0]

    def per_frame(self, beta_r: float, lambda_e: float) -> np.ndarray:
        return self._terms(beta_r, lambda_e)[0]

    def total(self, beta_r: float, lambda_e: float) -> float:
        return _ordered_sum(self.per_frame(beta_r, lambda_e))

    def score(self, beta_r: float, lambda_e: float) -> tuple[float, float, float]:
        """The total log-likelihood and its first and second derivatives in β_r."""
        terms = self._terms(beta_r, lambda_e)
        return _ordered_sum(terms[0]), _ordered_sum(terms[1]), _ordered_sum(terms[2])

    def _terms(self, beta_r, lambda_e):
        key = (beta_r, lambda_e)
        if key not in self._seen and self._parent is not None and key in self._parent._seen:
            self._seen[key] = np.ascontiguousarray(self._parent._seen[key][:, self._rows])
        if key not in self._seen:
            if self.form.normalised:
                log_z = log_z_moments(self.action_progress, self.model.action_speeds, beta_r, lambda_e)
            else:
                log_z = np.zeros((3,) + self.progress.shape)
            self._seen[key] = _posterior_terms(self.progress, self.speed, log_z, self.data.goal, beta_r, lambda_e)
        return self._seen[key]


def _progress(model: UserModel, data: Frames, goals: np.ndarray):
    """Eq. 5's progress (λ_e = 0 in ``model``) of each frame's input, (N, G), and of every action of the set
    at every frame, (N, G, M) (None for a form without Z): computed once for the whole table ``data`` was cut
    from, then its rows. Rows of the whole are the same bits as the rows computed alone: ``reward_kernel``
    rescales by a power of two only."""
    key = (model.dt, model.normalised, None if model.actions is None else model.actions.tobytes(), goals.tobytes())
    if key not in data.shared:
        s, a = data.shared["table"]
        action = None
        if model.normalised:
            action = np.ascontiguousarray(np.moveaxis(model.reward_kernel(
                model.actions, s[:, None, :], goals, model.action_speeds), 1, 2))
        data.shared[key] = model.reward_kernel(a, s, goals, norm(a)), action
    progress, action = data.shared[key]
    if data.rows is None:
        return progress, action
    return progress[data.rows], None if action is None else np.ascontiguousarray(action[data.rows])


# The compiled helpers below (and log_z_moments) are not fastmath and add in loop order: the same bits on every CPU.
@nb.njit(cache=True)
def _posterior_terms(progress, speed, log_z, goal, beta_r, lambda_e):
    """Per frame, log P(θ_u | s, a_H) and its first two derivatives in β_r, (3, N): ℓ(θ) = β_r r(θ) − log Z(s, θ)
    with ``log_z`` as ``log_z_moments`` returns it (zeros for a form without Z), softmax over the goals.
    Mirrors lsa.core.model.update_belief_kernel (Eq. 2), from a uniform prior."""
    n, g_count = progress.shape
    out = np.empty((3, n))
    ell, d1 = np.empty(g_count), np.empty(g_count)
    for i in range(n):
        top = -math.inf
        for g in range(g_count):
            reward = progress[i, g] - lambda_e * speed[i]
            ell[g] = beta_r * reward - log_z[0, i, g]
            d1[g] = reward - log_z[1, i, g]
            top = max(top, ell[g])
        acc = 0.0
        for g in range(g_count):
            acc += math.exp(ell[g] - top)
        log_sum = top + math.log(acc)
        mean_d1, mean_d2, mean_sq = 0.0, 0.0, 0.0
        for g in range(g_count):
            p = math.exp(ell[g] - log_sum)
            mean_d1 += p * d1[g]
            mean_d2 -= p * log_z[2, i, g]
            mean_sq += p * d1[g] * d1[g]
        u = goal[i]
        out[0, i] = ell[u] - log_sum
        out[1, i] = d1[u] - mean_d1
        out[2, i] = -log_z[2, i, u] - mean_d2 - (mean_sq - mean_d1 * mean_d1)
    return out


@nb.njit(cache=True)
def _ordered_sum(x):
    """Σ x in index order. Mirrors builtins.sum."""
    acc = 0.0
    for v in x:
        acc += v
    return acc


def effort_cancels(form: ModelForm, data: Frames, goals, beta_r: float | None = None) -> float:
    """Largest change in per-frame log P(θ_u | s, a_H) when λ_e goes from 0 to 10 s at β_r: zero up to
    rounding for a form without Z (the effort term is the same for every goal), not for one with Z."""
    like = GoalLikelihood(form, data, goals)
    b = form.beta_r if beta_r is None else beta_r
    return float(np.max(np.abs(like.per_frame(b, 0.0) - like.per_frame(b, LAMBDA_E_MAX))))


@dataclass(frozen=True)
class Estimate:
    beta_r: float
    beta_r_lo: float
    beta_r_hi: float
    lambda_e: float
    lambda_e_lo: float
    lambda_e_hi: float
    loglik: float
    converged: bool
    note: str


def _best_beta(like: GoalLikelihood, lambda_e: float, lo: float, hi: float, start: float | None = None, *,
               value: bool = True):
    """The best x = log β_r in [lo, hi]: Newton with the analytic derivatives of ``GoalLikelihood.score``, from
    β_r = ``start`` (default: the form's current β_r), each step at most 1 in x and halved while the likelihood
    falls. It stops where |d ll / dx| < GTOL, or after a step shorter than XTOL: Newton's error after it is of
    the order of its square. One evaluation per step, and none after the last unless ``value`` (the likelihood
    there) is asked for: returns (x, log-likelihood or None, converged)."""
    start = like.form.beta_r if start is None else start
    first = math.log(start)

    def terms(x):
        b = start if x == first else math.exp(x)  # start itself, not exp(log(start)): its evaluation may be shared
        ll, g, h = like.score(b, lambda_e)
        return ll, b * g, b * b * h + b * g

    x = float(np.clip(first, lo, hi))
    ll, g, h = terms(x)
    for _ in range(NEWTON_STEPS):
        if abs(g) < GTOL:
            break
        step = float(np.clip(-g / h if h < 0 else math.copysign(1.0, g), -1.0, 1.0))
        if abs(step) < XTOL and h < 0 and lo <= x + step <= hi:
            x, ll, g = x + step, like.total(math.exp(x + step), lambda_e) if value else None, 0.0
            break
        while True:  # past the range only to see that the optimum lies beyond
            new = float(np.clip(x + step, lo - 1.0, hi + 1.0))
            if new == x:
                break
            got = terms(new)
            if got[0] >= ll or abs(step) < XTOL:
                break
            step /= 2
        if new == x:
            break
        x, (ll, g, h) = new, got
    if not lo <= x <= hi:  # the optimum lies beyond the search range: its edge is the best allowed value
        x = float(np.clip(x, lo, hi))
        return x, like.total(math.exp(x), lambda_e), False
    return x, ll, abs(g) < GTOL * (1.0 if ll is None else max(1.0, abs(ll)))


def _beta_bound(like: GoalLikelihood, lambda_e: float, best_x: float, best_ll: float, edge: float):
    """Where the log-likelihood in x = log β_r drops by CHI2_95 / 2 on the side of ``edge``: Halley's method
    (scipy's root_scalar, the second derivative is at hand) from a step of the curvature's width; (edge, False)
    if it never does before edge (looked at first only when the curvature puts the bound past it)."""
    target = best_ll - CHI2_95 / 2

    def gap(x):
        b = math.exp(np.clip(x, min(best_x, edge) - 1.0, max(best_x, edge) + 1.0))
        ll, g, h = like.score(b, lambda_e)
        return ll - target, b * g, b * b * h + b * g

    b = math.exp(best_x)
    _, g, h = like.score(b, lambda_e)
    curvature = -(b * b * h + b * g)
    step = np.sqrt(CHI2_95 / max(curvature, 1e-12))
    if step >= abs(edge - best_x) and gap(edge)[0] > 0:  # the curvature puts the bound past the edge: is it?
        return edge, False
    start = best_x + np.sign(edge - best_x) * min(step, abs(edge - best_x))
    res = scipy.optimize.root_scalar(gap, x0=start, fprime=True, fprime2=True, method="halley", xtol=1e-9)
    if res.converged and min(best_x, edge) <= res.root <= max(best_x, edge) and (res.root - best_x) * (edge - best_x) > 0:
        return float(res.root), True
    f = lambda x: like.total(math.exp(x), lambda_e)  # noqa: E731  (Halley strayed: bracket instead)
    return _profile_bound(f, best_x, best_ll, edge)


def _profile_bound(f, best_x, best_ll, edge) -> tuple[float, bool]:
    """Where the profile log-likelihood f drops by CHI2_95 / 2 between best_x and edge; (edge, False) if it never does."""
    gap = lambda x: f(x) - (best_ll - CHI2_95 / 2)  # noqa: E731
    if gap(edge) > 0:
        return edge, False
    return float(scipy.optimize.brentq(gap, min(best_x, edge), max(best_x, edge), xtol=1e-7)), True


def fit(form: ModelForm, data: Frames, goals, *, fit_lambda_e: bool = False, who: str = "pooled",
        like: GoalLikelihood | None = None) -> Estimate:
    """Maximum-likelihood β_r (and, with ``fit_lambda_e``, λ_e) with profile-likelihood 95 % intervals.

    Without Z, λ_e cancels and keeps its current value (``fit_lambda_e`` is refused). With Z it is
    weakly identified (see ``lambda_e_profile``); jointly it costs about 20 times a β_r fit. A fit whose
    optimum sits on the search range's edge, or whose interval never closes, is reported in
    ``converged`` and ``note``, never as NaN. ``like``: the likelihood of ``data``, if the caller has it
    (``fit_table`` reuses its evaluations for the held-out folds).
    """
    if len(data) < MIN_FRAMES:
        raise FitError(f"participant {who}: {len(data)} non-idle frames, need at least {MIN_FRAMES}")
    if fit_lambda_e and not form.normalised:
        raise ValueError(f"λ_e cancels in the {form.name!r} form (no Z): it cannot be fitted")
    like = GoalLikelihood(form, data, goals) if like is None else like
    centre = math.log(form.beta_r)
    lo, hi = centre - LOG_BETA_RANGE, centre + LOG_BETA_RANGE
    notes = []
    if fit_lambda_e:
        res = scipy.optimize.minimize(lambda p: -like.total(math.exp(p[0]), p[1]), [centre, form.lambda_e],
                                      method="L-BFGS-B", bounds=[(lo, hi), (0.0, LAMBDA_E_MAX)])
        x, lam, ll, ok = float(res.x[0]), float(res.x[1]), -float(res.fun), bool(res.success)
        if not ok:
            notes.append(f"L-BFGS-B: {res.message}")
        prof_b = lambda v: _best_lambda(like, math.exp(v))[1]  # noqa: E731
        prof_l = lambda v: _best_beta(like, v, lo, hi)[1]  # noqa: E731
        lam_lo, closed_lo = _profile_bound(prof_l, lam, ll, 0.0)
        lam_hi, closed_hi = _profile_bound(prof_l, lam, ll, LAMBDA_E_MAX)
        if not closed_lo and lam_lo == 0.0 and lam < 1e-9:
            closed_lo = True  # the boundary value itself is the estimate
        if not (closed_lo and closed_hi):
            notes.append("λ_e interval reaches the search range [0, 10 s]: weakly identified")
    else:
        lam = form.lambda_e
        x, ll, ok = _best_beta(like, lam, lo, hi)
        if not ok:
            notes.append("Newton did not converge")
        lam_lo, lam_hi = lam, lam
        notes.append("λ_e cancels without Z: not fitted" if not form.normalised
                     else f"λ_e fixed at {lam:g} s (weakly identified: lambda_e_profile)")
    if min(x - lo, hi - x) < 1e-3:
        ok = False
        notes.append("β_r at the edge of its search range")
    if fit_lambda_e:
        b_lo, c_lo = _profile_bound(prof_b, x, ll, lo)
        b_hi, c_hi = _profile_bound(prof_b, x, ll, hi)
    else:
        b_lo, c_lo = _beta_bound(like, lam, x, ll, lo)
        b_hi, c_hi = _beta_bound(like, lam, x, ll, hi)
    if not (c_lo and c_hi):
        ok = False
        notes.append("β_r interval open at the search range")
    return Estimate(math.exp(x), math.exp(b_lo), math.exp(b_hi), lam, lam_lo, lam_hi, ll, ok,
                    "; ".join(notes))


def _best_lambda(like: GoalLikelihood, beta_r: float):
    res = scipy.optimize.minimize_scalar(lambda v: -like.total(beta_r, v), bounds=(0.0, LAMBDA_E_MAX),
                                         method="bounded", options={"xatol": 1e-6})
    return float(res.x), -float(res.fun)


def lambda_e_profile(form: ModelForm, data: Frames, goals, values) -> pd.DataFrame:
    """Profile log-likelihood of λ_e: at each value, β_r at its best. Columns lambda_e, beta_r, loglik, drop
    (below the best value; the 95 % interval is where drop < CHI2_95 / 2 = 1.92)."""
    like = GoalLikelihood(form, data, goals)
    centre = math.log(form.beta_r)
    rows = []
    for v in values:
        x, ll, _ = _best_beta(like, float(v), centre - LOG_BETA_RANGE, centre + LOG_BETA_RANGE)
        rows.append({"lambda_e": float(v), "beta_r": math.exp(x), "loglik": ll})
    out = pd.DataFrame(rows)
    return out.assign(drop=out.loglik.max() - out.loglik)


def heldout_loglik(form: ModelForm, data: Frames, goals, folds: int = FOLDS, seed: int = 0, *,
                   like: GoalLikelihood | None = None, beta_r: float | None = None) -> float:
    """Mean log P(θ_u | s, a_H) per frame on held-out trials: fit on the other folds of trials, score each fold.

    ``like`` and ``beta_r``: the likelihood of ``data`` and its fitted β_r, if the caller has them. Each fold's
    search then starts there, near its own optimum, and its first evaluation is read from ``like``'s."""
    trials = np.unique(data.trial)
    if trials.size < folds:
        raise FitError(f"{trials.size} trials with non-idle frames, need at least {folds} for {folds}-fold validation")
    fold_of = dict(zip(np.random.default_rng(seed).permutation(trials), np.arange(trials.size) % folds, strict=True))
    which = np.array([fold_of[t] for t in data.trial])
    like = GoalLikelihood(form, data, goals) if like is None else like
    centre = math.log(form.beta_r)
    total = 0.0
    for k in range(folds):
        x, _, _ = _best_beta(like.subset(which != k), form.lambda_e, centre - LOG_BETA_RANGE,
                             centre + LOG_BETA_RANGE, beta_r, value=False)
        total += like.subset(which == k).total(math.exp(x), form.lambda_e)
    return total / len(data)


def simulate_frames(form: ModelForm, goals, beta_r: float, lambda_e: float, n: int, seed: int, lo, hi) -> pd.DataFrame:
    """SYNTHETIC frames for parameter recovery: states uniform in the box [lo, hi], a true goal per frame
    uniform over ``goals``, and a_H drawn from Eq. 4 over the form's action set (its exact π_H there).
    Returns a frame table and its trial table (each frame its own trial), as ``fit_table`` reads them."""
    rng = np.random.default_rng(seed)
    goals = np.asarray(goals, dtype=float)
    s = rng.uniform(lo, hi, (n, goals.shape[1]))
    goal = rng.integers(goals.shape[0], size=n)
    model = form.at(beta_r, lambda_e)
    if model.actions is None:
        raise ValueError(f"{form.name}: simulating Eq. 4 needs its action set (the form has no Z)")
    reward = model.reward_kernel(model.actions, s[:, None, :], goals, model.action_speeds)  # (N, M, G)
    reward = np.take_along_axis(reward, goal[:, None, None], axis=2)[..., 0]
    a = model.actions[_draw(beta_r * reward, rng.uniform(size=n))]
    axes = "xyz"[: goals.shape[1]]
    frames = pd.DataFrame({"participant": "S01", "trial": np.arange(1, n + 1),
                           **{f"s_{c}": s[:, i] for i, c in enumerate(axes)},
                           **{f"a_h_{c}": a[:, i] for i, c in enumerate(axes)}})
    trials = pd.DataFrame({"participant": "S01", "trial": np.arange(1, n + 1), "true_goal": goal})
    return frames, trials


@nb.njit(cache=True)
def _draw(x, u):
    """Per row of ``x`` (N, M), the action whose cumulative softmax probability first reaches ``u``: an inverse-CDF
    draw from exp(x) / Σ exp(x) with the C library's exp, summed in order (the module doc says why).
    Mirrors numpy.random.Generator.choice (p = the softmax of x)."""
    n, m_count = x.shape
    pick = np.empty(n, dtype=np.int64)
    for i in range(n):
        top = -math.inf
        for j in range(m_count):
            top = max(top, x[i, j])
        acc = 0.0
        for j in range(m_count):
            acc += math.exp(x[i, j] - top)
        log_sum = top + math.log(acc)
        k, c = 0, math.exp(x[i, 0] - log_sum)
        while c < u[i] and k < m_count - 1:
            k += 1
            c += math.exp(x[i, k] - log_sum)
        pick[i] = k
    return pick


def fit_table(frames: pd.DataFrame, trials: pd.DataFrame, goals, forms, *, progress: bool = True) -> pd.DataFrame:
    """One row per participant and form, plus a ``pooled`` row per form.

    Columns: participant, model, beta_r, beta_r_lo, beta_r_hi, lambda_e, lambda_e_lo, lambda_e_hi, frames,
    loglik_heldout (fitted values, 5 folds by trial), current_beta_r, current_lambda_e, loglik_current
    (today's values on the same frames), loglik_chance (log 1/G), converged, note. Log-likelihoods are nats per frame.
    """
    from tqdm.auto import tqdm

    rows = []
    people = sorted(pd.unique(frames["participant"]))
    jobs = [(f, p) for f in forms for p in [*people, "pooled"]]
    tables = {}  # one per form: its progress is computed once (Frames)
    for form, who in tqdm(jobs, desc="fitting", disable=not progress):
        data = tables.setdefault(id(form), frames_to_fit(frames, trials, form.eps))
        if who != "pooled":
            data = data.subset(data.participant == who)
        like = GoalLikelihood(form, data, goals)
        est = fit(form, data, goals, who=who, like=like)
        current = like.total(form.beta_r, form.lambda_e) / len(data)
        rows.append({"participant": who, "model": form.name, "beta_r": est.beta_r, "beta_r_lo": est.beta_r_lo,
                     "beta_r_hi": est.beta_r_hi, "lambda_e": est.lambda_e, "lambda_e_lo": est.lambda_e_lo,
                     "lambda_e_hi": est.lambda_e_hi, "frames": len(data),
                     "loglik_heldout": heldout_loglik(form, data, goals, like=like, beta_r=est.beta_r),
                     "current_beta_r": form.beta_r,
                     "current_lambda_e": form.lambda_e, "loglik_current": current,
                     "loglik_chance": -math.log(len(goals)), "converged": est.converged, "note": est.note,
                     "source": form.source})
    return pd.DataFrame(rows)
