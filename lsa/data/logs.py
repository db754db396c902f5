"""The kit's trial logs on disk: writer (locked, validated, atomic, never overwrites) and loaders.

Layout: ``<root>/<study>/<participant>/trial-NNN.json`` (the per-trial record)
beside ``trial-NNN-frames.csv`` (one row per control step) and ``session.json``
(seed and protocol size). Both are plain JSON/CSV that pandas reads without the
kit; ``data/README.md`` is the data dictionary and ``data/schema/`` holds the
JSON Schemas of the record and session files (``lsa.data.schema``: the fields, the ID rule and the schemas)
and ``data/datapackage.json`` a Frictionless description (``datapackage``).
Participants are identified by ID only: no names are ever logged.

The rules every reader shares, so that nothing is silently lost or counted twice:

* one writer per participant folder (a ``filelock`` lock held while the logger is open);
* a record is validated against ``TRIAL_FILE_SCHEMA`` on write and on load, its file
  name matches its ``trial``, its folder its ``participant`` and ``study``, and it
  carries the sha256 of its frames file and of its own values;
* loaders refuse repeated (study, participant, trial), identical files under two
  names, one trial's frames and answers under two names (``lsa.data.fingerprint``), and
  folders or files the layout does not have, unless named in ``include``.

``read_participant`` and ``refuse_duplicates`` are the building blocks (``python -m
lsa.collect`` reuses them); ``load_trials`` and ``load_frames`` apply them to a tree.
"""

from __future__ import annotations

import csv
import io
import json
import os
import re
import secrets
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from filelock import FileLock, Timeout

from lsa.data.fingerprint import trial_fingerprint
from lsa.data.schema import (
    SESSION_SCHEMA,
    STUDIES,
    TRIAL_FIELDS,
    TRIAL_FILE_SCHEMA,
    TRIAL_SCHEMA,
    LogError,
    check_participant_id,
    check_study,
    dumps,
    is_participant_id,
    record_checksum,
    sha256,
    validate,
)

# The layout of a log tree: file names and the files beside participant folders.
RECORD_NAME = re.compile(r"trial-([0-9]{3,})\.json", re.ASCII)
FRAMES_NAME = re.compile(r"trial-([0-9]{3,})-frames\.csv", re.ASCII)
SESSION_FILE = "session.json"
LOCK_FILE = ".lsa-writer.lock"
SYNTHETIC_MARKER = "SYNTHETIC.txt"  # written by lsa.study.synthetic in each simulated participant's folder
# Files a log tree may hold besides participant folders (never read as data).
DOCUMENT_FILES = ("README.md", "datapackage.json")


# Bounds checked before any JSON is parsed: the kit's files are small and shallow (a published
# CR5 log, the largest, is 1.4 MB; a datapackage.json nests 5 deep), while json's recursive
# decoder dies with a RecursionError near depth 1000 and a huge file is held whole in memory.
MAX_JSON_BYTES = 16 << 20
MAX_JSON_DEPTH = 64
_JSON_STRING = re.compile(rb'"(?:[^"\\]+|\\.)*"?')  # the closing quote optional: never backtracks
_NOT_BRACKET = bytes(sorted(set(range(256)) - set(b"[]{}")))


def json_depth(data: bytes) -> int:
    """How deep the arrays and objects of JSON text ``data`` nest (brackets inside strings
    do not count), found without parsing it."""
    brackets = np.frombuffer(_JSON_STRING.sub(b"", data).translate(None, _NOT_BRACKET), np.uint8)
    if not brackets.size:
        return 0
    return int(np.cumsum(np.where((brackets == ord("[")) | (brackets == ord("{")), 1, -1)).max())


def parse_json(data: bytes, origin):
    """Parse JSON bytes strictly (UTF-8, no NaN/Infinity, at most ``MAX_JSON_BYTES`` and
    ``MAX_JSON_DEPTH`` deep); LogError names ``origin``."""
    def no_constants(name):
        raise ValueError(f"{name} is not a finite number")
    if len(data) > MAX_JSON_BYTES:
        raise LogError(f"{origin}: over {MAX_JSON_BYTES >> 20} MiB; not a file the kit writes")
    few = data.count(b"[") + data.count(b"{") <= MAX_JSON_DEPTH  # a record: no scan needed
    if not few and (depth := json_depth(data)) > MAX_JSON_DEPTH:
        raise LogError(f"{origin}: JSON nested {depth} deep, over the {MAX_JSON_DEPTH} the kit reads; "
                       "not a file the kit writes")
    try:
        return json.loads(data.decode("utf-8"), parse_constant=no_constants)
    except (UnicodeDecodeError, ValueError) as exc:  # JSONDecodeError is a ValueError
        raise LogError(f"{origin}: not valid UTF-8 JSON ({exc})") from None


def read_json(path: Path):
    """Parse a JSON file by ``parse_json``'s rules, reading no more than its size cap."""
    with open(path, "rb") as fh:
        data = fh.read(MAX_JSON_BYTES + 1)  # bounded: a FIFO or /dev/zero reports no size
    return parse_json(data, path)


def frame_columns(dim: int, n_goals: int) -> list[str]:
    """Columns of the per-frame table for positions of ``dim`` coordinates."""
    axes = "xyz"[:dim]
    vec = lambda name: [f"{name}_{c}" for c in axes]  # noqa: E731
    return (["t", "lateness", *vec("s"), *vec("a_h"), *vec("a_r"), *vec("a")]
            + [f"belief_{i}" for i in range(n_goals)] + ["theta_star", "beta", "legibility"])


def _fsync_dir(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomic(path: Path, write, *, binary: bool = False, overwrite: bool = False) -> None:
    """Write through a temporary file in the same folder, then rename: all or nothing.

    ``write(fh)`` fills the file. Unless ``overwrite``, an existing ``path`` is never
    replaced (logged data are immutable; a hard link publishes the file only if the
    name is free) and LogError says so. Files get mode 0666 less the umask, like any
    file the user creates; only the temporary file this call made is ever removed.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{secrets.token_hex(6)}.tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
    try:
        with os.fdopen(fd, "wb" if binary else "w", **({} if binary else {"newline": "", "encoding": "utf-8"})) as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        if overwrite:
            os.replace(tmp, path)
        else:
            try:
                os.link(tmp, path)
            except FileExistsError:
                raise LogError(f"{path} already exists; logged trials are never overwritten") from None
        _fsync_dir(path.parent)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def participant_folder(root, study: str, participant: str) -> Path:
    """``root/<study>/<participant>`` after checking both names (nothing can escape ``root``)."""
    return Path(root) / check_study(study) / check_participant_id(participant)


def completed_trials(folder: Path) -> list[int]:
    """The trial numbers whose records a participant folder holds (read only: no lock is taken)."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    return sorted(int(m.group(1)) for p in folder.iterdir() if (m := RECORD_NAME.fullmatch(p.name)))


class TrialLogger:
    """Writes one participant's trials under ``<root>/<study>/<participant>/``.

    Opening a participant who already has trials raises unless ``resume=True``,
    which continues at the next trial index. While open, the logger holds an
    exclusive lock on the folder: a second writer (another process, notebook or
    session) gets LogError naming the folder. ``close()`` (or the end of a ``with``
    block) releases it; a closed logger takes the lock again on its next write.
    Each trial is written atomically when it ends (frames first, then the record
    that marks it complete and carries the frames' sha256), so an interruption
    loses at most the trial in progress.
    """

    def __init__(self, root, study: str, participant: str, *, resume: bool = False):
        self.folder = participant_folder(root, study, participant)
        self.study, self.participant = study, participant
        self._refuse_existing(resume)
        self.folder.mkdir(parents=True, exist_ok=True)
        self._lock = FileLock(self.folder / LOCK_FILE, timeout=0, preserve_lock_file=True)
        self._acquire()
        self._refuse_existing(resume)  # again, now that no one else can write
        self._next = self.next_trial

    def _refuse_existing(self, resume: bool) -> None:
        done = self.completed_trials()
        if done and not resume:
            raise LogError(
                f"participant {self.participant} already has {len(done)} trial(s) in {self.folder}; "
                f"pass resume=True to continue at trial {max(done) + 1}, or use a new participant ID")

    def _acquire(self) -> None:
        try:
            self._lock.acquire()
        except Timeout:
            raise LogError(f"{self.folder} is being written by another session or process "
                           f"(lock {LOCK_FILE}); close it first, or use another participant ID") from None

    def close(self) -> None:
        """Release the folder's lock (the logger can still write later, if no one else holds it)."""
        self._lock.release(force=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def completed_trials(self) -> list[int]:
        return completed_trials(self.folder)

    @property
    def next_trial(self) -> int:
        done = self.completed_trials()
        return max(done) + 1 if done else 1

    def write(self, record: dict, frames: pd.DataFrame) -> Path:
        """Log one finished trial as the next trial number; returns the record's path.

        The logger owns ``study``, ``participant`` and ``trial``: a record that sets
        them is refused, as is any value the schema does not allow (LogError names it).
        """
        owned = sorted({"study", "participant", "trial"} & set(record))
        if owned:
            raise LogError(f"trial record sets {owned}: the logger writes those itself")
        if not isinstance(frames, pd.DataFrame) or "t" not in frames:
            raise LogError("trial frames must be a DataFrame with a 't' column")
        if not self._lock.is_locked:
            self._acquire()
        n = self.next_trial
        if n != self._next:
            raise LogError(f"{self.folder}: the next trial is {n} on disk but {self._next} here; trials "
                           "appeared or vanished while this logger was closed. Open the participant again")
        record = _jsonable({"study": self.study, "participant": self.participant, "trial": n, **record})
        unknown, missing = set(record) - set(TRIAL_FIELDS), set(TRIAL_FIELDS) - set(record)
        if unknown or missing:
            raise LogError(f"trial record: unknown fields {sorted(unknown)}, missing {sorted(missing)}")
        validate(record, TRIAL_SCHEMA, f"trial {n} of {self.folder}")
        frames_bytes = frames.to_csv(index=False, float_format="%.17g", lineterminator="\n").encode()
        record["frames_sha256"] = sha256(frames_bytes)
        record["record_sha256"] = record_checksum(record)
        frames_path, record_path = self.folder / f"trial-{n:03d}-frames.csv", self.folder / f"trial-{n:03d}.json"
        if frames_path.exists():  # an interrupted trial's frames: kept aside, never deleted
            os.rename(frames_path, frames_path.with_name(f".{frames_path.name}.interrupted-{secrets.token_hex(4)}"))
        write_atomic(frames_path, lambda fh: fh.write(frames_bytes), binary=True)
        write_atomic(record_path, lambda fh: fh.write(dumps(record)))
        self._next = n + 1
        return record_path


def _jsonable(record: dict) -> dict:
    def conv(v):
        if v is None or (isinstance(v, float) and np.isnan(v)) or v is pd.NA:
            return None
        if isinstance(v, np.generic):
            return v.item()
        return v
    return {k: conv(v) for k, v in record.items()}


def read_session(folder) -> dict | None:
    """The validated ``session.json`` of a participant folder, or None when it has none."""
    path = Path(folder) / SESSION_FILE
    if not path.exists():
        return None
    return validate(read_json(path), SESSION_SCHEMA, path)


def write_session(folder, settings: dict) -> None:
    """Write a new ``session.json`` (validated; an existing one is never replaced)."""
    path = Path(folder) / SESSION_FILE
    validate(settings, SESSION_SCHEMA, path)
    write_atomic(path, lambda fh: fh.write(dumps(settings)))


@dataclass(frozen=True)
class TrialFile:
    """One validated trial on disk: its record (the schema's fields), files and checksums."""

    record: dict
    path: Path
    frames: Path
    sha256: str  # of the record file's bytes


def _is_kit_aside(name: str) -> bool:
    """Hidden files are never data: the lock, temporaries and interrupted frames the writer kept."""
    return name.startswith(".")


def _included(path: Path, include: list[Path]) -> bool:
    """``path`` is, or lies inside, a path named in ``include`` (already resolved)."""
    if not include:
        return False
    path = path.resolve()
    return any(path == p or p in path.parents for p in include)


def read_participant(folder, *, study: str | None = None, include: Iterable = ()) -> list[TrialFile]:
    """Validate one participant folder and return its trials in trial order.

    Refuses (LogError naming the file and the way past it): a record that fails the
    schema, or whose name, folder or ``study`` disagree with its content; a record
    whose frames file is missing or whose bytes differ from the sha256 it carries;
    a file or folder the layout does not have (frames without a record among them);
    a missing or corrupt ``session.json``; values that differ from the record's own checksum;
    a gap in the trial numbers or fewer trials than the session's protocol has
    (an unfinished session: include the folder to analyse it anyway). Frames of an interrupted trial (no record) and hidden
    files (the writer's lock and temporaries) are not data and are skipped.

    Parameters
    ----------
    folder : path
        ``<root>/<study>/<participant>``, or a folder named in ``include``.
    study : str, optional
        The study folder it sits in; records must agree. Default: its parent's name
        when that is a known study, else unchecked.
    include : iterable of paths
        Files or folders accepted although the layout does not have them. An
        included folder is read itself as a participant folder whose name is not
        checked; an included file is left unread.

    Returns
    -------
    list of TrialFile
    """
    folder = Path(folder)
    include = _resolved(include)
    own_name = not _included(folder, include)
    if own_name:
        check_participant_id_of(folder)
    if study is None and folder.parent.name in STUDIES:
        study = folder.parent.name
    session = read_session(folder)
    inner = [p for p in include if folder.resolve() in p.parents]  # included strays inside this folder
    records, frames, strays = {}, {}, []
    for path in sorted(folder.iterdir()):
        if _is_kit_aside(path.name) or _included(path, inner):
            continue
        if (m := RECORD_NAME.fullmatch(path.name)) and path.is_file():
            records[path] = int(m.group(1))
        elif (m := FRAMES_NAME.fullmatch(path.name)) and path.is_file():
            frames[int(m.group(1))] = path
        elif path.name not in (SESSION_FILE, SYNTHETIC_MARKER):
            strays.append(path)
    if strays:
        kind = "folder" if strays[0].is_dir() else "file"
        raise LogError(f"{strays[0]}: a {kind} that is not part of the log layout; move it out, or pass "
                       f"include=[{str(strays[0])!r}] (--include) to accept it")
    orphans = sorted(set(frames) - set(records.values()))
    if orphans:
        path = frames[orphans[0]]
        raise LogError(f"{path}: frames without their record (a deleted record, or a write cut short; "
                       "resuming the session sets them aside); pass "
                       f"include=[{str(path)!r}] (--include) to leave it unread")
    out = _read_records(folder, records, frames, study, own_name)
    _check_complete(folder, out, session, own_name)
    return out


def _check_complete(folder: Path, files: list[TrialFile], session: dict | None, own_name: bool) -> None:
    """Trials 1..N of the session's N, no gap, no missing session: else something was lost."""
    if not own_name:
        return  # an included folder: the caller accepted it as it is
    past = f"; pass include=[{str(folder)!r}] (--include) to read it as it is"
    if files and session is None:
        raise LogError(f"{folder}: trials without a {SESSION_FILE}{past}")
    numbers = [f.record["trial"] for f in files]
    if numbers != list(range(1, len(numbers) + 1)):
        gap = min(set(range(1, max(numbers) + 1)) - set(numbers))
        raise LogError(f"{folder}: trial {gap} is missing (trials must run 1, 2, ... without gaps){past}")
    if session is not None and len(numbers) != session["trials"]:
        raise LogError(f"{folder}: {len(numbers)} of the session's {session['trials']} trials are logged: an "
                       f"unfinished (or damaged) session{past}")
    mixed = [f.path for f in files if session is not None and f.record["synthetic"] != session["synthetic"]]
    if mixed:
        raise LogError(f"{mixed[0]}: 'synthetic' disagrees with {SESSION_FILE}")


def _read_records(folder, records, frames, study, own_name) -> list[TrialFile]:
    out = []
    for path, n in records.items():
        data = path.read_bytes()
        rec = validate(read_json(path), TRIAL_FILE_SCHEMA, path)
        if rec["record_sha256"] != record_checksum(rec):
            raise LogError(f"{path}: its values differ from its record_sha256 (edited or damaged)")
        if path.name != f"trial-{rec['trial']:03d}.json":
            raise LogError(f"{path}: the file name disagrees with its content (trial {rec['trial']})")
        if own_name and rec["participant"] != folder.name:
            raise LogError(f"{path}: participant {rec['participant']!r} in a folder named {folder.name!r}")
        if study is not None and rec["study"] != study:
            raise LogError(f"{path}: study {rec['study']!r} in the {study!r} study folder")
        frames_path = frames.get(n)
        if frames_path is None:
            raise LogError(f"{path}: its frames file trial-{n:03d}-frames.csv is missing")
        if sha256(frames_path.read_bytes()) != rec["frames_sha256"]:
            raise LogError(f"{frames_path}: bytes differ from the sha256 its record {path.name} carries "
                           "(truncated, changed or another trial's frames)")
        out.append(TrialFile({k: rec[k] for k in TRIAL_FIELDS}, path, frames_path, sha256(data)))
    return sorted(out, key=lambda f: f.record["trial"])


def check_participant_id_of(folder: Path) -> None:
    try:
        check_participant_id(folder.name)
    except ValueError:
        raise LogError(f"{folder}: a folder whose name is not a participant ID; move it out, or pass "
                       f"include=[{str(folder)!r}] (--include) to read it as a participant folder") from None


def refuse_duplicates(files: Iterable[TrialFile]) -> None:
    """Refuse trials that would be counted twice: the same (study, participant, trial),
    identical record bytes under two names, or one trial's content (frames and answers,
    ``lsa.data.fingerprint``) under another participant or trial number, as a renamed and
    edited copy has it. LogError names both files."""
    files = list(files)
    by_key, by_hash = {}, {}
    for f in files:
        key = (f.record["study"], f.record["participant"], f.record["trial"])
        for seen, k, what in ((by_key, key, f"{key[1]} trial {key[2]} of {key[0]}"),
                              (by_hash, f.sha256, "identical content")):
            if k in seen:
                raise LogError(f"{f.path} and {seen[k]}: {what} twice; remove one copy "
                               "(the statistics would count it twice)")
            seen[k] = f.path
    refuse_same_content((f.path, trial_fingerprint(f.record, f.frames.read_bytes())) for f in files)


def refuse_same_content(trials: Iterable[tuple]) -> None:
    """Refuse two trials with one content fingerprint (``lsa.data.fingerprint.trial_fingerprint``):
    ``trials`` are (where, fingerprint) pairs, ``where`` naming each in the message."""
    owner = {}
    for where, digest in trials:
        if digest in owner:
            raise LogError(f"{where} is the same trial as {owner[digest]} (same frames and answers); "
                           "a copied trial is counted once, so remove the copy")
        owner[digest] = where


def participant_folders(root, include: Iterable = ()) -> list[Path]:
    """The participant folders of a log tree, checking its layout.

    ``root`` may be a participant folder, a study folder (named after a study in
    ``STUDIES``, or holding participant folders) or a root holding study folders.
    A folder or file that does not belong there raises LogError, unless ``include``
    names it (an included folder is then read as a participant folder).
    """
    root = Path(root)
    if not root.is_dir():
        raise LogError(f"{root}: no such folder of trial logs")
    include = _resolved(include)
    names = [p.name for p in root.iterdir()]
    if any(RECORD_NAME.fullmatch(n) or n == SESSION_FILE for n in names):
        found = [root]
    elif root.name in STUDIES or (not set(names) & set(STUDIES) and any(is_participant_id(n) for n in names)):
        found = _children(root, check_participant_id_of, include)
    else:
        found = [q for s in _children(root, _check_study_folder, include)
                 for q in ([s] if _included(s, include) else _children(s, check_participant_id_of, include))]
    nested = [p for p in include if p.is_dir() and root.resolve() in p.parents]
    return sorted({p.resolve(): p for p in [*found, *nested]}.values())


def _resolved(include: Iterable) -> list[Path]:
    out = [Path(p).resolve() for p in include]
    for p in out:
        if not p.exists():
            raise LogError(f"{p}: named in include but does not exist")
    return out


def _check_study_folder(p: Path) -> None:
    if p.name not in STUDIES:
        raise LogError(f"{p}: a folder that is not a study ({list(STUDIES)}); move it out, or pass "
                       f"include=[{str(p)!r}] (--include) to read it as a participant folder")


def _children(folder: Path, check, include) -> list[Path]:
    out = []
    for p in sorted(folder.iterdir()):
        if _is_kit_aside(p.name) or (p.is_file() and p.name in DOCUMENT_FILES):
            continue
        if _included(p, include):
            if p.is_dir():
                out.append(p)
            continue
        if not p.is_dir():
            raise LogError(f"{p}: a file that is not part of the log layout; move it out, or pass "
                           f"include=[{str(p)!r}] (--include) to accept it")
        check(p)
        out.append(p)
    return out


def read_tree(root, include: Iterable = ()) -> list[TrialFile]:
    """Every trial below ``root``, validated and free of duplicates (see ``participant_folders``).
    A ``datapackage.json`` in ``root`` is a roster: the tree must match it (``check_datapackage``)."""
    files = [f for folder in participant_folders(root, include)
             for f in read_participant(folder, include=include)]
    if not files:
        raise LogError(f"no trial records (trial-NNN.json) below {root}")
    refuse_duplicates(files)
    if (Path(root) / "datapackage.json").is_file():
        check_datapackage(root, files)
    return files


def check_datapackage(root, files: list[TrialFile]) -> None:
    """Check a tree against the ``datapackage.json`` written for it (``datapackage``): every
    file it lists present with its sha256, and every trial file listed. Without this roster,
    a participant whose every file was removed would look like one never recorded."""
    path = Path(root) / "datapackage.json"
    descriptor = read_json(path)
    try:
        listed = {Path(root) / r["path"]: r["hash"].removeprefix("sha256:") for r in descriptor["resources"]}
    except (KeyError, TypeError, AttributeError):
        raise LogError(f"{path}: not a data package descriptor with resources of path and hash") from None
    for p, digest in listed.items():
        if not p.is_file() or sha256(p.read_bytes()) != digest:
            raise LogError(f"{path} lists {p}, which is {'changed' if p.is_file() else 'missing'}; restore it, "
                           "or remove datapackage.json to read the tree without its roster")
    unlisted = [p for f in files for p in (f.path, f.frames) if p not in listed]
    if unlisted:
        raise LogError(f"{unlisted[0]}: not listed in {path}; write the package again (lsa.data.logs.datapackage) "
                       "if it belongs to the data")


def trial_table(files: list[TrialFile]) -> pd.DataFrame:
    table = pd.DataFrame([f.record for f in files], columns=list(TRIAL_FIELDS))
    return coerce_trials(table, [f.path for f in files])


def load_trials(root, include: Iterable = ()) -> pd.DataFrame:
    """All trial records below ``root`` as one tidy DataFrame, validated.

    Parameters
    ----------
    root : path
        A log root, study folder or participant folder (see ``participant_folders``).
    include : iterable of paths
        Stray files or folders to accept (see ``read_participant``); by default
        anything the layout does not have is refused, as are duplicates.

    Returns
    -------
    DataFrame
        One row per trial, columns ``TRIAL_FIELDS`` with their dtypes.
    """
    return trial_table(read_tree(root, include))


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


def read_frames(f: TrialFile) -> pd.DataFrame:
    """One trial's frame table (its bytes already checked against the record's sha256)."""
    text = f.frames.read_text(encoding="utf-8")
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or "t" not in rows[0] or any(len(r) != len(rows[0]) for r in rows):
        raise LogError(f"{f.frames}: not a complete frames table (header with 't', equal-length rows)")
    frame = pd.read_csv(io.StringIO(text))
    for name in ("trial", "participant", "study"):
        frame.insert(0, name, f.record[name])
    return frame


def load_frames(root, include: Iterable = ()) -> pd.DataFrame:
    """All per-frame tables below ``root``, with study, participant and trial columns
    taken from each frame file's own record (never from folder names)."""
    return pd.concat([read_frames(f) for f in read_tree(root, include)], ignore_index=True)


_FRAME_TYPES = {"theta_star": "integer", "sim_mode": "string"}


def datapackage(root, *, basepath=None, schemas: str | None = None, include: Iterable = ()) -> dict:
    """A Frictionless Data Package descriptor of a log tree.

    Written as ``<root>/datapackage.json`` it is also the tree's roster: the loaders then
    refuse a tree that lost, changed or gained a trial file. Every frames CSV is a tabular resource with its table schema, every record and
    session file a JSON resource, and each carries its sha256, so ``frictionless
    validate datapackage.json`` checks the frames' types and every file's bytes
    without the kit.

    Parameters
    ----------
    root : path
        The log tree (refused as ``load_trials`` would refuse it).
    basepath : path, optional
        Folder the resource paths are relative to (where ``datapackage.json`` goes); default ``root``.
    schemas : str, optional
        Path, relative to ``basepath``, of a copy of ``data/schema``: the JSON resources
        then name their JSON Schema in ``jsonschema``.
    """
    root = Path(root)
    if (root / "datapackage.json").exists():
        raise LogError(f"{root / 'datapackage.json'} exists; remove it first to describe the tree anew")
    base = Path(basepath) if basepath is not None else root
    rel = lambda p: p.relative_to(base).as_posix()  # noqa: E731
    ident = lambda p: rel(p).lower().replace("/", "-").replace("_", "-").replace(".", "-")  # noqa: E731
    refer = lambda name: {"jsonschema": f"{schemas}/{name}"} if schemas else {}  # noqa: E731
    resources, files = [], read_tree(root, include)
    for f in files:
        header = f.frames.read_text(encoding="utf-8").split("\n", 1)[0].split(",")
        resources.append({"name": ident(f.frames), "path": rel(f.frames), "profile": "tabular-data-resource",
                          "format": "csv", "hash": f"sha256:{sha256(f.frames.read_bytes())}",
                          "schema": {"fields": [{"name": c, "type": _FRAME_TYPES.get(c, "number")} for c in header]}})
        resources.append({"name": ident(f.path), "path": rel(f.path), "format": "json",
                          "hash": f"sha256:{f.sha256}", **refer("trial.schema.json")})
    for s in sorted({f.path.parent / SESSION_FILE for f in files}):
        if s.exists():
            resources.append({"name": ident(s), "path": rel(s), "format": "json",
                              "hash": f"sha256:{sha256(s.read_bytes())}", **refer("session.schema.json")})
    return {"name": "lsa-trial-logs", "title": "lsa trial logs", "profile": "data-package",
            "description": "Trial records (trial-NNN.json), per-frame tables (trial-NNN-frames.csv) and "
                           "session files of the lsa kit; the data dictionary is the kit's data/README.md",
            "resources": resources}
