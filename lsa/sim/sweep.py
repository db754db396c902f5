"""Parameter sweeps over synthetic 2D cohorts: all local cores, or a Dask cluster.

Each grid point × seed is one synthetic study (``lsa.sim.studies.simulate_plane_study``)
summarised into the study's measures per λ condition. Locally the cohorts run in
worker processes on every core; given a Dask scheduler address the same call
submits them to that cluster (``dask.distributed``; its workers need this kit
installed from the same ``environment.lock``). Results come back in grid order,
so the same call gives the same table wherever it runs.

    >>> from lsa.sim.sweep import sweep
    >>> table = sweep({"lam": [0.0, 5.0]}, seeds=[1], participants=2, workers=0, progress=False)  # 0: no processes
    >>> table[["lam", "seed", "n_participants"]].values.tolist()
    [[0.0, 1.0, 2.0], [5.0, 1.0, 2.0]]

Every row is SYNTHETIC (column ``data``).
"""

from __future__ import annotations

import concurrent.futures as cf
import dataclasses
import itertools
import multiprocessing
import os
from collections.abc import Iterable, Mapping

import pandas as pd
from tqdm.auto import tqdm

from lsa.core.presets import PAPER_2D, StudyPreset
from lsa.sim.participants import ParticipantParams

PHASE1_MEASURES = ("understanding_rate", "prediction_accuracy", "control_effort", "duration")
PHASE2_MEASURES = ("intuitiveness", "collaboration")
LAMBDA = "lam"  # grid key: every trial of the cohort at this λ (one condition)


def sweep(grid: Mapping[str, Iterable], seeds: Iterable[int] = (2026,), *, participants: int = 20,
          per_condition: int = 5, phases=(1,), preset: StudyPreset = PAPER_2D, address: str | None = None,
          workers: int | None = None, progress: bool = True) -> pd.DataFrame:
    """Simulate a synthetic cohort at every grid point and seed; one row per cohort and λ.

    Parameters
    ----------
    grid : mapping of name -> values
        Parameters to cross. Names are fields of the preset (``beta_base``,
        ``b_thresh``, ``cone_half_angle`` ...), of ``ParticipantParams``
        (``observer_beta_r``, ``reaction_delay`` ...), or ``"lam"``: the cohort runs
        all its trials at that λ instead of the preset's three conditions.
    seeds : iterable of int
        Base seeds; each gives a different cohort of simulated participants.
    participants, per_condition : int
        Cohort size and Phase-1 trials per λ condition.
    phases : tuple of int
        1: understanding, prediction accuracy, effort, duration; 2 adds the ratings.
    preset : StudyPreset
        The 2D system the grid varies.
    address : str, optional
        A Dask scheduler address (``tcp://host:8786``); default: local processes.
    workers : int, optional
        Local worker processes (default: every core). They are spawned, so a script that
        calls ``sweep`` must do so under ``if __name__ == "__main__":``.
    progress : bool
        Show a progress bar.

    Returns
    -------
    pandas.DataFrame
        Tidy: the grid's columns, ``seed``, ``lam`` (the condition), ``n_participants``,
        each measure as the mean over participants of their per-condition means, and
        ``data`` = "synthetic".
    """
    grid = {name: list(values) for name, values in grid.items()}
    _check_names(grid, preset)
    for name, values in grid.items():
        if not values:
            raise ValueError(f"grid entry {name!r} has no values")
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("seeds is empty")
    points = [dict(zip(grid, combo, strict=True)) for combo in itertools.product(*grid.values())]
    tasks = [(point, seed) for point in points for seed in seeds]
    settings = {"participants": participants, "per_condition": per_condition, "phases": tuple(phases),
                "preset": preset}
    results = run_tasks(cohort_measures, [((point, seed), settings) for point, seed in tasks], address=address,
                        workers=workers, progress=progress, desc="synthetic cohorts")
    return pd.concat(results, ignore_index=True)


def run_tasks(function, tasks: list[tuple[tuple, dict]], *, address: str | None = None, workers: int | None = None,
              progress: bool = True, desc: str = "tasks") -> list:
    """``function(*args, **kwargs)`` for each ``(args, kwargs)`` of ``tasks``, results in task order.

    Locally in spawned worker processes (``workers``, default every core; 0 runs them here, one
    by one, without starting processes), or on the Dask scheduler at ``address``; ``function``
    and its arguments must pickle.
    """
    if address is None and workers == 0:
        return [function(*args, **kwargs) for args, kwargs in tqdm(tasks, desc=desc, disable=not progress)]
    with _executor(address, workers) as pool:
        futures = {pool.submit(function, *args, **kwargs): i for i, (args, kwargs) in enumerate(tasks)}
        results: list = [None] * len(tasks)
        for future in tqdm(cf.as_completed(futures), total=len(tasks), desc=desc, disable=not progress):
            results[futures[future]] = future.result()
    return results


def cohort_measures(point: dict, seed: int, *, participants: int, per_condition: int, phases: tuple,
                    preset: StudyPreset) -> pd.DataFrame:
    """One grid point and seed: simulate the cohort (on one thread) and summarise it per λ."""
    from lsa.sim.studies import simulate_plane_study
    from lsa.stats import analysis

    cohort_preset, params = configure(point, preset)
    run = simulate_plane_study(cohort_preset, participants=participants, seed=seed, params=params,
                               per_condition=per_condition, phases=phases, parallel=False)
    trials = analysis.add_derived_measures(run.trials)
    parts = []
    for phase, measures in ((1, PHASE1_MEASURES), (2, PHASE2_MEASURES)):
        if phase in phases:
            long = analysis.per_participant(trials[trials.phase == phase], measures)
            parts.append(long.groupby(["lam", "measure"]).value.mean().unstack("measure").rename_axis(columns=None))
    table = pd.concat(parts, axis=1).reset_index()
    fixed = {name: value for name, value in point.items() if name != LAMBDA}
    table = table.assign(**fixed, seed=float(seed), n_participants=float(trials.participant.nunique()),
                         data="synthetic")
    measures = [m for m in PHASE1_MEASURES + PHASE2_MEASURES if m in table]
    return table[[*fixed, "seed", "lam", "n_participants", *measures, "data"]]


def tuned_lambda(table: pd.DataFrame, clarity: str = "prediction_accuracy", within: float = 0.05):
    """The smallest λ of a ``sweep`` table whose mean ``clarity`` (over seeds) is within
    ``within`` of the sweep's best: past it, more legibility buys little clarity but still
    costs time. Returns that λ and the per-λ means over seeds.

    Examples
    --------
    >>> t = pd.DataFrame({"lam": [0.0, 1.0, 2.0], "seed": 1.0, "prediction_accuracy": [0.2, 0.88, 0.9]})
    >>> tuned_lambda(t)[0]
    1.0
    """
    if clarity not in table:
        raise ValueError(f"the sweep table has no {clarity!r} column")
    means = table.groupby("lam").mean(numeric_only=True).drop(columns="seed", errors="ignore")
    good = means.index[means[clarity] >= means[clarity].max() - within]
    return float(good.min()), means


def configure(settings: Mapping, preset: StudyPreset = PAPER_2D,
              params: ParticipantParams | None = None) -> tuple[StudyPreset, ParticipantParams]:
    """Apply named settings: preset fields to ``preset``, ``ParticipantParams`` fields to
    ``params`` (default: the model's defaults), and ``"lam"`` as the one λ condition."""
    _check_names(settings, preset)
    changes = {k: v for k, v in settings.items() if k in _fields(preset)}
    if LAMBDA in settings:
        changes["lambdas"] = (float(settings[LAMBDA]),)
    people = {k: v for k, v in settings.items() if k in _fields(ParticipantParams)}
    return preset.replace(**changes), dataclasses.replace(params or ParticipantParams(), **people)


def _fields(cls) -> set[str]:
    return {f.name for f in dataclasses.fields(cls)}


def _check_names(grid: Mapping, preset: StudyPreset) -> None:
    known = _fields(preset) | _fields(ParticipantParams) | {LAMBDA}
    unknown = sorted(set(grid) - known)
    if unknown:
        raise ValueError(f"unknown sweep parameter(s) {unknown}; use preset or ParticipantParams fields, or 'lam'")
    if LAMBDA in grid and "lambdas" in grid:
        raise ValueError("sweep either 'lam' or 'lambdas', not both")


def _executor(address: str | None, workers: int | None) -> cf.Executor:
    if address is not None:
        try:
            from distributed import Client
        except ImportError:
            raise ImportError("a sweep on a Dask cluster needs the kit's `dask` extra: `make setup` installs it") from None

        return _ClientExecutor(Client(address))
    n = workers or os.cpu_count() or 1
    if n < 1:
        raise ValueError(f"workers must be >= 1, got {workers!r}")
    # spawn, not fork: a forked child would inherit numba's thread pool mid-state
    return cf.ProcessPoolExecutor(max_workers=n, mp_context=multiprocessing.get_context("spawn"))


class _ClientExecutor:
    """A Dask client's concurrent.futures executor that also closes the client."""

    def __init__(self, client):
        self.client, self.executor = client, client.get_executor()

    def __enter__(self):
        return self.executor

    def __exit__(self, *exc):
        self.executor.shutdown(wait=True)
        self.client.close()
