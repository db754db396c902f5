"""Notebook 08's validation: the table ``lsa validate`` writes, every held-out number against its 90 % interval,
and experiments that test why a number misses. Everything simulated here is SYNTHETIC.

``lsa validate --out data/processed/validation_synthetic.csv --trials-out data/processed/
validation_trials_synthetic.csv`` writes the tables (``make reproduce`` runs it before the notebooks); the notebook
reads them, or in fast mode runs the ``--quick`` budget itself (a smoke test whose calibration does not converge).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import numpy as np
import pandas as pd

from lsa.data import paths
from lsa.data.protocol import COHORT_SIZES
from lsa.stats import figures

TABLE = "validation_synthetic.csv"
TRIALS = "validation_trials_synthetic.csv"
ROLE_COLOURS = {"calibration": "0.55", "held-out": "#00798c"}


def table_path() -> Path:
    return paths.tables_dir() / TABLE


def trials_path() -> Path:
    return paths.tables_dir() / TRIALS


def command_args() -> list[str]:
    """``lsa validate``'s arguments that write the tables this module reads."""
    return ["--out", str(table_path()), "--trials-out", str(trials_path())]


@dataclass
class Result:
    """The validation table, the held-out CR5 participants' KS table, and where they came from."""

    table: pd.DataFrame
    trials: pd.DataFrame | None
    source: str
    summary: list[str] = field(default_factory=list)

    @property
    def converged(self) -> bool:
        return bool((self.table.calibration == "converged").all())


def load(fast: bool, data=None, seed: int = 2026) -> Result:
    """Fast: the ``--quick`` budget run here (nothing written). Otherwise the tables ``lsa validate`` wrote into
    ``paths.tables_dir()``; FileNotFoundError names the command when they are missing."""
    if fast:
        from lsa.sim import calibrate

        v = calibrate.validate(data, budget=calibrate.QUICK, seed=seed, progress=False)
        return Result(v.table, v.trials, "the --quick budget, run here (fast mode: a smoke test, not a validation)",
                      v.summary())
    if not table_path().exists():
        raise FileNotFoundError(f"{table_path()}: missing; run `lsa validate {' '.join(command_args())}`")
    trials = pd.read_csv(trials_path()) if trials_path().exists() else None
    table = pd.read_csv(table_path(), dtype={"lam": str})
    return Result(table, trials, f"{table_path().name}, written by `lsa validate` (the full budget)")


def counts(table: pd.DataFrame) -> dict:
    """How many numbers of each role lie inside their 90 % interval."""
    return {role: (int(g.inside.sum()), len(g)) for role, g in table.groupby("role")}


def misses(table: pd.DataFrame) -> pd.DataFrame:
    """The held-out numbers outside their interval (every one when the calibration did not converge)."""
    return table[(table.role == "held-out") & ~table.inside.astype(bool)]


def _label(r) -> str:
    return f"{r.study} {r.measure} λ={r.lam}"


def interval_figure(table: pd.DataFrame, title: str):
    """Every paper number against its 90 % posterior predictive interval, one row each. Each row is scaled so
    that its interval spans 0 to 1 (units differ row to row; the numbers are printed at the right): the bar is
    the interval, the dot the paper's number (filled inside, open outside), coloured by role."""
    import matplotlib.pyplot as plt

    rows = table.reset_index(drop=True)
    fig, ax = plt.subplots(figsize=(10, 0.26 * len(rows) + 1.4), constrained_layout=True)
    for i, r in rows.iterrows():
        colour = ROLE_COLOURS[r.role]
        width = r.sim_hi - r.sim_lo
        ax.plot([0, 1], [i, i], color=colour, lw=5, alpha=0.45, solid_capstyle="butt")
        x = 0.5 if not np.isfinite(width) else (r.paper - r.sim_lo) / width if width > 0 else (
            0.5 if r.paper == r.sim_lo else np.sign(r.paper - r.sim_lo) * 9)
        shown = float(np.clip(x, -1.5, 2.5))
        ax.plot(shown, i, "o" if shown == x else ">" if x > 0 else "<", ms=6, color=colour,
                mfc=colour if r.inside else "white", mew=1.5)
        ax.text(2.65, i, f"paper {r.paper:.3g}; 90 % {r.sim_lo:.3g} to {r.sim_hi:.3g}", va="center", fontsize=7)
    ax.set_yticks(range(len(rows)), [_label(r) for r in rows.itertuples()], fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(-1.6, 4.2)
    ax.set_xticks([-1, 0, 0.5, 1, 2], ["", "interval's\nlow end", "", "interval's\nhigh end", ""], fontsize=7)
    ax.axvspan(-1.6, 0, color="0.95", zorder=0)
    ax.axvspan(1, 2.55, color="0.95", zorder=0)
    handles = [plt.Line2D([], [], color=c, lw=5, alpha=0.45, label=f"{role}: 90 % interval")
               for role, c in ROLE_COLOURS.items()]
    handles += [plt.Line2D([], [], ls="", marker="o", color="k", label="paper, inside"),
                plt.Line2D([], [], ls="", marker="o", color="k", mfc="white", label="paper, not inside (outside, or not converged; arrow: far out)")]
    ax.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.04), ncol=4, frameon=False)
    ax.set_title(figures.title(title, synthetic=True), fontsize=10)
    return fig


# -- why a number misses: remove the suspected cause, measure again ------------------------------------------------

@dataclass(frozen=True)
class Experiment:
    """A suspected cause of a miss, removed by ``change`` (fields of every participant's parameters) on the
    validation's own participant model; the number is measured again on whole cohorts of the paper's size."""

    cause: str
    removed_by: str
    study: str
    measure: str
    lam: str
    change: dict


# The population's release hazard was fitted on the CR5 frames, where people rest the stick whether they are sure or
# not: r₁, its slope in the person's belief o(θ_u) − ½, is 0.054 (``POOLED_CR5.release_hazard``). If that is why its
# cohorts hardly respond to λ, the belief-driven threshold rule (the pooled fit's probit, centre 0.29, width 0.78)
# must move the effort change toward the paper's, in either study. The plane's cohorts run at the model's own values
# (HAND_SET perception, the pooled aiming spread), not at the 2D calibration's posterior, which has not converged.
_BELIEF_BLIND = ("the population lets go at a rate that hardly depends on its belief (release hazard slope 0.054 "
                 "per unit of o − ½), so legible motion cannot make it let go sooner")
_THRESHOLD = "letting go on belief instead (onoff 'threshold', the pooled fit's centre 0.29 and width 0.78)"
# On the plane the population sees with HAND_SET's observer β of 1.5 (the 2D calibration's range reaches 2^4.5). If a
# dull reading of the agent's motion is why legible motion hardly lowers its effort, the sharpest reading must.
# The population spreads people's parameters (its covariance). If the spread between people is why the cohorts'
# effort change is small (a few heavy pushers who never let go diluting everyone else's response), a cohort of
# identical people at the population's mean must respond as the paper's people did.
_SPREAD = ("people differ (the population's spread between participants), and those who hardly let go dilute the "
           "response of the rest")
_ALIKE = "everyone alike: each participant the population's mean (its covariance × 0)"
_DULL = "the participants read the agent's motion dully (observer β = 1.5), so legible motion tells them little"
_SHARP = "reading it as sharply as the 2D calibration allows (observer β = 2^4.5 ≈ 22.6)"
# On the plane the population aims at its own goal (pattern ``aim``). The two goals lie 36 px apart, 550 px from the
# start, so a push straight at either points almost the same way: if that is why the 2D robot learns so little of
# the goal that neither understanding nor the effort change can follow λ, the CR5 people's own per-axis driving,
# with its pull toward the own goal's side (``axis``), must move both.
_AIMING = ("the 2D participants aim straight at their goal, and from the start both goals lie almost the same way, "
           "so the robot learns little of which goal is meant")
_AXIS = ("driving the 2D stick as the CR5 people drove the arm (pattern 'axis': per axis, pulled toward the own "
         "goal's side)")
# The hazards and κ were fitted per frame of the authors' loop (0.05 s of the arm's motion), and the engine runs them
# per frame of its own 1/30 s step: the simulated people switch between resting and pushing 1.5 times as often per
# second as the fit says. If that is why the CR5 cohorts respond so little to λ, the same rate per second
# (``BehaviourParams.frame_time``) must move the change toward the paper's.
_CLOCK = ("the hazards and κ, fitted per 0.05 s frame of the authors' loop, run per 1/30 s frame on the engine, "
          "so the people switch 1.5 times as often per second as fitted")
_ON_CLOCK = "the fitted rate per second at every step (frame_time 0.05 s)"
EXPERIMENTS = (
    Experiment(_BELIEF_BLIND, _THRESHOLD, "cr5", "control_effort:change_pct", "0->1", {"onoff": "threshold"}),
    Experiment(_BELIEF_BLIND, _THRESHOLD, "plane", "control_effort:change_pct", "0->5,10", {"onoff": "threshold"}),
    Experiment(_SPREAD, _ALIKE, "cr5", "control_effort:change_pct", "0->1", {"spread": 0.0}),
    Experiment(_CLOCK, _ON_CLOCK, "cr5", "control_effort:change_pct", "0->1", {"frame_time": 0.05}),
    Experiment(_DULL, _SHARP, "plane", "control_effort:change_pct", "0->5,10", {"observer_beta_r": 2.0 ** 4.5}),
    Experiment(f"both: {_BELIEF_BLIND}; and {_DULL}", f"both: {_THRESHOLD}; and {_SHARP}", "plane",
               "control_effort:change_pct", "0->5,10", {"onoff": "threshold", "observer_beta_r": 2.0 ** 4.5}),
    Experiment(_AIMING, _AXIS, "plane", "control_effort:change_pct", "0->5,10", {"pattern": "axis"}),
    Experiment(_AIMING, _AXIS, "plane", "understanding_rate", "5", {"pattern": "axis"}),
)


def _changed(model, change: dict):
    """``model`` with ``change`` set on every participant's parameters (``calibrate.Population`` or ``Single``); on
    the population, a field its people's ``BehaviourParams`` lack is one of how everyone sees (``perception``),
    and ``spread`` scales the spread between people (the population's standard deviations)."""
    from lsa.sim import calibrate
    from lsa.sim.behaviour import BehaviourParams

    if isinstance(model, calibrate.Population):
        change = dict(change)
        if "spread" in change:
            pop = model.population
            model = replace(model, population=replace(pop, cov=pop.cov * float(change.pop("spread")) ** 2))
        own = {f.name for f in fields(BehaviourParams)}
        kept = dict(model.change) | {k: v for k, v in change.items() if k in own}  # on top of earlier changes
        return replace(model, change=tuple(kept.items()),
                       perception=replace(model.perception, **{k: v for k, v in change.items() if k not in own}))
    return replace(model, params=replace(model.params, **change))


def _experiment_seed(seed: int, j: int) -> int:
    """The seed of an experiment's ``j``-th cohort: every experiment here runs the same cohorts."""
    return seed * 10_000 + 9_000 + j


def _numbers(study: str, model, cohorts: int, seed: int) -> pd.DataFrame:
    from lsa.sim import calibrate

    rows = []
    for j in range(cohorts):
        trials, _ = model.cohort(study, _experiment_seed(seed, j))
        numbers = calibrate.cr5_numbers(trials) if study == "cr5" else calibrate.plane_numbers(trials)
        rows += [{"cohort": j, "measure": m, "lam": lam, "value": v} for (m, lam), v in numbers.items()]
    return pd.DataFrame(rows)


def _interval(values) -> tuple[float, float, float]:
    lo, mid, hi = np.quantile(np.asarray(values, float), [0.05, 0.5, 0.95])
    return float(mid), float(lo), float(hi)


def lam_means(table: pd.DataFrame, columns) -> pd.DataFrame | pd.Series:
    """The mean of the participants' means of ``columns`` per λ, as §V-B aggregates (rows: λ)."""
    return table.groupby(["participant", "lam"])[columns].mean().groupby("lam").mean()


def change_pct(means) -> float | pd.Series:
    """The change from the first λ to the last of ``lam_means``' rows, in per cent."""
    return 100 * (means.iloc[-1] / means.iloc[0] - 1)


def verdict(paper: float, before: tuple, after: tuple) -> str:
    """What removing the cause showed (``before``, ``after``: median, 5 % and 95 % quantiles): ``explains`` (the
    paper's number inside the interval afterwards, not before); ``explains part`` (the intervals apart and the
    median nearer the paper: how much of the way it moved); else ``refuted`` (the cause is not why)."""
    inside = lambda q: q[1] <= paper <= q[2]  # noqa: E731
    if inside(after) and not inside(before):
        return "explains"
    apart = after[1] > before[2] or after[2] < before[1]
    share = 1 - abs(after[0] - paper) / abs(before[0] - paper) if before[0] != paper else 0.0
    if apart and share > 0:
        return f"explains part ({100 * share:.0f} % of the way to the paper's number)"
    return "refuted"


def run_experiments(table: pd.DataFrame, model=None, cohorts: int = 20, seed: int = 2026,
                    experiments=EXPERIMENTS) -> pd.DataFrame:
    """Each experiment: the number's median and 90 % interval over ``cohorts`` SYNTHETIC cohorts of the validation's
    participant model (``model``: default ``calibrate.Population()``, as ``lsa validate``; at its own values, not
    the 2D calibration's posterior) and of the same model with the cause removed, and the verdict. Experiments
    on numbers the table does not hold are skipped."""
    from lsa.sim import calibrate

    model = model or calibrate.Population()
    paper = table.set_index(["study", "measure", "lam"]).paper
    rows, before = [], {}  # the model's own cohorts, measured once per study for all its experiments
    for e in experiments:
        if (e.study, e.measure, e.lam) not in paper.index:
            continue
        p = float(paper[(e.study, e.measure, e.lam)])
        if e.study not in before:
            before[e.study] = _numbers(e.study, model, cohorts, seed)
        got = []
        for d in (before[e.study], _numbers(e.study, _changed(model, e.change), cohorts, seed)):
            got.append(_interval(d[(d.measure == e.measure) & (d.lam == e.lam)].value))
        rows.append({"number": f"{e.study} {e.measure} λ={e.lam}", "paper": p, "cause": e.cause,
                     "removed by": e.removed_by, "before": "{:.3g} ({:.3g} to {:.3g})".format(*got[0]),
                     "after": "{:.3g} ({:.3g} to {:.3g})".format(*got[1]), "verdict": verdict(p, *got)})
    return pd.DataFrame(rows)


def ratings_carried(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """Experiment on the CR5 ratings' λ change: remove the simulated trials, score the ratings model on the real
    rated trials' own features (out of fold, ``ratings.lambda_change``) for each feature set. If the simulated
    trials were why the change misses, the model would give the real change here. ``trials``, ``frames``: the
    published logs in mm."""
    from lsa.sim.calibrate import rating_table
    from lsa.stats import ratings

    table = rating_table(trials, frames)
    parts = [ratings.lambda_change(table, f).assign(features=name, chosen=name == ratings.CHOSEN)
             for name, f in ratings.FEATURE_SETS.items()]
    return pd.concat(parts, ignore_index=True)


RELEASE_RULES = {"hazard": {}, "threshold": {"onoff": "threshold"}}  # the population's own, and the belief rule


def onoff_on_real_covariates(trials: pd.DataFrame, frames: pd.DataFrame, model=None, draws: int = 50,
                             cohorts: int = 20, seed: int = 2026, table: pd.DataFrame | None = None) -> pd.DataFrame:
    """Experiment on the CR5 effort change: the release rule, or the loop? Each of ``RELEASE_RULES`` (the
    population's own ``hazard``; ``threshold``, letting go on belief), at the pooled fit's parameters
    (``model.population.base``), is run twice with the same parameters: ``draws`` times over the real frames' own
    covariates (the replayed belief o(θ_u), the distance left; ``behaviour.rest_probability``), each trial
    starting on as the logs do; and in the closed loop, ``cohorts`` whole SYNTHETIC cohorts with every participant
    at those parameters. A last row is the validation's own participants (``model``, default
    ``calibrate.Population()``) in the closed loop. The rows give the share of active frames per λ beside the real
    share (the mean of participants' means per λ, as §V-B aggregates effort) and the change in per cent; a
    closed-loop change is the median over cohorts, with its 90 % interval in ``change_lo``, ``change_hi``.
    ``table``: the frames' ``behaviour.stick_table``, if already made."""
    from lsa.sim import behaviour, calibrate

    model = model or calibrate.Population()
    x = behaviour.stick_table(frames, trials) if table is None else table
    x = x.join(trials.set_index(["participant", "trial"]).lam, on=["participant", "trial"])
    shares = {"real": (x.pattern.to_numpy() != 0).astype(float)}
    for name, change in RELEASE_RULES.items():
        rule = replace(model.population.base, **change)
        shares[f"{name}, on the real covariates"] = _rule_on_real_covariates(rule, x, draws, seed)
    means = lam_means(pd.DataFrame({"participant": x.participant, "lam": x.lam, **shares})[~x["first"].to_numpy()],
                      list(shares))
    rows = [{"what": name, "active_lam_0": means[name].iloc[0], "active_lam_1": means[name].iloc[-1],
             "change_pct": change_pct(means[name])} for name in means]
    loops = {f"{name}, closed loop": lambda s, c=change: calibrate.engine_cohort(
        "cr5", [replace(model.population.base, **c)] * COHORT_SIZES["cr5"], s, frames=True,
        perception=model.perception) for name, change in RELEASE_RULES.items()}
    loops["the validation's participants (population draws), closed loop"] = \
        lambda s: model.cohort("cr5", s, frames=True)
    for name, run in loops.items():
        closed = np.array([_active_change(*run(_experiment_seed(seed, j))) for j in range(cohorts)])
        lo, mid, hi = np.quantile(closed[:, 2], [0.05, 0.5, 0.95])
        rows.append({"what": f"{name} ({cohorts} SYNTHETIC cohorts)", "active_lam_0": float(np.median(closed[:, 0])),
                     "active_lam_1": float(np.median(closed[:, 1])), "change_pct": float(mid),
                     "change_lo": float(lo), "change_hi": float(hi)})
    return pd.DataFrame(rows)


def _lockstep(first: np.ndarray) -> tuple[np.ndarray, list]:
    """A stick table's trials (runs of rows, each starting where ``first`` is true) stepped together: their
    first rows, and per frame index i the trials still running and their rows (every trial's frame i at once)."""
    start = np.flatnonzero(first)
    length = np.diff(np.append(start, len(first)))
    return start, [(live, start[live] + i) for i in range(int(length.max())) for live in [np.flatnonzero(length > i)]]


def _rule_on_real_covariates(rule, x: pd.DataFrame, draws: int, seed: int) -> np.ndarray:
    """Per frame of the stick table ``x``, the share of ``draws`` runs of ``rule``'s on/off part in which the
    stick is on, every trial starting on (the logs begin at the first input) and stepping through its real
    covariates."""
    from lsa.sim import behaviour

    start, steps = _lockstep(x["first"].to_numpy())
    rng = np.random.default_rng([seed, 8])
    on = np.ones((draws, len(start)), bool)
    rule_on = np.ones((draws, len(x)))
    for live, row in steps[1:]:  # a trial's first frame is on
        rest = behaviour.rest_probability(rule, np.tile(x.o_own.to_numpy()[row], draws),
                                          np.tile(x.remaining.to_numpy()[row], draws), on[:, live].ravel())
        on[:, live] = rng.random((draws, len(live))) >= rest.reshape(draws, -1)
        rule_on[:, row] = on[:, live]
    return rule_on.mean(axis=0)


def _active_change(trials: pd.DataFrame, frames: pd.DataFrame) -> tuple[float, float, float]:
    """A cohort's share of active frames at its first and last λ (mean of participants' means) and the change (%)."""
    active = np.abs(frames[["a_h_x", "a_h_y", "a_h_z"]].to_numpy()).max(axis=1) > 0
    per = pd.DataFrame({"participant": frames.participant, "trial": frames.trial, "active": active})
    per = per.join(trials.set_index(["participant", "trial"]).lam, on=["participant", "trial"])
    m = lam_means(per, "active")
    return m.iloc[0], m.iloc[-1], change_pct(m)


def pushes_on_real_states(trials: pd.DataFrame, frames: pd.DataFrame, model=None, draws: int = 20,
                          seed: int = 2026, table: pd.DataFrame | None = None) -> pd.DataFrame:
    """Experiment on the CR5 closed loop: do the simulated pushes tell the robot the goal as the real ones did?
    Along the real trials (their states, and when the stick was on), the population's pooled pattern rule
    (``behaviour.axis_pattern_probabilities`` with the lapse) draws ``draws`` sign patterns per frame, and the
    robot's Eq. 2 (``AUTHORS_CR5``'s model, the robot the participants used) reads them; the real sign patterns
    are read the same way. Every active axis counts at full deflection on both sides, so only the directions
    differ. Rows: the mean belief in the own goal per λ and fifth of the trial, from the real and the simulated
    patterns. ``trials``, ``frames``: the published logs in mm; ``table``: their ``behaviour.stick_table``, if
    already made."""
    from lsa.core.assist import SharedAutonomy
    from lsa.core.model import update_belief_kernel
    from lsa.core.presets import AUTHORS_CR5
    from lsa.sim import behaviour, calibrate

    model = model or calibrate.Population()
    p = model.population.base
    robot = SharedAutonomy.from_preset(AUTHORS_CR5, lam=0.0)
    x = behaviour.stick_table(frames, trials) if table is None else table
    x = x.join(trials.set_index(["participant", "trial"]).lam, on=["participant", "trial"])
    s = frames[["s_x", "s_y", "s_z"]].to_numpy(float)
    goals, vmax = AUTHORS_CR5.goals_array(), AUTHORS_CR5.vmax
    real = x.pattern.to_numpy()
    off, side = x[["off_x", "off_y", "off_z"]].to_numpy(), x[["side_x", "side_y", "side_z"]].to_numpy()
    start, steps = _lockstep(x["first"].to_numpy())
    rng = np.random.default_rng([seed, 9])
    n = len(start)
    sim = np.zeros((draws, n), np.int64)  # each draw's pattern on every trial's current frame
    belief = {"real": np.full((1, n, len(goals)), 0.5), "simulated": np.full((draws, n, len(goals)), 0.5)}
    own = trials.set_index(["participant", "trial"]).true_goal.loc[
        pd.MultiIndex.from_frame(x.loc[start, ["participant", "trial"]])].to_numpy(int)
    rows = {name: np.zeros((len(b), len(x))) for name, b in belief.items()}
    for live, row in steps:
        on = real[row] != 0
        prev = sim[:, live].ravel()
        moving = behaviour.with_lapse(behaviour.axis_pattern_probabilities(
            p, np.tile(off[row], (draws, 1)), np.tile(side[row], (draws, 1)), prev))
        drawn = (np.cumsum(moving, axis=1) < rng.random((len(prev), 1))).sum(axis=1).clip(1, behaviour.N_PATTERNS - 1)
        sim[:, live] = np.where(np.tile(on, draws), drawn, 0).reshape(draws, -1)
        for name, codes in (("real", real[row][None]), ("simulated", sim[:, live])):
            push = vmax * behaviour.PATTERN_SIGNS[codes].astype(float)  # (draws, live, 3)
            log_lik = robot.model.log_prob(push.reshape(-1, 3), np.tile(s[row], (len(codes), 1)), goals)
            b = belief[name][:, live].reshape(-1, len(goals))
            updated = update_belief_kernel(b, log_lik, AUTHORS_CR5.belief_floor, AUTHORS_CR5.floor_kind)
            b = np.where((codes.ravel() != 0)[:, None], updated, b)
            belief[name][:, live] = b.reshape(len(codes), -1, len(goals))
            rows[name][:, row] = belief[name][:, live, own[live]]
    return pd.concat({name: by_fifth(x, values.mean(axis=0)) for name, values in rows.items()}, names=["pushes"])


def on_the_robot_they_used(trials: pd.DataFrame, frames: pd.DataFrame, model=None, cohorts: int = 8,
                           trials_each: int | None = None, seed: int = 2026) -> pd.DataFrame:
    """Experiment on the CR5 effort change: the validation's cohorts run ``PAPER_CR5`` on the compiled engine,
    while the participants used the authors' robot. The cause is removed by replaying the real protocol (each
    participant's own λ and goals, the first ``trials_each`` trials if given) with the population's participants
    against ``AUTHORS_CR5`` on the per-step kit, on the logs' clock (``replay_protocol``), ``cohorts`` times.
    One row as ``run_experiments`` gives, against the real trials' own change."""
    from lsa.sim import calibrate, fitted

    model = model or calibrate.Population()
    if model.clock is None:
        model = replace(model, clock=fitted.log_clock(trials, frames))
    protocol = trials[["participant", "trial", "lam", "true_goal"]].sort_values(["participant", "trial"])
    if trials_each is not None:
        protocol = protocol.groupby("participant").head(int(trials_each))

    def change(t):
        return change_pct(lam_means(t, "control_effort"))

    measure = "control_effort:change_pct"
    engine = _numbers("cr5", model, cohorts, seed)
    before = _interval(engine[engine.measure == measure].value)
    after = _interval([change(model.replay_protocol(protocol, seed * 100 + k)[0]) for k in range(cohorts)])
    paper = float(change(trials))
    return pd.DataFrame([{"number": f"cr5 {measure} λ=0->1", "paper": paper,
                          "cause": "the cohorts run the paper's robot (PAPER_CR5, the compiled engine), not the one "
                                   "the participants used",
                          "removed by": "the participants' own protocols replayed on AUTHORS_CR5 (the per-step kit, "
                                        "the logs' clock)" + ("" if trials_each is None else
                                                              f", {trials_each} trials each"),
                          "before": "{:.3g} ({:.3g} to {:.3g})".format(*before),
                          "after": "{:.3g} ({:.3g} to {:.3g})".format(*after), "verdict": verdict(paper, before, after)}])


def by_fifth(keys: pd.DataFrame, values) -> pd.DataFrame:
    """Mean of per-frame ``values`` per λ (rows) and fifth of the trial (columns 1-5); ``keys``: the frames'
    ``participant, trial, lam`` in trial order."""
    trial = keys.groupby(["participant", "trial"], sort=False)
    fifth = np.minimum((trial.cumcount() / trial.participant.transform("size")).to_numpy() * 5, 4).astype(int) + 1
    return pd.DataFrame({"lam": keys.lam.to_numpy(), "fifth": fifth, "value": np.asarray(values, float)}) \
        .groupby(["lam", "fifth"]).value.mean().unstack("fifth")


def robot_belief(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """``by_fifth`` of the robot's belief in the participant's own goal (the frames' ``belief_k``)."""
    keys = frames[["participant", "trial"]].join(trials.set_index(["participant", "trial"])[["lam", "true_goal"]],
                                                 on=["participant", "trial"])
    beliefs = frames[sorted(c for c in frames.columns if c.startswith("belief_"))].to_numpy(float)
    return by_fifth(keys, beliefs[np.arange(len(frames)), keys.true_goal.to_numpy(int)])


def plane_robot_belief(model=None, cohorts: int = 6, seed: int = 2026) -> pd.DataFrame:
    """The 2D robot's belief in the participant's own goal (``robot_belief``, mean over ``cohorts`` SYNTHETIC
    phase-1 cohorts) for each of ``calibrate.PLANE_PATTERNS``, at the model's own values otherwise (the same
    seeds as ``run_experiments``). Rows: (pattern, λ); columns: fifths of the trial."""
    from lsa.sim import calibrate

    model = model or calibrate.Population()
    out = {}
    for pattern in calibrate.PLANE_PATTERNS:
        changed = _changed(model, {"pattern": pattern})
        runs = [changed.cohort("plane", _experiment_seed(seed, j), phases=(1,), frames=True) for j in range(cohorts)]
        out[pattern] = sum(robot_belief(*r) for r in runs) / cohorts
    return pd.concat(out, names=["pattern"])


# -- the what-if app's band --------------------------------------------------------------------------------------

def bands(study: str) -> tuple[dict, str] | None:
    """{(measure, λ): (lo, hi)} of ``study``'s per-λ numbers in the table ``lsa validate`` wrote, and a label;
    None when no table is there."""
    if not table_path().exists():
        return None
    t = pd.read_csv(table_path(), dtype={"lam": str})
    t = t[(t.study == study) & ~t.measure.str.contains(":")]
    state = "" if (t.calibration == "converged").all() else ", calibration NOT converged"
    out = {(r.measure, float(r.lam)): (float(r.sim_lo), float(r.sim_hi)) for r in t.itertuples()
           if np.isfinite(r.sim_lo) and np.isfinite(r.sim_hi)}
    return out, f"band: validated population's 90 % interval at the paper's settings (lsa validate{state})"
