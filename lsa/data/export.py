"""One participant's session as a zip, for carrying it from the machine it was recorded on.

The archive holds the participant folder as the logger wrote it
(``<study>/<participant>/session.json``, ``trial-NNN.json``, ``trial-NNN-frames.csv``)
and ``lsa-export.json``, which names the study and participant and gives every
file's sha256, so the collect step (``lsa.data.collect``) can tell a damaged or
edited copy from the original. Only completed trials go in: a frames file whose
record was never written belongs to an interrupted trial, and hidden files
(a write in progress, a lock) are the logger's own. The same folder always gives
the same bytes (fixed timestamps, sorted members).
"""

from __future__ import annotations

import hashlib
import io
import json
import re
import zipfile
from pathlib import Path

from lsa.data import __version__
from lsa.data.logs import LogError, check_participant_id

MANIFEST = "lsa-export.json"
FORMAT = "lsa-session-export/1"
SESSION_FILE = "session.json"
RECORD = re.compile(r"^trial-(\d{3,})\.json$")
FRAMES = re.compile(r"^trial-(\d{3,})-frames\.csv$")
_EPOCH = (1980, 1, 1, 0, 0, 0)  # zip's earliest date: no wall clock in the bytes


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def archive_name(study: str, participant: str) -> str:
    """The download's file name, e.g. ``lsa-plane-P07.zip``."""
    return f"lsa-{study}-{check_participant_id(participant)}.zip"


def session_files(folder) -> dict[str, bytes]:
    """The files of a participant folder that make up its completed trials, by name.

    Raises LogError for a file or folder the logger never writes (a stray copy, a
    nested backup): an export carries the session and nothing else.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise LogError(f"{folder}: no such participant folder")
    names = {}
    for path in sorted(folder.iterdir()):
        if path.name.startswith("."):
            continue  # the logger's temporary and lock files
        if path.is_dir() or not (path.name == SESSION_FILE or RECORD.match(path.name) or FRAMES.match(path.name)):
            raise LogError(f"{path}: not a file the trial logger writes; move it out of the participant folder")
        names[path.name] = path
    completed = {m.group(1) for n in names if (m := RECORD.match(n))}
    keep = {n: p for n, p in names.items() if not (m := FRAMES.match(n)) or m.group(1) in completed}
    return {n: p.read_bytes() for n, p in keep.items()}


def export_session(folder, study: str, participant: str) -> bytes:
    """Zip the participant folder ``folder`` (logged for ``study``, ``participant``)."""
    check_participant_id(participant)
    files = session_files(folder)
    if SESSION_FILE not in files:
        raise LogError(f"{folder}: no {SESSION_FILE}; is this a participant folder of a study session?")
    members = {f"{study}/{participant}/{name}": data for name, data in sorted(files.items())}
    manifest = {"format": FORMAT, "study": study, "participant": participant,
                "trials": sum(1 for n in files if RECORD.match(n)), "exported_by": f"lsa {__version__}",
                "files": {name: sha256(data) for name, data in members.items()}}
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in [(MANIFEST, json.dumps(manifest, indent=1).encode()), *members.items()]:
            info = zipfile.ZipInfo(name, date_time=_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, data)
    return buf.getvalue()
