"""One trial of shared control: a world, the shared-autonomy system and the frame log.

``Trial.step(a_h)`` runs exactly one control period, so the same object serves
a headless loop (``run``), a simulated participant and the live 30 Hz loop of
the notebooks, which calls it from an asyncio task.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pandas as pd

from lsa.core.assist import SharedAutonomy, StepRecord
from lsa.core.measures import control_effort
from lsa.core.model import norm
from lsa.data.logs import frame_columns
from lsa.sim.worlds.base import World


class Trial:
    """A trial toward ``true_goal``; frames record the state each decision was made in."""

    def __init__(self, world: World, system: SharedAutonomy, *, true_goal: int, seed: int | None = None):
        n_goals = len(system.goals)
        if not (0 <= int(true_goal) < n_goals):
            raise ValueError(f"true_goal must be in 0..{n_goals - 1}, got {true_goal!r}")
        self.world, self.system, self.true_goal, self.seed = world, system, int(true_goal), seed
        self.state = world.reset(seed=seed)
        system.reset()
        self.start_distance = float(norm(system.goals[self.true_goal] - self.state))
        self.last: StepRecord | None = None
        self._rows: list[np.ndarray] = []
        # the authors' code keeps everything still until the user's first input (preset.wait_for_input)
        self.started = not world.preset.wait_for_input

    @property
    def reached(self) -> bool:
        """The true goal's region holds the state (other goals' regions do not end a trial)."""
        return self.true_goal in self.world.inside_goals

    @property
    def done(self) -> bool:
        return self.reached or self.world.timed_out

    @property
    def time(self) -> float:
        return self.world.time

    @property
    def progress(self) -> float:
        """1 − d/d₀ toward the true goal (§IV-A's pause comes at 0.5)."""
        d = float(norm(self.system.goals[self.true_goal] - self.state))
        return 1.0 - d / self.start_distance if self.start_distance > 0 else 1.0

    def direction_to(self, goal: int) -> np.ndarray:
        """Unit vector from the current state toward goal ``goal`` (any fixed one on the goal)."""
        return unit(self.system.goals[goal] - self.state)

    def direction_to_goal(self) -> np.ndarray:
        """Unit vector from the current state toward the true goal."""
        return self.direction_to(self.true_goal)

    def step(self, a_h, lateness: float = 0.0) -> StepRecord:
        """One control period: decide in the current state, fuse, move the world.

        ``lateness`` (s) is how late the frame started; it is logged but never
        changes the simulated Δt.
        """
        if self.done:
            raise RuntimeError("the trial is over; start a new Trial")
        rec = self.system.step(self.state, a_h)
        self.started = self.started or rec.updated
        executed = rec.action if self.started else np.zeros_like(rec.action)
        self._rows.append(np.concatenate([
            [self.world.time, lateness], self.state, rec.a_h, rec.a_r, executed, rec.belief,
            [rec.theta_star, rec.beta, rec.legibility]]))
        self.state = self.world.step(executed)
        self.last = rec
        return rec

    def frames(self) -> pd.DataFrame:
        cols = frame_columns(self.world.preset.dim, len(self.system.goals))
        frame = pd.DataFrame(np.array(self._rows).reshape(-1, len(cols)), columns=cols)
        return frame.astype({"theta_star": int})

    def summary(self) -> dict:
        """Duration, Eq. 14 effort and the goal reached, for the trial record."""
        frames = self.frames()
        a_h = frames[[c for c in frames.columns if c.startswith("a_h_")]].to_numpy()
        return {"duration": self.world.time, "reached_goal": self.true_goal if self.reached else None,
                "control_effort": control_effort(a_h) if len(a_h) else float("nan")}


def run(trial: Trial, user: Callable[[Trial], np.ndarray]) -> Trial:
    """Step the trial with ``user(trial) -> a_h`` until it ends."""
    while not trial.done:
        trial.step(user(trial))
    return trial


def straight_user(speed: float | None = None) -> Callable[[Trial], np.ndarray]:
    """A scripted user pushing straight at the true goal at ``speed`` (default vmax)."""
    def push(trial: Trial) -> np.ndarray:
        return (trial.world.preset.vmax if speed is None else speed) * trial.direction_to_goal()
    return push


def unit(v: np.ndarray) -> np.ndarray:
    """``v`` scaled to length 1 (a zero vector stays zero)."""
    return v / max(float(norm(v)), 1e-12)
