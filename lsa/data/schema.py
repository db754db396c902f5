"""What a trial log holds: its fields, the participant-ID rule, the JSON Schemas and their checks.

``TRIAL_FIELDS`` is the per-trial record (field, dtype, meaning); ``TRIAL_SCHEMA``,
``TRIAL_FILE_SCHEMA`` and ``SESSION_SCHEMA`` are the JSON Schemas of the record, its file and
``session.json`` (published in ``data/schema/`` by ``write_schemas``); ``check_participant_id``
is the kit's one ID rule (IDs only, never names); ``validate`` checks a value against a
schema and ``record_checksum`` binds a record file to its values. Writing and reading the
files is ``lsa.data.logs``.
"""

from __future__ import annotations

import hashlib
import json
import math
import re
from pathlib import Path

STUDIES = ("plane", "cr5")  # the kit's study designs (lsa.study.session): the only study folders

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
    "length_unit": ("string", "unit of positions in the frames: px, m, mm"),
    "seed": ("Int64", "seed of the trial's randomness, null for human trials"),
    "synthetic": ("boolean", "true when a simulated participant produced the trial"),
    "source": ("string", "what produced the log: kit version, or the importer"),
}

# A short capital prefix and digits, optionally in underscore-joined groups: P07, S12,

# A short capital prefix and digits, optionally in underscore-joined groups: P07, S12,
# P20260223_193332. ASCII only and matched in full, so no name, newline or full-width digit passes.
PARTICIPANT_PATTERN = r"[A-Z]{1,3}[0-9]{1,12}(?:_[0-9]{1,12}){0,3}"
_PARTICIPANT = re.compile(PARTICIPANT_PATTERN, re.ASCII)


def is_participant_id(name) -> bool:
    """Whether ``name`` passes ``check_participant_id`` (a folder name, say)."""
    return isinstance(name, str) and _PARTICIPANT.fullmatch(name) is not None

_RANGE = {"phase": {"enum": [1, 2]}, "trial": {"minimum": 1}, "lam": {"minimum": 0},
          "true_goal": {"minimum": 0}, "reached_goal": {"minimum": 0}, "duration": {"minimum": 0},
          "control_effort": {"minimum": 0}, "inferred_goal_answer": {"minimum": 0},
          "robot_goal_at_pause": {"minimum": 0}, "intuitiveness": {"minimum": 1, "maximum": 10},
          "collaboration": {"minimum": 1, "maximum": 10}, "length_unit": {"enum": ["px", "m", "mm"]},
          "seed": {"minimum": 0}, "study": {"enum": list(STUDIES)},
          "participant": {"pattern": f"^{PARTICIPANT_PATTERN}$"}}
_NULLABLE = {"reached_goal", "understood", "inferred_goal_answer", "robot_goal_at_pause",
             "intuitiveness", "collaboration", "seed"}
_JSON_TYPE = {"string": "string", "Int64": "integer", "float64": "number", "boolean": "boolean"}


def _value_schema(name: str) -> dict:
    dtype, meaning = TRIAL_FIELDS[name]
    kind = _JSON_TYPE[dtype]
    return {"description": meaning, "type": [kind, "null"] if name in _NULLABLE else kind, **_RANGE.get(name, {})}


_DRAFT = "https://json-schema.org/draft/2020-12/schema"
TRIAL_SCHEMA = {  # one row of the trial table (a record without its file envelope)
    "$schema": _DRAFT, "title": "lsa trial record", "type": "object",
    "properties": {name: _value_schema(name) for name in TRIAL_FIELDS},
    "required": list(TRIAL_FIELDS), "additionalProperties": False,
}
TRIAL_FILE_SCHEMA = {  # trial-NNN.json as written: the record plus the checksum of its frames
    **TRIAL_SCHEMA, "title": "lsa trial record file (trial-NNN.json)",
    "properties": {**TRIAL_SCHEMA["properties"], "frames_sha256": {
        "description": "sha256 of trial-NNN-frames.csv: binds the record to its own frames",
        "type": "string", "pattern": "^[0-9a-f]{64}$"},
        "record_sha256": {
            "description": "sha256 of the other fields as canonical JSON (keys sorted, separators ',' ':'): "
                           "a damaged value cannot pass as data; anyone can recompute it, so it does not stop a "
                           "deliberate edit (an export signed with the class key does)",
            "type": "string", "pattern": "^[0-9a-f]{64}$"}},
    "required": [*TRIAL_FIELDS, "frames_sha256", "record_sha256"],
}
SESSION_SCHEMA = {
    "$schema": _DRAFT, "title": "lsa session file (session.json)", "type": "object",
    "properties": {
        "seed": {"type": "integer", "minimum": 0, "description": "seed of the trial order and goals"},
        "per_condition": {"type": "integer", "minimum": 1, "description": "phase-1 trials per condition"},
        "synthetic": {"type": "boolean", "description": "true when a simulated participant runs the session"},
        "trials": {"type": "integer", "minimum": 1, "description": "trials in the protocol (a complete session)"},
    },
    "required": ["seed", "per_condition", "synthetic", "trials"], "additionalProperties": False,
}


class LogError(ValueError):
    """A log file is missing, malformed, duplicated, or would be overwritten."""


def check_participant_id(pid) -> str:
    """Return ``pid`` if it is a participant ID, else raise ValueError naming it.

    The one ID rule of the kit (the writer, the CR5 importer and ``lsa.collect`` call
    it): a short capital ASCII prefix (1-3 letters) and digits, optionally in groups
    joined by underscores, matched in full: ``P07``, ``S12`` (synthetic),
    ``P20260223_193332`` (the published CR5 IDs). ``Alice1``, ``JohnDoe_1990``,
    ``'P01\\n'`` and full-width digits do not pass.

    Examples
    --------
    >>> check_participant_id("P20260223_193332")
    'P20260223_193332'
    """
    if not is_participant_id(pid):
        raise ValueError(f"participant ID {pid!r} must be a capital prefix and digits like P07 or "
                         "P20260223_193332, never a name")
    return pid


def check_study(study) -> str:
    """Return ``study`` if it is one of the kit's studies (``STUDIES``), else raise ValueError."""
    if study not in STUDIES:
        raise ValueError(f"study {study!r} is not one of the kit's studies {list(STUDIES)}")
    return study


_VALIDATORS: dict = {}  # title -> jsonschema.Draft202012Validator, made on first use


def validate(value: dict, schema: dict, origin) -> dict:
    """Check ``value`` against a JSON Schema; LogError names ``origin``, the field and the value."""
    for name, v in value.items() if isinstance(value, dict) else ():
        if isinstance(v, float) and not math.isfinite(v):
            raise LogError(f"{origin}: field {name!r} is {v!r}; values must be finite")
    import jsonschema  # here, not at the top: its import takes seconds, and readers that check nothing skip it

    validator = _VALIDATORS.setdefault(schema["title"], jsonschema.Draft202012Validator(schema))
    error = jsonschema.exceptions.best_match(validator.iter_errors(value))
    if error is not None:
        where = f"field {error.path[0]!r}" if error.path else "record"
        raise LogError(f"{origin}: {where}: {error.message}")
    return value


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def dumps(value: dict) -> str:
    """JSON as the kit writes its files (indent 1, no NaN): the bytes the checksums and digests hold."""
    return json.dumps(value, indent=1, allow_nan=False)


def record_checksum(record: dict) -> str:
    """sha256 of a record file's fields but ``record_sha256``, as canonical JSON."""
    fields = {k: v for k, v in record.items() if k != "record_sha256"}
    return sha256(json.dumps(fields, sort_keys=True, separators=(",", ":"), allow_nan=False).encode())


def publish_dir() -> Path:
    return Path(__file__).resolve().parents[2] / "data"


SCHEMA_FILES = {"trial.schema.json": TRIAL_FILE_SCHEMA, "session.schema.json": SESSION_SCHEMA}


def write_schemas(folder=None) -> list[Path]:
    """Write the published JSON Schemas (``data/schema/`` by default); the tests check they are current."""
    folder = Path(folder) if folder is not None else publish_dir() / "schema"
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for name, schema in SCHEMA_FILES.items():
        (folder / name).write_text(dumps(schema) + "\n", encoding="utf-8")
        out.append(folder / name)
    return out
