"""Merge a class's sessions (exported zips or log folders) into one dataset, refusing what
would change the statistics.

Every participant is validated before anything is written: the ID rule
(``check_participant_id``), file names that agree with their records, the record
schema, complete frames, trials numbered 1..n without a gap, and for a zip the sha256
of every file against its ``lsa-export.json``. Then the merge refuses:

* a participant ID that arrives twice (two sources, or a source and the dataset
  already collected) unless the two are byte-identical copies of what the dataset
  already holds, which are skipped, never counted twice;
* a trial whose frames and answers equal another trial's, under another participant or
  trial number (a copied folder or file, renamed and edited);
* real and simulated (synthetic) participants in one dataset.

The dataset is the kit's usual layout, ``<out>/<study>/<participant>/``, so
``lsa.analysis``, the notebooks and plain pandas read it, plus ``collection.json``:
its name (which tables and figures carry), the study, and each participant's files
with their sha256. Nothing in it names a person or the machine a session came from.
Each participant folder appears whole or not at all (written aside, then renamed).
"""

from __future__ import annotations

import io
import json
import math
import os
import shutil
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd
from filelock import FileLock, Timeout

from lsa.data import __version__
from lsa.data.export import FORMAT, FRAMES, MANIFEST, RECORD, SESSION_FILE, session_files, sha256
from lsa.data.logs import TRIAL_FIELDS, LogError, check_participant_id, coerce_trials, write_atomic

COLLECTION = "collection.json"
STUDIES = ("plane", "cr5")
MAX_ZIP_BYTES = 1 << 30  # uncompressed; a session is a few MB, a larger zip is not one
RATINGS = ("intuitiveness", "collaboration")


@dataclass
class Session:
    """One participant's files as found in a source (a zip, a folder, the dataset itself)."""

    source: str  # for messages only; never written to the dataset
    study: str
    participant: str
    folder: Path  # the participant folder on disk (a zip's is unpacked into a staging folder)
    files: dict[str, bytes] = field(repr=False)

    @property
    def synthetic(self) -> bool:
        return any(json.loads(self.files[n])["synthetic"] for n in self.files if RECORD.match(n))

    def fingerprints(self) -> dict[str, str]:
        """Record name -> sha256 of the trial without its identity (participant, trial number):
        its frames and every other field. Equal fingerprints are one trial logged twice."""
        out = {}
        for name in self.files:
            if RECORD.match(name):
                rec = json.loads(self.files[name])
                rec.pop("participant", None), rec.pop("trial", None)
                frames = self.files.get(name.replace(".json", "-frames.csv"), b"")
                out[name] = sha256(json.dumps(rec, sort_keys=True).encode() + b"\0" + frames)
        return out

    @property
    def trials(self) -> int:
        return sum(1 for n in self.files if RECORD.match(n))


@dataclass
class Result:
    name: str
    study: str
    out: Path
    added: list[str]
    already: list[str]
    skipped: list[str]  # notes about what was found but is not part of this study
    participants: int
    trials: int
    synthetic: bool


def read_zip(path, staging) -> Session:
    """The session inside an exported zip, every file checked against its manifest, then
    unpacked below ``staging`` (a fresh folder) as ``<study>/<participant>/``."""
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as zf:
            infos = [i for i in zf.infolist() if not i.is_dir()]
            if sum(i.file_size for i in infos) > MAX_ZIP_BYTES:
                raise LogError(f"{path}: over {MAX_ZIP_BYTES >> 20} MiB unpacked; not a session export")
            members = {i.filename: zf.read(i) for i in infos}
    except (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError) as exc:
        raise LogError(f"{path}: not a readable zip ({exc})") from None
    if MANIFEST not in members:
        raise LogError(f"{path}: no {MANIFEST}; export the session with the kit's Export button, "
                       f"or give its folder instead")
    manifest = _json(members.pop(MANIFEST), f"{path}:{MANIFEST}")
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise LogError(f"{path}: {MANIFEST} is not a {FORMAT} manifest")
    study, pid, listed = manifest.get("study"), manifest.get("participant"), manifest.get("files")
    if study not in STUDIES:  # both become folder names: nothing else may
        raise LogError(f"{path}: unknown study {study!r} in {MANIFEST}")
    try:
        check_participant_id(pid)
    except ValueError as exc:
        raise LogError(f"{path}: {exc}") from None
    prefix = f"{study}/{pid}/"
    if not isinstance(listed, dict) or set(listed) != set(members):
        extra = sorted(set(members) - set(listed or {}))
        lost = sorted(set(listed or {}) - set(members))
        raise LogError(f"{path}: files disagree with {MANIFEST} (not listed: {extra}, missing: {lost})")
    files = {}
    for name, data in members.items():
        short = name.removeprefix(prefix)
        if not name.startswith(prefix) or not (short == SESSION_FILE or RECORD.match(short) or FRAMES.match(short)):
            raise LogError(f"{path}: member {name!r} is not a file the logger writes in {prefix}")
        if sha256(data) != listed[name]:
            raise LogError(f"{path}: {name} does not match its sha256 in {MANIFEST} (changed after export)")
        files[short] = data
    folder = Path(staging) / str(study) / str(pid)
    folder.mkdir(parents=True)
    for short, data in files.items():
        (folder / short).write_bytes(data)
    return Session(str(path), str(study), str(pid), folder, files)


def find_sessions(folder, study: str) -> tuple[list[Session], list[str]]:
    """Participant folders (``.../<study>/<ID>/`` holding a session) below ``folder``.

    Returns the sessions of ``study`` and notes on the other studies' folders skipped.
    """
    folder = Path(folder)
    found, notes = [], []
    for marker in sorted(folder.rglob(SESSION_FILE)):
        here = marker.parent
        if here.parent.name != study:
            notes.append(f"{here}: a {here.parent.name} session, not {study}: skipped")
            continue
        found.append(Session(str(here), study, here.name, here, session_files(here)))
    for record in sorted(folder.rglob("trial-*.json")):
        if not (record.parent / SESSION_FILE).exists():
            raise LogError(f"{record}: a trial record in a folder without {SESSION_FILE}; "
                           f"give participant folders as the kit wrote them")
    return found, notes


def _json(data: bytes, origin: str):
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise LogError(f"{origin}: not valid JSON ({exc})") from None


def validate(session: Session) -> pd.DataFrame:
    """Check one participant's files; returns its trial records as a schema-typed table."""
    src, study, pid = session.source, session.study, session.participant
    try:
        check_participant_id(pid)
    except ValueError as exc:
        raise LogError(f"{src}: {exc}") from None
    if study not in STUDIES:
        raise LogError(f"{src}: unknown study {study!r} (known: {', '.join(STUDIES)})")
    if SESSION_FILE not in session.files:
        raise LogError(f"{src}: no {SESSION_FILE}")
    settings = _json(session.files[SESSION_FILE], f"{src}/{SESSION_FILE}")
    if not isinstance(settings, dict) or "seed" not in settings:
        raise LogError(f"{src}/{SESSION_FILE}: no seed; not a session file")
    records = sorted((int(m.group(1)), n) for n in session.files if (m := RECORD.match(n)))
    if not records:
        raise LogError(f"{src}: no completed trials")
    numbers = [k for k, _ in records]
    if numbers != list(range(1, len(numbers) + 1)):
        gaps = sorted(set(range(1, numbers[-1] + 1)) - set(numbers))
        raise LogError(f"{src}: trial(s) {gaps or numbers} missing or misnumbered; trials run 1..n")
    rows, origins = [], []
    for k, name in records:
        origin = f"{src}/{name}"
        rec = _json(session.files[name], origin)
        if not isinstance(rec, dict) or set(rec) != set(TRIAL_FIELDS):
            got = set(rec) if isinstance(rec, dict) else set()
            raise LogError(f"{origin}: fields differ from the schema (unknown {sorted(got - set(TRIAL_FIELDS))}, "
                           f"missing {sorted(set(TRIAL_FIELDS) - got)})")
        for key, want in (("participant", pid), ("study", study), ("trial", k)):
            if rec[key] != want:
                raise LogError(f"{origin}: {key} is {rec[key]!r} but the file says {want!r}")
        _check_values(rec, origin)
        _check_frames(session.files.get(f"trial-{name[6:-5]}-frames.csv"), f"{src}/trial-{name[6:-5]}-frames.csv")
        rows.append(rec)
        origins.append(origin)
    return coerce_trials(pd.DataFrame(rows, columns=list(TRIAL_FIELDS)), origins)


def _check_values(rec: dict, origin: str) -> None:
    for key, (dtype, _) in TRIAL_FIELDS.items():
        v = rec[key]
        if dtype == "Int64" and v is not None and not (isinstance(v, int) and -2**63 <= v < 2**63):
            raise LogError(f"{origin}: {key} is {v!r}, expected a 64-bit integer or null")
    for key in RATINGS:
        v = rec[key]
        if v is not None and not (isinstance(v, int) and not isinstance(v, bool) and 1 <= v <= 10):
            raise LogError(f"{origin}: {key} is {v!r}, expected an integer rating 1-10 or null")
    for key in ("duration", "control_effort"):
        v = rec[key]
        if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v >= 0):
            raise LogError(f"{origin}: {key} is {v!r}, expected a finite number >= 0")


def _check_frames(data: bytes | None, origin: str) -> None:
    if data is None:
        raise LogError(f"{origin}: missing (every trial record has its frames)")
    try:
        frames = pd.read_csv(io.BytesIO(data))
    except (ValueError, UnicodeDecodeError, pd.errors.ParserError) as exc:
        raise LogError(f"{origin}: not a readable CSV ({exc})") from None
    if "t" not in frames or frames.empty or frames.isna().all(axis=1).any() or frames["t"].isna().any():
        raise LogError(f"{origin}: empty, truncated or without its 't' column")


def dataset_name(folder) -> str | None:
    """The name a collected dataset was given, for ``folder`` = the dataset or its study folder."""
    for candidate in (Path(folder), Path(folder).parent):
        path = candidate / COLLECTION
        if path.is_file():
            return _json(path.read_bytes(), str(path))["name"]
    return None


def _existing(out: Path, study: str) -> list[Session]:
    base = out / study
    if not base.is_dir():
        return []
    return [Session(f"{out} (already collected)", study, p.name, p, session_files(p))
            for p in sorted(base.iterdir()) if p.is_dir() and not p.name.startswith(".")]


def _refuse_duplicates(new: list[Session], old: list[Session]) -> tuple[list[Session], list[str]]:
    """The sessions to add; identical copies of collected ones are dropped, anything else
    that repeats a participant or a file's bytes is refused."""
    held = {s.participant: s for s in old}
    seen: dict[str, Session] = {}
    add, already = [], []
    for s in new:
        if s.participant in seen:
            raise LogError(f"participant {s.participant} comes from both {seen[s.participant].source} "
                           f"and {s.source}; give each participant once")
        seen[s.participant] = s
        if s.participant in held:
            if held[s.participant].files != s.files:
                raise LogError(f"participant {s.participant} from {s.source} differs from the one already in "
                               f"{held[s.participant].source}; nothing is overwritten: collect it into a new folder")
            already.append(s.participant)
        else:
            add.append(s)
    owner: dict[str, str] = {}
    for s in [*old, *add]:
        for name, digest in s.fingerprints().items():
            here = f"{s.source}/{name}"
            if digest in owner:
                raise LogError(f"{here} is the same trial as {owner[digest]} (same frames and answers); "
                               f"a copied trial is counted once, so remove the copy")
            owner[digest] = here
    kinds = {s.synthetic: s for s in [*old, *add]}
    if len(kinds) == 2:
        raise LogError(f"{kinds[True].source} is synthetic (simulated participants) and {kinds[False].source} "
                       f"is not; collect them into separate datasets")
    return add, already


def _write(session: Session, out: Path) -> None:
    base = out / session.study
    base.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{session.participant}.", dir=base))
    try:
        for name, data in session.files.items():
            (tmp / name).write_bytes(data)
            os.chmod(tmp / name, 0o644)
        os.chmod(tmp, 0o755)
        os.rename(tmp, base / session.participant)  # fails rather than merge into an existing folder
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def collect(sources, study: str, out, name: str | None = None) -> Result:
    """Validate every source, then add its participants to the dataset ``out``.

    ``sources`` are exported zips and folders of logs (searched for participant folders
    of ``study``). ``out`` is a new or empty folder, or a dataset collected before, to
    which new participants are added; ``name`` (default: the folder's name) labels it.
    """
    if study not in STUDIES:
        raise LogError(f"unknown study {study!r} (known: {', '.join(STUDIES)})")
    out = Path(out)
    manifest_path = out / COLLECTION
    if out.exists() and any(not p.name.startswith(".") for p in out.iterdir()) and not manifest_path.exists():
        raise LogError(f"{out} is not empty and holds no {COLLECTION}; collect into a new folder")
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    lock = out / ".collect.lock"
    try:
        with FileLock(lock, timeout=0):
            return _collect(sources, study, out, name, manifest_path)
    except Timeout:
        raise LogError(f"{out} is being collected into by another process; wait for it to finish") from None
    finally:
        if created and not manifest_path.exists() and [p.name for p in out.iterdir()] == [lock.name]:
            shutil.rmtree(out)  # a refused first collect leaves no folder behind


def _collect(sources, study, out, name, manifest_path) -> Result:
    previous = _json(manifest_path.read_bytes(), str(manifest_path)) if manifest_path.exists() else {}
    if previous and previous.get("study") != study:
        raise LogError(f"{out} holds the {previous.get('study')} study, not {study}")
    name = name or previous.get("name") or out.resolve().name
    if previous and previous["name"] != name:
        raise LogError(f"{out} is the dataset {previous['name']!r}, not {name!r}")
    staging = Path(tempfile.mkdtemp(prefix=".staging-", dir=out))
    try:
        return _merge(sources, study, out, name, manifest_path, staging)
    finally:
        shutil.rmtree(staging)


def _merge(sources, study, out, name, manifest_path, staging) -> Result:
    new, notes = [], []
    for k, src in enumerate(map(Path, sources)):
        if src.resolve().is_relative_to(out.resolve()):
            raise LogError(f"{src} is inside the dataset {out}; give the class's sessions, not the dataset")
        if src.is_dir():
            found, skipped = find_sessions(src, study)
            new += found
            notes += skipped
        elif src.is_file() and src.suffix == ".zip":
            s = read_zip(src, staging / str(k))
            if s.study != study:
                notes.append(f"{src}: a {s.study} session, not {study}: skipped")
                continue
            new.append(s)
        else:
            raise LogError(f"{src}: neither a folder of logs nor an exported .zip")
    if not new:
        raise LogError(f"no {study} sessions in {', '.join(map(str, sources))}")
    for s in new:
        validate(s)
    old = _existing(out, study)
    add, already = _refuse_duplicates(new, old)
    for s in add:
        _write(s, out)
    everyone = _existing(out, study)
    synthetic = any(s.synthetic for s in everyone)
    manifest = {"name": name, "study": study, "synthetic": synthetic, "collected_by": f"lsa {__version__}",
                "participants": {s.participant: {"trials": s.trials,
                                                 "files": {n: sha256(d) for n, d in sorted(s.files.items())}}
                                 for s in everyone}}
    write_atomic(manifest_path, lambda fh: json.dump(manifest, fh, indent=1), overwrite=True)
    return Result(name, study, out, [s.participant for s in add], already, notes, len(everyone),
                  sum(s.trials for s in everyone), synthetic)
