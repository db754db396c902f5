"""The open-questions suite: scenarios × methods × λ with simulated participants. SYNTHETIC.

``run_trial`` runs one trial of a scenario (``lsa.sim.scenarios``) under one
assistance method (``lsa.sim.baselines``) with one participant, on the per-step
kit (``Trial`` in ``KinematicWorld``), and measures it (``trial_measures``).
``suite`` runs every cell of a grid through ``lsa.sim.sweep.run_tasks``: local
worker processes with a progress bar, or a Dask cluster with ``address=``; the
table comes back in grid order, the same bytes either way.

The participant is a parameter: any ``participant(seed) -> Participant`` whose
``stick(trial)`` reads the trial it is given (the default builds
``SimulatedParticipant``; a fitted model drops in the same way). Two things of a
scenario reach the participant through that trial view, never through its
internals: its aim (the decoy before a confident-wrong switch) and, for the
``display`` method, the robot's belief written into the participant's own belief
``o`` after its reaction delay, with the robot's motion hidden from its observer.

Measures (one row per trial; times in s from the trial's start, lengths in the
preset's unit):

* ``t_theta_right``: when θ* = argmax b became the true goal for good (NaN: never);
* ``t_observer_80``: when an outside ideal observer of the motion alone (Eq. 2 over
  the fused action with the robot's own Eq. 4 model) first gives the true goal 0.8;
* ``control_effort`` (Eq. 14), ``duration``, ``path_length``;
* failures: ``reached`` (False: timed out), ``oscillating`` (θ* changed more than
  ``OSCILLATION_CHANGES`` times), ``hit_wall`` (the state touched the workspace box);
* confident-wrong only: ``switch_confident`` (the robot was confidently wrong when the
  participant switched; False: it switched on entering the decoy region without that),
  ``t_switch``, ``t_override`` (switch to θ* right for good), ``effort_override`` (the
  stick travel ∫‖a_H‖dt over that time), ``entered_decoy`` (the state entered the decoy's
  region after the switch) and ``wrong_at_end`` (timed out with θ* still wrong).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np
import pandas as pd

from lsa.core.measures import control_effort
from lsa.core.model import norm, update_belief_kernel
from lsa.data.logs import frame_columns
from lsa.data.protocol import Participant
from lsa.sim import baselines, population, scenarios
from lsa.sim.behaviour import BehaviourParticipant
from lsa.sim.engine import SUMMARY, Engine, check_preset, ideal_observer
from lsa.sim.participants import SimulatedParticipant
from lsa.sim.scenarios import Scenario
from lsa.sim.stick import user_input
from lsa.sim.trial import Trial
from lsa.sim.worlds.kinematic import KinematicWorld

OBSERVER_SURE = 0.8  # the outside observer's confidence that counts as "understood"
OSCILLATION_CHANGES = 3  # more θ* changes than this in one trial count as oscillating
MEASURES = ("t_theta_right", "t_observer_80", "control_effort", "duration", "path_length", "reached",
            "oscillating", "hit_wall")
OVERRIDE_MEASURES = ("switch_confident", "t_switch", "t_override", "effort_override", "entered_decoy",
                     "wrong_at_end")


def default_participant(seed: int) -> Participant:
    """The kit's simulated participant with its default parameters."""
    return SimulatedParticipant(seed=seed)


@dataclass(frozen=True)
class PopulationParticipant:
    """``participant(seed)`` for the suite: a ``BehaviourParticipant`` whose own parameters are drawn by its seed
    from ``population`` (default ``lsa.sim.population.load()``, fitted on the 15 real CR5 participants' frames), so
    a cell's participants spread the way those people do. They drive as the population was fitted (its variant:
    per-axis driving on the CR5 geometry); perception and answers are ``HAND_SET``'s."""

    population: population.Population = field(default_factory=population.load)

    def __call__(self, seed: int) -> BehaviourParticipant:
        return BehaviourParticipant(seed, population.draw_participants(self.population, 1, seed)[0])


class _View:
    """The running trial as the participant sees it: ``true_goal`` is where it heads now
    (a decoy before a switch), ``last`` is None when it may not read the motion."""

    def __init__(self, trial: Trial, aim: int, last):
        self._trial, self.true_goal, self.last = trial, aim, last

    def __getattr__(self, name):
        return getattr(self._trial, name)

    def direction_to_goal(self) -> np.ndarray:
        return self._trial.direction_to(self.true_goal)


def run_trial(scenario: Scenario, method: baselines.Assistance, person: Participant, *, trial: int,
              goal: int, frames: bool = False) -> dict:
    """One trial toward ``goal``; returns its measures (and ``"frames"`` if asked)."""
    preset = scenario.preset
    run = Trial(KinematicWorld(preset), method, true_goal=goal)
    person.begin(SimpleNamespace(design=SimpleNamespace(preset=preset), spec=SimpleNamespace(trial=trial)), run)
    switch = scenario.switch
    aim = goal if switch is None else switch.decoy
    aim_d0 = float(norm(method.goals[aim] - run.state))
    switch_frame, confident = None, False
    shown = deque(maxlen=person.delay_frames(preset)) if method.display else None
    steps = 0
    while not run.done:
        if aim != goal:
            d = float(norm(method.goals[aim] - run.state))
            confident = 1.0 - d / aim_d0 >= switch.moment and method.belief[aim] >= switch.confidence
            if confident or d < preset.goal_radius:
                aim, switch_frame = goal, steps
        if shown is not None:
            shown.append(method.belief.copy())
            if len(shown) == shown.maxlen:
                person.o = shown.popleft()
        view = _View(run, aim, None if shown is not None else run.last)
        run.step(user_input(person.stick(view), preset))
        steps += 1
    table = run.frames()
    out = trial_measures(table, scenario, goal, final_belief=method.belief, final_state=run.state,
                         reached=run.reached)
    if switch is not None:
        out.update(override_measures(table, scenario, goal, switch_frame, confident, out, run.reached))
    if frames:
        out["frames"] = table
    return out


def trial_measures(table: pd.DataFrame, scenario: Scenario, goal: int, *, final_belief, final_state,
                   reached: bool) -> dict:
    """The measures of one trial from its frame table (see the module doc)."""
    preset = scenario.preset
    axes = "xyz"[: preset.dim]
    t = table["t"].to_numpy()
    dt = preset.dt
    duration = float(t[-1] + dt)
    s = table[[f"s_{c}" for c in axes]].to_numpy()
    a = table[[f"a_{c}" for c in axes]].to_numpy()
    a_h = table[[f"a_h_{c}" for c in axes]].to_numpy()
    theta = np.append(table["theta_star"].to_numpy(), int(np.argmax(final_belief)))
    times = np.append(t, duration)
    wrong = np.flatnonzero(theta != goal)
    t_right = 0.0 if wrong.size == 0 else (math.nan if wrong[-1] == len(theta) - 1 else float(times[wrong[-1] + 1]))
    path = np.vstack([s, final_state])
    lo = np.asarray(preset.workspace_lo) + preset.agent_radius
    hi = np.asarray(preset.workspace_hi) - preset.agent_radius
    return {
        "t_theta_right": t_right,
        "t_observer_80": observer_time(s, a, scenario, goal),
        "control_effort": control_effort(a_h),
        "duration": duration,
        "path_length": float(norm(np.diff(path, axis=0)).sum()),
        "reached": bool(reached),
        "oscillating": bool(np.count_nonzero(np.diff(theta)) > OSCILLATION_CHANGES),
        "hit_wall": bool(np.any(path <= lo + 1e-9) or np.any(path >= hi - 1e-9)),
    }


def observer_time(s: np.ndarray, a: np.ndarray, scenario: Scenario, goal: int) -> float:
    """First time the ideal observer's belief in ``goal`` reaches ``OBSERVER_SURE`` (NaN: never)."""
    preset = scenario.preset
    goals = preset.goals_array()
    model = ideal_observer(preset)
    log_lik = model.log_prob_kernel(a, s, goals, model.log_normaliser_kernel(s, goals))
    o = np.full(len(goals), 1.0 / len(goals))
    moving = norm(a) > 1e-9
    for k in range(len(s)):
        if moving[k]:
            o = update_belief_kernel(o, log_lik[k], preset.belief_floor)
            if o[goal] >= OBSERVER_SURE:
                return float((k + 1) * preset.dt)
    return math.nan


def override_measures(table, scenario, goal, switch_frame, confident, measures, reached) -> dict:
    """Confident-wrong measures: the switch, the override's time and stick travel, the decoy."""
    preset = scenario.preset
    axes = "xyz"[: preset.dim]
    if switch_frame is None:  # timed out before switching: the override never began
        return {"switch_confident": False, "t_switch": math.nan, "t_override": math.nan,
                "effort_override": math.nan, "entered_decoy": False,
                "wrong_at_end": bool(not reached and math.isnan(measures["t_theta_right"]))}
    t_switch = switch_frame * preset.dt
    t_override = max(measures["t_theta_right"] - t_switch, 0.0) if not math.isnan(measures["t_theta_right"]) else math.nan
    end = len(table) if math.isnan(t_override) else switch_frame + int(round(t_override / preset.dt))
    a_h = table[[f"a_h_{c}" for c in axes]].to_numpy()[switch_frame:end]
    s = table[[f"s_{c}" for c in axes]].to_numpy()[switch_frame:]
    goals = preset.goals_array()
    inside = norm(s - goals[scenario.switch.decoy]) < preset.goal_radius
    outside_own = norm(s - goals[goal]) >= preset.goal_radius
    return {"switch_confident": bool(confident), "t_switch": float(t_switch), "t_override": t_override,
            "effort_override": float(norm(a_h).sum() * preset.dt),
            "entered_decoy": bool(np.any(inside & outside_own)),
            "wrong_at_end": bool(not reached and math.isnan(measures["t_theta_right"]))}


def engine_trial(scenario: Scenario, method: str, lam: float, person: Participant, *, trial: int, goal: int) -> dict:
    """``run_trial`` with frames, on the compiled engine (the same numbers: ``tests/sim/test_engine.py``)."""
    fast = Engine(scenario.preset, observer_sure=OBSERVER_SURE, max_changes=OSCILLATION_CHANGES)
    summary, store = fast.trials([(method, lam, person, trial, goal)], switch=scenario.switch, frames=True,
                                 parallel=False)
    columns = frame_columns(scenario.dim, scenario.n_goals)
    frames = pd.DataFrame(store[0, : int(summary[0, 0]), : len(columns)], columns=columns)
    return _engine_row(summary[0], scenario) | {"frames": frames.astype({"theta_star": int})}


def trial_goal(scenario: Scenario, seed: int, participant: int, trial: int) -> int:
    """The seeded true goal of one trial, the same for every method (a paired design)."""
    return int(np.random.default_rng([int(seed), participant, trial]).choice(scenario.targets))


def run_cell(scenario: Scenario, method: str, lam: float, *, participants: int, trials: int, seed: int,
             participant: Callable[[int], Participant] = default_participant, engine: bool | None = None,
             parallel: bool = False) -> pd.DataFrame:
    """Every trial of one scenario × method × λ cell; one row per trial. SYNTHETIC.

    ``engine``: run on the compiled ``lsa.sim.engine`` (same numbers, tested), or the per-step
    kit; None picks the engine whenever it follows the participant model and the preset.
    """
    people = [participant(seed * 1000 + 500 + p) for p in range(int(participants))]
    specs = [(p, k, trial_goal(scenario, seed, p, k)) for p in range(len(people)) for k in range(1, int(trials) + 1)]
    if engine is None:
        engine = all(type(q) in (SimulatedParticipant, BehaviourParticipant) for q in people) and \
            _engine_follows(scenario.preset)
    if engine:
        fast = Engine(scenario.preset, observer_sure=OBSERVER_SURE, max_changes=OSCILLATION_CHANGES)
        summary = fast.trials([(method, lam, people[p], k, g) for p, k, g in specs], switch=scenario.switch,
                              parallel=parallel)
        measures = [_engine_row(row, scenario) for row in summary]
    else:
        measures = [run_trial(scenario, baselines.make(method, scenario.preset, lam), people[p], trial=k, goal=g)
                    for p, k, g in specs]
    rows = [{"scenario": scenario.name, "family": scenario.family, "method": method, "lam": float(lam),
             "participant": f"S{p + 1:02d}", "trial": k, "goal": g, **m} for (p, k, g), m in zip(specs, measures, strict=True)]
    table = pd.DataFrame(rows)
    for name in OVERRIDE_MEASURES:
        if name not in table:
            table[name] = np.nan
    return table.assign(data="synthetic")


def _engine_follows(preset) -> bool:
    try:
        check_preset(preset)
    except ValueError:
        return False
    return True


def _engine_row(row: np.ndarray, scenario: Scenario) -> dict:
    """An engine summary row as ``run_trial``'s measures."""
    r = dict(zip(SUMMARY, row[: len(SUMMARY)].tolist(), strict=True))
    out = {m: r[m] for m in MEASURES}
    for flag in ("reached", "oscillating", "hit_wall"):
        out[flag] = bool(out[flag])
    if scenario.switch is not None:
        switched = r["switch_frame"] >= 0
        out.update(switch_confident=bool(r["switch_confident"]) and switched,
                   t_switch=r["switch_frame"] * scenario.preset.dt if switched else math.nan,
                   t_override=r["t_override"], effort_override=r["effort_override"],
                   entered_decoy=bool(r["entered_decoy"]), wrong_at_end=bool(r["wrong_at_end"]))
    return out


def cells(scenario_list: Iterable[Scenario], methods: Iterable[str], lams: Iterable[float]) -> list[tuple]:
    """The grid's cells in order; a method that ignores λ runs once, at the first λ."""
    lams = [float(x) for x in lams]
    out = []
    for sc in scenario_list:
        for method in methods:
            uses = baselines.make(method, sc.preset, 0.0).uses_lambda
            out += [(sc, method, lam) for lam in (lams if uses else lams[:1])]
    return out


def suite(scenario_list: Iterable[Scenario] | None = None, methods: Iterable[str] = baselines.METHODS,
          lams: Iterable[float] = (0.0, 5.0, 10.0), *, participants: int = 20, trials: int = 15, seed: int = 2026,
          participant: Callable[[int], Participant] = default_participant, address: str | None = None,
          workers: int | None = None, progress: bool = True) -> pd.DataFrame:
    """Run every cell; one row per trial, in grid order. SYNTHETIC (column ``data``).

    ``scenario_list`` defaults to one scenario per family (``scenarios.representative``);
    ``address`` sends the cells to a Dask scheduler, else local processes (``workers``; 0: in this
    process, which saves the processes' start-up on small grids).
    """
    from lsa.sim.sweep import run_tasks

    grid = cells(scenario_list or scenarios.representative(), methods, lams)
    settings = {"participants": participants, "trials": trials, "seed": seed, "participant": participant}
    tasks = [((sc, method, lam), settings) for sc, method, lam in grid]
    parts = run_tasks(run_cell, tasks, address=address, workers=workers, progress=progress, desc="suite cells")
    return pd.concat(parts, ignore_index=True)


def summarise(table: pd.DataFrame) -> pd.DataFrame:
    """Per scenario × method × λ: the mean of each measure over trials (failures as rates)."""
    keys = ["family", "scenario", "method", "lam"]
    present = [m for m in MEASURES + OVERRIDE_MEASURES if m in table and table[m].notna().any()]
    numeric = table[keys + present].copy()
    for m in present:
        numeric[m] = numeric[m].astype(float)
    out = numeric.groupby(keys, sort=False).mean().reset_index()
    return out.assign(n_trials=table.groupby(keys, sort=False).size().to_numpy(), data="synthetic")
