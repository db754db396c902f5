"""Candidate stick behaviours of a simulated participant, scored on the real CR5 frames. Outputs are SYNTHETIC.

What a person's stick did on a frame is read as one of 27 **sign patterns**: per axis (x, y, z) the input is
zero, positive or negative (``pattern_code``); the pattern with all three zero is the resting stick (‖a_H‖ < ε;
on the authors' per-axis stick every non-zero axis is above the 0.15 dead zone). A variant gives each frame a
probability over the 27 patterns from what the participant saw up to then, so variants are compared by the
log-likelihood of the same observations (``frame_probabilities`` rows sum to 1). The magnitude of an active
axis is not scored: it is modelled the same way in the simulation of every variant with per-axis driving.

A variant is two parts, each with its parameters (``BehaviourParams``):

* **when the stick rests** (``onoff``):
  - ``threshold``: today's rule (``SimulatedParticipant.decide``): rest once the observer's belief in the own
    goal o(θ_u) passes a threshold; people's thresholds scatter, so per frame P(rest) = Φ((o − c) / σ).
  - ``hazard``: the stick is on or off, a two-state process with per-frame hazards: from on,
    P(off) = σ(r₀ + r₁ (o − ½) + r₂ d/d₀); from off, P(on) = σ(p₀ + p₁ (o − ½) + p₂ d/d₀), d/d₀ the
    distance left to the own goal as a fraction of the start's. Rests and bursts of taps come from it whether
    or not the person is sure.
* **where the stick points while on** (``pattern``):
  - ``aim``: today's rule (``SimulatedParticipant._aim``): toward the own goal in 3-D with an aiming error
    of ``direction_sd`` per perpendicular angle (its stationary spread), at magnitude N(m, m_sd), through
    the preset's dead zone. Scored by Monte Carlo with fixed draws (``AIM_DRAWS``).
  - ``axis``: per-axis driving. Each axis k on its own is zero, + or −, a three-way logit with utility
    a_k + s (b_k tanh(Δ_k / r) + c_k side_k) for s = ±1 (0 for zero): Δ_k the offset to the own goal along
    k, r the goal radius, side_k the sign of the own goal's offset from the other goal along k (people
    push toward their goal's side). Patterns with every axis zero are excluded while the stick is on.
    With probability κ (``axis_keep``) the previous frame's pattern is kept: switching is a choice, not noise.

Every pattern probability is mixed with a lapse of ``LAPSE`` spread over the 26 non-resting patterns, the same
in every variant, so that no frame has probability zero.

``compare_variants`` ranks the variants by held-out log-likelihood per frame, 5 folds by participant; ``fit``
fits one variant; ``BehaviourParticipant`` simulates one (``make_participant`` picks the class for a params).

The compiled twin (``lsa.sim.kernels.behaviour_stick_kernel`` in ``lsa.sim.engine``, every variant; held to this
class frame by frame by ``tests/sim/test_engine_behaviour.py``) keeps, per participant and trial: the state (the
observer's belief and delay queue and the command meant, as today's participant; the current pattern, 0 = at
rest; the three axis magnitudes; a first-frame flag), the draws (``behaviour_draws``: 5 uniforms per frame from
the stream (seed, trial, ``BEHAVIOUR_STREAM``): rest, pattern, one magnitude per axis; ``aim`` keeps
``stick_noise``) and the parameters (the 3 + 3 hazard coefficients, a_k, b_k, c_k per axis, κ at the step, the
three full shares, the step in the hazards' frames (``frames_per_step``); the preset's goal radius and dead
zone). Per frame: ``rest_probability``, then ``axis_pattern_probabilities`` with the lapse, a pattern by the
inverse CDF of the pattern draw, magnitudes redrawn only when the pattern changes.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np
import pandas as pd
import scipy.optimize
import scipy.special
import scipy.stats

from lsa.core.presets import AUTHORS_CR5, StudyPreset, documented, parameter_table
from lsa.sim.participants import HAND_SET, ParticipantParams, SimulatedParticipant
from lsa.sim.stick import user_input

N_PATTERNS = 27  # 3 axes × (zero, +, −)
LAPSE = 1e-3  # chosen: share of a frame's probability spread over the 26 moving patterns in every variant
AIM_DRAWS = 128  # Monte Carlo draws per frame that score the ``aim`` pattern model (fixed seed: deterministic)
AIM_SEED = 20261217
FOLD_SEED = 0  # the seeded shuffle of participants into folds
ONOFF = ("threshold", "hazard")
PATTERN = ("aim", "axis")
VARIANTS = {"threshold-aim": ("threshold", "aim"), "hazard-aim": ("hazard", "aim"),
            "threshold-axis": ("threshold", "axis"), "hazard-axis": ("hazard", "axis")}
TODAY = "threshold-aim"  # the structure of ``SimulatedParticipant``
BEHAVIOUR_STREAM = 2  # the behaviour's uniform draws, beside the stick's and the rating noise's streams
DRAWS_PER_FRAME = 5  # on/off, pattern, and one magnitude per axis


def pattern_code(a_h: np.ndarray, eps: float = 0.0) -> np.ndarray:
    """The sign pattern of each row of ``a_h`` (N, ≤3): Σ_k 3^k c_k with c_k = 0 (|a_k| ≤ eps), 1 (+), 2 (−)."""
    a = np.asarray(a_h, float)
    c = np.where(a > eps, 1, np.where(a < -eps, 2, 0))
    return (c * 3 ** np.arange(a.shape[1])).sum(axis=1)


PATTERN_SIGNS = np.array([[(p // 3**k) % 3 for k in range(3)] for p in range(N_PATTERNS)])
PATTERN_SIGNS = np.where(PATTERN_SIGNS == 2, -1, PATTERN_SIGNS)  # (27, 3): each pattern's sign per axis


@dataclass(frozen=True)
class BehaviourParams:
    """A behaviour variant and its parameters (each: unit and source). Defaults: ``hazard-axis`` fitted to
    all 15 CR5 participants' frames (``fit``, 4 digits; ``POOLED_CR5``), and the ``threshold`` and ``aim``
    parts fitted the same way (``fit(x, "threshold-aim")``); none comes from the paper."""

    onoff: str = documented("hazard", "-", "when the stick rests: 'threshold' (today's rule) or 'hazard'")
    pattern: str = documented("axis", "-", "where it points while on: 'aim' (today's rule) or 'axis'")
    release_centre: float = documented(0.2907, "-", "threshold: centre c of the probit of resting on o(θ_u); "
                                       "fitted to the 15 CR5 participants")
    release_width: float = documented(0.7832, "-", "threshold: width σ of that probit; fitted as c")
    release_hazard: tuple = documented((-3.61, 0.05362, 0.4361), "logit", "hazard: r₀, r₁ (per o − ½), r₂ "
                                       "(per d/d₀) of P(off | on) per frame; fitted to the 15")
    press_hazard: tuple = documented((-5.028, -1.255, 1.507), "logit", "hazard: p₀, p₁, p₂ of P(on | off) per "
                                     "frame; fitted to the 15")
    direction_sd: float = documented(1.992, "rad", "aim: aiming error per perpendicular angle (stationary SD); "
                                     "fitted to the 15 (grid)")
    noise_time: float = documented(1.976, "s", "aim: the aiming error's correlation time (OU), simulation "
                                   "only: FITTED_CR5's")
    stick_magnitude: float = documented(1.0, "of full deflection", "aim: median pushing speed / vmax (≤ 1)")
    magnitude_sd: float = documented(0.1614, "of full deflection", "aim: its SD")
    axis_bias: tuple = documented((0.01763, -0.0734, -4.457), "logit", "axis: a_k, how readily axis x, y, z is "
                                  "used; fitted to the 15")
    axis_goal: tuple = documented((1.077, 0.01738, 0.2793), "logit", "axis: b_k, pull toward the own goal's "
                                  "offset; fitted to the 15")
    axis_side: tuple = documented((-0.197, 0.6559, 0.0), "logit", "axis: c_k, pull toward the own goal's side "
                                  "(z: both goals at one height, so 0); fitted to the 15")
    axis_keep: float = documented(0.918, "probability per frame", "axis: κ, keep the previous frame's pattern; "
                                  "fitted to the 15")
    axis_full: tuple = documented((0.3709, 0.1735, 0.8179), "probability", "axis: an active axis at full "
                                  "deflection (else uniform above the dead zone), drawn when the pattern "
                                  "changes; share of the 15's active frames at full deflection")
    frame_time: float | None = documented(None, "s (None: any step)", "the step the hazards and κ are per frame "
                                          "of. None (today): per frame of whatever loop runs them, as they were "
                                          "fitted on the authors' 0.05 s frames. A time: at a step Δt they become "
                                          "the same rate per second, 1 − (1 − P)^(Δt / time) and κ^(Δt / time); "
                                          "0.05 s (AUTHORS_CR5.dt) is the fit's own. Chosen, not the paper's")

    def __post_init__(self):
        if self.onoff not in ONOFF or self.pattern not in PATTERN:
            raise ValueError(f"unknown behaviour variant onoff={self.onoff!r}, pattern={self.pattern!r}: "
                             f"choose from {ONOFF} and {PATTERN}")

    @property
    def variant(self) -> str:
        return f"{self.onoff}-{self.pattern}"

    def table(self) -> list[dict]:
        """Rows of (parameter, value, unit, meaning)."""
        return parameter_table(self)


# -- the observations ---------------------------------------------------------------------------------------
POOLED_CR5 = BehaviourParams()  # the pooled fit by name; tests/sim/test_behaviour.py refits and compares


def stick_table(frames: pd.DataFrame, trials: pd.DataFrame, preset: StudyPreset = AUTHORS_CR5,
                observer: ParticipantParams = HAND_SET) -> pd.DataFrame:
    """One row per real frame: what the stick did (``pattern``, its previous frame's, ``first`` of a trial)
    and what the participant saw (o_own from ``lsa.sim.fitted.behaviour_frames``'s replay with ``observer``;
    remaining distance, per-axis offsets and sides, the unit direction to the own goal). ``preset``'s unit."""
    from lsa.sim.fitted import behaviour_frames

    goals = preset.goals_array()
    dim = goals.shape[1]
    beh = behaviour_frames(frames, trials, preset, observer)
    own = trials.set_index(["participant", "trial"]).true_goal
    g = own.loc[pd.MultiIndex.from_frame(frames[["participant", "trial"]])].to_numpy(int)
    axes = "xyz"[:dim]
    s = frames[[f"s_{c}" for c in axes]].to_numpy(float)
    u = frames[[f"a_h_{c}" for c in axes]].to_numpy(float)
    pattern = np.where(np.linalg.norm(u, axis=1) < preset.eps, 0, pattern_code(u))
    key = frames.participant.astype(str) + "/" + frames.trial.astype(str)
    first = (key != key.shift()).to_numpy()
    offset = goals[g] - s
    dist = np.linalg.norm(offset, axis=1)
    start = pd.Series(dist).groupby(key.to_numpy()).transform("first").to_numpy()
    other = goals[1 - g] if len(goals) == 2 else goals[g]  # the other goal (CR5 and the 2D study have two)
    out = pd.DataFrame({"participant": frames.participant.to_numpy(), "trial": frames.trial.to_numpy(),
                        "t": frames.t.to_numpy(), "first": first, "pattern": pattern,
                        "prev": np.where(first, 0, np.roll(pattern, 1)), "o_own": beh.o_own.to_numpy(),
                        "remaining": dist / np.maximum(start, 1e-12)})
    for k, c in enumerate(axes):
        out[f"off_{c}"] = offset[:, k] / preset.goal_radius
        out[f"side_{c}"] = np.sign(goals[g][:, k] - other[:, k])
        out[f"dir_{c}"] = offset[:, k] / np.maximum(dist, 1e-12)
        out[f"mag_{c}"] = np.abs(u[:, k]) / preset.vmax
    return out


@dataclass(frozen=True)
class StickColumns:
    """A ``stick_table``'s columns as arrays (``off``, ``side``, ``dir``, ``mag``: (N, D), one column per axis).
    A fit evaluates the likelihood thousands of times, and pandas' column lookups cost more than its arithmetic:
    the table is read into arrays once."""

    first: np.ndarray
    pattern: np.ndarray
    prev: np.ndarray
    o_own: np.ndarray
    remaining: np.ndarray
    off: np.ndarray
    side: np.ndarray
    dir: np.ndarray
    mag: np.ndarray

    @classmethod
    def of(cls, x: pd.DataFrame | StickColumns) -> StickColumns:
        if isinstance(x, cls):
            return x
        axes = [c for c in "xyz" if f"off_{c}" in x]
        # a table without a block (the recovery tests' synthetic one has no ``dir``) gets it with no columns
        per_axis = {name: x[[f"{name}_{c}" for c in axes if f"{name}_{c}" in x]].to_numpy()
                    for name in ("off", "side", "dir", "mag")}
        return cls(x["first"].to_numpy(), x.pattern.to_numpy(), x.prev.to_numpy(), x.o_own.to_numpy(),
                   x.remaining.to_numpy(), **per_axis)

    def __len__(self) -> int:
        return len(self.pattern)

    def rows(self, keep: np.ndarray) -> StickColumns:
        return StickColumns(*(getattr(self, f.name)[keep] for f in fields(self)))


# -- the parts' probabilities ---------------------------------------------------------------------------------
def _rest_probability(p: BehaviourParams, x: StickColumns) -> np.ndarray:
    """P(stick at rest) per frame (a trial's first frame is on: the logs start with the first input)."""
    rest = rest_probability(p, x.o_own, x.remaining, x.prev != 0)
    return np.where(x.first, 0.0, rest)


def frames_per_step(p: BehaviourParams, step: float | None) -> float:
    """How many of ``p``'s frames one simulation step of ``step`` seconds is (1: the hazards as fitted)."""
    return 1.0 if step is None or p.frame_time is None else step / p.frame_time


def rest_probability(p: BehaviourParams, o_own, remaining, was_on, step: float | None = None) -> np.ndarray:
    """P(stick at rest) from the belief in the own goal, the distance left (fraction of the start's) and
    whether the stick was on the frame before (``hazard`` only); at a simulation ``step`` (s), each hazard P
    becomes 1 − (1 − P)^``frames_per_step`` (``BehaviourParams.frame_time``)."""
    o = np.asarray(o_own, float)
    if p.onoff == "threshold":
        return scipy.stats.norm.cdf((o - p.release_centre) / p.release_width)
    covariates = np.column_stack([np.ones(o.shape[0]), o - 0.5, np.asarray(remaining, float)])
    off_from_on = scipy.special.expit(covariates @ np.asarray(p.release_hazard, float))
    on_from_off = scipy.special.expit(covariates @ np.asarray(p.press_hazard, float))
    k = frames_per_step(p, step)
    if k != 1.0:  # the same hazard per second: survive k frames of the fitted length
        off_from_on, on_from_off = (-np.expm1(k * np.log1p(-h)) for h in (off_from_on, on_from_off))
    return np.where(was_on, off_from_on, 1.0 - on_from_off)


def _axis_pattern(p: BehaviourParams, x: StickColumns) -> np.ndarray:
    """P(pattern | on) per frame under per-axis driving, (N, 27), before the lapse."""
    return axis_pattern_probabilities(p, x.off, x.side, x.prev)


def axis_pattern_probabilities(p: BehaviourParams, offset: np.ndarray, side: np.ndarray,
                               prev: np.ndarray, step: float | None = None) -> np.ndarray:
    """P(pattern | on) under per-axis driving, (N, 27), before the lapse: ``offset`` (N, D) to the own goal in
    goal radii, ``side`` (N, D) the own goal's side, ``prev`` the previous frame's pattern (0: at rest); at a
    simulation ``step`` (s), κ becomes κ^``frames_per_step``."""
    n, dim = offset.shape
    per_axis = np.zeros((n, 3, 3))  # (frame, axis, zero/+/−); axes beyond D (2-D) always zero
    per_axis[:, :, 0] = 1.0
    for k in range(dim):
        pull = p.axis_goal[k] * np.tanh(offset[:, k]) + p.axis_side[k] * side[:, k]
        util = np.column_stack([np.zeros(n), p.axis_bias[k] + pull, p.axis_bias[k] - pull])
        per_axis[:, k] = scipy.special.softmax(util, axis=1)
    signs = np.where(PATTERN_SIGNS == -1, 2, PATTERN_SIGNS)  # (27, 3) category per axis
    probs = per_axis[:, 0, signs[:, 0]] * per_axis[:, 1, signs[:, 1]] * per_axis[:, 2, signs[:, 2]]
    probs[:, 0] = 0.0
    probs /= probs.sum(axis=1, keepdims=True)
    keep = np.zeros_like(probs)
    keep[np.arange(n), prev] = 1.0
    kappa = np.where(prev != 0, p.axis_keep ** frames_per_step(p, step), 0.0)[:, None]
    return kappa * keep + (1 - kappa) * probs


def with_lapse(moving: np.ndarray) -> np.ndarray:
    """P(pattern | on) mixed with the lapse (``LAPSE`` spread over the 26 moving patterns)."""
    out = (1 - LAPSE) * moving
    out[:, 1:] += LAPSE / (N_PATTERNS - 1)
    return out


def _perpendiculars(d: np.ndarray) -> np.ndarray:
    """``cone_frame``'s perpendicular rows for every row of ``d`` (N, D): (N, D − 1, D)."""
    if d.shape[1] == 2:
        return np.stack([-d[:, 1], d[:, 0]], axis=1)[:, None, :]
    helper = np.eye(3)[np.argmin(np.abs(d), axis=1)]
    e1 = np.cross(d, helper)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    return np.stack([e1, np.cross(d, e1)], axis=1)


def _aim_pattern(p: BehaviourParams, x: StickColumns, preset: StudyPreset) -> np.ndarray:
    """P(pattern | on) per frame under today's aiming, (N, 27), by Monte Carlo with fixed draws."""
    d = x.dir
    dim = d.shape[1]
    z = np.random.default_rng(AIM_SEED).standard_normal((AIM_DRAWS, dim))
    perp = _perpendiculars(d)  # (N, D−1, D)
    stick = d[:, None, :] + np.einsum("rj,njd->nrd", np.tan(p.direction_sd * z[:, :-1]), perp)
    stick /= np.linalg.norm(stick, axis=2, keepdims=True)
    magnitude = np.clip(p.stick_magnitude + p.magnitude_sd * z[:, -1], 0.0, 1.0)
    stick *= magnitude[None, :, None]
    n = len(x)
    flat = stick.reshape(-1, dim)
    a_h = np.array([user_input(v, preset) for v in flat]) if preset.stick_mapping != "per-axis" else \
        np.where(np.abs(flat) > preset.dead_zone, flat, 0.0)
    codes = np.where(np.linalg.norm(a_h, axis=1) < 1e-12, 0, pattern_code(a_h)).reshape(n, AIM_DRAWS)
    index = (np.arange(n)[:, None] * N_PATTERNS + codes).ravel()
    probs = np.bincount(index, minlength=n * N_PATTERNS).reshape(n, N_PATTERNS) / AIM_DRAWS
    probs[:, 0] = 0.0  # on, the stick is not at rest: condition on a moving pattern
    total = probs.sum(axis=1, keepdims=True)
    return np.where(total > 0, probs / np.where(total > 0, total, 1.0), 0.0)


def frame_probabilities(p: BehaviourParams, x: pd.DataFrame | StickColumns,
                        preset: StudyPreset = AUTHORS_CR5) -> np.ndarray:
    """P(pattern) of each frame of ``x`` (``stick_table``) under ``p``, (N, 27); each row sums to 1."""
    x = StickColumns.of(x)
    rest = _rest_probability(p, x)
    moving = _axis_pattern(p, x) if p.pattern == "axis" else _aim_pattern(p, x, preset)
    out = (1 - rest)[:, None] * with_lapse(moving)
    out[:, 0] = rest
    return out


def frame_loglik(p: BehaviourParams, x: pd.DataFrame | StickColumns, preset: StudyPreset = AUTHORS_CR5) -> np.ndarray:
    """log P(observed pattern) per frame."""
    x = StickColumns.of(x)
    probs = frame_probabilities(p, x, preset)
    return np.log(probs[np.arange(len(x)), x.pattern])


# -- fitting --------------------------------------------------------------------------------------------------
def _onoff_loglik(p, x: StickColumns):
    """log P(rest or not) per frame, in log space (0 on a trial's first frame, which is always on)."""
    idle = x.pattern == 0
    if p.onoff == "threshold":
        z = (x.o_own - p.release_centre) / p.release_width
        ll = np.where(idle, scipy.stats.norm.logcdf(z), scipy.stats.norm.logsf(z))
    else:
        covariates = np.column_stack([np.ones(len(x)), x.o_own - 0.5, x.remaining])
        was_on = x.prev != 0
        eta = np.where(was_on, covariates @ np.asarray(p.release_hazard, float),
                       covariates @ np.asarray(p.press_hazard, float))  # logit of leaving the current state
        leaves = idle == was_on
        ll = -np.logaddexp(0.0, np.where(leaves, -eta, eta))
    return np.where(x.first, 0.0, ll)


def _minimise(loss, start):
    res = scipy.optimize.minimize(loss, np.asarray(start, float), method="L-BFGS-B")
    if not np.isfinite(res.fun):
        raise RuntimeError(f"behaviour fit did not converge: {res.message}")
    return res.x


def fit(x: pd.DataFrame | StickColumns, variant: str = "hazard-axis", preset: StudyPreset = AUTHORS_CR5,
        prior: tuple[BehaviourParams, float] | None = None) -> BehaviourParams:
    """Maximum-likelihood ``BehaviourParams`` of ``variant`` on the frames ``x`` (``stick_table``).

    ``prior`` = (centre, sd): a normal prior of that sd on every fitted coordinate (``to_vector``) around the
    centre's: a participant's fit is shrunk toward the group where its own frames cannot tell a parameter.
    The magnitudes (``aim``: m and m_sd of the pushing speed; ``axis``: the share of full deflections) are
    read by moments, as in ``lsa.sim.fitted.fit_behaviour``; they do not enter the likelihood.
    """
    from threadpoolctl import threadpool_limits

    # the likelihood's matrix products are (N, 3) @ (3,): OpenBLAS's extra threads only spin on them (a quarter
    # of lsa validate's CPU), and each output element is the same dot product whatever the thread count
    with threadpool_limits(limits=1, user_api="blas"):
        return _fit(StickColumns.of(x), variant, preset, prior)


def _fit(x: StickColumns, variant: str, preset: StudyPreset, prior) -> BehaviourParams:
    onoff, pattern = VARIANTS[variant]
    base = replace(BehaviourParams(), onoff=onoff, pattern=pattern)
    base = _magnitudes(base, x, preset)
    names = fitted_names(variant)
    centre = to_vector(prior[0], names) if prior else None

    onoff_names = [n for n in names if n in ONOFF_NAMES]
    pattern_names = [n for n in names if n not in ONOFF_NAMES]
    start = to_vector(prior[0] if prior else base, names)

    def part(keys, score):
        """The loss of the coordinates ``keys`` (the others held at ``start``) and their indices."""
        k0 = [names.index(k) for k in keys]

        def loss(v):
            full = start.copy()
            full[k0] = v
            shrink = 0.0 if prior is None else 0.5 * float(np.sum(((v - centre[k0]) / prior[1]) ** 2))
            return -float(np.sum(score(from_vector(base, names, full)))) + shrink
        return loss, k0

    vector = start.copy()
    loss, k0 = part(onoff_names, lambda q: _onoff_loglik(q, x))
    vector[k0] = _minimise(loss, start[k0])
    xo = x.rows(x.pattern != 0)
    if pattern == "axis":
        loss, k1 = part(pattern_names, lambda q: _pattern_loglik(q, xo, preset))
        vector[k1] = _minimise(loss, start[k1])
    else:
        vector[names.index("log_direction_sd")] = _aim_grid(base, xo, preset, prior)
    return from_vector(base, names, vector)


def _pattern_loglik(p, xo, preset):
    probs = frame_probabilities(replace(p, onoff="threshold", release_centre=np.inf, release_width=1.0), xo,
                                preset)
    return np.log(probs[np.arange(len(xo)), xo.pattern])


def _aim_grid(base, xo, preset, prior):
    """log direction_sd of ``aim`` by a grid (the Monte Carlo likelihood is a step function of it)."""
    grid = np.log(np.geomspace(0.05, 3.0, 21))
    centre = np.log(prior[0].direction_sd) if prior else 0.0
    scores = [float(np.sum(_pattern_loglik(replace(base, direction_sd=float(np.exp(v))), xo, preset)))
              - (0.0 if prior is None else 0.5 * ((v - centre) / prior[1]) ** 2) for v in grid]
    return grid[int(np.argmax(scores))]


def _magnitudes(p: BehaviourParams, x: StickColumns, preset: StudyPreset) -> BehaviourParams:
    mags = x.mag
    dim = mags.shape[1]
    on = x.pattern != 0
    speed = np.linalg.norm(mags[on], axis=1)
    full = []
    for k in range(3):
        active = mags[on, k] > 0 if k < dim else np.zeros(0, bool)
        full.append(float(np.mean(mags[on, k][active] >= 1 - 1e-3)) if active.sum() >= 5 else 0.5)
    return replace(p, stick_magnitude=float(min(np.median(speed), 1.0)) if len(speed) else p.stick_magnitude,
                   magnitude_sd=float(np.std(np.minimum(speed, 1.0))) if len(speed) else p.magnitude_sd,
                   axis_full=tuple(full))


ONOFF_NAMES = ("release_centre", "log_release_width", "release_hazard_0", "release_hazard_1", "release_hazard_2",
               "press_hazard_0", "press_hazard_1", "press_hazard_2")


def fitted_names(variant: str) -> list[str]:
    """The coordinates ``fit`` estimates for ``variant`` (transformed: log of a width, logit of κ)."""
    onoff, pattern = VARIANTS[variant]
    names = ["release_centre", "log_release_width"] if onoff == "threshold" else \
        [f"{h}_hazard_{i}" for h in ("release", "press") for i in range(3)]
    if pattern == "aim":
        return names + ["log_direction_sd"]
    return names + [f"axis_{w}_{k}" for w in ("bias", "goal", "side") for k in range(3)] + ["logit_axis_keep"]


def to_vector(p: BehaviourParams, names) -> np.ndarray:
    """``p``'s values at the coordinates ``names`` (see ``fitted_names``)."""
    out = []
    for n in names:
        if n == "log_release_width":
            out.append(np.log(p.release_width))
        elif n == "log_direction_sd":
            out.append(np.log(p.direction_sd))
        elif n == "logit_axis_keep":
            out.append(scipy.special.logit(p.axis_keep))
        elif n.startswith(("release_hazard_", "press_hazard_", "axis_")):
            field, k = n.rsplit("_", 1)
            out.append(getattr(p, field)[int(k)])
        else:
            out.append(getattr(p, n))
    return np.asarray(out, float)


def from_vector(p: BehaviourParams, names, v) -> BehaviourParams:
    """``p`` with the coordinates ``names`` set to ``v`` (the inverse of ``to_vector``)."""
    values: dict = {}
    for n, x in zip(names, np.asarray(v, float), strict=True):
        if n == "log_release_width":
            values["release_width"] = float(np.exp(x))
        elif n == "log_direction_sd":
            values["direction_sd"] = float(np.exp(x))
        elif n == "logit_axis_keep":
            values["axis_keep"] = float(scipy.special.expit(x))
        elif n.startswith(("release_hazard_", "press_hazard_", "axis_")):
            field, k = n.rsplit("_", 1)
            current = list(values.get(field, getattr(p, field)))
            current[int(k)] = float(x)
            values[field] = tuple(current)
        else:
            values[n] = float(x)
    return replace(p, **values)


# -- comparison -----------------------------------------------------------------------------------------------
def folds_by_participant(participants, folds: int = 5, seed: int = FOLD_SEED) -> list[list]:
    """A seeded shuffle of the participant IDs into ``folds`` held-out groups (15 -> 5 groups of 3)."""
    order = list(np.random.default_rng(seed).permutation(sorted(participants)))
    return [sorted(order[i::folds]) for i in range(folds)]


def fit_all(x: pd.DataFrame | StickColumns, preset: StudyPreset = AUTHORS_CR5) -> dict[str, BehaviourParams]:
    """Every variant fitted on ``x``. The parts are fitted apart (the likelihood factorises into the resting
    part and the pattern part), so two fits give all four variants."""
    a, b = fit(x, "threshold-aim", preset), fit(x, "hazard-axis", preset)
    mixed = {"threshold-aim": a, "hazard-axis": b}
    for name, (onoff, pattern) in VARIANTS.items():
        if name not in mixed:
            rest, point = (a if onoff == "threshold" else b), (a if pattern == "aim" else b)
            mixed[name] = replace(point, onoff=onoff, release_centre=rest.release_centre,
                                  release_width=rest.release_width, release_hazard=rest.release_hazard,
                                  press_hazard=rest.press_hazard)
    return {name: mixed[name] for name in VARIANTS}


def compare_variants(x: pd.DataFrame, folds: int = 5, seed: int = FOLD_SEED,
                     preset: StudyPreset = AUTHORS_CR5) -> pd.DataFrame:
    """Held-out log-likelihood per frame of every variant, ``folds``-fold by participant (fit on the others,
    score the held-out participants' frames). One row per variant, best first: the number of fitted
    parameters, train and held-out log-likelihood per frame (all frames of the folds pooled), the held-out
    value's spread over folds, its resting and pattern parts, and the number of folds."""
    rows, columns = [], StickColumns.of(x)  # read into arrays once; each fold and part is a row subset
    for k, test in enumerate(folds_by_participant(x.participant.unique(), folds, seed)):
        held = x.participant.isin(test).to_numpy()
        fits = fit_all(columns.rows(~held), preset)
        for name, p in fits.items():
            for part, keep in (("train", ~held), ("heldout", held)):
                part_x = columns.rows(keep)
                ll = frame_loglik(p, part_x, preset)
                rest = _onoff_loglik(p, part_x)
                rows.append({"variant": name, "fold": k, "part": part, "frames": len(ll), "loglik": ll.sum(),
                             "onoff": rest.sum(), "pattern": ll.sum() - rest.sum()})
    t = pd.DataFrame(rows)
    out = []
    for name in VARIANTS:
        v = t[t.variant == name]
        tr, he = v[v.part == "train"], v[v.part == "heldout"]
        out.append({"variant": name, "today's structure": name == TODAY, "parameters": len(fitted_names(name)),
                    "train_loglik": tr.loglik.sum() / tr.frames.sum(),
                    "heldout_loglik": he.loglik.sum() / he.frames.sum(),
                    "heldout_fold_sd": float(np.std(he.loglik / he.frames, ddof=1)),
                    "heldout_rest_part": he.onoff.sum() / he.frames.sum(),
                    "heldout_pattern_part": he.pattern.sum() / he.frames.sum(), "folds": folds})
    return pd.DataFrame(out).sort_values("heldout_loglik", ascending=False, ignore_index=True)


# -- simulation -----------------------------------------------------------------------------------------------
def behaviour_draws(seed: int, trial: int, preset) -> np.ndarray:
    """The uniform draws of one trial's behaviour, ``(max frames, DRAWS_PER_FRAME)``: per frame the
    on/off draw, the pattern draw and one magnitude draw per axis."""
    frames = int(np.ceil(preset.timeout / preset.dt)) + 1
    return np.random.default_rng([int(seed), int(trial), BEHAVIOUR_STREAM]).random((frames, DRAWS_PER_FRAME))


class BehaviourParticipant(SimulatedParticipant):
    """A simulated participant of a behaviour variant (``BehaviourParams``). SYNTHETIC outputs only.

    Perception, the observer, answers and ratings are ``SimulatedParticipant``'s (``params``). Each frame:
    the stick rests or not (``rest_probability``: threshold or hazard), then, while on, ``aim`` pushes as
    today's participant does, and ``axis`` draws its sign pattern from ``frame_probabilities``' distribution
    (with the lapse), holding each active axis's magnitude until the pattern changes. A trial's first frame
    is on (the logs start with the first input). Modes logged: ``push`` and ``release``.
    """

    def __init__(self, seed: int, behaviour: BehaviourParams | None = None, params: ParticipantParams | None = None):
        super().__init__(seed, params)
        self.behaviour = behaviour or BehaviourParams()

    def begin(self, session, trial) -> None:
        super().begin(session, trial)
        self.draws = iter(behaviour_draws(self.seed, self.trial_index, session.design.preset))
        self.pattern = 0
        self.magnitude = np.zeros(3)
        self.first = True

    def decide(self, own: int) -> str:
        raise NotImplementedError("BehaviourParticipant decides in stick()")

    def stick(self, trial) -> np.ndarray:
        self.perceive(trial)
        b, preset, own = self.behaviour, trial.world.preset, trial.true_goal
        z = next(self.draws)
        goals = trial.system.goals
        offset = goals[own] - trial.state
        remaining = float(np.linalg.norm(offset)) / max(trial.start_distance, 1e-12)
        rest = 0.0 if self.first else float(rest_probability(b, [self.o[own]], [remaining],
                                                             [self.pattern != 0], preset.dt)[0])
        self.first = False
        self.mode = "release" if z[0] < rest else "push"
        self.log["sim_mode"].append(self.mode)
        for i, oi in enumerate(self.o):
            self.log[f"sim_observer_{i}"].append(float(oi))
        dim = len(trial.state)
        if self.mode == "release":
            self.pattern, self.meant = 0, np.zeros(dim)
            return self.meant.copy()
        if b.pattern == "aim":
            self.pattern = -1  # on, pattern not tracked
            p = replace(self.params, stick_magnitude=b.stick_magnitude, magnitude_sd=b.magnitude_sd,
                        direction_sd=b.direction_sd, noise_time=b.noise_time)
            to_own = trial.direction_to_goal()
            noise = next(self.noise)
            self.meant = user_input(p.stick_magnitude * to_own, preset)
            direction = self._aim(to_own, preset.dt, p.direction_sd * noise[:-1], b.noise_time)
            return float(np.clip(p.stick_magnitude + p.magnitude_sd * noise[-1], 0.0, 1.0)) * direction
        other = goals[1 - own] if len(goals) == 2 else goals[own]
        probs = with_lapse(axis_pattern_probabilities(
            b, offset[None, :] / preset.goal_radius, np.sign(goals[own] - other)[None, :],
            np.array([max(self.pattern, 0)]), preset.dt))[0]
        pattern = int(min(np.searchsorted(np.cumsum(probs), z[1] * probs.sum(), side="right"), N_PATTERNS - 1))
        if pattern != self.pattern:
            dz = preset.dead_zone
            full = np.asarray(b.axis_full, float)
            partial = dz + (1 - dz) * np.clip((z[2:] - full) / np.maximum(1 - full, 1e-12), 0, 1)
            self.magnitude = np.where(z[2:] < full, 1.0, np.maximum(partial, dz + 1e-9))
        self.pattern = pattern
        stick = (PATTERN_SIGNS[pattern] * self.magnitude)[:dim]
        self.meant = user_input(stick, preset)
        return stick


def make_participant(seed: int, params, perception: ParticipantParams | None = None) -> SimulatedParticipant:
    """The simulated participant for ``params``: ``ParticipantParams`` -> today's ``SimulatedParticipant``,
    ``BehaviourParams`` -> ``BehaviourParticipant`` (observer, answers, ratings at ``perception``, default
    ``HAND_SET``)."""
    if isinstance(params, BehaviourParams):
        return BehaviourParticipant(seed, params, perception)
    return SimulatedParticipant(seed, params)


def synthetic_stick_table(p: BehaviourParams, trials: int = 60, frames: int = 150, seed: int = 0) -> pd.DataFrame:
    """A SYNTHETIC ``stick_table`` drawn from ``p`` (``axis`` patterns) for parameter recovery: per trial a
    straight approach from 18 goal radii away on x and ±1.5 on y, o(θ_u) a random walk in (0, 1), the pattern
    of every frame drawn from ``frame_probabilities``' distribution given the frame before."""
    rng = np.random.default_rng([int(seed), 7])
    rows = []
    for k in range(trials):
        side = 1.0 if k % 2 else -1.0
        o = scipy.special.expit(np.cumsum(rng.normal(0, 0.15, frames)))
        remaining = np.linspace(1.0, 0.05, frames)
        off_x, off_y = 18.0 * remaining, 1.5 * side * remaining
        prev, codes = 0, []
        u = rng.random((frames, 2))
        for i in range(frames):
            rest = 0.0 if i == 0 else float(rest_probability(p, [o[i]], [remaining[i]], [prev != 0])[0])
            if u[i, 0] < rest:
                prev = 0
            else:
                probs = with_lapse(axis_pattern_probabilities(p, np.array([[off_x[i], off_y[i], 0.0]]),
                                                              np.array([[-side * 0.5, side, 0.0]]),
                                                              np.array([prev])))[0]
                prev = int(min(np.searchsorted(np.cumsum(probs), u[i, 1] * probs.sum(), side="right"),
                               N_PATTERNS - 1))
            codes.append(prev)
        codes = np.array(codes)
        rows.append(pd.DataFrame({"participant": f"S{k % 4 + 1:02d}", "trial": k, "t": np.arange(frames) * 0.05,
                                  "first": np.arange(frames) == 0, "pattern": codes,
                                  "prev": np.concatenate([[0], codes[:-1]]), "o_own": o, "remaining": remaining,
                                  "off_x": off_x, "off_y": off_y, "off_z": 0.0, "side_x": -0.5 * side,
                                  "side_y": side, "side_z": 0.0,
                                  **{f"mag_{c}": (PATTERN_SIGNS[codes][:, j] != 0) * 1.0
                                     for j, c in enumerate("xyz")}}))
    return pd.concat(rows, ignore_index=True)
