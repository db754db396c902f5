"""One rule for "the same trial counted twice", shared by the loaders (``lsa.data.logs``),
``lsa.collect`` and the CR5 importer (``lsa.data.paperdata``).

A trial's content is what happened in it: its frames and the participant's answers
(``ANSWER_FIELDS``). Left out is what a renamed or re-exported copy changes without
changing that: its identity (study, participant, trial number), its provenance (the
``source`` text, the kit version, checksums), its timing (``TIMING_COLUMNS`` of the frames,
the record's ``duration``) and the labels derived from or attached to the frames (λ, goals,
effort). Two trials with the same fingerprint are one trial logged twice.

A simulated trial also keeps its ``seed``: a noiseless stand-in (``ScriptedParticipant``)
repeats its frames and answers exactly whenever a trial's condition and goal repeat, and
then the seed is what makes two such trials two draws. A person never repeats frames, so a
real trial's seed, which only orders the protocol, is left out with the rest.
"""

from __future__ import annotations

import hashlib
import json
import math
import operator
from collections.abc import Mapping

import numpy as np
import pandas as pd

ANSWER_FIELDS = ("understood", "inferred_goal_answer", "intuitiveness", "collaboration")
TIMING_COLUMNS = ("t", "lateness")  # when a frame was drawn, not what it holds
IDENTITY_COLUMNS = ("study", "participant", "trial")  # added to frame tables by the loaders


def _answer(value):
    """An answer as plain JSON: None for every missing kind, numbers as float (5 == 5.0 == int64 5)."""
    if value is None or value is pd.NA or (isinstance(value, float) and math.isnan(value)):
        return None
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(value)
    return str(value)


def _csv_content(frames: bytes) -> bytes:
    """A frames CSV without its timing and identity columns, the rest sorted by name, its
    cells as the logger wrote them (``%.17g``): a copy keeps them, and rewriting them means
    recomputing the checksums on purpose. Text, not parsed numbers: the loaders fingerprint
    every trial, and this is some ten times faster than parsing."""
    lines = frames.rstrip(b"\n").split(b"\n")
    header = lines[0].split(b",")
    skip = {n.encode() for n in (*TIMING_COLUMNS, *IDENTITY_COLUMNS)}
    order = sorted((i for i, name in enumerate(header) if name not in skip), key=header.__getitem__)
    if not order:
        return b""
    pick = operator.itemgetter(*order, order[0])  # one column more: always a tuple to join
    out = []
    for line in lines:
        try:
            out.append(b",".join(pick(line.split(b","))))
        except IndexError:  # a short row (a damaged or hand-made file): compared as it is
            out.append(line)
    return b"\n".join(out)


def _table_content(frames: pd.DataFrame) -> bytes:
    """A frames table without its timing and identity columns, by name: each column's numbers
    as float64 bytes (1 and 1.0 alike, -0.0 as 0.0, one NaN), a text column as its text."""
    parts = []
    for name in sorted(set(map(str, frames.columns)) - set(TIMING_COLUMNS) - set(IDENTITY_COLUMNS)):
        values = frames[name]
        try:
            numbers = values.to_numpy(dtype=float, na_value=np.nan) + 0.0
            data = np.where(np.isnan(numbers), np.nan, numbers).tobytes()
        except (TypeError, ValueError):
            data = "\x1f".join(map(str, values)).encode()
        parts.append(name.encode() + b"\0" + data)
    return b"\0".join(parts)


def trial_fingerprint(record: Mapping, frames: pd.DataFrame | bytes) -> str:
    """sha256 of a trial's content: its answers (``ANSWER_FIELDS`` of ``record``; the seed
    too when ``record["synthetic"]``) and every frame column but ``TIMING_COLUMNS``.

    ``frames`` is the CSV bytes of a ``trial-NNN-frames.csv`` (the loaders and ``lsa.collect``
    compare files: cells as written) or a frames table (the CR5 importer: numbers). Compare
    fingerprints of one form; within it, column order and the identity columns a loader
    adds do not matter.

    Examples
    --------
    >>> f = pd.DataFrame({"t": [0.0, 0.1], "lateness": [0, 0.2], "s_x": [1.0, 2.0]})
    >>> rec = {"intuitiveness": 7, "collaboration": 6, "source": "kit 1.0"}
    >>> trial_fingerprint(rec, f) == trial_fingerprint({**rec, "source": "a copy"}, f.assign(lateness=9))
    True
    >>> csv = f.to_csv(index=False).encode()
    >>> trial_fingerprint(rec, csv) == trial_fingerprint(rec, f[["s_x", "t"]].to_csv(index=False).encode())
    True
    """
    answers = [_answer(record.get(k)) for k in ANSWER_FIELDS]
    if record.get("synthetic"):
        answers.append(_answer(record.get("seed")))
    content = _csv_content(frames) if isinstance(frames, bytes) else _table_content(frames)
    return hashlib.sha256(json.dumps(answers).encode() + b"\0" + content).hexdigest()
