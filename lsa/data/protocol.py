"""The study protocols (§IV-A, §V-A) as data, and what a stand-in participant must do.

The trial order is the part of a study every layer needs: the session runs it live,
the batched engine simulates it, the analysis reads it back from the logs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core.presets import PAPER_2D, PAPER_CR5, StudyPreset

COHORT_SIZES = {"plane": 20, "cr5": 15}  # participants in the paper's studies: §IV-A and §V-A

# How each goal looks in the study apps, for every instruction that names one: the 2D view labels its circles,
# the CR5 camera shows two boxes (colours: ``lsa.sim.worlds.arm.STUDY_GOAL_COLOURS``; Goal 0 is on the left).
GOAL_DESCRIPTIONS = {"plane": ("the upper circle", "the lower circle"),
                     "cr5": ("the orange box on the left", "the blue box on the right")}


def goal_name(study: str, goal: int) -> str:
    """A goal as the participant is told it: "Goal 0, the orange box on the left"."""
    described = GOAL_DESCRIPTIONS.get(study, ())
    return f"Goal {goal}, {described[goal]}" if goal < len(described) else f"Goal {goal}"


@dataclass(frozen=True)
class TrialSpec:
    """One trial of a protocol: its phase, λ, true goal, and what to ask."""

    trial: int  # 1-based index within the participant's session
    phase: int
    lam: float
    goal: int
    pause: bool  # midpoint questions at 50 % progress (plane Phase 1)
    rate: bool  # 1-10 ratings after the trial


def plane_protocol(seed: int, preset: StudyPreset = PAPER_2D, per_condition: int = 5) -> list[TrialSpec]:
    """§IV-A. Phase 1: ``per_condition`` trials per λ in a seeded random order, with a random
    goal each, pausing at 50 %. Phase 2: one trial per λ in sequence, then ratings."""
    rng = np.random.default_rng(seed)
    lams = np.repeat(preset.lambdas, per_condition)
    rng.shuffle(lams)
    n_goals = len(preset.goals)
    specs = [TrialSpec(i + 1, 1, float(lam), int(rng.integers(n_goals)), True, False) for i, lam in enumerate(lams)]
    specs += [TrialSpec(len(specs) + k + 1, 2, float(lam), int(rng.integers(n_goals)), False, True)
              for k, lam in enumerate(preset.lambdas)]
    return specs


def cr5_protocol(seed: int, preset: StudyPreset = PAPER_CR5, per_condition: int = 5) -> list[TrialSpec]:
    """§V-A: ``per_condition`` trials per λ, seeded random order and goals, no pause
    (stopping the arm mid-motion would be unsafe), ratings after every trial."""
    rng = np.random.default_rng(seed)
    lams = np.repeat(preset.lambdas, per_condition)
    rng.shuffle(lams)
    return [TrialSpec(i + 1, 1, float(lam), int(rng.integers(len(preset.goals))), False, True)
            for i, lam in enumerate(lams)]


class Participant:
    """What a stand-in participant does: the stick, the two answers, the ratings.

    Each method is given the running ``lsa.sim.trial.Trial`` (its state, last step, goals).
    """

    synthetic = True

    def begin(self, session, trial) -> None:
        """Called when a trial starts (it knows its true goal, as a person would)."""

    def stick(self, trial) -> np.ndarray:
        raise NotImplementedError

    def answer(self, trial) -> tuple[bool, int]:
        raise NotImplementedError

    def rate(self, trial) -> tuple[int, int]:
        raise NotImplementedError

    def frame_columns(self) -> dict[str, list]:
        """Extra per-frame columns for the log (a simulated participant's mode, say)."""
        return {}
