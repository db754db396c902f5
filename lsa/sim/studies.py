"""Whole synthetic studies on the compiled engine: the §IV-A plane study and the §V-A CR5 study.

The participants, seeds and protocol are those of ``make data`` (``lsa.study.synthetic``):
participant k gets session seed ``seed·1000 + k`` and participant seed
``seed·1000 + 500 + k``. Only the world differs: the engine's is ``KinematicWorld``'s box
clip, where ``make data`` runs pymunk's ``PlaneWorld`` (whose walls stop the agent by
contact) and pybullet's ``ArmWorld`` (whose tool tracks the commanded path within a
millimetre). In free space the 2D worlds agree to rounding (``tests/sim/test_studies.py``);
``agreement`` measures how far a logged cohort is from its engine twin.

Used by the what-if apps (notebook 07), ``lsa.sim.sweep``, the fitted participants and
``make data``'s check. Everything here is SYNTHETIC, never the paper's data.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from lsa.core.presets import PAPER_2D, PAPER_CR5, StudyPreset
from lsa.data import __version__
from lsa.data.logs import coerce_trials, frame_columns
from lsa.data.protocol import COHORT_SIZES, cr5_protocol, plane_protocol
from lsa.data.schema import TRIAL_FIELDS
from lsa.sim.behaviour import BehaviourParams, make_participant
from lsa.sim.engine import PROTOCOL, SUMMARY, Engine
from lsa.sim.participants import MODES, ParticipantParams

SOURCE = f"lsa {__version__} batched engine, simulated participant (synthetic)"
STUDIES = {"plane": (PAPER_2D, plane_protocol), "cr5": (PAPER_CR5, cr5_protocol)}
NO_GOAL = -1


@dataclass(frozen=True)
class CohortRun:
    """A synthetic study run on the engine. SYNTHETIC, never the paper's data.

    ``trials`` is a kit trial table (``lsa.data.schema.TRIAL_FIELDS``, ``synthetic`` true), so
    ``lsa.stats.analysis`` reads it as it reads logs; ``frames`` (if asked for) has the
    columns of a logged frame table plus ``participant`` and ``trial``.
    """

    trials: pd.DataFrame
    frames: pd.DataFrame | None


def simulate_study(study: str, preset: StudyPreset | None = None, *, participants: int | None = None,
                   seed: int = 2026, params: ParticipantParams | BehaviourParams | Sequence | None = None,
                   perception: ParticipantParams | None = None, per_condition: int = 5, phases=(1, 2),
                   normaliser: str = "auto", frames: bool = False, parallel: bool = True) -> CohortRun:
    """Simulate study ``study`` ("plane" or "cr5") with ``participants`` simulated participants, all at once.

    Parameters
    ----------
    study : {"plane", "cr5"}
        The protocol (``lsa.data.protocol``): plane's two phases with midpoint questions, or CR5's
        ratings after every trial.
    preset : StudyPreset
        Defaults to the study's (``PAPER_2D``, ``PAPER_CR5``); vary it with ``preset.replace(...)``.
    participants, seed, per_condition : int
        Cohort size (default: the paper's, 20 and 15), base seed, trials per λ.
    params : ParticipantParams, BehaviourParams, or a sequence of them
        The simulated participants' parameters (default: ``ParticipantParams()``): one for everyone, or one per
        participant (``lsa.sim.population.draw_participants``), so that the cohort's people differ. A
        ``BehaviourParams`` participant is a ``lsa.sim.behaviour.BehaviourParticipant``.
    perception : ParticipantParams
        What ``BehaviourParams`` participants see, answer and rate with (their observer, delay and answer
        threshold; default ``HAND_SET``). Ignored for ``ParticipantParams`` participants.
    phases : tuple of int
        Protocol phases to run (plane: 1, midpoint questions; 2, ratings).
    normaliser : {"auto", "table", "exact"}
        log Z of Eq. 4 (``lsa.sim.engine.Engine``).
    frames : bool
        Also return every frame (memory: about 200 bytes per frame).
    parallel : bool
        Spread the trials over all cores (False: one thread, for sweep workers).

    Examples
    --------
    >>> from lsa.sim.studies import simulate_study
    >>> run = simulate_study("cr5", participants=2)
    >>> run.trials.groupby("lam").size().to_dict()
    {0.0: 10, 1.0: 10}
    """
    if study not in STUDIES:
        raise ValueError(f"study must be one of {sorted(STUDIES)}, got {study!r}")
    default_preset, protocol = STUDIES[study]
    preset = default_preset if preset is None else preset
    participants = COHORT_SIZES[study] if participants is None else participants
    if int(participants) < 1:
        raise ValueError(f"participants must be >= 1, got {participants!r}")
    if not phases or set(phases) - {1, 2}:
        raise ValueError(f"phases must be a non-empty subset of (1, 2), got {phases!r}")
    fast = Engine(preset, normaliser)
    params = params or ParticipantParams()
    own = list(params) if isinstance(params, Sequence) else [params] * int(participants)
    if len(own) != int(participants):
        raise ValueError(f"params: {len(own)} given for {int(participants)} participants (one each, or one for all)")
    people, specs = [], []
    for k in range(int(participants)):
        person = make_participant(seed * 1000 + 500 + k, own[k], perception)
        session_seed = seed * 1000 + k
        for spec in protocol(session_seed, preset, per_condition=per_condition):
            if spec.phase in phases:
                people.append((f"S{k + 1:02d}", person, session_seed))
                specs.append(spec)
    summary, store = _batches(fast, [("paper", sp.lam, person, sp.trial, sp.goal)
                                     for (_, person, _), sp in zip(people, specs, strict=True)],
                              [sp.pause for sp in specs], frames, parallel)
    rows = [_record(study, pid, person, session_seed, spec, summary[i], preset.length_unit)
            for i, ((pid, person, session_seed), spec) in enumerate(zip(people, specs, strict=True))]
    trials = coerce_trials(pd.DataFrame(rows)[list(TRIAL_FIELDS)],
                           [f"batched {r['participant']} trial {r['trial']}" for r in rows])
    return CohortRun(trials, _frame_table(store, summary, preset, rows) if frames else None)


def _batches(fast: Engine, rows: list, pauses: list, frames: bool, parallel: bool):
    """``fast.trials`` of ``rows`` in one batch per ``ParticipantParams`` (the engine's one observer per batch),
    put back in the rows' order: (summary, frame store or None)."""
    groups: dict = {}
    for i, row in enumerate(rows):
        groups.setdefault(row[2].params, []).append(i)
    summary, store = None, None
    for index in groups.values():
        out = fast.trials([rows[i] for i in index], pauses=[pauses[i] for i in index], frames=frames,
                          parallel=parallel)
        part, part_store = out if frames else (out, None)
        if summary is None:
            summary = np.empty((len(rows), part.shape[1]))
            store = np.empty((len(rows), *part_store.shape[1:])) if frames else None
        summary[index] = part
        if frames:
            store[index] = part_store
    return summary, store


def simulate_plane_study(preset: StudyPreset = PAPER_2D, **options) -> CohortRun:
    """The §IV-A study on the engine (``simulate_study("plane", ...)``).

    >>> simulate_plane_study(participants=2, phases=(1,)).trials.groupby("lam").size().to_dict()
    {0.0: 10, 5.0: 10, 10.0: 10}
    """
    return simulate_study("plane", preset, **options)


def simulate_cr5_study(preset: StudyPreset = PAPER_CR5, **options) -> CohortRun:
    """The §V-A study on the engine (``simulate_study("cr5", ...)``)."""
    return simulate_study("cr5", preset, **options)


def _record(study, pid, person, session_seed, spec, row, length_unit) -> dict:
    r = dict(zip(SUMMARY + PROTOCOL, row.tolist(), strict=True))
    frames = r["frames"]
    ratings = {"intuitiveness": None, "collaboration": None}
    if spec.rate:  # from the participant's stream of this trial, as in run_session
        e = {"clarity": r["frames_sure"] / frames, "correcting": r["frames_correcting"] / frames,
             "pushing": r["frames_pushing"] / frames}
        ratings["intuitiveness"], ratings["collaboration"] = person.rate_experience(e, spec.trial)
    asked = spec.pause and r["robot_goal_at_pause"] != NO_GOAL
    return {"study": study, "participant": pid, "phase": spec.phase, "trial": spec.trial, "lam": spec.lam,
            "true_goal": spec.goal, "reached_goal": int(spec.goal) if r["reached"] else None,
            "duration": r["duration"], "control_effort": r["control_effort"],
            "understood": bool(r["understood"]) if asked else None,
            "inferred_goal_answer": int(r["inferred_goal"]) if asked else None,
            "robot_goal_at_pause": int(r["robot_goal_at_pause"]) if asked else None, **ratings,
            "length_unit": length_unit, "seed": session_seed * 1000 + spec.trial, "synthetic": True,
            "source": SOURCE}


def _frame_table(store, summary, preset, rows) -> pd.DataFrame:
    n_goals = len(preset.goals)
    columns = frame_columns(preset.dim, n_goals) + ["sim_mode"] + [f"sim_observer_{g}" for g in range(n_goals)]
    parts = []
    for i, row in enumerate(rows):
        part = pd.DataFrame(store[i, : int(summary[i, 0])], columns=columns)
        part["theta_star"] = part["theta_star"].astype(int)
        part["sim_mode"] = np.asarray(MODES)[part["sim_mode"].to_numpy(int)]
        part.insert(0, "trial", row["trial"])
        part.insert(0, "participant", row["participant"])
        parts.append(part)
    return pd.concat(parts, ignore_index=True)


OUTCOMES = ("reached_goal", "understood", "inferred_goal_answer", "robot_goal_at_pause", "intuitiveness",
            "collaboration")
# How close a logged cohort must stay to its engine twin (``make data`` checks it), and why that close.
TOLERANCES = {
    "plane": (1e-9, "pymunk moves the agent exactly as the kinematic world does away from the walls"),
    "cr5": (5e-3, "pybullet's tool tracks the commanded path within 0.6 mm a period (tests/sim/test_arm.py), and the "
                  "participant reacts to the motion it sees, so lags of a period or two compound; 5 mm is a quarter "
                  "of the goal radius"),
}


@dataclass(frozen=True)
class Agreement:
    """How far a logged synthetic cohort is from its engine twin (same participants, seeds and protocol).

    Frames are compared while the logged state is in free space: each trial's frames before its state
    first touches the workspace box, where the worlds' walls could act differently.
    """

    study: str
    unit: str
    trials: int
    same_goal: int  # trials ending at the same goal (or both at none)
    same_answers: int  # trials with the same answers and ratings too
    frames: int  # free-space frames compared
    trial_gaps: np.ndarray  # per trial, the largest ‖s_logged − s_engine‖ over those frames, in ``unit``
    largest_duration_gap: float  # s

    @property
    def within(self) -> int:
        """Trials whose largest state gap is within the study's tolerance (``TOLERANCES``)."""
        return int(np.sum(self.trial_gaps <= TOLERANCES[self.study][0]))

    def holds(self) -> bool:
        """Every trial ends at the same goal, and 90 % of trials stay within the tolerance."""
        return self.same_goal == self.trials and self.within >= 0.9 * self.trials

    def line(self) -> str:
        g = self.trial_gaps
        return (f"{self.study}: engine vs logged cohort, {self.trials} trials: same goal in {self.same_goal}, same "
                f"answers and ratings in {self.same_answers}; over {self.frames} free-space frames the state differs "
                f"by median {np.median(g):.2g}, 90th percentile {np.percentile(g, 90):.2g}, largest {g.max():.2g} "
                f"{self.unit} per trial ({self.within} trials within {TOLERANCES[self.study][0]:g} {self.unit}); "
                f"durations by at most {self.largest_duration_gap:.2g} s")


def agreement(study: str, trials: pd.DataFrame, frames: pd.DataFrame, *, seed: int = 2026,
              preset: StudyPreset | None = None) -> Agreement:
    """Compare a logged cohort (``make data``: pymunk's or pybullet's world) with the same cohort on the
    engine; ``trials`` and ``frames`` as ``lsa.data.logs.load_trials`` / ``load_frames`` read them."""
    preset = STUDIES[study][0] if preset is None else preset
    ids = sorted(trials.participant.unique())
    if ids != [f"S{k + 1:02d}" for k in range(len(ids))]:
        raise ValueError(f"agreement needs the participants S01..S{len(ids):02d} of lsa.cohorts, got {ids}")
    phases = tuple(sorted(int(p) for p in trials.phase.unique()))
    run = simulate_study(study, preset, participants=len(ids), seed=seed, phases=phases, frames=True)
    key = ["participant", "trial"]
    logged = trials.sort_values(key).set_index(key)
    twin = run.trials.set_index(key).reindex(logged.index)
    same = {c: logged[c].astype("Float64").fillna(-1).to_numpy() == twin[c].astype("Float64").fillna(-1).to_numpy()
            for c in OUTCOMES}
    axes = [f"s_{c}" for c in "xyz"[: preset.dim]]
    lo = np.asarray(preset.workspace_lo, dtype=float) + preset.agent_radius
    hi = np.asarray(preset.workspace_hi, dtype=float) - preset.agent_radius
    mine = {k: g[axes].to_numpy() for k, g in run.frames.groupby(key, sort=False)}
    gaps, compared = [], 0
    for k, g in frames.groupby(key, sort=False):
        s = g[axes].to_numpy()
        touching = np.any((s <= lo + 1e-9) | (s >= hi - 1e-9), axis=1)
        n = min(int(np.argmax(touching)) if touching.any() else len(s), len(mine[k]))
        gaps.append(float(np.max(np.linalg.norm(s[:n] - mine[k][:n], axis=1))) if n else 0.0)
        compared += n
    return Agreement(study, preset.length_unit, len(logged), int(same["reached_goal"].sum()),
                     int(np.logical_and.reduce(list(same.values())).sum()), compared, np.array(gaps),
                     float(np.max(np.abs(logged.duration.to_numpy() - twin.duration.to_numpy()))))
