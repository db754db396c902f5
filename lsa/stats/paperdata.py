"""The authors' published CR5 study logs: importer, manifest and pinned fetch.

The logs are never committed to the kit. They are read from a folder (the
``LSA_CR5_DATA`` environment variable, else ``data/external/cr5-study``) or
fetched by ``make fetch-paper-data`` from the authors' repository at a pinned
commit, each file checked against the sha256 below.

The participants' names in the original JSON files are removed on the way in,
and the file re-serialised with ``json.dumps(indent=1)``; the JSON checksums
below are of those de-identified bytes (the spreadsheets are unchanged).
The importer keeps only the participant ID of participant_info: ages, genders
and timestamps never reach the kit's tables.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

import numpy as np
import pandas as pd

from lsa.core.measures import control_effort
from lsa.core.presets import length_factor
from lsa.data import paths
from lsa.data.logs import TRIAL_FIELDS, LogError, coerce_trials

REPO = "Jinwei-Liu/legible_shared_autonomy_CR5"
COMMIT = "f759c4ad01c7e4ddcb986bff8a0fbdea49023751"
SUBDIR = "user_study_data"

PARTICIPANTS = (
    "P20260223_193332", "P20260223_194028", "P20260223_195042", "P20260224_102004",
    "P20260224_102621", "P20260224_194450", "P20260224_195110", "P20260224_195625",
    "P20260225_100846", "P20260225_145254", "P20260225_170711", "P20260225_171547",
    "P20260225_172511", "P20260225_173221", "P20260225_173757",
)
MANIFEST_FILE = Path(__file__).with_name("cr5_manifest.json")


def manifest() -> dict[str, str]:
    """File name -> sha256 of every published file (JSON: de-identified bytes)."""
    return json.loads(MANIFEST_FILE.read_text())


def default_data_dir() -> Path | None:
    """Where the published logs are: $LSA_CR5_DATA, else data/external/cr5-study."""
    env = os.environ.get("LSA_CR5_DATA")
    path = Path(env) if env else paths.ROOT / "data" / "external" / "cr5-study"
    return path if path.is_dir() else None


def deidentify(raw: bytes) -> bytes:
    """The published JSON without the participant's name, serialised as shipped here."""
    data = json.loads(raw)
    data.get("participant_info", {}).pop("name", None)
    return json.dumps(data, indent=1).encode()


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def verify(folder) -> None:
    """Check every manifest file in ``folder``; LogError names the first bad one."""
    folder = Path(folder)
    for name, digest in manifest().items():
        path = folder / name
        if not path.exists():
            raise LogError(f"{path}: missing from the published CR5 data")
        if sha256(path.read_bytes()) != digest:
            raise LogError(f"{path}: sha256 does not match the pinned release ({digest[:12]}…)")


def read_cr5_study(folder=None, *, length_unit: str = "m") -> tuple[pd.DataFrame, pd.DataFrame]:
    """Import the published CR5 logs as the kit's tidy (trials, frames) tables.

    Positions and velocities are converted from the logs' mm to ``length_unit``
    (m by default; "mm" keeps the logged numbers exactly); control effort is
    recomputed from the frames by Eq. 14 (and checked against the authors'
    ``avg_user_effort``). Ratings come from the spreadsheets; λ, goal and
    duration must agree between spreadsheet and JSON.

    Examples
    --------
    >>> trials, frames = read_cr5_study("../shared/paper-data/cr5-study")  # doctest: +SKIP
    >>> trials.groupby("lam").intuitiveness.mean().round(2).tolist()  # doctest: +SKIP
    [5.08, 8.25]
    """
    folder = Path(folder) if folder is not None else default_data_dir()
    if folder is None or not folder.is_dir():
        raise LogError("published CR5 logs not found: set LSA_CR5_DATA or run `make fetch-paper-data`")
    json_paths = sorted(folder.glob("P*.json"))
    if not json_paths:
        raise LogError(f"{folder}: no participant files P*.json")
    trials, frames, origins = [], [], []
    scale = length_factor("mm", length_unit)
    for path in json_paths:
        t, f = _read_participant(path, scale, length_unit)
        trials += t
        frames.append(f)
        origins += [path] * len(t)
    table = coerce_trials(pd.DataFrame(trials, columns=list(TRIAL_FIELDS)), origins)
    return table, pd.concat(frames, ignore_index=True)


def _field(obj: dict, key: str, path: Path, where: str):
    if key not in obj:
        raise LogError(f"{path}: {where} has no field {key!r}")
    return obj[key]


def _read_participant(path: Path, scale: float, length_unit: str):
    try:
        data = json.loads(path.read_bytes())
    except json.JSONDecodeError as exc:
        raise LogError(f"{path}: not valid JSON ({exc})") from None
    info = _field(data, "participant_info", path, "the file")
    pid = _field(info, "participant_id", path, "participant_info")
    scores = _read_scores(path.with_name(f"Scores_{pid}.xlsx"))
    trials, frames = [], []
    for rnd in _field(data, "rounds", path, "the file"):
        n = int(_field(rnd, "round_num", path, "a round"))
        where = f"round {n}"
        raw = _field(rnd, "frames", path, where)
        if not raw:
            raise LogError(f"{path}: {where} has no frames")
        frame = _frame_table(raw, path, where, scale)
        effort = control_effort(frame[["a_h_x", "a_h_y", "a_h_z"]].to_numpy())
        logged = float(_field(rnd, "avg_user_effort", path, where)) * scale
        if not np.isclose(effort, logged, rtol=1e-9):
            raise LogError(f"{path}: {where} avg_user_effort {logged / scale} disagrees with its frames")
        lam, goal = float(_field(rnd, "task_weight", path, where)), int(_field(rnd, "target_goal", path, where))
        duration = float(_field(rnd, "duration", path, where))
        score = scores.get(n)
        if score is None:
            raise LogError(f"Scores_{pid}.xlsx: no row for Round {n}")
        for col, value in (("Task_Weight", lam), ("Target_Goal", goal), ("Duration_sec", duration)):
            if not np.isclose(score[col], value):
                raise LogError(f"Scores_{pid}.xlsx: Round {n} {col}={score[col]} but the JSON has {value}")
        trials.append(dict(
            study="cr5", participant=pid, phase=1, trial=n, lam=lam, true_goal=goal,
            reached_goal=None, duration=duration, control_effort=effort, understood=None,
            inferred_goal_answer=None, robot_goal_at_pause=None, intuitiveness=int(score["Intuitiveness_Score"]),
            collaboration=int(score["Collaboration_Score"]), length_unit=length_unit, seed=None,
            synthetic=False, source=f"{REPO}@{COMMIT[:7]} (authors' published logs)"))
        frame.insert(0, "trial", n)
        frame.insert(0, "participant", pid)
        frame.insert(0, "study", "cr5")
        frames.append(frame)
    return trials, pd.concat(frames, ignore_index=True)


def _frame_table(raw: list, path: Path, where: str, scale: float) -> pd.DataFrame:
    try:
        t = pd.to_datetime([fr["time"] for fr in raw])
        vec = {key: np.asarray([fr[key] for fr in raw], dtype=float) * scale
               for key in ("position", "user_input", "robot_action", "combined_action")}
        beliefs = np.asarray([fr["beliefs"] for fr in raw], dtype=float)
        beta = np.asarray([fr["beta"] for fr in raw], dtype=float)
    except (KeyError, TypeError, ValueError) as exc:
        raise LogError(f"{path}: {where} has a malformed frame ({type(exc).__name__}: {exc})") from None
    cols = {"t": (t - t[0]).total_seconds().to_numpy(), "lateness": np.nan}
    for key, name in (("position", "s"), ("user_input", "a_h"), ("robot_action", "a_r"), ("combined_action", "a")):
        for i, axis in enumerate("xyz"):
            cols[f"{name}_{axis}"] = vec[key][:, i]
    for i in range(beliefs.shape[1]):
        cols[f"belief_{i}"] = beliefs[:, i]
    cols.update(theta_star=beliefs.argmax(axis=1), beta=beta, legibility=np.nan)
    return pd.DataFrame(cols)


def _read_scores(path: Path) -> dict[int, dict]:
    if not path.exists():
        raise LogError(f"{path}: rating spreadsheet missing")
    sheet = pd.read_excel(path, sheet_name="Data")
    need = ["Round", "Task_Weight", "Target_Goal", "Duration_sec", "Intuitiveness_Score", "Collaboration_Score"]
    missing = [c for c in need if c not in sheet]
    if missing:
        raise LogError(f"{path}: sheet 'Data' lacks column(s) {missing}")
    return {int(r["Round"]): r for r in sheet[need].to_dict("records")}

# The layout the published logs were recorded in (authors' code, robot base frame, m):
# 70.7 mm apart, where the paper says 8 cm; the kit's own preset PAPER_CR5 uses 8 cm.
AUTHORS_GOALS = ((0.650, 0.000, 0.350), (0.700, -0.050, 0.350))
AUTHORS_GOAL_RADIUS = 0.020
