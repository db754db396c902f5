"""Merge a class's sessions (exported zips or log folders) into one dataset, refusing what
would change the statistics.

Every participant is validated before anything is written, by the loader's own rules
(``lsa.data.logs.read_participant``: the ID rule, the schema, names that agree with their
content, frames bound to their records, no gap, no stray file, a complete session unless
``include`` names it) and, for a zip, the sha256 of every file against its
``lsa-export.json``. Then the merge refuses:

* a participant ID that arrives twice (two sources, or a source and the dataset
  already collected) unless the two are byte-identical copies of what the dataset
  already holds, which are skipped, never counted twice;
* a trial counted twice (``lsa.data.logs.refuse_duplicates``), or whose frames and
  answers equal another trial's under another participant or trial number (a copied
  folder, renamed and edited);
* real and simulated (synthetic) participants in one dataset.

The dataset is the kit's usual layout, ``<out>/<study>/<participant>/``, so
``lsa.analysis``, the notebooks and plain pandas read it, described by
``datapackage.json`` (a Frictionless Data Package, ``lsa.data.logs.datapackage``) whose
``lsa_dataset`` names it (the name tables and figures carry) and says which study it is
and whether it is synthetic. Nothing in it names a person or the machine a session came
from. Each participant folder appears whole or not at all (written aside, then renamed).
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

from filelock import FileLock, Timeout

from lsa.data import __version__
from lsa.data.export import FORMAT, MANIFEST, session_files
from lsa.data.logs import (
    FRAMES_NAME,
    RECORD_NAME,
    SESSION_FILE,
    STUDIES,
    SYNTHETIC_MARKER,
    LogError,
    TrialFile,
    check_participant_id,
    datapackage,
    participant_folders,
    read_participant,
    refuse_duplicates,
    sha256,
    write_atomic,
)

DESCRIPTOR = "datapackage.json"
MAX_ZIP_BYTES = 1 << 30  # uncompressed; a session is a few MB, a larger zip is not one
IDENTITY = ("participant", "trial", "record_sha256")  # what a renamed copy changes


@dataclass
class Session:
    """One participant's files as found in a source (a zip, a folder, the dataset itself)."""

    source: str  # for messages only; never written to the dataset
    study: str
    participant: str
    folder: Path  # the participant folder on disk (a zip's is unpacked into a staging folder)
    files: dict[str, bytes] = field(repr=False)
    included: bool = False  # taken as it is (an unfinished session, say), as --include asks
    trials: list[TrialFile] = field(default_factory=list, repr=False)

    @property
    def synthetic(self) -> bool:
        return any(f.record["synthetic"] for f in self.trials)

    def fingerprints(self) -> dict[str, str]:
        """Record name -> sha256 of the trial without its identity (participant, trial number,
        the record's own checksum): its frames and every other field. Equal fingerprints are
        one trial logged twice."""
        out = {}
        for name in self.files:
            if RECORD_NAME.fullmatch(name):
                rec = {k: v for k, v in json.loads(self.files[name]).items() if k not in IDENTITY}
                frames = self.files.get(name.replace(".json", "-frames.csv"), b"")
                out[name] = sha256(json.dumps(rec, sort_keys=True).encode() + b"\0" + frames)
        return out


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


def _json(data: bytes, origin: str):
    try:
        return json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise LogError(f"{origin}: not valid JSON ({exc})") from None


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
        if not name.startswith(prefix) or not (short in (SESSION_FILE, SYNTHETIC_MARKER)
                                               or RECORD_NAME.fullmatch(short) or FRAMES_NAME.fullmatch(short)):
            raise LogError(f"{path}: member {name!r} is not a file the logger writes in {prefix}")
        if sha256(data) != listed[name]:
            raise LogError(f"{path}: {name} does not match its sha256 in {MANIFEST} (changed after export)")
        files[short] = data
    folder = Path(staging) / study / pid
    folder.mkdir(parents=True)
    for short, data in files.items():
        (folder / short).write_bytes(data)
    return Session(str(path), study, pid, folder, files)


def find_sessions(folder, study: str, include=()) -> tuple[list[Session], list[str]]:
    """The participant folders of a log tree (``lsa.data.logs.participant_folders``) that
    belong to ``study``; returns them and notes on the other studies' folders skipped."""
    found, notes = [], []
    for here in participant_folders(folder, include):
        if here.parent.name != study:
            notes.append(f"{here}: a {here.parent.name} session, not {study}: skipped")
            continue
        found.append(Session(str(here), study, here.name, here, session_files(here, study)))
    return found, notes


def validate(session: Session) -> Session:
    """Check one participant by the loader's rules; keeps its validated trials."""
    include = [session.folder] if session.included else []
    session.trials = read_participant(session.folder, study=session.study, include=include)
    if not session.trials:
        raise LogError(f"{session.source}: no completed trials")
    return session


def dataset_info(folder) -> dict | None:
    """The ``lsa_dataset`` of a collected dataset (``folder`` = the dataset or its study folder)."""
    for candidate in (Path(folder), Path(folder).parent):
        path = candidate / DESCRIPTOR
        if path.is_file():
            return _json(path.read_bytes(), str(path)).get("lsa_dataset")
    return None


def dataset_name(folder) -> str | None:
    """The name a collected dataset was given (None for logs that were not collected)."""
    info = dataset_info(folder)
    return info["name"] if info else None


def _existing(out: Path, study: str, included: set[str]) -> list[Session]:
    base = out / study
    if not base.is_dir():
        return []
    return [validate(Session(f"{out} (already collected)", study, p.name, p, session_files(p, study),
                             included=p.name in included))
            for p in sorted(base.iterdir()) if p.is_dir() and not p.name.startswith(".")]


def _refuse_duplicates(new: list[Session], old: list[Session]) -> tuple[list[Session], list[str]]:
    """The sessions to add; identical copies of collected ones are dropped, anything else
    that repeats a participant or a trial is refused."""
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
    everyone = [*old, *add]
    refuse_duplicates(f for s in everyone for f in s.trials)
    owner: dict[str, str] = {}
    for s in everyone:
        for name, digest in s.fingerprints().items():
            here = f"{s.source}/{name}"
            if digest in owner:
                raise LogError(f"{here} is the same trial as {owner[digest]} (same frames and answers); "
                               f"a copied trial is counted once, so remove the copy")
            owner[digest] = here
    kinds = {s.synthetic: s for s in everyone}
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


def collect(sources, study: str, out, name: str | None = None, include=()) -> Result:
    """Validate every source, then add its participants to the dataset ``out``.

    ``sources`` are exported zips and folders of logs (searched for participant folders
    of ``study``). ``out`` is a new or empty folder, or a dataset collected before, to
    which new participants are added; ``name`` (default: the folder's name) labels it.
    ``include`` names sources (zips, folders) to take as they are, as the loaders'
    ``include`` does: an unfinished session, say. The dataset remembers them.
    """
    if study not in STUDIES:
        raise LogError(f"unknown study {study!r} (known: {', '.join(STUDIES)})")
    out = Path(out)
    descriptor = out / DESCRIPTOR
    if out.exists() and any(not p.name.startswith(".") for p in out.iterdir()) and not descriptor.exists():
        raise LogError(f"{out} is not empty and holds no {DESCRIPTOR}; collect into a new folder")
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    lock = out / ".collect.lock"
    try:
        with FileLock(lock, timeout=0):
            return _collect(sources, study, out, name, [Path(p).resolve() for p in include])
    except Timeout:
        raise LogError(f"{out} is being collected into by another process; wait for it to finish") from None
    finally:
        if created and not descriptor.exists() and [p.name for p in out.iterdir()] == [lock.name]:
            shutil.rmtree(out)  # a refused first collect leaves no folder behind


def _collect(sources, study, out, name, include) -> Result:
    previous = dataset_info(out) or {}
    if previous and previous.get("study") != study:
        raise LogError(f"{out} holds the {previous.get('study')} study, not {study}")
    name = name or previous.get("name") or out.resolve().name
    if previous and previous["name"] != name:
        raise LogError(f"{out} is the dataset {previous['name']!r}, not {name!r}")
    staging = Path(tempfile.mkdtemp(prefix=".staging-", dir=out))
    try:
        return _merge(sources, study, out, name, include, set(previous.get("included", [])), staging)
    finally:
        shutil.rmtree(staging)


def _merge(sources, study, out, name, include, included, staging) -> Result:
    taken = lambda p: any(p == q or q in p.parents for q in include)  # noqa: E731
    new, notes = [], []
    for k, src in enumerate(map(Path, sources)):
        if src.resolve().is_relative_to(out.resolve()):
            raise LogError(f"{src} is inside the dataset {out}; give the class's sessions, not the dataset")
        if src.is_dir():
            found, skipped = find_sessions(src, study, include)
            notes += skipped
        elif src.is_file() and src.suffix == ".zip":
            found = [read_zip(src, staging / str(k))]
            if found[0].study != study:
                notes.append(f"{src}: a {found[0].study} session, not {study}: skipped")
                continue
        else:
            raise LogError(f"{src}: neither a folder of logs nor an exported .zip")
        for s in found:
            s.included = taken(src.resolve()) if src.is_file() else taken(s.folder.resolve())
        new += found
    if not new:
        raise LogError(f"no {study} sessions in {', '.join(map(str, sources))}")
    for s in new:
        validate(s)
    old = _existing(out, study, included)
    add, already = _refuse_duplicates(new, old)
    for s in add:
        _write(s, out)
    included |= {s.participant for s in add if s.included}
    everyone = _existing(out, study, included)
    synthetic = any(s.synthetic for s in everyone)
    aside = out / f".{DESCRIPTOR}.previous"  # datapackage() describes a tree without a descriptor
    if (out / DESCRIPTOR).exists():
        os.replace(out / DESCRIPTOR, aside)
    try:
        package = datapackage(out, include=[out / study / p for p in sorted(included)])
    except BaseException:
        if aside.exists():
            os.replace(aside, out / DESCRIPTOR)
        raise
    package["lsa_dataset"] = {"name": name, "study": study, "synthetic": synthetic,
                              "collected_by": f"lsa {__version__}", "included": sorted(included),
                              "participants": {s.participant: len(s.trials) for s in everyone}}
    package["title"] = f"{name}: lsa {study} study sessions" + (" (SYNTHETIC)" if synthetic else "")
    write_atomic(out / DESCRIPTOR, lambda fh: json.dump(package, fh, indent=1), overwrite=True)
    aside.unlink(missing_ok=True)
    return Result(name, study, out, [s.participant for s in add], already, notes, len(everyone),
                  sum(len(s.trials) for s in everyone), synthetic)
