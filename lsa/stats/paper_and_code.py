"""Notebook 09's measurements: the paper's equations against the authors' code, one option at a time.

Everything here runs the kit's own functions; the notebook narrates the results.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from lsa.core.assist import SharedAutonomy
from lsa.core.model import norm
from lsa.core.presets import AUTHORS_CR5, StudyPreset
from lsa.stats import figures, replay

# Each option of the authors' CR5 code, and the value the PAPER presets give it.
OPTIONS = {
    "normaliser": "actions", "reward_horizon": None, "update_order": "act-then-update",
    "candidates": "cone", "belief_floor": 1e-6, "q_horizon": 1 / 30, "legibility_horizon": 1 / 30,
}


def one_option_at_a_time(trials: pd.DataFrame, frames: pd.DataFrame, tol: float = 1e-6) -> pd.DataFrame:
    """Replay the logs through AUTHORS_CR5 with one option switched to the paper's value.

    Returns one row per option: the share of frames whose belief, β or robot action moved by more
    than ``tol`` (mm/s for actions), over all trials and over the λ = 1 trials.
    """
    rows = []
    for option, value in OPTIONS.items():
        system = replay.at_geometry(AUTHORS_CR5.replace(**{option: value}))
        moved = {"belief": 0, "beta": 0, "a_r": 0}
        moved_leg, frames_leg, total = 0, 0, 0
        for (pid, rnd), part in frames.groupby(["participant", "trial"], sort=False):
            lam = float(trials[(trials.participant == pid) & (trials.trial == rnd)].lam.iloc[0])
            got = replay.replay_trial(part, system, lam)
            d_belief = np.abs(got[["belief_0", "belief_1"]].to_numpy() - part[["belief_0", "belief_1"]].to_numpy()).max(axis=1)
            d_beta = np.abs(got.beta.to_numpy() - part.beta.to_numpy())
            d_ar = norm(got[["a_r_x", "a_r_y", "a_r_z"]].to_numpy() - part[["a_r_x", "a_r_y", "a_r_z"]].to_numpy())
            moved["belief"] += int((d_belief > tol).sum())
            moved["beta"] += int((d_beta > tol).sum())
            moved["a_r"] += int((d_ar > tol).sum())
            total += len(part)
            if lam > 0:
                moved_leg += int((d_ar > tol).sum())
                frames_leg += len(part)
        rows.append({"option": option, "paper value": value, "belief moved": moved["belief"] / total,
                     "beta moved": moved["beta"] / total, "robot action moved": moved["a_r"] / total,
                     "robot action moved (λ = 1)": moved_leg / frames_leg})
    return pd.DataFrame(rows)


def option_traces(part: pd.DataFrame, lam: float, options=("update_order", "normaliser", "candidates")):
    """One logged trial: belief, β and the robot action's heading, logged and with one option switched."""
    fig, axes = plt.subplots(3, 1, figsize=(9, 7.5), sharex=True, constrained_layout=True)
    t = part.t.to_numpy()
    variants = {"logged (the robot that ran)": part}
    for option in options:
        variants[f"{option} = {OPTIONS[option]!r}"] = replay.replay_trial(
            part, replay.at_geometry(AUTHORS_CR5.replace(**{option: OPTIONS[option]})), lam)
    for k, (label, v) in enumerate(variants.items()):
        style = {"lw": 2.5, "color": "black"} if k == 0 else {"lw": 1.3}
        axes[0].plot(t, v.belief_1.to_numpy(), label=label, **style)
        axes[1].plot(t, v.beta.to_numpy(), **style)
        heading = np.degrees(np.arctan2(v.a_r_y.to_numpy(), v.a_r_x.to_numpy()))
        axes[2].plot(t, heading, **style)
    axes[0].set_ylabel("belief in Goal 1")
    axes[1].set_ylabel("user authority β")
    axes[2].set_ylabel("robot action heading (°, xy)")
    axes[2].set_xlabel("time in trial (s)")
    axes[0].legend(fontsize=8, loc="lower right")
    return fig


def time_to_confidence(preset: StudyPreset, hz: float, goal: int = 1, level: float = 0.9) -> float:
    """Seconds until a full-speed push at ``goal`` from the start makes the belief reach ``level``.

    The loop runs at ``hz`` (the preset's dt set to 1/hz); the tool moves straight at vmax.
    """
    system = SharedAutonomy.from_preset(preset.replace(dt=1.0 / hz), lam=0.0)
    s, target = preset.start_array(), preset.goals_array()[goal]
    direction = (target - s) / np.linalg.norm(target - s)
    for frame in range(1, 100_000):
        system.step(s, preset.vmax * direction)
        if system.belief[goal] >= level:
            return frame / hz
        s = s + direction * preset.vmax / hz
    raise RuntimeError(f"belief never reached {level} at {hz} Hz")


def path_figure(paths: dict, preset: StudyPreset):
    """Legible paths of several presets side by side, on the 2D layout."""
    fig, axes = plt.subplots(1, len(paths), figsize=(4.2 * len(paths), 3.6), sharey=True, constrained_layout=True)
    goals = preset.goals_array()
    for ax, (label, runs) in zip(np.atleast_1d(axes), paths.items(), strict=True):
        for lam, path in runs.items():
            ax.plot(path[:, 0], path[:, 1], color=figures.CONDITION_COLOURS[lam], lw=1.8, label=f"λ = {lam:g}")
        for g, colour in zip(goals, ("#d1495b", "#30638e"), strict=True):
            ax.add_patch(plt.Circle(g, preset.goal_radius, fill=False, color=colour, lw=1.5))
        ax.plot(*preset.start, "ko", ms=4)
        ax.set_title(label, fontsize=10)
        ax.set_xlim(80, 720)
        ax.set_ylim(480, 220)  # screen coordinates: y grows downward
        ax.set_aspect("equal")
        ax.set_xlabel("x (px)")
    np.atleast_1d(axes)[0].set_ylabel("y (px)")
    np.atleast_1d(axes)[0].legend(fontsize=8, loc="lower left")
    return fig


def legibility_along(path: np.ndarray, preset: StudyPreset, lam: float, goal: int) -> pd.DataFrame:
    """L of the chosen action and how far it turns from the goal direction, along a path, by distance."""
    system = SharedAutonomy.from_preset(preset, lam)
    system.reset(belief=np.eye(len(preset.goals))[goal] * 0.98 + 0.01)
    rows = []
    target = preset.goals_array()[goal]
    for s in path[:-1]:
        ev = system.policy.evaluate(s, system.goals, system.belief)
        to_goal = target - s
        cos = ev.action @ to_goal / (norm(ev.action) * norm(to_goal))
        rows.append({"distance": float(norm(to_goal)), "legibility": float(ev.legibility[ev.best]),
                     "turn_deg": float(np.degrees(np.arccos(np.clip(cos, -1, 1))))})
    return pd.DataFrame(rows)
