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
from.

A collect is all or nothing: the dataset as it will be is built beside the old one (hard
links to the files it holds, then the new participants and a new ``datapackage.json``),
read as the loaders read it, and swapped in with one rename (``_swap``). A refused collect
leaves the dataset as it was, byte for byte. Its input is bounded: every source together
unpacks to at most ``MAX_INPUT_BYTES``, refused by the zips' declared sizes and the folders'
file sizes before anything is read, and a zip member is unpacked a chunk at a time, never
past the size it declares.
"""

from __future__ import annotations

import ctypes
import errno
import glob
import hmac
import json
import os
import re
import shutil
import tempfile
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path

from filelock import FileLock, Timeout

from lsa.data import __version__
from lsa.data.export import (
    CLASS_KEY,
    FORMAT,
    MANIFEST,
    SIGNATURE,
    class_key,
    session_files,
    signature,
)
from lsa.data.logs import (
    FRAMES_NAME,
    RECORD_NAME,
    SESSION_FILE,
    SYNTHETIC_MARKER,
    TrialFile,
    datapackage,
    parse_json,
    participant_folders,
    read_json,
    read_participant,
    refuse_duplicates,
    write_atomic,
)
from lsa.data.schema import STUDIES, LogError, check_participant_id, sha256

DESCRIPTOR = "datapackage.json"
MAX_INPUT_BYTES = 512 << 20  # all sources of one collect, unpacked: a paper-protocol session is ~2 MB
MAX_FILE_BYTES = 64 << 20  # one file of a session: a trial's frames table is under 1 MB
LOCK_NAME = ".collect.lock"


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


class Budget:
    """What is left of ``MAX_INPUT_BYTES`` for one collect's sources."""

    def __init__(self):
        self.limit = self.left = MAX_INPUT_BYTES

    def take(self, size: int, origin) -> None:
        self.left -= size
        if self.left < 0:
            raise LogError(f"{origin}: with it the sources unpack to over {self.limit / 2**20:g} MiB, more than a "
                           "class's sessions; collect them in batches (each collect adds to the dataset)")


# What zipfile raises on a damaged, encrypted or exotic archive (a bad member surfaces only when read).
_ZIP_ERRORS = (zipfile.BadZipFile, zipfile.LargeZipFile, EOFError, zlib.error, NotImplementedError, RuntimeError)


def _zip_members(zf: zipfile.ZipFile, path) -> list[zipfile.ZipInfo]:
    """The file members by their declared sizes (the central directory: nothing is unpacked)."""
    infos = [i for i in zf.infolist() if not i.is_dir()]
    names = [i.filename for i in infos]
    if len(set(names)) != len(names):
        raise LogError(f"{path}: a member name appears twice; not a session export")
    big = next((i for i in infos if i.file_size > MAX_FILE_BYTES), None)
    if big is not None:
        raise LogError(f"{path}: member {big.filename!r} unpacks to {big.file_size >> 20} MiB, over the "
                       f"{MAX_FILE_BYTES >> 20} MiB of any file the logger writes; not a session export")
    return infos


def declared_size(path) -> int:
    """The bytes an exported zip says it unpacks to."""
    try:
        with zipfile.ZipFile(path) as zf:
            return sum(i.file_size for i in _zip_members(zf, path))
    except _ZIP_ERRORS as exc:
        raise LogError(f"{path}: not a readable zip ({exc})") from None


def _unpack(zf: zipfile.ZipFile, info: zipfile.ZipInfo, path) -> bytes:
    """One member, a chunk at a time, never past its declared size (zipfile stops there and
    checks the CRC; this refuses a stream that goes on anyway)."""
    chunks, size = [], 0
    with zf.open(info) as fh:
        while chunk := fh.read(1 << 20):
            size += len(chunk)
            if size > info.file_size:
                raise LogError(f"{path}: member {info.filename!r} unpacks past the {info.file_size} bytes it declares")
            chunks.append(chunk)
    return b"".join(chunks)


def read_zip(path, staging) -> Session:
    """The session inside an exported zip, every file checked against its manifest, then
    unpacked below ``staging`` (a fresh folder) as ``<study>/<participant>/``."""
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as zf:
            members = {i.filename: _unpack(zf, i, path) for i in _zip_members(zf, path)}
    except _ZIP_ERRORS as exc:
        raise LogError(f"{path}: not a readable zip ({exc})") from None
    if MANIFEST not in members:
        raise LogError(f"{path}: no {MANIFEST}; export the session with the kit's Export button, "
                       f"or give its folder instead")
    manifest = parse_json(members.pop(MANIFEST), f"{path}:{MANIFEST}")
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise LogError(f"{path}: {MANIFEST} is not a {FORMAT} manifest")
    if (key := class_key()) is not None:
        mac = manifest.get(SIGNATURE)
        if not isinstance(mac, str) or not hmac.compare_digest(mac, signature(manifest, key)):
            raise LogError(f"{path}: {'not signed' if mac is None else 'its signature does not match'} with the class "
                           f"key ({CLASS_KEY}): exported where the key is not set, or changed after export")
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
            info = read_json(path)
            info = info.get("lsa_dataset") if isinstance(info, dict) else None
            if info is not None and not (isinstance(info, dict) and isinstance(info.get("name"), str)
                                         and info.get("study") in STUDIES
                                         and isinstance(info.get("included", []), list)):
                raise LogError(f"{path}: its lsa_dataset is not the one lsa.collect writes (name, study, included)")
            return info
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
    refuse_duplicates(f for s in everyone for f in s.trials)  # a renamed copy's frames and answers too
    kinds = {s.synthetic: s for s in everyone}
    if len(kinds) == 2:
        raise LogError(f"{kinds[True].source} is synthetic (simulated participants) and {kinds[False].source} "
                       f"is not; collect them into separate datasets")
    return add, already


def _link(src, dst) -> None:
    try:
        os.link(src, dst, follow_symlinks=False)  # the kit never changes a logged file in place
    except OSError:
        shutil.copy2(src, dst, follow_symlinks=False)


def _stage(out: Path, add: list[Session], dest: Path) -> None:
    """The dataset ``out`` as it will be, built at ``dest``: everything it holds but its
    descriptor (hard links), then the participants ``add``."""
    top = out.resolve()
    shutil.copytree(top, dest, symlinks=True, copy_function=_link,
                    ignore=lambda d, names: [DESCRIPTOR] if Path(d) == top and DESCRIPTOR in names else [])
    for s in add:
        folder = dest / s.study / s.participant
        if os.path.lexists(folder) or (folder.parent.exists() and not folder.parent.is_dir()):
            raise LogError(f"{folder}: in the way of participant {s.participant} from {s.source}; the "
                           "dataset holds only participant folders, so move it out")
        folder.mkdir(parents=True)
        os.chmod(folder.parent, 0o755)
        for name, data in s.files.items():
            (folder / name).write_bytes(data)
            os.chmod(folder / name, 0o644)
        os.chmod(folder, 0o755)


_AT_FDCWD, _RENAME_EXCHANGE = -100, 2  # <fcntl.h>, <linux/fs.h>


def _swap(new: Path, old: Path) -> None:
    """Put the folder ``new`` where ``old`` is with one rename (Linux's renameat2 exchange), so
    a reader sees the old tree or the new, never a mix; ``new`` then names the old tree."""
    try:
        exchange = ctypes.CDLL(None, use_errno=True).renameat2
    except (OSError, AttributeError):
        exchange = None
    if exchange is not None:
        exchange.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
        if exchange(_AT_FDCWD, os.fsencode(new), _AT_FDCWD, os.fsencode(old), _RENAME_EXCHANGE) == 0:
            return
        if (err := ctypes.get_errno()) not in (errno.ENOSYS, errno.EINVAL):
            raise OSError(err, os.strerror(err), str(old))
    aside = new.with_name(new.name + ".old")  # no exchange here (macOS, another file system): two renames
    os.rename(old, aside)
    os.rename(new, old)
    os.rename(aside, new)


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
    if out.exists() and not out.is_dir():
        raise LogError(f"{out} is a file; collect into a new folder, or a dataset collected before")
    if out.exists() and any(not p.name.startswith(".") for p in out.iterdir()) and not descriptor.exists():
        raise LogError(f"{out} is not empty and holds no {DESCRIPTOR}; collect into a new folder")
    created = not out.exists()
    out.mkdir(parents=True, exist_ok=True)
    lock = out / LOCK_NAME  # kept in the dataset (a hard link in the next one), so a refusal changes nothing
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
    if (out / DESCRIPTOR).exists() and not previous:
        raise LogError(f"{out / DESCRIPTOR} is not one lsa.collect wrote (no lsa_dataset); collect into a new folder")
    if previous and previous.get("study") != study:
        raise LogError(f"{out} holds the {previous.get('study')} study, not {study}")
    name = name or previous.get("name") or out.resolve().name
    if previous and previous["name"] != name:
        raise LogError(f"{out} is the dataset {previous['name']!r}, not {name!r}")
    top = out.resolve()
    prefix = f".{top.name}.collect-"
    for stale in top.parent.glob(glob.escape(prefix) + "*"):  # a crashed collect's work: ours, and we hold the lock
        shutil.rmtree(stale, ignore_errors=True)
    work = Path(tempfile.mkdtemp(prefix=prefix, dir=top.parent))  # beside the dataset: one rename swaps them
    try:
        return _merge(sources, study, out, name, include, set(previous.get("included", [])), work)
    except (LogError, OSError) as exc:
        raise LogError(_as_given(str(exc), work, sources, out)) from None
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _as_given(message: str, work: Path, sources, out: Path) -> str:
    """A message about the work folder, which is gone when the user reads it, in the user's
    paths: the dataset for the new tree, ``ZIP:member`` for an unpacked zip."""
    message = message.replace(str(work / "dataset"), str(out))
    zips = re.escape(str(work / "zips")) + r"/(\d+)/"
    source = lambda m: str(sources[int(m.group(1))])  # noqa: E731
    message = re.sub(f"include=\\['{zips}[^']*'\\]", lambda m: f"include=[{source(m)!r}]", message)  # the zip
    return re.sub(zips, lambda m: f"{source(m)}:", message)


def _folder_size(folder: Path) -> int:
    return sum(p.stat().st_size for p in folder.iterdir() if p.is_file() and not p.name.startswith("."))


def _merge(sources, study, out, name, include, included, work) -> Result:
    taken = lambda p: any(p == q or q in p.parents for q in include)  # noqa: E731
    budget, plan, notes = Budget(), [], []
    for src in map(Path, sources):  # sizes first (declared, or on disk): nothing is read or unpacked yet
        if src.resolve().is_relative_to(out.resolve()):
            raise LogError(f"{src} is inside the dataset {out}; give the class's sessions, not the dataset")
        if src.is_dir():
            if class_key() is not None:
                notes.append(f"{src}: a folder of logs, not a signed export: checked for damage, not for "
                             f"forgery ({CLASS_KEY} signs exports)")
            found = []
            for here in participant_folders(src, include):
                if here.parent.name != study:
                    notes.append(f"{here}: a {here.parent.name} session, not {study}: skipped")
                    continue
                budget.take(_folder_size(here), here)
                found.append(here)
            plan.append((src, found))
        elif src.is_file() and src.suffix == ".zip":
            budget.take(declared_size(src), src)
            plan.append((src, None))
        else:
            raise LogError(f"{src}: neither a folder of logs nor an exported .zip")
    new = []
    for k, (src, folders) in enumerate(plan):
        if folders is None:
            s = read_zip(src, work / "zips" / str(k))
            if s.study != study:
                notes.append(f"{src}: a {s.study} session, not {study}: skipped")
                continue
            s.included = taken(src.resolve())
            new.append(s)
        else:
            new += [Session(str(here), study, here.name, here, session_files(here, study),
                            included=taken(here.resolve())) for here in folders]
    if not new:
        raise LogError(f"no {study} sessions in {', '.join(map(str, sources))}")
    for s in new:
        validate(s)
    old = _existing(out, study, included)
    add, already = _refuse_duplicates(new, old)
    included |= {s.participant for s in add if s.included}
    everyone = [*old, *add]
    synthetic = any(s.synthetic for s in everyone)
    staged = work / "dataset"
    _stage(out, add, staged)
    # described, and so read by the loaders' rules, as the analysis will read it
    package = datapackage(staged, include=[staged / study / p for p in sorted(included)])
    package["lsa_dataset"] = {"name": name, "study": study, "synthetic": synthetic,
                              "collected_by": f"lsa {__version__}", "included": sorted(included),
                              "participants": {s.participant: len(s.trials) for s in sorted(everyone, key=lambda s: s.participant)}}
    package["title"] = f"{name}: lsa {study} study sessions" + (" (SYNTHETIC)" if synthetic else "")
    write_atomic(staged / DESCRIPTOR, lambda fh: json.dump(package, fh, indent=1))
    _swap(staged, out.resolve())
    return Result(name, study, out, [s.participant for s in add], already, notes, len(everyone),
                  sum(len(s.trials) for s in everyone), synthetic)
