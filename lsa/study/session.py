"""The paper's study protocols (§IV-A, §V-A) and the session that runs one participant.

``StudySession`` is a state machine shared by the live notebook app and headless
runs: it orders the trials (seeded, and the seed is logged), builds each trial's
world and system, pauses at 50 % progress where the protocol asks, collects
answers and ratings, and logs each trial when it ends. ``run_session`` drives it
synchronously with a stand-in participant (scripted or simulated) for nbconvert,
nbval, tests and ``make data``.

Participants never see λ or the belief: the session exposes only what the
protocol shows them (which goal to reach, the questions).
"""

from __future__ import annotations

import hashlib
import hmac
import json
import os
import secrets
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lsa.core.assist import SharedAutonomy
from lsa.core.presets import PAPER_2D, PAPER_CR5, StudyPreset
from lsa.data import __version__
from lsa.data.logs import SESSION_FILE, LogError, TrialLogger, read_session, write_session
from lsa.data.protocol import Participant, TrialSpec, cr5_protocol, goal_name, plane_protocol
from lsa.sim.stick import user_input
from lsa.sim.trial import Trial
from lsa.sim.worlds.base import World


@dataclass(frozen=True)
class StudyDesign:
    """A study: its name (the log folder), preset, world and protocol."""

    name: str
    preset: StudyPreset
    make_world: Callable[[StudyPreset], World]
    protocol: Callable[..., list[TrialSpec]]


def _plane_world(preset):
    from lsa.sim.worlds.plane import PlaneWorld

    return PlaneWorld(preset)


def _arm_world(preset):
    from lsa.sim.worlds.arm import STUDY_GOAL_COLOURS, ArmWorld

    return ArmWorld(preset, goal_colours=STUDY_GOAL_COLOURS)


PLANE = StudyDesign("plane", PAPER_2D, _plane_world, plane_protocol)
CR5 = StudyDesign("cr5", PAPER_CR5, _arm_world, cr5_protocol)

RATING_RANGE = (1, 10)

# The participant app gives each new participant a resume code and keeps only a salted hash of it in a hidden
# file of their folder (hidden files are never data: not read, not exported). Resuming an ID asks for the code,
# so nobody at the app can open, extend or export another participant's session by typing their ID.
RESUME_FILE = ".lsa-resume-code.json"
RESUME_ALPHABET = "ABCDEFGHJKLMNPQRSTUVWXYZ23456789"  # no 0/O or 1/I to misread
RESUME_LENGTH = 8  # 32**8 ≈ 1.1e12 codes, each guess one slow PBKDF2
RESUME_ITERATIONS = 200_000


def _code_hash(code: str, salt: bytes, iterations: int) -> str:
    normal = code.strip().upper().replace("-", "").replace(" ", "")
    return hashlib.pbkdf2_hmac("sha256", normal.encode(), salt, iterations).hex()


def issue_resume_code(folder) -> str:
    """A new resume code for a participant folder; only its salted hash is written, and never over an
    existing one (LogError). Returns the code, formatted ``ABCD-EFGH``, to show the participant once."""
    code = "".join(secrets.choice(RESUME_ALPHABET) for _ in range(RESUME_LENGTH))
    salt = secrets.token_bytes(16)
    text = json.dumps({"scheme": "pbkdf2_sha256", "iterations": RESUME_ITERATIONS, "salt": salt.hex(),
                       "hash": _code_hash(code, salt, RESUME_ITERATIONS)})
    path = Path(folder) / RESUME_FILE
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    except FileExistsError:
        raise LogError(f"{path}: this participant already has a resume code") from None
    with os.fdopen(fd, "w") as fh:
        fh.write(text)
    return f"{code[:4]}-{code[4:]}"


def has_resume_code(folder) -> bool:
    return (Path(folder) / RESUME_FILE).exists()


def resume_code_matches(folder, code: str) -> bool:
    """Whether ``code`` is the folder's resume code (False when it has none, or the file is damaged)."""
    try:
        stored = json.loads((Path(folder) / RESUME_FILE).read_text())
        expected, salt, iterations = stored["hash"], bytes.fromhex(stored["salt"]), int(stored["iterations"])
    except (OSError, ValueError, KeyError, TypeError):
        return False
    return hmac.compare_digest(_code_hash(code, salt, iterations), expected)


class StudySession:
    """One participant's session of a study design.

    Parameters
    ----------
    design : StudyDesign
    root : path
        Log root; trials go to ``root/<study>/<participant>/``.
    participant : str
        Participant ID (never a name).
    seed : int, optional
        Seed of the trial order and goals; stored in ``session.json`` so a resumed
        session continues the same order. Default: fresh entropy, logged.
    resume : bool
        Continue a participant who already has trials (otherwise an error).
    synthetic : bool
        True when a simulated participant, not a person, produces the trials.
    per_condition : int
        Phase-1 trials per condition (5 in the paper; fewer for quick demos).
    """

    def __init__(self, design: StudyDesign, root, participant: str, *, seed: int | None = None,
                 resume: bool = False, synthetic: bool = False, per_condition: int = 5, source: str = ""):
        self.design, self.synthetic = design, synthetic
        self.logger = TrialLogger(root, design.name, participant, resume=resume)
        self.participant = participant
        self.source = source or f"lsa {__version__}"
        try:
            settings = self._session_settings(seed, per_condition, resume)
        except BaseException:
            self.logger.close()  # a session that could not open must not keep the folder locked
            raise
        self.seed, self.per_condition = settings["seed"], settings["per_condition"]
        self.specs = design.protocol(self.seed, design.preset, per_condition=self.per_condition)
        self.position = self.logger.next_trial - 1
        self.trial: Trial | None = None
        self._reset_trial_state()

    def _session_settings(self, seed, per_condition, resume) -> dict:
        folder = self.logger.folder
        stored = read_session(folder)  # a corrupt file is a LogError naming it
        if stored is not None:
            if not resume and seed is not None and stored["seed"] != seed:
                raise LogError(f"{folder / SESSION_FILE}: participant {self.participant} already has seed {stored['seed']}")
            n = len(self.design.protocol(stored["seed"], self.design.preset, per_condition=stored["per_condition"]))
            if n != stored["trials"]:
                raise LogError(f"{folder / SESSION_FILE}: {stored['trials']} trials, but the "
                               f"{self.design.name} protocol now has {n}")
            return stored
        if self.logger.completed_trials():  # never reseed: the logged trials' order would be lost
            raise LogError(f"{folder / SESSION_FILE} is missing but the folder has logged trials; the trial "
                           "order cannot be recovered. Restore the file from a copy, or use a new participant ID")
        # fresh seeds below 2**32: each trial logs seed * 1000 + trial, which must fit the logs' int64
        seed = int(np.random.SeedSequence().entropy % 2**32) if seed is None else int(seed)
        n = len(self.design.protocol(seed, self.design.preset, per_condition=int(per_condition)))
        settings = {"seed": seed, "per_condition": int(per_condition), "synthetic": self.synthetic, "trials": n}
        write_session(folder, settings)
        return settings

    def close(self) -> None:
        """Release the participant folder for another session (see ``TrialLogger``)."""
        self.logger.close()

    def _reset_trial_state(self):
        self.paused = self.asked = False
        self.answers: dict = {"understood": None, "inferred_goal_answer": None, "robot_goal_at_pause": None}
        self.ratings: dict = {"intuitiveness": None, "collaboration": None}

    @property
    def finished(self) -> bool:
        return self.position >= len(self.specs)

    @property
    def spec(self) -> TrialSpec:
        if self.finished:
            raise RuntimeError(f"participant {self.participant} has finished all {len(self.specs)} trials")
        return self.specs[self.position]

    def instructions(self) -> str:
        """What the participant is told before the trial: which goal to reach, nothing else."""
        spec = self.spec
        return f"Trial {spec.trial} of {len(self.specs)}: move to {goal_name(self.design.name, spec.goal)}."

    def begin_trial(self) -> Trial:
        spec = self.spec
        self._reset_trial_state()
        preset = self.design.preset
        system = SharedAutonomy.from_preset(preset, lam=spec.lam)
        self.trial = Trial(self.design.make_world(preset), system, true_goal=spec.goal,
                           seed=self.seed * 1000 + spec.trial)
        return self.trial

    def tick(self, a_h, lateness: float = 0.0) -> str:
        """One control period. Returns ``"running"``, ``"pause"`` (ask the midpoint
        questions now; the trial waits) or ``"ended"``."""
        if self.trial is None:
            raise RuntimeError("begin_trial() first")
        if self.paused:
            return "pause"
        if self.trial.done:
            return "ended"
        self.trial.step(a_h, lateness)
        if self.spec.pause and not self.asked and self.trial.progress >= 0.5:
            self.paused = self.asked = True
            self.answers["robot_goal_at_pause"] = int(np.argmax(self.trial.system.belief))
            return "pause"
        return "ended" if self.trial.done else "running"

    def answer(self, understood: bool, inferred_goal: int) -> None:
        """The two midpoint questions of §IV-A; the trial then resumes."""
        if not self.paused:
            raise RuntimeError("no question is pending")
        n_goals = len(self.design.preset.goals)
        if not isinstance(understood, (bool, np.bool_)):
            raise ValueError(f"understood must be True or False, got {understood!r}")
        if not (isinstance(inferred_goal, (int, np.integer)) and 0 <= inferred_goal < n_goals):
            raise ValueError(f"inferred_goal must be a goal index 0..{n_goals - 1}, got {inferred_goal!r}")
        self.answers.update(understood=bool(understood), inferred_goal_answer=int(inferred_goal))
        self.paused = False

    def rate(self, intuitiveness: int, collaboration: int) -> None:
        lo, hi = RATING_RANGE
        for name, value in (("intuitiveness", intuitiveness), ("collaboration", collaboration)):
            if not (isinstance(value, (int, np.integer)) and lo <= value <= hi):
                raise ValueError(f"{name} must be an integer rating {lo}..{hi}, got {value!r}")
        self.ratings.update(intuitiveness=int(intuitiveness), collaboration=int(collaboration))

    def finish_trial(self, extra_columns: dict | None = None) -> Path:
        """Log the ended trial atomically and move to the next one. ``extra_columns``
        (one value per frame) join the frame table, e.g. a simulated participant's state."""
        spec, trial = self.spec, self.trial
        if trial is None or not trial.done:
            raise RuntimeError("the trial has not ended")
        if spec.pause and self.answers["understood"] is None and self.asked:
            raise RuntimeError("answer the midpoint questions first")
        if spec.rate and self.ratings["intuitiveness"] is None:
            raise RuntimeError("rate the trial first")
        summary = trial.summary()
        if self.logger.next_trial != spec.trial:
            raise LogError(f"{self.logger.folder}: the next trial on disk is {self.logger.next_trial}, "
                           f"this session is at trial {spec.trial}")
        record = {"phase": spec.phase, "lam": spec.lam, "true_goal": spec.goal,
                  **summary, **self.answers, **self.ratings, "length_unit": self.design.preset.length_unit,
                  "seed": trial.seed, "synthetic": self.synthetic, "source": self.source}
        frames = trial.frames()
        for name, values in (extra_columns or {}).items():
            if len(values) != len(frames):
                raise ValueError(f"extra column {name!r} has {len(values)} values for {len(frames)} frames")
            frames[name] = values
        path = self.logger.write(record, frames)
        self.position += 1
        self.trial = None
        return path


class ScriptedParticipant(Participant):
    """A fixed script for tests and demos, not a model of people: pushes straight at its
    goal; says the robot understood when the last fused motion points nearer its goal
    than any other; rates 5 and 5."""

    def stick(self, trial):
        return trial.direction_to_goal()

    def answer(self, trial):
        heading = trial.last.action
        to_goals = trial.system.goals - trial.state
        cosines = to_goals @ heading / (np.linalg.norm(to_goals, axis=1) * max(np.linalg.norm(heading), 1e-12))
        seen = int(np.argmax(cosines))
        return seen == trial.true_goal, seen

    def rate(self, trial):
        return 5, 5


def run_session(session: StudySession, participant: Participant, max_trials: int | None = None) -> list[Path]:
    """Run the remaining trials synchronously with a stand-in participant."""
    written = []
    while not session.finished and (max_trials is None or len(written) < max_trials):
        trial = session.begin_trial()
        participant.begin(session, trial)
        # the stand-in pushes the stick; the preset's dead zone applies as for a person
        while (event := session.tick(user_input(participant.stick(trial), session.design.preset))) != "ended":
            if event == "pause":
                session.answer(*participant.answer(trial))
        if session.spec.rate:
            session.rate(*participant.rate(trial))
        written.append(session.finish_trial(participant.frame_columns()))
    session.close()  # the folder is free again; the session takes the lock back if it writes more
    return written

