"""One participant's session as a zip, for carrying it from the machine it was recorded on.

The archive holds the participant folder as the logger wrote it
(``<study>/<participant>/session.json``, ``trial-NNN.json``, ``trial-NNN-frames.csv``)
and ``lsa-export.json``, which names the study and participant and gives every
file's sha256, so the collect step (``lsa.data.collect``) can tell a damaged copy from
the original. A checksum anyone can recompute does not stop a deliberate edit: with the
class key set (``LSA_CLASS_KEY``, on the machines that record and the one that collects)
the manifest also carries its HMAC-SHA256 under that key, and ``lsa.collect`` with the
key refuses an export that is unsigned or was changed after export. Only completed trials go in, validated as the loader
validates them; hidden files (the writer's lock, temporaries, interrupted frames it set
aside) are the logger's own. The same folder always gives the same bytes (fixed
timestamps, sorted members).
"""

from __future__ import annotations

import hashlib
import hmac
import io
import json
import zipfile
from pathlib import Path

from lsa.data import __version__, settings
from lsa.data.logs import (
    RECORD_NAME,
    SESSION_FILE,
    SYNTHETIC_MARKER,
    read_participant,
)
from lsa.data.schema import LogError, check_participant_id, sha256

MANIFEST = "lsa-export.json"
FORMAT = "lsa-session-export/1"
_EPOCH = (1980, 1, 1, 0, 0, 0)  # zip's earliest date: no wall clock in the bytes
CLASS_KEY = "LSA_CLASS_KEY"  # the environment variable holding the class's signing key
SIGNATURE = "hmac_sha256"


def class_key() -> bytes | None:
    """The class key from ``LSA_CLASS_KEY``, or None when it is not set."""
    key = settings.get(CLASS_KEY)
    return key.encode() if key else None


def signature(manifest: dict, key: bytes) -> str:
    """HMAC-SHA256 under ``key`` of the manifest (without its signature) as canonical JSON:
    it lists every file's sha256, so it signs every byte of the export."""
    body = {k: v for k, v in manifest.items() if k != SIGNATURE}
    return hmac.new(key, json.dumps(body, sort_keys=True, separators=(",", ":")).encode(), hashlib.sha256).hexdigest()


def archive_name(study: str, participant: str) -> str:
    """The download's file name, e.g. ``lsa-plane-P07.zip``."""
    return f"lsa-{study}-{check_participant_id(participant)}.zip"


def session_files(folder, study: str) -> dict[str, bytes]:
    """The files of a participant folder that make up its completed trials, by name.

    Every trial is validated as the loader validates it (``read_participant``), but an
    unfinished session is taken as it is: a participant may hand in what they did. A file
    or folder the logger never writes (a stray copy, a nested backup) is refused.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise LogError(f"{folder}: no such participant folder")
    if not (folder / SESSION_FILE).is_file():
        raise LogError(f"{folder}: no {SESSION_FILE}; is this a participant folder of a study session?")
    trials = read_participant(folder, study=study, include=[folder])
    paths = [folder / SESSION_FILE, *[p for f in trials for p in (f.path, f.frames)]]
    paths += [folder / SYNTHETIC_MARKER] if (folder / SYNTHETIC_MARKER).exists() else []
    return {p.name: p.read_bytes() for p in sorted(paths)}


def export_session(folder, study: str, participant: str) -> bytes:
    """Zip the participant folder ``folder`` (logged for ``study``, ``participant``)."""
    check_participant_id(participant)
    if Path(folder).name != participant:
        raise LogError(f"{folder}: not the folder of participant {participant}")
    files = session_files(folder, study)
    members = {f"{study}/{participant}/{name}": data for name, data in sorted(files.items())}
    manifest = {"format": FORMAT, "study": study, "participant": participant,
                "trials": sum(1 for n in files if RECORD_NAME.fullmatch(n)), "exported_by": f"lsa {__version__}",
                "files": {name: sha256(data) for name, data in members.items()}}
    if (key := class_key()) is not None:
        manifest[SIGNATURE] = signature(manifest, key)
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
        for name, data in [(MANIFEST, json.dumps(manifest, indent=1).encode()), *members.items()]:
            info = zipfile.ZipInfo(name, date_time=_EPOCH)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, data)
    return buf.getvalue()
