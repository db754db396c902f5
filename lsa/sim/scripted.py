"""Scripted users and the path measures that compare presets: what λ does to a trial.

Two fixed scripts, not models of people: push straight at the true goal
throughout, or push until halfway (1 − d/d₀ = 0.5) and then let go. Run in the
kinematic world, each trial gives its duration, the largest distance from the
start–goal line and the overshoot past the goal along that line.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from lsa.core.assist import SharedAutonomy
from lsa.core.presets import StudyPreset, length_factor
from lsa.sim.trial import Trial
from lsa.sim.worlds import KinematicWorld

USERS = ("push", "release")


def scripted_trial(preset: StudyPreset, lam: float, goal: int, user: str) -> tuple[Trial, np.ndarray]:
    """One trial of a scripted user; returns the trial and its path (positions, start included)."""
    if user not in USERS:
        raise ValueError(f"user must be one of {USERS}, got {user!r}")
    trial = Trial(KinematicWorld(preset), SharedAutonomy.from_preset(preset, lam), true_goal=goal, seed=0)
    path = [trial.state.copy()]
    while not trial.done:
        pushing = user == "push" or trial.progress < 0.5
        trial.step(preset.vmax * trial.direction_to_goal() if pushing else np.zeros(preset.dim))
        path.append(trial.state.copy())
    return trial, np.array(path)


def path_measures(preset: StudyPreset, path: np.ndarray, goal: int, unit: str | None = None) -> dict:
    """Largest distance from the start–goal line and overshoot past the goal, in ``unit``."""
    start, target = path[0], preset.goals_array()[goal]
    along = (target - start) / np.linalg.norm(target - start)
    rel = path - start
    k = length_factor(preset.length_unit, unit or preset.length_unit)
    off_line = np.linalg.norm(rel - np.outer(rel @ along, along), axis=1).max()
    overshoot = max(0.0, float((rel @ along).max() - np.linalg.norm(target - start)))
    return {"off_line": k * float(off_line), "overshoot": k * overshoot}


def lambda_table(preset: StudyPreset, lams=None, unit: str | None = None) -> pd.DataFrame:
    """Per scripted user, goal and λ > 0: duration ratio to λ = 0, off-line distance, overshoot."""
    lams = [lam for lam in (preset.lambdas if lams is None else lams) if lam > 0]
    rows = []
    for user in USERS:
        for goal in range(len(preset.goals)):
            base = scripted_trial(preset, 0.0, goal, user)[0].time
            for lam in lams:
                trial, path = scripted_trial(preset, lam, goal, user)
                rows.append({"preset": preset.name, "user": user, "goal": goal, "lam": lam,
                             "duration_ratio": trial.time / base, "reached": trial.reached,
                             **path_measures(preset, path, goal, unit)})
    return pd.DataFrame(rows)
