"""The 2D study by simulation-based inference, and every paper number predicted with an interval (issue 25 items 4-5).

Everything simulated here is SYNTHETIC. The paper's 2D participants left no frames, only the aggregates of §IV-B.
What the CR5 frames tell about people (how hard they push, where they aim, when they let go) comes from the
participant model (``ParticipantModel``): by default ``Population``, each simulated participant its own
``BehaviourParams`` drawn from the population fitted on the 15 real CR5 participants' frames
(``lsa.sim.population``); ``Single(FITTED_CR5)``, one fitted participant for everyone (``lsa.sim.fitted``),
stays by name (``MODELS``). What they cannot tell is calibrated on a declared subset of §IV-B's numbers
(``CALIBRATION_SUBSET``) by pyabc's ABC-SMC, whose result is a posterior (a pyabc ``History``), not a point:

* how people answer the midpoint questions (``answer_confidence``);
* how they read motion on the 2D screen (``observer_beta_r``);
* for the population, how strongly pressing the 2D stick again follows their belief in the own goal
  (``press_belief_gain``, ``POPULATION_CALIBRATED``);
* how they drive the 2D study's stick (``PLANE_PATTERNS``): aiming at the goal with an error ``direction_sd``, or
  the CR5 people's own per-axis driving with its pull toward the own goal's side. The pattern is a model index of
  the same ABC-SMC (pyabc's model selection), so the posterior gives each pattern a probability.

Every other §IV-B and §V-B number is held out and predicted by the posterior predictive: whole cohorts of the
paper's size (20 on the plane, 15 on the CR5), each from a posterior draw and a fresh seed, analysed as the paper
analyses its people (``lsa.stats.analysis``'s aggregation). Ratings are never simulated by a stated experience
model here: they are drawn from the ordinal models fitted on the 150 real rated CR5 trials (``lsa.stats.ratings``)
on what each simulated participant saw in its trial.
"""

from __future__ import annotations

import logging
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Protocol

import numpy as np
import pandas as pd
import scipy.stats

from lsa.core.presets import AUTHORS_CR5, PAPER_2D, PAPER_CR5
from lsa.data.protocol import COHORT_SIZES
from lsa.sim import behaviour, fitted, population
from lsa.sim.behaviour import BehaviourParams
from lsa.sim.participants import HAND_SET, ParticipantParams
from lsa.sim.studies import simulate_study
from lsa.stats import analysis, ratings, reported

# The parameters the CR5 frames cannot tell: name -> (prior low, prior high, why it is calibrated on the 2D study).
# Priors are uniform; observer_beta_r is calibrated on a log2 scale (it spans an order of magnitude).
CALIBRATED = {
    "log2_observer_beta_r": (-1.0, 4.5, "how sharply people read the agent's motion on the 2D screen: the CR5 frames "
                                        "show pushes and releases, never what a person believed the robot meant"),
    "answer_confidence": (0.5, 0.99, "how sure a person must be to answer 'yes, it understood': only the 2D study "
                                     "asked the midpoint questions"),
}
# How people drive the 2D study's stick, a model index of the calibration (uniform prior over the patterns), with
# the parameters each pattern adds. ``aim``: toward the own goal with an aiming error (rad) the CR5 frames cannot
# give, since their 63 degrees RMS come from driving one axis at a time. ``axis``: the CR5 people's own per-axis
# driving (``lsa.sim.behaviour``), pull toward the own goal's side included, nothing added. Only ``aim`` was
# tried at first; ``axis`` was added after notebook 08's experiment showed that aiming straight at the goal gives
# the 2D robot almost no evidence of which goal is meant (its belief in the right goal 0.51-0.54 at every λ,
# 0.79-0.81 with ``axis``). The choice between them is made on the calibration subset only, by the posterior.
PLANE_PATTERNS = {
    "aim": {"direction_sd": (0.02, 1.2, "aiming error on the 2D study's analog stick (rad): the CR5 frames' 63 "
                                        "degrees RMS come from driving the arm one axis at a time")},
    "axis": {},
}
# Calibrated for the population only (its people have hazards; today's participant has none). The CR5 frames give
# the slope p₁ of pressing again on o(θ_u) − ½ (``BehaviourParams.press_hazard``): on the plane it is multiplied by
# this gain. Added after the full run with both patterns (f506e8f) stopped at a 2D effort change of −19 % against
# −47 %: a grid over the gain at that run's posterior median (2 cohorts each) reached −42 % at × 3. That run's
# held-out numbers had been printed by then; the gain is calibrated on the declared subset alone, like the rest.
POPULATION_CALIBRATED = {
    "press_belief_gain": (1.0, 8.0, "how strongly pressing the 2D stick again follows the belief in the own goal, "
                                    "× the CR5 people's slope: the CR5 frames show an arm, not a screen game"),
}
# observer_beta_r is snapped to a grid of 2^(k/3): the engine tabulates Eq. 4's log Z once per β and keeps 32
# tables, so a continuous β would rebuild a table (about 1.5 s) for every simulated cohort.
BETA_GRID = 3

# Declared before any held-out number was looked at, and never chosen by fit: the §IV-B numbers the calibration
# sees. Understanding per λ is the midpoint answer itself (answer_confidence, observer_beta_r); the effort change
# is the only §IV-B number about the stick (the pattern, direction_sd). Prediction accuracy, the ratings, every
# Friedman χ² and all of §V-B are held out.
CALIBRATION_SUBSET = (
    ("plane", "understanding_rate", "0"),
    ("plane", "understanding_rate", "5"),
    ("plane", "understanding_rate", "10"),
    ("plane", "control_effort:change_pct", "0->5,10"),
)
# Distance units: rates as they are, the effort change in fractions (−47 % -> −0.47), so that one unit means the
# same in each. A cohort of 20 scatters each of the four by about 0.05 (a rate of 100 answers: √(p(1−p)/100)),
# so a root-sum-square distance of 0.12 is within the scatter of cohorts of the paper's size.
EPSILON_TARGET = 0.12
MIN_ACCEPTANCE = 0.02  # below this the sampler is searching, not converging: stop and say so


@dataclass(frozen=True)
class Budget:
    """How much to simulate: ABC population and generations, posterior predictive cohorts per study, and the
    real trials per held-out CR5 participant to check against (None: all)."""

    population: int
    generations: int
    plane_cohorts: int
    cr5_cohorts: int
    check_trials: int | None
    max_simulations: int


# FULL within 10 minutes on 2 idle cores: about 700 phase-1 2D cohorts of the calibration at ~0.35 s, 50 + 30
# predictive cohorts (a CR5 cohort with its frames takes ~2.5 s) and the held-out check's 150 per-step trials.
FULL = Budget(population=40, generations=5, plane_cohorts=50, cr5_cohorts=30, check_trials=None, max_simulations=700)
QUICK = Budget(population=6, generations=1, plane_cohorts=3, cr5_cohorts=2, check_trials=1, max_simulations=30)


class ParticipantModel(Protocol):
    """Who the simulated participants are, and how their cohorts run: ``Population`` (each participant its own
    parameters, ``lsa.sim.population``) or ``Single`` (one parameter set for everyone)."""

    name: str
    plane_patterns: tuple  # the 2D stick patterns (``PLANE_PATTERNS``' names) the calibration chooses between
    plane_parameters: dict  # calibrated parameters of this model only (name -> prior low, high, why)

    def cohort(self, study: str, seed: int, theta: dict | None = None, phases=(1, 2),
               frames: bool = False) -> tuple[pd.DataFrame, pd.DataFrame | None]:
        """A SYNTHETIC cohort of ``study`` of the paper's size (trials, and frames if asked), with the 2D
        study's calibrated parameters ``theta`` (``CALIBRATED``'s names, ``pattern`` and its own) where given."""

    def fit(self, trials: pd.DataFrame, frames: pd.DataFrame, participants) -> ParticipantModel:
        """The same kind of model fitted on the real CR5 ``participants`` only (a fold)."""

    def replay_protocol(self, protocol: pd.DataFrame, seed: int) -> tuple[pd.DataFrame, pd.DataFrame]:
        """SYNTHETIC trials of a real CR5 ``protocol`` (participant, trial, lam, true_goal) against the robot the
        participants used (``AUTHORS_CR5``), as ``lsa.sim.fitted.simulate_trials`` returns them."""


def plane_pattern(theta: dict | None, default: str = "aim") -> str:
    """The 2D stick pattern of a calibrated ``theta`` (``PLANE_PATTERNS``; ``default`` when it names none)."""
    return default if not theta else str(theta.get("pattern", default))


def with_theta(params: ParticipantParams, theta: dict | None) -> ParticipantParams:
    """``params`` with the 2D study's calibrated parameters ``theta`` (β snapped to ``BETA_GRID``; the aiming
    error only where the pattern aims)."""
    if theta is None:
        return params
    beta = float(2.0 ** (np.round(BETA_GRID * float(theta["log2_observer_beta_r"])) / BETA_GRID))
    params = replace(params, observer_beta_r=beta, answer_confidence=float(theta["answer_confidence"]))
    return replace(params, direction_sd=float(theta["direction_sd"])) if plane_pattern(theta) == "aim" else params


_EXACT_BETAS: set = set()  # β whose tabulated log Z misses the engine's tolerance: summed exactly instead


def engine_cohort(study: str, params, seed: int, phases=(1, 2), frames: bool = False,
                  perception: ParticipantParams | None = None):
    """A SYNTHETIC cohort of the paper's size on the engine (``simulate_study``): everyone with ``params`` (a
    ``ParticipantParams``), or one ``BehaviourParams`` per participant (a list) seeing with ``perception``."""
    observer = params if isinstance(params, ParticipantParams) else perception
    kind = "exact" if (study, observer.observer_beta_r) in _EXACT_BETAS else "auto"
    try:
        out = simulate_study(study, PAPER_2D if study == "plane" else PAPER_CR5, seed=seed, params=params,
                             perception=perception, phases=phases, frames=frames, normaliser=kind)
    except ValueError as err:
        if kind == "exact" or "tabulated log Z" not in str(err):
            raise
        _EXACT_BETAS.add((study, observer.observer_beta_r))
        return engine_cohort(study, params, seed, phases, frames, perception)
    return out.trials, out.frames


@dataclass(frozen=True)
class Single:
    """One ``ParticipantParams`` for every participant (the hand-set or the single fitted participant), on the
    engine: the CR5 cohorts run ``PAPER_CR5`` there (the engine does not run the authors' unnormalised
    ``AUTHORS_CR5``); the held-out check runs ``AUTHORS_CR5`` on the per-step kit."""

    params: ParticipantParams = fitted.FITTED_CR5
    name: str = "fitted participant (lsa.sim.fitted.FITTED_CR5)"
    plane_patterns: tuple = ("aim",)  # today's participant only aims
    plane_parameters: dict = field(default_factory=dict)

    def cohort(self, study, seed, theta=None, phases=(1, 2), frames=False):
        return engine_cohort(study, with_theta(self.params, theta), seed, phases, frames)

    def fit(self, trials, frames, participants) -> Single:
        keep = set(participants)
        beh = fitted.behaviour_frames(frames[frames.participant.isin(keep)], trials[trials.participant.isin(keep)],
                                      AUTHORS_CR5)
        params, _ = fitted.fit_behaviour(beh, AUTHORS_CR5, base=self.params)
        return replace(self, params=params, name=f"{self.name}, refitted on {len(keep)} participants")

    def replay_protocol(self, protocol, seed):
        return fitted.simulate_trials(self.params, AUTHORS_CR5, protocol, seed)


# How the population drives each study. The CR5 study: ``hazard-axis`` as fitted, since the CR5 frames show
# per-axis driving and the authors' per-axis stick (one axis per key or stick direction) forces it. The 2D study:
# the population's on/off part (``hazard``: when people rest the stick, with or without being sure: a property
# of the person, not of the stick) with the calibrated pattern (``PLANE_PATTERNS``): a 2D thumb stick moves both
# axes at once, so nothing forces one-axis driving there, and whether people drive it as they drove the arm is
# left to the calibration. Both are the kit's modelling choices, not the paper's.


@dataclass(frozen=True)
class Population:
    """Each simulated participant draws its own ``BehaviourParams`` from ``population`` (default
    ``lsa.sim.population.load()``, the 15 CR5 participants' population), seeded by the cohort's seed
    (``draw_participants``); everyone sees, answers and rates with ``perception`` (``HAND_SET``, with the 2D
    study's calibrated values when given). On the plane the pattern is ``theta``'s (``plane_pattern``), on the
    CR5 the population's own. ``fit`` refits the population (and the logs' clock) on training participants as
    ``lsa.sim.population.heldout_check`` does; ``replay_protocol`` is ``population.replay``."""

    population: population.Population = field(default_factory=population.load)
    perception: ParticipantParams = HAND_SET
    clock: tuple | None = None
    name: str = "population of the CR5 participants (lsa.sim.population, hazard-axis)"
    table: pd.DataFrame | None = field(default=None, compare=False, repr=False)  # the real frames' stick_table
    change: tuple = ()  # (field, value) pairs set on every drawn participant's BehaviourParams (an experiment's)
    plane_patterns: tuple = tuple(PLANE_PATTERNS)
    plane_parameters: dict = field(default_factory=lambda: dict(POPULATION_CALIBRATED))

    def with_table(self, trials: pd.DataFrame, frames: pd.DataFrame) -> Population:
        """This model with the real frames' ``behaviour.stick_table`` made once, so ``fit`` slices it per fold."""
        return replace(self, table=behaviour.stick_table(frames, trials))

    def people(self, study: str, seed: int, theta: dict | None = None) -> list[BehaviourParams]:
        """The cohort's participants' own parameters (``COHORT_SIZES[study]`` of them)."""
        drawn = [replace(b, **dict(self.change))
                 for b in population.draw_participants(self.population, COHORT_SIZES[study], seed)]
        if study != "plane":
            return drawn
        if theta and "press_belief_gain" in theta:
            gain = float(theta["press_belief_gain"])
            drawn = [replace(b, press_hazard=(b.press_hazard[0], gain * b.press_hazard[1], b.press_hazard[2]))
                     for b in drawn]
        # the calibrated pattern; without one, an experiment's (``change``) or aiming
        if plane_pattern(theta, dict(self.change).get("pattern", "aim")) == "axis":
            return [replace(b, pattern="axis") for b in drawn]
        sd = self.population.base.direction_sd if theta is None else float(theta["direction_sd"])
        return [replace(b, pattern="aim", direction_sd=sd) for b in drawn]

    def cohort(self, study, seed, theta=None, phases=(1, 2), frames=False):
        return engine_cohort(study, self.people(study, seed, theta), seed, phases, frames,
                             perception=with_theta(self.perception, theta))

    def fit(self, trials, frames, participants) -> Population:
        keep = sorted(set(participants))
        table = self.table if self.table is not None else \
            behaviour.stick_table(frames[frames.participant.isin(keep)], trials[trials.participant.isin(keep)])
        pop, _, clock = population.fit_fold(trials, frames, table, keep, self.population.variant)
        return replace(self, population=pop, clock=clock,
                       name=f"{self.name}, refitted on {len(keep)} participants")

    def replay_protocol(self, protocol, seed):
        return population.replay(self.population, protocol, seed, self.clock)


# -- the paper's statistics of one cohort ------------------------------------------------------------------------

def _wide(trials: pd.DataFrame, measure: str) -> pd.DataFrame:
    long = analysis.per_participant(trials, [measure])
    return long.pivot(index="participant", columns="lam", values="value")


def _friedman(wide: pd.DataFrame) -> float:
    """Friedman's χ² (ties corrected, as pingouin's Q); 0 when no participant ranks the conditions apart."""
    w = wide.dropna().to_numpy(float)
    if len(w) < 2 or np.all(w == w[:, :1]):
        return 0.0
    return float(scipy.stats.friedmanchisquare(*w.T).statistic)


def _correlations(rated: pd.DataFrame) -> dict:
    both = rated[["intuitiveness", "collaboration"]].astype(float).dropna()
    if len(both) < 3 or both.std().min() == 0:
        return {("ratings:pearson_r", "all"): np.nan, ("ratings:spearman_rho", "all"): np.nan}
    return {("ratings:pearson_r", "all"): float(scipy.stats.pearsonr(both.intuitiveness, both.collaboration)[0]),
            ("ratings:spearman_rho", "all"): float(scipy.stats.spearmanr(both.intuitiveness, both.collaboration)[0])}


def plane_numbers(trials: pd.DataFrame) -> dict:
    """§IV-B's numbers of one 2D cohort (phases 1 and 2, ratings filled in): {(measure, lam): value}."""
    t = analysis.add_derived_measures(trials)
    out = {}
    for phase, measures in ((1, ("understanding_rate", "prediction_accuracy", "control_effort")),
                            (2, ("intuitiveness", "collaboration"))):
        part = t[t.phase == phase]
        if part.empty:  # a calibration cohort runs phase 1 only
            continue
        for m in measures:
            wide = _wide(part, m)
            if m != "control_effort":
                out |= {(m, f"{lam:g}"): float(wide[lam].mean()) for lam in wide}
            out[(f"{m}:friedman_chi2", "0,5,10")] = _friedman(wide)
            if m == "control_effort":
                legible = wide[[c for c in wide if c > 0]].to_numpy().mean()
                out[("control_effort:change_pct", "0->5,10")] = 100 * (legible / wide[wide.columns[0]].mean() - 1)
    return out | (_correlations(t[t.phase == 2]) if (t.phase == 2).any() else {})


def cr5_numbers(trials: pd.DataFrame) -> dict:
    """§V-B's numbers of one CR5 cohort (ratings filled in): {(measure, lam): value}."""
    t = analysis.add_derived_measures(trials)
    out = {}
    for m in analysis.CR5_MEASURES:
        wide = _wide(t, m)
        c0, c1 = wide.columns
        out |= {(m, "0"): float(wide[c0].mean()), (m, "1"): float(wide[c1].mean()),
                (f"{m}:change_pct", "0->1"): 100 * (wide[c1].mean() / wide[c0].mean() - 1)}
    return out | _correlations(t)


# -- ratings, predicted ------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RatingPredictor:
    """Both ratings drawn from their ordinal models (``lsa.stats.ratings``, fitted on the real rated CR5 trials),
    coupled by a Gaussian copula: people who rate one question high rate the other high too, beyond what the
    trial's features explain. ``rho`` is that coupling, the correlation of the real ratings' normal scores
    (each rating's mid-point probability integral transform under its model)."""

    models: dict
    rho: float

    @classmethod
    def fit(cls, real_trials: pd.DataFrame, real_frames: pd.DataFrame) -> RatingPredictor:
        table = rating_table(real_trials, real_frames)
        models = {r: ratings.fit_rating(table, r) for r in ratings.RATINGS}
        scores = []
        for r, model in models.items():
            cdf = np.cumsum(model.probabilities(table), axis=1)
            k = table[r].astype(int).to_numpy() - 1
            below = np.where(k > 0, cdf[np.arange(len(k)), np.maximum(k - 1, 0)], 0.0)
            scores.append(scipy.stats.norm.ppf(np.clip((below + cdf[np.arange(len(k)), k]) / 2, 1e-9, 1 - 1e-9)))
        return cls(models, float(np.corrcoef(*scores)[0, 1]))

    def sample(self, table: pd.DataFrame, rng) -> dict:
        """One draw of each rating per row of ``table`` (``ratings.FEATURES`` columns)."""
        z = rng.standard_normal((2, len(table)))
        z[1] = self.rho * z[0] + np.sqrt(1 - self.rho**2) * z[1]
        out = {}
        for r, u in zip(ratings.RATINGS, scipy.stats.norm.cdf(z), strict=True):
            model = self.models[r]
            cdf = np.cumsum(model.probabilities(table), axis=1)
            out[r] = model.levels[np.minimum((cdf < u[:, None]).sum(axis=1), len(model.levels) - 1)]
        return out


def with_own_belief(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """``frames`` with ``o_own``, the participant's belief in its own goal (``ratings``' ``belief_own``): on
    simulated frames the participant's own observer (``sim_observer_k``); on the real CR5 frames (mm) the kit's
    model observer (``HAND_SET``) replayed on what the robot did (``fitted.behaviour_frames``). Frames that carry
    ``o_own`` already (a ``behaviour.stick_table``'s, made by the same replay) keep it."""
    if "o_own" in frames:
        return frames
    observer = sorted(c for c in frames.columns if c.startswith("sim_observer_"))
    if observer:
        goal = trials.set_index(["participant", "trial"]).true_goal
        g = goal.loc[pd.MultiIndex.from_frame(frames[["participant", "trial"]])].to_numpy(int)
        return frames.assign(o_own=frames[observer].to_numpy(float)[np.arange(len(frames)), g])
    replayed = fitted.behaviour_frames(frames, trials, AUTHORS_CR5, HAND_SET)
    same = ["participant", "trial"]
    if not replayed[same].reset_index(drop=True).equals(frames[same].reset_index(drop=True)):
        raise ValueError("the frames are not grouped by participant and trial: sort them first")
    return frames.assign(o_own=replayed.o_own.to_numpy())


def rating_table(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """``ratings.trial_features`` of ``trials`` with every feature, ``belief_own`` included."""
    return ratings.trial_features(trials, with_own_belief(trials, frames))


def predict_ratings(trials: pd.DataFrame, frames: pd.DataFrame, predictor: RatingPredictor, rng) -> pd.DataFrame:
    """``trials`` (every one rated) with its ratings drawn by ``predictor`` from what each trial showed."""
    out = trials.copy()
    for r, values in predictor.sample(rating_table(out, frames), rng).items():
        out[r] = values
    return out


# -- calibration -------------------------------------------------------------------------------------------------

@dataclass
class Calibration:
    """The ABC-SMC result: ``history`` (pyabc), the final population's particles (a ``pattern`` column, and
    NaN where a pattern has no such parameter) and their weights over all patterns (they sum to 1, so a pattern's
    share is its posterior probability), and whether it reached ``EPSILON_TARGET``."""

    history: object
    particles: pd.DataFrame
    weights: np.ndarray
    epsilon: float
    target: float
    generations: int
    simulations: int
    patterns: tuple = ("aim",)  # the 2D stick patterns compared (pyabc's models, in this order)

    @property
    def converged(self) -> bool:
        return bool(self.epsilon <= self.target)

    def line(self) -> str:
        state = "converged" if self.converged else "NOT converged"
        return (f"calibration {state}: ε = {self.epsilon:.3g} after {self.generations} generation(s), "
                f"{self.simulations} simulated 2D cohorts (target ε ≤ {self.target:g})")

    def pattern_probabilities(self) -> dict:
        """The posterior probability of each 2D stick pattern the calibration compared."""
        share = pd.Series(self.weights).groupby(self.particles.pattern.to_numpy()).sum()
        return {k: float(share.get(k, 0.0)) for k in self.patterns}

    def posterior(self) -> pd.DataFrame:
        """Posterior median and 90 % interval of each calibrated parameter (β back on its own scale; a
        pattern's own parameter given that pattern), then each pattern's probability (``median``)."""
        rows = []
        for name in (c for c in self.particles.columns if c != "pattern"):
            keep = self.particles[name].notna().to_numpy()
            q = _weighted_quantiles(self.particles[name].to_numpy(float)[keep], self.weights[keep], (0.05, 0.5, 0.95))
            if name.startswith("log2_"):
                name, q = name.removeprefix("log2_"), 2.0 ** q
            rows.append({"parameter": name, "median": q[1], "lo": q[0], "hi": q[2]})
        for k, prob in self.pattern_probabilities().items():
            rows.append({"parameter": f"2D stick pattern {k} (probability)", "median": prob, "lo": np.nan,
                         "hi": np.nan})
        return pd.DataFrame(rows)


def _weighted_quantiles(x, w, qs) -> np.ndarray:
    order = np.argsort(x)
    cdf = np.cumsum(w[order]) / np.sum(w)
    return np.array([x[order][min(np.searchsorted(cdf, q), len(x) - 1)] for q in qs])


def _distance_units(numbers: dict) -> dict:
    """The calibration subset of ``numbers`` ({(measure, lam): value}) in distance units (``EPSILON_TARGET``)."""
    return {f"{m}:{lam}": numbers[(m, lam)] / (100 if m.endswith(":change_pct") else 1)
            for _, m, lam in CALIBRATION_SUBSET}


def observed_calibration() -> dict:
    """The paper's calibration subset in distance units."""
    paper = reported.paper_numbers()
    return _distance_units(paper[paper.study == "plane"].set_index(["measure", "lam"]).paper.to_dict())


def calibrate(model: ParticipantModel, budget: Budget, seed: int, db: Path, client=None,
              target: float = EPSILON_TARGET) -> Calibration:
    """ABC-SMC of ``CALIBRATED`` on ``CALIBRATION_SUBSET``: each particle is a whole phase-1 2D cohort of the
    paper's size. The model's 2D stick patterns (``model.plane_patterns``) are pyabc's models, each with its
    own parameters added (``PLANE_PATTERNS``) under a uniform prior over patterns. ``client`` (a
    dask.distributed Client) spreads the cohorts over a cluster; without it they run here, one after another
    (each on both cores), and the same seed gives the same posterior."""
    import pyabc

    def simulator(pattern):
        def simulate(theta):
            s = int(np.random.randint(2**31 - 1))  # the sampler's draws come from numpy's global state, seeded below
            trials, _ = model.cohort("plane", s, {**theta, "pattern": pattern}, phases=(1,))
            return _distance_units(plane_numbers(trials))
        return pyabc.model.FunctionModel(simulate, name=pattern)

    patterns = tuple(model.plane_patterns)
    priors = [pyabc.Distribution(**{k: pyabc.RV("uniform", lo, hi - lo)
                                    for k, (lo, hi, _) in {**CALIBRATED, **model.plane_parameters,
                                                           **PLANE_PATTERNS[m]}.items()})
              for m in patterns]
    sampler = (pyabc.sampler.DaskDistributedSampler(dask_client=client) if client is not None
               else pyabc.sampler.SingleCoreSampler())
    np.random.seed(seed)
    abc = pyabc.ABCSMC([simulator(m) for m in patterns], priors, pyabc.PNormDistance(p=2),
                       population_size=budget.population, sampler=sampler, eps=pyabc.QuantileEpsilon(alpha=0.5))
    history = abc.new(f"sqlite:///{db}", observed_calibration())
    abc.run(minimum_epsilon=target, max_nr_populations=budget.generations, min_acceptance_rate=MIN_ACCEPTANCE,
            max_total_nr_simulations=budget.max_simulations)
    probabilities = history.get_model_probabilities(history.max_t).p  # indexed by model, dead ones left out
    parts, weights = [], []
    for m, pattern in enumerate(patterns):
        prob = float(probabilities.get(m, 0.0))
        if prob <= 0.0:
            continue
        particles, w = history.get_distribution(m=m, t=history.max_t)
        parts.append(particles.reset_index(drop=True).assign(pattern=pattern))
        weights.append(prob * np.asarray(w, float) / np.sum(w))
    pops = history.get_all_populations()
    last = pops[pops.t == history.max_t]
    return Calibration(history, pd.concat(parts, ignore_index=True), np.concatenate(weights),
                       float(last.epsilon.iloc[0]), target, int(history.max_t + 1), int(history.total_nr_simulations),
                       patterns)


# -- posterior predictive ----------------------------------------------------------------------------------------

def predictive(model: ParticipantModel, calibration: Calibration, predictor: RatingPredictor, budget: Budget, seed: int,
               progress=None) -> pd.DataFrame:
    """Every paper number of ``budget``'s cohorts: one row per cohort and number (study, measure, lam, value).

    A 2D cohort draws its calibrated parameters from the posterior; the CR5 cohorts need none of them.
    """
    rng = np.random.default_rng([seed, 25])
    p = calibration.weights / calibration.weights.sum()
    draws = rng.choice(len(p), size=budget.plane_cohorts, p=p)
    rows = []
    for j, i in enumerate(draws):
        s = seed * 10_000 + 5_000 + j
        theta = calibration.particles.iloc[int(i)].dropna().to_dict()
        t1, _ = model.cohort("plane", s, theta, phases=(1,))
        t2, f2 = model.cohort("plane", s, theta, phases=(2,), frames=True)  # the same people: seeds per trial
        t2 = predict_ratings(t2, f2, predictor, rng)
        rows += [("plane", j, m, lam, v) for (m, lam), v in plane_numbers(pd.concat([t1, t2])).items()]
        if progress is not None:
            progress.update()
    for j in range(budget.cr5_cohorts):
        s = seed * 10_000 + 8_000 + j
        t, f = model.cohort("cr5", s, frames=True)
        t = predict_ratings(t, f, predictor, rng)
        rows += [("cr5", j, m, lam, v) for (m, lam), v in cr5_numbers(t).items()]
        if progress is not None:
            progress.update()
    return pd.DataFrame(rows, columns=["study", "cohort", "measure", "lam", "value"])


COLUMNS = ["study", "measure", "lam", "paper", "sim_median", "sim_lo", "sim_hi", "role", "inside", "calibration"]


def table(draws: pd.DataFrame, calibration: Calibration) -> pd.DataFrame:
    """One row per paper number: the 90 % posterior predictive interval over cohorts, its role, and whether the
    paper's number is inside (never when the calibration did not converge; the ``calibration`` column says)."""
    paper = reported.paper_numbers()
    q = draws.groupby(["study", "measure", "lam"]).value.quantile([0.05, 0.5, 0.95]).unstack()
    q.columns = ["sim_lo", "sim_median", "sim_hi"]
    out = paper.join(q, on=["study", "measure", "lam"])
    subset = set(CALIBRATION_SUBSET)
    out["role"] = ["calibration" if (r.study, r.measure, r.lam) in subset else "held-out" for r in out.itertuples()]
    out["inside"] = (calibration.converged & (out.sim_lo <= out.paper) & (out.paper <= out.sim_hi)).astype(bool)
    out["calibration"] = "converged" if calibration.converged else f"not converged (ε = {calibration.epsilon:.3g})"
    return out[COLUMNS]


# -- held-out real CR5 participants ------------------------------------------------------------------------------

TRIAL_COLUMNS = ["measure", "ks", "sim_median", "real_median"]


def held_out_trials(model: ParticipantModel, trials: pd.DataFrame, frames: pd.DataFrame, budget: Budget, seed: int,
                    folds: int = 5, progress=None) -> pd.DataFrame:
    """Per-trial effort, duration, first release and idle share of the real CR5 participants held out of each
    fold (folds by participant), against SYNTHETIC trials of their own protocol by the model fitted on the other
    folds, on the robot they used (``AUTHORS_CR5``, the per-step kit). KS distance and both medians."""
    people = sorted(trials.participant.unique())
    real_t, real_f, sim_t, sim_f = [], [], [], []
    for k, test in enumerate(behaviour.folds_by_participant(people, folds)):  # population.heldout_check's folds
        fold = model.fit(trials, frames, [p for p in people if p not in test])
        held = trials[trials.participant.isin(test)]
        if budget.check_trials is not None:
            held = held.groupby("participant").head(budget.check_trials)
        st, sf = fold.replay_protocol(held[["participant", "trial", "lam", "true_goal"]], seed * 100 + k)
        sim_t.append(st)
        sim_f.append(sf)
        keys = pd.MultiIndex.from_frame(held[["participant", "trial"]])
        real_t.append(held)
        real_f.append(frames[pd.MultiIndex.from_frame(frames[["participant", "trial"]]).isin(keys)])
        if progress is not None:
            progress.update()
    out = fitted.check(pd.concat(real_t), pd.concat(real_f), pd.concat(sim_t), pd.concat(sim_f))
    return out.rename(columns={"synthetic_median": "sim_median"})[TRIAL_COLUMNS]


MODELS = {"population": Population, "fitted": Single}  # lsa validate --model NAME


# -- the whole validation ----------------------------------------------------------------------------------------

@dataclass
class Validation:
    table: pd.DataFrame
    trials: pd.DataFrame | None
    calibration: Calibration
    model: str

    def summary(self) -> list[str]:
        """A few lines: the calibration's state, the posterior, how many numbers lie inside their intervals."""
        t = self.table
        held = t[t.role == "held-out"]
        lines = [f"SYNTHETIC cohorts of {self.model} against the paper's numbers", self.calibration.line()]
        for r in self.calibration.posterior().itertuples():
            interval = "" if np.isnan(r.lo) else f" (90 % {r.lo:.3g} to {r.hi:.3g})"
            lines.append(f"  {r.parameter}: {r.median:.3g}{interval}")
        if not self.calibration.converged:
            lines.append("  no number is reported inside its interval: the calibration did not converge")
        lines.append(f"held-out numbers inside their 90 % interval: {int(held.inside.sum())} of {len(held)}; "
                     f"calibration numbers: {int(t[t.role == 'calibration'].inside.sum())} of "
                     f"{int((t.role == 'calibration').sum())}")
        miss = held[~held.inside]
        if len(miss) and self.calibration.converged:
            lines.append("outside: " + ", ".join(f"{r.study} {r.measure} λ={r.lam}" for r in miss.itertuples()))
        lines.append("note: the CR5 rating rows are held out of the calibration, not of the ratings model, which "
                     "was fitted on those 150 real rated trials (from what each trial showed, never its λ)")
        if self.trials is not None:
            lines.append("held-out CR5 participants, KS: " + ", ".join(
                f"{r.measure.split(' (')[0]} {r.ks:.2f}" for r in self.trials.itertuples()))
        return lines


class _Generations(logging.Filter):
    """Of pyabc's INFO lines keep one per generation (its ε) and why it stopped: the command's progress."""

    def filter(self, record) -> bool:
        text = record.getMessage()
        return record.levelno > logging.INFO or text.startswith(("t: ", "Accepted", "Stop"))


def quiet_pyabc() -> None:
    """pyabc logs timings and set-up at INFO on its ``ABC`` logger; show only its generations."""
    import pyabc  # noqa: F401  (its import installs the handler the filter goes on)

    for handler in logging.getLogger("ABC").handlers:
        if not any(isinstance(f, _Generations) for f in handler.filters):
            handler.addFilter(_Generations())


def validate(data, *, model: ParticipantModel | None = None, budget: Budget = FULL, seed: int = 2026,
             client=None, trials_out: bool = True, db: Path | None = None, progress: bool = True,
             target: float = EPSILON_TARGET) -> Validation:
    """Calibrate, predict every paper number, and (``trials_out``) check held-out real CR5 participants.

    ``data`` is the published CR5 logs' folder (``lsa.data.paperdata``); ``db`` where pyabc keeps its History
    (default: a temporary folder, removed afterwards).
    """
    from tqdm.auto import tqdm

    from lsa.data import paperdata

    model = model or Population()
    quiet_pyabc()
    real_trials, real_frames = paperdata.read_cr5_study(data, length_unit=AUTHORS_CR5.length_unit)
    if trials_out and isinstance(model, Population) and model.table is None:
        model = model.with_table(real_trials, real_frames)
    # the stick table's replayed belief is the ratings' belief_own: the observer is replayed once, not twice
    seen = real_frames.assign(o_own=model.table.o_own.to_numpy()) if getattr(model, "table", None) is not None \
        else real_frames
    predictor = RatingPredictor.fit(real_trials, seen)
    with tempfile.TemporaryDirectory(prefix="lsa-abc-") as tmp:
        path = Path(db) if db is not None else Path(tmp) / "abc.db"
        if progress:
            print(f"calibrating {', '.join([*CALIBRATED, *model.plane_parameters])} and the 2D stick pattern "
                  f"({', '.join(model.plane_patterns)}) by ABC-SMC (up to {budget.generations} generations of "
                  f"{budget.population})", flush=True)
        calibration = calibrate(model, budget, seed, path, client, target)
        if progress:
            print(calibration.line(), flush=True)
        with tqdm(total=budget.plane_cohorts + budget.cr5_cohorts, desc="posterior predictive cohorts",
                  disable=not progress) as bar:
            draws = predictive(model, calibration, predictor, budget, seed, bar)
    checked = None
    if trials_out:
        with tqdm(total=5, desc="held-out CR5 folds", disable=not progress) as bar:
            checked = held_out_trials(model, real_trials, real_frames, budget, seed, progress=bar)
    return Validation(table(draws, calibration), checked, calibration, model.name)

