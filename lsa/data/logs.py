"""The kit's one trial-log schema: writer (atomic, resumable, never overwrites) and loader.

Layout: ``<root>/<study>/<participant>/trial-NNN.json`` (the per-trial record)
beside ``trial-NNN-frames.csv`` (one row per control step). Both are plain
JSON/CSV that pandas reads without the kit; ``data/README.md`` is the data
dictionary. Participants are identified by ID only: no names are ever logged.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

# Per-trial record: field -> (dtype, meaning). Missing values are JSON null.
TRIAL_FIELDS: dict[str, tuple[str, str]] = {
    "study": ("string", "study name, e.g. plane, cr5"),
    "participant": ("string", "participant ID (no names)"),
    "phase": ("Int64", "study phase (plane: 1 transparency, 2 ratings; cr5: 1)"),
    "trial": ("Int64", "trial index within the participant, from 1"),
    "lam": ("float64", "legibility weight λ of the trial's condition"),
    "true_goal": ("Int64", "goal the participant was asked to reach"),
    "reached_goal": ("Int64", "goal region entered, null on timeout"),
    "duration": ("float64", "trial duration, s"),
    "control_effort": ("float64", "Eq. 14: mean ‖a_H‖ over frames, length_unit/s"),
    "understood": ("boolean", "midpoint answer: did the robot understand? (plane phase 1)"),
    "inferred_goal_answer": ("Int64", "midpoint answer: which goal did the robot infer?"),
    "robot_goal_at_pause": ("Int64", "θ* the robot held at the midpoint pause (scores the answer)"),
    "intuitiveness": ("Int64", "1-10 rating"),
    "collaboration": ("Int64", "1-10 rating"),
    "length_unit": ("string", "unit of positions in the frames: px, m"),
    "seed": ("Int64", "seed of the trial's randomness, null for human trials"),
    "synthetic": ("boolean", "true when a simulated participant produced the trial"),
    "source": ("string", "what produced the log: kit version, or the importer"),
}

PARTICIPANT_ID = re.compile(r"^[A-Za-z]{0,8}[-_]?\d+(?:[-_]\d+)*$")


class LogError(ValueError):
    """A log file is missing, malformed, or would be overwritten."""


def check_participant_id(pid: str) -> str:
    """IDs are a short letter prefix and digits (P07, S12, P20260223_193332): never a name."""
    if not isinstance(pid, str) or not PARTICIPANT_ID.match(pid):
        raise ValueError(f"participant ID {pid!r} must look like P07 (letters then digits), never a name")
    return pid


def frame_columns(dim: int, n_goals: int) -> list[str]:
    """Columns of the per-frame table for positions of ``dim`` coordinates."""
    axes = "xyz"[:dim]
    vec = lambda name: [f"{name}_{c}" for c in axes]  # noqa: E731
    return (["t", "lateness", *vec("s"), *vec("a_h"), *vec("a_r"), *vec("a")]
            + [f"belief_{i}" for i in range(n_goals)] + ["theta_star", "beta", "legibility"])


def write_atomic(path: Path, write, *, binary: bool = False, overwrite: bool = False) -> None:
    """Write through a temporary file in the same folder, then rename: all or nothing.

    ``write(fh)`` fills the file. Unless ``overwrite``, an existing ``path`` is never
    replaced (logged data are immutable) and LogError says so.
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"newline": ""})) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        if path.exists() and not overwrite:
            raise LogError(f"{path} already exists; logged trials are never overwritten")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


class TrialLogger:
    """Writes one participant's trials under ``<root>/<study>/<participant>/``.

    Opening a participant who already has trials raises unless ``resume=True``,
    which continues at the next trial index. Each trial is written atomically
    when it ends (frames first, then the record that marks it complete), so an
    interruption loses at most the trial in progress.
    """

    def __init__(self, root, study: str, participant: str, *, resume: bool = False):
        self.folder = Path(root) / study / check_participant_id(participant)
        self.study, self.participant = study, participant
        done = self.completed_trials()
        if done and not resume:
            raise LogError(
                f"participant {participant} already has {len(done)} trial(s) in {self.folder}; "
                f"pass resume=True to continue at trial {max(done) + 1}, or use a new participant ID")
        self.folder.mkdir(parents=True, exist_ok=True)

    def completed_trials(self) -> list[int]:
        return sorted(int(p.stem.split("-")[1]) for p in self.folder.glob("trial-*[0-9].json"))

    @property
    def next_trial(self) -> int:
        done = self.completed_trials()
        return max(done) + 1 if done else 1

    def write(self, record: dict, frames: pd.DataFrame) -> Path:
        """Log one finished trial; returns the record's path."""
        record = {"study": self.study, "participant": self.participant, **record}
        unknown = set(record) - set(TRIAL_FIELDS)
        missing = set(TRIAL_FIELDS) - set(record)
        if unknown or missing:
            raise LogError(f"trial record: unknown fields {sorted(unknown)}, missing {sorted(missing)}")
        n = int(record["trial"])
        base = self.folder / f"trial-{n:03d}"
        frames_path, record_path = base.with_name(base.name + "-frames.csv"), base.with_suffix(".json")
        if record_path.exists():
            raise LogError(f"{record_path} already exists; logged trials are never overwritten")
        if frames_path.exists():  # frames of an interrupted trial that never completed
            frames_path.unlink()
        write_atomic(frames_path, lambda fh: frames.to_csv(fh, index=False, float_format="%.17g"))
        write_atomic(record_path, lambda fh: json.dump(_jsonable(record), fh, indent=1))
        return record_path


def _jsonable(record: dict) -> dict:
    def conv(v):
        if v is None or (isinstance(v, float) and np.isnan(v)) or v is pd.NA:
            return None
        if isinstance(v, np.generic):
            return v.item()
        return v
    return {k: conv(v) for k, v in record.items()}


def load_trials(root) -> pd.DataFrame:
    """All trial records below ``root`` as one tidy DataFrame, validated.

    A missing field or a value of the wrong type raises LogError naming the
    file and the field.
    """
    paths = sorted(Path(root).glob("**/trial-*[0-9].json"))
    if not paths:
        raise LogError(f"no trial records (trial-NNN.json) below {root}")
    rows = []
    for path in paths:
        try:
            rec = json.loads(path.read_text())
        except json.JSONDecodeError as exc:
            raise LogError(f"{path}: not valid JSON ({exc})") from None
        missing = [f for f in TRIAL_FIELDS if f not in rec]
        if missing:
            raise LogError(f"{path}: missing field(s) {missing}")
        rows.append(rec)
    table = pd.DataFrame(rows, columns=list(TRIAL_FIELDS))
    return coerce_trials(table, paths)


def coerce_trials(table: pd.DataFrame, origins) -> pd.DataFrame:
    """Give each column its schema dtype; a bad value raises naming its origin and field."""
    out = {}
    for name, (dtype, _) in TRIAL_FIELDS.items():
        col = table[name]
        try:
            out[name] = col.astype(dtype)
        except (TypeError, ValueError):
            for i, v in enumerate(col):
                try:
                    pd.Series([v]).astype(dtype)
                except (TypeError, ValueError):
                    raise LogError(f"{origins[i]}: field {name!r} has {v!r}, expected {dtype}") from None
            raise
    return pd.DataFrame(out)


def load_frames(root) -> pd.DataFrame:
    """All per-frame tables below ``root``, with participant and trial columns added."""
    parts = []
    for path in sorted(Path(root).glob("**/trial-*-frames.csv")):
        if not path.with_name(path.name.replace("-frames.csv", ".json")).exists():
            continue  # an interrupted trial: its record was never written
        frame = pd.read_csv(path)
        if "t" not in frame:
            raise LogError(f"{path}: missing column 't'")
        frame.insert(0, "trial", int(path.name.split("-")[1]))
        frame.insert(0, "participant", path.parent.name)
        frame.insert(0, "study", path.parent.parent.name)
        parts.append(frame)
    if not parts:
        raise LogError(f"no frame tables (trial-NNN-frames.csv) below {root}")
    return pd.concat(parts, ignore_index=True)
