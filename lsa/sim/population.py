"""A population of simulated participants, fitted to the real CR5 participants. Draws are SYNTHETIC.

1. Each real participant's parameters of a behaviour variant (``lsa.sim.behaviour``, default the
   ``hazard-axis`` variant that ``compare_variants`` ranks first) are fitted by maximum a posteriori: a
   normal prior of sd ``PRIOR_SD`` on every fitted coordinate around the pooled fit of all the participants
   being fitted. Where a person's frames cannot tell a parameter (e.g. the z axis, used on 1 % of frames),
   the estimate stays near the group's; where they can, the prior hardly moves it.
2. The share of full deflections of an active axis (x, y) is read per person by moments, shrunk toward the
   pooled share with ``FULL_PSEUDO_FRAMES`` pseudo-frames.
3. The population is a multivariate normal on those coordinates (transformed: logits and logs, as
   ``behaviour.fitted_names``; logit of each full share), with the mean and covariance of the per-person
   estimates; the covariance is shrunk halfway toward its diagonal (``COV_SHRINK``): 15 people give at most
   14 directions of a 18-dimensional covariance, so the sample covariance alone is singular.

``draw_participants(population, n, seed)`` gives each simulated participant its own ``BehaviourParams``.
The named participants stay available (``named``): ``hand-set`` (``HAND_SET``), ``fitted``
(``lsa.sim.fitted.FITTED_CR5``, today's structure fitted to 10 people) and ``pooled`` (``POOLED_CR5``).
Every choice here is the kit's, stated with its reason; none comes from the paper.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.special

from lsa.core.presets import AUTHORS_CR5, StudyPreset
from lsa.sim import behaviour
from lsa.sim.behaviour import BehaviourParams
from lsa.sim.participants import HAND_SET

PRIOR_SD = 1.0  # chosen: logit/log units; a person's coordinate may move e-fold from the group's at one sd
FULL_PSEUDO_FRAMES = 20.0  # chosen: the pooled full-deflection share counts as 20 of a person's frames
COV_SHRINK = 0.5  # chosen: weight of the diagonal in the population covariance (see the module doc)
FULL_AXES = (0, 1)  # x and y: the axes people drive; z keeps the pooled share (1 % of frames)
CR5_FILE = Path(__file__).with_name("cr5_population.json")  # fit_population of all 15 (``save``), by name


@dataclass(frozen=True)
class Population:
    """A multivariate normal over participants' coordinates ``names`` (see the module doc)."""

    variant: str
    names: tuple
    mean: np.ndarray
    cov: np.ndarray
    base: BehaviourParams  # the pooled fit: everything not drawn
    people: pd.DataFrame  # one row per real participant: its estimate of every coordinate

    def params(self, vector) -> BehaviourParams:
        """The ``BehaviourParams`` at one point of the coordinates."""
        return _from_coordinates(self.base, self.names, vector)


def _coordinate_names(variant: str) -> tuple:
    return tuple(behaviour.fitted_names(variant)) + tuple(f"logit_axis_full_{k}" for k in FULL_AXES)


def _coordinates(p: BehaviourParams, names) -> np.ndarray:
    fitted = [n for n in names if not n.startswith("logit_axis_full_")]
    full = [scipy.special.logit(np.clip(p.axis_full[int(n[-1])], 1e-3, 1 - 1e-3))
            for n in names if n.startswith("logit_axis_full_")]
    return np.concatenate([behaviour.to_vector(p, fitted), full])


def _from_coordinates(base: BehaviourParams, names, vector) -> BehaviourParams:
    fitted = [n for n in names if not n.startswith("logit_axis_full_")]
    v = np.asarray(vector, float)
    p = behaviour.from_vector(base, fitted, v[:len(fitted)])
    full = list(p.axis_full)
    for n, x in zip(names[len(fitted):], v[len(fitted):], strict=True):
        full[int(n[-1])] = float(scipy.special.expit(x))
    return replace(p, axis_full=tuple(full))


def fit_people(x: pd.DataFrame, variant: str = "hazard-axis", preset: StudyPreset = AUTHORS_CR5,
               pooled: BehaviourParams | None = None) -> dict[str, BehaviourParams]:
    """Each participant's ``BehaviourParams`` of ``x`` (``behaviour.stick_table``), shrunk toward ``pooled``
    (default: the pooled fit of ``x``)."""
    pooled = pooled or behaviour.fit(x, variant, preset)
    out = {}
    for pid, own in x.groupby("participant", sort=True):
        p = behaviour.fit(own, variant, preset, prior=(pooled, PRIOR_SD))
        full = list(pooled.axis_full)
        mags = own[[c for c in ("mag_x", "mag_y", "mag_z") if c in own]].to_numpy()
        for k in FULL_AXES:
            active = mags[:, k] > 0
            hits = float(np.sum(mags[active, k] >= 1 - 1e-3))
            full[k] = (hits + FULL_PSEUDO_FRAMES * pooled.axis_full[k]) / (active.sum() + FULL_PSEUDO_FRAMES)
        out[pid] = replace(p, axis_full=tuple(full), stick_magnitude=pooled.stick_magnitude,
                           magnitude_sd=pooled.magnitude_sd)
    return out


def fit_population(x: pd.DataFrame, variant: str = "hazard-axis", preset: StudyPreset = AUTHORS_CR5) -> Population:
    """The population of ``x``'s participants (see the module doc)."""
    pooled = behaviour.fit(x, variant, preset)
    people = fit_people(x, variant, preset, pooled)
    names = _coordinate_names(variant)
    table = pd.DataFrame([_coordinates(p, names) for p in people.values()], index=list(people), columns=names)
    values = table.to_numpy()
    cov = np.atleast_2d(np.cov(values, rowvar=False))
    cov = (1 - COV_SHRINK) * cov + COV_SHRINK * np.diag(np.diag(cov))
    return Population(variant, names, values.mean(axis=0), cov, pooled, table.rename_axis("participant"))


def draw_participants(population: Population, n: int, seed: int) -> list[BehaviourParams]:
    """``n`` participants' own parameters, drawn from ``population``; the same seed gives the same draws."""
    rng = np.random.default_rng([int(seed), 25])
    # eigh: a coordinate the data never move (the z side: both goals at one height) has variance 0
    draws = rng.multivariate_normal(population.mean, population.cov, size=int(n), method="eigh")
    return [population.params(v) for v in draws]


def save(pop: Population, path=CR5_FILE) -> None:
    """Write ``pop`` as JSON (the per-person table too), so cohorts can be drawn without the logs."""
    data = {"variant": pop.variant, "names": list(pop.names), "mean": pop.mean.tolist(), "cov": pop.cov.tolist(),
            "base": {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(pop.base).items()},
            "people": pop.people.reset_index().to_dict(orient="list")}
    Path(path).write_text(json.dumps(data, indent=1) + "\n")


def load(path=CR5_FILE) -> Population:
    """A population written by ``save``; by default ``CR5_FILE``, the 15 CR5 participants' population."""
    data = json.loads(Path(path).read_text())
    base = BehaviourParams(**{k: tuple(v) if isinstance(v, list) else v for k, v in data["base"].items()})
    people = pd.DataFrame(data["people"]).set_index("participant")
    return Population(data["variant"], tuple(data["names"]), np.asarray(data["mean"]), np.asarray(data["cov"]),
                      base, people)


def named(name: str):
    """A named participant model: ``hand-set``, ``fitted`` (today's structure), ``pooled`` (``POOLED_CR5``),
    or ``population`` (the 15 CR5 participants' ``Population``, ``load()``: draw from it)."""
    if name == "population":
        return load()
    from lsa.sim.fitted import FITTED_CR5

    models = {"hand-set": HAND_SET, "fitted": FITTED_CR5, "pooled": behaviour.POOLED_CR5}
    if name not in models:
        raise ValueError(f"unknown participant model {name!r}: choose from {sorted(models) + ['population']}")
    return models[name]


_FOLDS: dict = {}  # fit_fold's results by the content of what they were fitted on (a fit takes about a minute)


def fit_fold(trials: pd.DataFrame, frames: pd.DataFrame, table: pd.DataFrame, train, variant: str = "hazard-axis",
             population: bool = True) -> tuple[Population | None, BehaviourParams, tuple[float, float]]:
    """One fold of the held-out check, fitted on the participants ``train`` only: their population (if asked),
    the pooled fit and the logs' clock (``lsa.sim.fitted.log_clock``). ``table``: ``behaviour.stick_table``
    of at least their frames. The same frames give the same fit, so a fold fitted before in this process is
    read back (keyed by a hash of the very rows it was fitted on)."""
    from lsa.sim import fitted

    keep = trials.participant.isin(train)
    train_f = frames[frames.participant.isin(trials.participant[keep])]
    train_x = table[table.participant.isin(train)]
    key = (variant, population, *(int(pd.util.hash_pandas_object(d, index=False).sum())
                                  for d in (trials[keep], train_f, train_x)))
    if key not in _FOLDS:
        clock = fitted.log_clock(trials[keep], train_f)
        pop = fit_population(train_x, variant) if population else None
        _FOLDS[key] = pop, (pop.base if pop is not None else behaviour.fit(train_x, variant)), clock
    return _FOLDS[key]


def replay(pop: Population, protocol: pd.DataFrame, seed: int, clock: tuple[float, float] | None = None):
    """SYNTHETIC trials of a real CR5 ``protocol`` (participant, trial, lam, true_goal) by participants drawn
    from ``pop`` (seeded by ``seed``, one per protocol participant in sorted order), against the robot they
    used (``AUTHORS_CR5``) on the per-step kit, on the logs' ``clock``: ``lsa.sim.fitted.simulate_trials``."""
    from lsa.sim import fitted

    ids = sorted(pd.unique(protocol.participant))
    people = dict(zip(ids, draw_participants(pop, len(ids), seed), strict=True))
    return fitted.simulate_trials(people, AUTHORS_CR5, protocol, seed, clock=clock)


def heldout_check(trials: pd.DataFrame, frames: pd.DataFrame, variant: str = "hazard-axis", folds: int = 5,
                  seed: int = 2026, check_trials: int | None = None, table: pd.DataFrame | None = None,
                  models: tuple = ("pooled", "population"), progress: bool = True) -> dict:
    """Issue 25's check on held-out CR5 participants, ``folds``-fold by participant (``behaviour.
    folds_by_participant``): per fold, the pooled fit, the population and the logs' clock are fitted on the
    other participants only; the held-out participants' protocol (their λ and goals, the first
    ``check_trials`` trials each if given) is re-run by SYNTHETIC participants against ``AUTHORS_CR5``, once
    with the pooled fit and once with participants drawn from the population. The KS distances of effort,
    duration, first release and idle share (``lsa.sim.fitted.check``) are over all folds' trials pooled.
    ``trials``, ``frames``: the logs in mm; ``table``: their ``behaviour.stick_table``, if already made (the
    fits use its frames of the training participants); ``models``: which re-runs to make, of ``pooled``,
    ``population`` and ``hand-set`` (``HAND_SET``, today's participant untouched, on the same clock).
    Returns {"check": KS table with a ``participant_model`` column, "sim": {model: (trials, frames)}}."""
    from tqdm.auto import tqdm

    from lsa.sim import fitted

    x = behaviour.stick_table(frames, trials) if table is None else table
    sims: dict[str, list] = {name: [] for name in models}
    held_keys = []
    for k, test in enumerate(tqdm(behaviour.folds_by_participant(trials.participant.unique(), folds),
                                  desc=f"held-out check ({variant})", disable=not progress)):
        train = sorted(set(trials.participant) - set(test))
        pop, pooled, clock = fit_fold(trials, frames, x, train, variant, population="population" in models)
        held = trials[trials.participant.isin(test)]
        if check_trials is not None:
            held = held.groupby("participant").head(int(check_trials))
        protocol = held[["participant", "trial", "lam", "true_goal"]]
        held_keys.append(protocol[["participant", "trial"]])
        for name in models:
            sims[name].append(replay(pop, protocol, seed * 100 + k, clock) if name == "population" else
                              fitted.simulate_trials({"pooled": pooled, "hand-set": HAND_SET}[name], AUTHORS_CR5,
                                                     protocol, seed * 100 + k, clock=clock))
    keys = pd.MultiIndex.from_frame(pd.concat(held_keys))
    real = trials[pd.MultiIndex.from_frame(trials[["participant", "trial"]]).isin(keys)]
    real_frames = frames[pd.MultiIndex.from_frame(frames[["participant", "trial"]]).isin(keys)]
    out, joined = [], {}
    for name, parts in sims.items():
        joined[name] = (pd.concat([p[0] for p in parts], ignore_index=True),
                        pd.concat([p[1] for p in parts], ignore_index=True))
        label = name if name == "hand-set" else f"{variant}, {name}"
        out.append(fitted.check(real, real_frames, *joined[name]).assign(participant_model=label))
    return {"check": pd.concat(out, ignore_index=True), "sim": joined}
