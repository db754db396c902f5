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
import warnings
from pathlib import Path

import numpy as np
import pandas as pd

from lsa.core.measures import control_effort
from lsa.core.presets import length_factor
from lsa.data import paths, settings
from lsa.data.fingerprint import trial_fingerprint
from lsa.data.logs import coerce_trials, parse_json, read_json, refuse_same_content
from lsa.data.schema import TRIAL_FIELDS, TRIAL_SCHEMA, LogError, check_participant_id, validate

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
SOURCE = f"{REPO}@{COMMIT[:7]} (authors' published logs)"  # the trials' ``source``
# The spreadsheet's Duration_sec and the JSON's duration were written from one number, but a
# spreadsheet saved again (pandas, a spreadsheet program) may round its last bits: 7.350000000000001
# against 7.3500000000000005. A frame is 33 ms, so a real disagreement is never within 1 µs.
DURATION_TOLERANCE_S = 1e-6
N_GOALS = 2  # a CR5 log's beliefs: one per goal (AUTHORS_GOALS)


def manifest() -> dict[str, str]:
    """File name -> sha256 of every published file (JSON: de-identified bytes)."""
    return json.loads(MANIFEST_FILE.read_text())


def default_data_dir() -> Path | None:
    """Where the published logs are: $LSA_CR5_DATA, else data/external/cr5-study."""
    path = settings.get("LSA_CR5_DATA") or paths.ROOT / "data" / "external" / "cr5-study"
    return path if path.is_dir() else None


def deidentify(raw: bytes, origin="the download") -> bytes:
    """The published JSON without the participant's name, serialised as shipped here."""
    data = parse_json(raw, origin)  # bounded: a download is untrusted until its sha256 matches
    if isinstance(data, dict) and isinstance(data.get("participant_info"), dict):
        data["participant_info"].pop("name", None)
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


def published_subset(trials: pd.DataFrame) -> bool:
    """True when ``trials`` hold some of the published participants but not all: a copy
    narrowed by ``include`` or with files removed, read with ``allow_modified``."""
    published = set(trials.loc[trials.source == SOURCE, "participant"]) & set(PARTICIPANTS)
    return 0 < len(published) < len(PARTICIPANTS)


class ModifiedDataWarning(UserWarning):
    """A changed copy of the published CR5 logs is being analysed (``allow_modified``)."""


def read_cr5_study(folder=None, *, length_unit: str = "m", include=(),
                   allow_modified: bool = False) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Import CR5 logs in the authors' format as the kit's tidy (trials, frames) tables.

    Positions and velocities are converted from the logs' mm to ``length_unit``
    (m by default; "mm" keeps the logged numbers exactly); control effort is
    recomputed from the frames by Eq. 14. Ratings come from the spreadsheets.
    Every cross-check runs, always: each file's name agrees with its participant ID
    (which must pass ``check_participant_id``), round numbers are unique and match
    the file's trial sequence and spreadsheet rows, λ and goal agree between
    spreadsheet and JSON (duration within ``DURATION_TOLERANCE_S``), each round has the
    frames it says it has (3-D positions and actions, one belief per goal) and the
    ``avg_user_effort`` they give, no two files are identical, no round has another
    round's frames and ratings (``lsa.data.fingerprint``: one participant copied under
    a second ID), and the folder holds nothing else.

    When the files carry the published participants' IDs, the folder must also be
    the published release: every pinned file present with its pinned sha256, every
    published participant read (none left out by ``include``) and no other
    participant. A difference is a LogError naming the file, unless
    ``allow_modified``, which turns it into a one-line ``ModifiedDataWarning`` so that
    a deliberately changed copy can be analysed; fewer participants than published
    make the analysis tables say "subset" (``published_subset``). Folders of other CR5
    logs in this format (a new study, a class's recordings) skip only the manifest.

    Parameters
    ----------
    folder : path, optional
        Default: ``default_data_dir()``.
    include : iterable of paths
        Files or folders in ``folder`` to accept although they are not participant
        files; they are left unread. In the published release, leaving a participant
        unread is a change like any other (see ``allow_modified``).
    allow_modified : bool
        Analyse a copy of the published logs that differs from the pinned release.

    Examples
    --------
    >>> trials, frames = read_cr5_study("../shared/paper-data/cr5-study")  # doctest: +SKIP
    >>> trials.groupby("lam").intuitiveness.mean().round(2).tolist()  # doctest: +SKIP
    [5.08, 8.25]
    """
    folder = Path(folder) if folder is not None else default_data_dir()
    if folder is None or not folder.is_dir():
        raise LogError("published CR5 logs not found: set LSA_CR5_DATA or run `make fetch-paper-data`")
    json_paths = _participant_files(folder, {Path(p).resolve() for p in include})
    _check_against_manifest(folder, [p.stem for p in json_paths], allow_modified)
    trials, frames, origins, contents = [], [], [], []
    scale = length_factor("mm", length_unit)
    for path in json_paths:
        t, f, c = _read_participant(path, scale, length_unit)
        trials += t
        frames.append(f)
        origins += [path] * len(t)
        contents += c
    refuse_same_content(contents)
    table = coerce_trials(pd.DataFrame(trials, columns=list(TRIAL_FIELDS)), origins)
    return table, pd.concat(frames, ignore_index=True)


def _participant_files(folder: Path, include: set) -> list[Path]:
    """The P<id>.json files of a CR5 folder, after refusing strays and identical copies."""
    json_paths, sheets, seen = [], set(), {}
    for path in sorted(folder.iterdir()):
        if path.name.startswith(".") or path.resolve() in include:
            continue
        stem = path.stem.removeprefix("Scores_")
        kind = {".json": "json", ".xlsx": "sheet"}.get(path.suffix) if path.is_file() else None
        if kind is None or (kind == "sheet") != path.name.startswith("Scores_") or not _is_id(stem):
            raise LogError(f"{path}: not a CR5 participant file (P<id>.json, Scores_P<id>.xlsx); move it "
                           f"out, or pass include=[{str(path)!r}] (--include) to leave it unread")
        digest = sha256(path.read_bytes())
        if digest in seen:
            raise LogError(f"{path} and {seen[digest]}: identical files under two names; remove one copy "
                           "(the statistics would count it twice)")
        seen[digest] = path
        (json_paths.append(path) if kind == "json" else sheets.add(stem))
    if not json_paths:
        raise LogError(f"{folder}: no participant files P<id>.json")
    lonely = sorted(sheets - {p.stem for p in json_paths})
    if lonely:
        raise LogError(f"{folder / f'Scores_{lonely[0]}.xlsx'}: a rating spreadsheet without {lonely[0]}.json")
    return json_paths


def is_cr5_folder(folder) -> bool:
    """Does ``folder`` hold logs in the authors' format (``<ID>.json`` files), not the kit's layout?"""
    return any(p.suffix == ".json" and _is_id(p.stem) and p.is_file() for p in Path(folder).iterdir())


def _is_id(text: str) -> bool:
    try:
        check_participant_id(text)
    except ValueError:
        return False
    return True


def _check_against_manifest(folder: Path, pids: list[str], allow_modified: bool) -> None:
    """A folder with the published IDs must be the pinned release, or an explicitly allowed change.
    ``pids`` are the participants that will be read: the published set, all of them."""
    if not set(pids) & set(PARTICIPANTS):
        return  # other CR5 logs in the same format: every check but this one
    pinned = manifest()
    problems = [f"{name} is missing" for name in pinned if not (folder / name).exists()]
    problems += [f"{pid}.json is left unread (named in include)" for pid in PARTICIPANTS
                 if pid not in pids and (folder / f"{pid}.json").exists()]
    problems += [f"{name} differs from the pinned release (sha256)" for name in pinned
                 if (folder / name).exists() and sha256((folder / name).read_bytes()) != pinned[name]]
    problems += [f"{pid}.json is not one of the published participants" for pid in pids if pid not in PARTICIPANTS]
    if not problems:
        return
    more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
    if not allow_modified:
        raise LogError(f"{folder}: {problems[0]}{more}; these are the published participants' IDs, so the "
                       "folder must be the release `make fetch-paper-data` verifies. To analyse a changed copy "
                       "on purpose, pass allow_modified=True (--allow-modified)")
    warnings.warn(f"{folder}: analysing a MODIFIED copy of the published CR5 logs: {problems[0]}{more}",
                  ModifiedDataWarning, stacklevel=3)


def _field(obj: dict, key: str, path: Path, where: str):
    if not isinstance(obj, dict) or key not in obj:
        raise LogError(f"{path}: {where} has no field {key!r}")
    return obj[key]


def _number(obj: dict, key: str, path: Path, where: str, kind=float):
    value = _field(obj, key, path, where)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value) \
            or (kind is int and value != int(value)):
        raise LogError(f"{path}: {where} field {key!r} is {value!r}, expected a finite {kind.__name__}")
    return kind(value)


def _read_participant(path: Path, scale: float, length_unit: str):
    data = read_json(path)
    info = _field(data, "participant_info", path, "the file")
    pid = _field(info, "participant_id", path, "participant_info")
    if pid != path.stem:
        raise LogError(f"{path}: the file name disagrees with its participant_id {pid!r}")
    rounds = _field(data, "rounds", path, "the file")
    if not isinstance(rounds, list) or not rounds:
        raise LogError(f"{path}: the file has no rounds")
    numbers = [_number(rnd, "round_num", path, "a round", int) for rnd in rounds]
    repeated = sorted({n for n in numbers if numbers.count(n) > 1})
    if repeated or min(numbers) < 1:
        bad = repeated[0] if repeated else min(numbers)
        raise LogError(f"{path}: round {bad} is repeated or not a positive number")
    sequence = _field(data, "trial_sequence", path, "the file")
    planned = ({_number(s, "round_num", path, "trial_sequence", int): s for s in sequence}
               if isinstance(sequence, list) else {})
    if sorted(planned) != sorted(numbers):
        raise LogError(f"{path}: rounds {sorted(numbers)} disagree with its trial_sequence {sorted(planned)}")
    scores = _read_scores(path.with_name(f"Scores_{pid}.xlsx"), pid)
    if sorted(scores) != sorted(numbers):
        raise LogError(f"Scores_{pid}.xlsx: rounds {sorted(scores)} but {path.name} has rounds {sorted(numbers)}")
    trials, frames, contents = [], [], []
    for n, rnd in zip(numbers, rounds, strict=True):
        where = f"round {n}"
        raw = _field(rnd, "frames", path, where)
        if not isinstance(raw, list) or not raw:
            raise LogError(f"{path}: {where} has no frames")
        if len(raw) != _number(rnd, "num_frames", path, where, int):
            raise LogError(f"{path}: {where} has {len(raw)} frames but says num_frames={rnd['num_frames']}")
        frame = _frame_table(raw, path, where, scale)
        effort = control_effort(frame[["a_h_x", "a_h_y", "a_h_z"]].to_numpy())
        logged = _number(rnd, "avg_user_effort", path, where) * scale
        if not np.isclose(effort, logged, rtol=1e-9):
            raise LogError(f"{path}: {where} avg_user_effort {logged / scale} disagrees with its frames")
        lam, goal = _number(rnd, "task_weight", path, where), _number(rnd, "target_goal", path, where, int)
        duration = _number(rnd, "duration", path, where)
        score = scores[n]
        for col, value, tolerance in (("Task_Weight", lam, 0.0), ("Target_Goal", goal, 0.0),
                                      ("Duration_sec", duration, DURATION_TOLERANCE_S)):
            if not _agrees(score[col], value, tolerance):
                raise LogError(f"Scores_{pid}.xlsx: Round {n} {col}={score[col]} but the JSON has {value}")
        plan = planned[n]
        if (_number(plan, "task_weight", path, "trial_sequence"),
                _number(plan, "target_goal", path, "trial_sequence", int)) != (lam, goal):
            raise LogError(f"{path}: {where} has λ={lam}, goal {goal}; its trial_sequence says otherwise")
        record = dict(
            study="cr5", participant=pid, phase=1, trial=n, lam=lam, true_goal=goal,
            reached_goal=None, duration=duration, control_effort=effort, understood=None,
            inferred_goal_answer=None, robot_goal_at_pause=None, intuitiveness=score["Intuitiveness_Score"],
            collaboration=score["Collaboration_Score"], length_unit=length_unit, seed=None,
            synthetic=False, source=SOURCE)
        trials.append(validate(_plain(record), TRIAL_SCHEMA, f"{path}: {where}"))
        contents.append((f"{path}: {where}", trial_fingerprint(trials[-1], frame)))
        frame.insert(0, "trial", n)
        frame.insert(0, "participant", pid)
        frame.insert(0, "study", "cr5")
        frames.append(frame)
    return trials, pd.concat(frames, ignore_index=True), contents


def _agrees(cell, value: float, tolerance: float) -> bool:
    """A spreadsheet cell holds a number within ``tolerance`` of the JSON's (never a text or NaN cell)."""
    number = isinstance(cell, (int, float, np.integer, np.floating)) and not isinstance(cell, (bool, np.bool_))
    return number and abs(float(cell) - value) <= tolerance


def _plain(record: dict) -> dict:
    """numpy scalars from the spreadsheet as Python numbers (integral floats as int), for the schema."""
    out = {}
    for k, v in record.items():
        v = v.item() if isinstance(v, np.generic) else v
        out[k] = int(v) if isinstance(v, float) and v.is_integer() and TRIAL_FIELDS[k][0] == "Int64" else v
    return out


VECTORS = ("position", "user_input", "robot_action", "combined_action")  # per frame, x y z in mm
VECTOR_COLUMNS = {"position": "s", "user_input": "a_h", "robot_action": "a_r", "combined_action": "a"}


def frames_in_unit(frames_mm: pd.DataFrame, length_unit: str) -> pd.DataFrame:
    """``read_cr5_study(..., length_unit="mm")``'s frames with their positions and actions in ``length_unit``:
    the same floats a read in that unit gives (both multiply the logged millimetres by one factor), without
    reading the logs again."""
    scale = length_factor("mm", length_unit)
    if scale == 1.0:
        return frames_mm
    columns = [f"{name}_{axis}" for name in VECTOR_COLUMNS.values() for axis in "xyz"]
    return frames_mm.assign(**{c: frames_mm[c].to_numpy() * scale for c in columns})


def _frame_table(raw: list, path: Path, where: str, scale: float) -> pd.DataFrame:
    try:
        t = pd.to_datetime([fr["time"] for fr in raw])
        vec = {key: np.asarray([fr[key] for fr in raw], dtype=float) * scale for key in VECTORS}
        beliefs = np.asarray([fr["beliefs"] for fr in raw], dtype=float)
        beta = np.asarray([fr["beta"] for fr in raw], dtype=float)
    except (KeyError, TypeError, ValueError, OverflowError) as exc:
        raise LogError(f"{path}: {where} has a malformed frame ({type(exc).__name__}: {exc})") from None
    shapes = {**{key: (v.shape, (len(raw), 3), "3 numbers (x, y, z)") for key, v in vec.items()},
              "beliefs": (beliefs.shape, (len(raw), N_GOALS), f"{N_GOALS} numbers (one per goal)"),
              "beta": (beta.shape, (len(raw),), "one number")}
    for key, (shape, need, what) in shapes.items():
        if shape != need:
            bad = next((fr[key] for fr in raw if np.shape(fr[key]) != need[1:]), raw[0][key])
            raise LogError(f"{path}: {where} has a frame whose {key!r} is {bad!r}, expected {what}")
    if not all(np.isfinite(v).all() for v in (*vec.values(), beliefs, beta)):
        raise LogError(f"{path}: {where} has a frame with a number that is not finite")
    cols = {"t": (t - t[0]).total_seconds().to_numpy(), "lateness": np.nan}
    for key, name in VECTOR_COLUMNS.items():
        for i, axis in enumerate("xyz"):
            cols[f"{name}_{axis}"] = vec[key][:, i]
    for i in range(N_GOALS):
        cols[f"belief_{i}"] = beliefs[:, i]
    cols.update(theta_star=beliefs.argmax(axis=1), beta=beta, legibility=np.nan)
    return pd.DataFrame(cols)


def _read_scores(path: Path, pid: str) -> dict[int, dict]:
    if not path.exists():
        raise LogError(f"{path}: rating spreadsheet missing")
    try:
        sheet = pd.read_excel(path, sheet_name="Data")
    except Exception as exc:  # openpyxl raises many types for a damaged workbook
        raise LogError(f"{path}: not a readable spreadsheet with a sheet 'Data' ({type(exc).__name__}: {exc})") from None
    need = ["Participant_ID", "Round", "Task_Weight", "Target_Goal", "Duration_sec", "Intuitiveness_Score",
            "Collaboration_Score"]
    missing = [c for c in need if c not in sheet]
    if missing:
        raise LogError(f"{path}: sheet 'Data' lacks column(s) {missing}")
    others = sorted(set(sheet["Participant_ID"].astype(str)) - {pid})
    if others:
        raise LogError(f"{path}: rows of participant {others[0]!r} in {pid}'s spreadsheet")
    rounds = sheet["Round"].tolist()
    repeated = sorted({r for r in rounds if rounds.count(r) > 1})
    if repeated:
        raise LogError(f"{path}: Round {repeated[0]} appears more than once")
    return {int(r["Round"]): r for r in sheet[need].to_dict("records")}

# The layout the published logs were recorded in (authors' code, robot base frame, m):
# 70.7 mm apart, where the paper says 8 cm; the kit's own preset PAPER_CR5 uses 8 cm.
AUTHORS_GOALS = ((0.650, 0.000, 0.350), (0.700, -0.050, 0.350))
AUTHORS_GOAL_RADIUS = 0.020
