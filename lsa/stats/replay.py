"""Replay logged trials through a preset: what would this system have done, frame by frame?

Every logged CR5 frame holds the position the robot decided in and the stick
input it read. Feeding those two through ``SharedAutonomy.from_preset(preset, λ)``
gives the belief, β, robot action and combined action that preset computes; the
differences from the logged values say how close the preset is to the robot
that ran the study. ``AUTHORS_CR5`` reproduces all 28,044 published frames to
rounding; ``PAPER_CR5`` shows how far the paper's equations are from them.

The replay runs at the geometry of the logs (the authors' goals and workspace
box), converted to the preset's length unit; only the equations and their
options come from the preset.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from lsa.core.assist import SharedAutonomy
from lsa.core.presets import AUTHORS_CR5, PRESETS, StudyPreset, length_factor

COLUMNS = ["participant", "round", "lam", "frames", "belief_err", "beta_err", "a_r_err", "action_err"]
GEOMETRY = ("workspace_lo", "workspace_hi", "goals", "start")


def preset_named(name: str) -> StudyPreset:
    """A preset by its name (``paper_2d``, ``paper_cr5``, ``authors_2d``, ``authors_cr5``)."""
    key = name.replace("-", "_").lower()
    if key not in PRESETS:
        raise ValueError(f"unknown preset {name!r}; choose one of {sorted(PRESETS)}")
    return PRESETS[key]


def at_geometry(preset: StudyPreset, geometry: StudyPreset = AUTHORS_CR5) -> StudyPreset:
    """``preset``'s equations at ``geometry``'s goals, box and start, in ``preset``'s unit."""
    k = length_factor(geometry.length_unit, preset.length_unit)
    source = f"{geometry.name}'s geometry, converted to {preset.length_unit}"
    return preset.replace(**{name: (_scaled(getattr(geometry, name), k), source) for name in GEOMETRY})


def _scaled(value, k: float):
    """A length, or a (nested) tuple of them, times ``k``."""
    return tuple(_scaled(v, k) for v in value) if isinstance(value, tuple) else float(value) * k


def replay_trial(frames: pd.DataFrame, preset: StudyPreset, lam: float) -> pd.DataFrame:
    """Step one trial's logged (s, a_H) through ``preset``; per frame, what it computes.

    ``frames`` are in ``preset``'s length unit, with the columns of a kit frame table
    (``s_*``, ``a_h_*``; two goals' ``belief_*``). Returns columns ``belief_0..``,
    ``beta``, ``a_r_*``, ``a_*`` as the preset computes them.
    """
    axes = "xyz"[: preset.dim]
    s = frames[[f"s_{a}" for a in axes]].to_numpy()
    a_h = frames[[f"a_h_{a}" for a in axes]].to_numpy()
    system = SharedAutonomy.from_preset(preset, lam)
    rows = []
    for state, stick in zip(s, a_h, strict=True):
        rec = system.step(state, stick)
        rows.append(np.concatenate([rec.belief, [rec.beta], rec.a_r, rec.action]))
    n_goals = len(preset.goals)
    columns = ([f"belief_{g}" for g in range(n_goals)] + ["beta"] + [f"a_r_{a}" for a in axes]
               + [f"a_{a}" for a in axes])
    return pd.DataFrame(np.array(rows).reshape(-1, len(columns)), columns=columns, index=frames.index)


def replay(trials: pd.DataFrame, frames: pd.DataFrame, preset: StudyPreset) -> pd.DataFrame:
    """Replay every logged trial through ``preset`` at the logs' geometry.

    Parameters
    ----------
    trials, frames : DataFrame
        The kit's tables of a CR5 study (``lsa.data.paperdata.read_cr5_study``).
    preset : StudyPreset
        The equations and options to replay with.

    Returns
    -------
    DataFrame
        One row per trial: ``participant, round, lam, frames`` and the largest absolute
        difference over its frames of the belief, β, and (vector norms, in the logs'
        own unit, mm/s) the robot and combined actions.
    """
    system = at_geometry(preset)
    to_log_unit = length_factor(system.length_unit, AUTHORS_CR5.length_unit)
    out = []
    for (pid, rnd), part in frames.groupby(["participant", "trial"], sort=False):
        trial = trials[(trials.participant == pid) & (trials.trial == rnd)].iloc[0]
        logged = _in_unit(part, trial.length_unit, system.length_unit)  # exact when already in that unit
        got = replay_trial(logged, system, float(trial.lam))
        axes = "xyz"[: system.dim]
        beliefs = [c for c in got.columns if c.startswith("belief_")]
        out.append({
            "participant": pid, "round": int(rnd), "lam": float(trial.lam), "frames": len(part),
            "belief_err": float(np.abs(got[beliefs].to_numpy() - logged[beliefs].to_numpy()).max()),
            "beta_err": float(np.abs(got.beta.to_numpy() - logged.beta.to_numpy()).max()),
            "a_r_err": to_log_unit * _vector_err(got, logged, [f"a_r_{a}" for a in axes]),
            "action_err": to_log_unit * _vector_err(got, logged, [f"a_{a}" for a in axes]),
        })
    return pd.DataFrame(out, columns=COLUMNS)


def summary(table: pd.DataFrame, preset_name: str) -> str:
    """A few lines: how many trials and frames, the largest errors, the share of trials off."""
    worst = table[["belief_err", "beta_err", "a_r_err", "action_err"]].max()
    off = (table[["belief_err", "beta_err", "a_r_err", "action_err"]] > 1e-9).any(axis=1)
    return (f"replayed {len(table)} trials ({int(table.frames.sum())} frames) through {preset_name}\n"
            f"largest differences: belief {worst.belief_err:.3g}, beta {worst.beta_err:.3g}, "
            f"robot action {worst.a_r_err:.3g} mm/s, combined action {worst.action_err:.3g} mm/s\n"
            f"trials off by more than 1e-9: {int(off.sum())} of {len(table)}")


def _in_unit(frames: pd.DataFrame, from_unit: str, to_unit: str) -> pd.DataFrame:
    k = length_factor(from_unit, to_unit)
    lengths = [c for c in frames.columns if c.split("_")[0] in ("s", "a") and c[-2:] in ("_x", "_y", "_z")]
    out = frames.copy()
    out[lengths] = out[lengths] * k
    return out


def _vector_err(got: pd.DataFrame, logged: pd.DataFrame, cols: list[str]) -> float:
    return float(np.linalg.norm(got[cols].to_numpy() - logged[cols].to_numpy(), axis=1).max())
