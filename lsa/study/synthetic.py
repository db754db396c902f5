"""``make data``: SYNTHETIC study cohorts from simulated participants.

Writes through the same ``StudySession`` and logger as real sessions, into
``data/raw/synthetic/<study>/S01 ...``: every path, record (``synthetic: true``)
and table made from them says synthetic. Same seed, same bytes. Participants
already complete are skipped; an interrupted one resumes (to the same bytes: every
trial's randomness comes from the seed, the participant and the trial number).
Each simulated participant's folder carries the marker file ``SYNTHETIC.txt``;
``--regenerate`` deletes only folders whose marker has exactly the kit's bytes, and
in them only the kit's own files (anything else there stops it, named).

    python -m lsa.cohorts {plane,cr5,all} [--participants N] [--seed S] [--regenerate]
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing
import os
import re
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from filelock import FileLock
from tqdm.auto import tqdm

from lsa import study
from lsa.data import __version__, paths, settings
from lsa.data.logs import (
    FRAMES_NAME,
    LOCK_FILE,
    RECORD_NAME,
    SESSION_FILE,
    SYNTHETIC_MARKER,
    LogError,
    write_atomic,
)
from lsa.data.protocol import COHORT_SIZES
from lsa.sim.participants import ParticipantParams, SimulatedParticipant

SYNTHETIC_ROOT = paths.ROOT / "data" / "raw" / "synthetic"
DEFAULT_PARAMS = ParticipantParams()
SOURCE = f"lsa {__version__} simulated participant (synthetic)"
MARKER_TEXT = ("SYNTHETIC: the trials in this folder were simulated by lsa (python -m lsa.cohorts), "
               "not recorded from a person.\n")


def is_synthetic_folder(folder: Path) -> bool:
    """True when ``folder`` carries the kit's synthetic marker with exactly the kit's bytes."""
    marker = Path(folder) / SYNTHETIC_MARKER
    return marker.is_file() and marker.read_bytes() == MARKER_TEXT.encode()


# write_atomic's temporary name for the marker: a run killed while writing it leaves one behind
_MARKER_TMP = re.compile(rf"\.{re.escape(SYNTHETIC_MARKER)}\.[0-9a-f]{{12}}\.tmp", re.ASCII)


def clean_stale_marker(folder: Path) -> None:
    """Remove what a run killed while writing the marker left: the temporary file, if it holds
    the start of the kit's marker text and nothing else (anything else is left alone)."""
    if not Path(folder).is_dir():
        return
    for p in Path(folder).iterdir():
        if _MARKER_TMP.fullmatch(p.name) and p.is_file() and not p.is_symlink() \
                and p.stat().st_size <= len(MARKER_TEXT.encode()) and MARKER_TEXT.encode().startswith(p.read_bytes()):
            p.unlink()


def remove_synthetic_folder(folder: Path) -> None:
    """Delete a simulated participant's folder: only with the exact marker, only the kit's files."""
    if not is_synthetic_folder(folder):
        raise LogError(f"{folder}: not removed by --regenerate: it has no {SYNTHETIC_MARKER} written by the kit")
    own = [p for p in folder.iterdir() if p.name in (SYNTHETIC_MARKER, SESSION_FILE, LOCK_FILE)
           or RECORD_NAME.fullmatch(p.name) or FRAMES_NAME.fullmatch(p.name)
           or (p.name.startswith(".") and p.name.endswith((".tmp",)) or ".interrupted-" in p.name)]
    others = sorted(set(folder.iterdir()) - set(own))
    if others:
        raise LogError(f"{others[0]}: not a file the kit writes, so --regenerate leaves {folder} alone; "
                       "move it out first")
    for p in own:
        p.unlink()
    folder.rmdir()


def designs() -> dict[str, study.StudyDesign]:
    found = {"plane": study.PLANE}
    if hasattr(study, "CR5"):
        found["cr5"] = study.CR5
    return found


def participant_ids(n: int) -> list[str]:
    return [f"S{k:02d}" for k in range(1, n + 1)]


def _complete(design: study.StudyDesign, root: Path, pid: str, session_seed: int) -> bool:
    """Whether a simulated participant's session is already whole, so that no process need start for it."""
    clean_stale_marker(root / design.name / pid)
    if not is_synthetic_folder(root / design.name / pid):
        return False
    session = study.StudySession(design, root, pid, seed=session_seed, resume=True, synthetic=True, source=SOURCE)
    try:
        return session.finished
    finally:
        session.close()


def _simulate_participant(name: str, root: Path, k: int, pid: str, seed: int, regenerate: bool,
                          params: ParticipantParams) -> str | None:
    """Participant ``k`` (``pid``) of the cohort, from scratch or resumed; its ID if it simulated trials now, else None.

    Its bytes depend only on ``seed`` and ``k``, so participants may run in any order and in any process."""
    design = designs()[name]
    folder = root / design.name / pid
    clean_stale_marker(folder)
    if regenerate and folder.exists() and any(folder.iterdir()):
        remove_synthetic_folder(folder)
    resume = folder.exists() and any(folder.iterdir())
    if resume and not is_synthetic_folder(folder):
        raise LogError(f"{folder} exists without the kit's {SYNTHETIC_MARKER}; the cohort is not written "
                       "into a folder it did not create")
    folder.mkdir(parents=True, exist_ok=True)
    if not resume:
        write_atomic(folder / SYNTHETIC_MARKER, lambda fh: fh.write(MARKER_TEXT))
    session = study.StudySession(design, root, pid, seed=seed * 1000 + k, resume=True, synthetic=True,
                                 source=SOURCE)
    try:
        if session.finished:
            return None
        study.run_session(session, SimulatedParticipant(seed=seed * 1000 + 500 + k, params=params))
        return pid
    finally:
        session.close()


def _die_with_parent() -> None:
    """A worker ends when the command that started it is killed (Linux), as a single process would: no orphan
    goes on writing, holding a participant's lock, while the user resumes."""
    try:
        import ctypes
        import signal

        ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def generate(name: str, root=SYNTHETIC_ROOT, participants: int | None = None, seed: int = 2026,
             regenerate: bool = False, params: ParticipantParams = DEFAULT_PARAMS,
             progress: bool = True, workers: int | None = None) -> list[str]:
    """Simulate one study's cohort; returns the IDs simulated now (skipped ones excluded), in ID order.

    Participants are independent, so ``workers`` processes (default: one per core) simulate them side by side;
    every participant's files are the same bytes whatever the number of workers."""
    root = Path(root)
    if "synthetic" not in root.parts:
        raise ValueError(f"synthetic cohorts go under a path containing 'synthetic' as a folder name, got {root}")
    design = designs()[name]  # an unknown study stops here, before any process starts
    root.mkdir(parents=True, exist_ok=True)
    # Notebooks run side by side (nbval under xdist) may ask for the same cohort at once: the second waits for the
    # first, then finds every participant complete, instead of meeting a participant's lock mid-write.
    with FileLock(root / f".{name}.generating.lock"):
        return _generate(design, root, participants, seed, regenerate, params, progress, workers)


def _generate(design, root, participants, seed, regenerate, params, progress, workers) -> list[str]:
    name = design.name
    n = COHORT_SIZES[name] if participants is None else participants
    bar = tqdm(total=n, desc=f"synthetic {name} cohort", unit="participant", disable=not progress)
    jobs = [(name, root, k, pid, seed, regenerate, params) for k, pid in enumerate(participant_ids(n))
            if regenerate or not _complete(design, root, pid, seed * 1000 + k)]
    bar.update(n - len(jobs))
    workers = min(len(jobs), os.cpu_count() or 1) if workers is None else min(len(jobs), workers)
    if workers <= 1:
        simulated = []
        for job in jobs:
            simulated.append(_simulate_participant(*job))
            bar.update()
    else:
        context = multiprocessing.get_context("spawn")  # no forked copy of numba's threads or pybullet
        with ProcessPoolExecutor(workers, mp_context=context, initializer=_die_with_parent) as pool:
            futures = [pool.submit(_simulate_participant, *job) for job in jobs]
            for _ in as_completed(futures):
                bar.update()
            simulated = [f.result() for f in futures]
    bar.close()
    return [pid for pid in simulated if pid is not None]


# sha256 of every simulated participant's files at the default seed and parameters; make data and
# tests/study/test_cohorts_bytes.py hold new runs to them (same seed, same bytes). S01-S04 (plane) and S01-S03 (CR5)
# were written one at a time by the kit before make data ran on both cores (d27d7f7), the rest by the first
# two-worker make data, which reproduced those first ones byte for byte.
DIGESTS = Path(__file__).with_name("synthetic_digests.json")


def participant_digest(folder) -> str:
    """sha256 over a participant folder's files, names and bytes, in name order (hidden files, such as the
    writer's lock, are not data and are left out)."""
    h = hashlib.sha256()
    for p in sorted(Path(folder).iterdir()):
        if p.is_file() and not p.name.startswith("."):
            h.update(p.name.encode() + b"\0" + hashlib.sha256(p.read_bytes()).digest())
    return h.hexdigest()


def check_digests(name: str, root) -> list[str]:
    """The participants under ``root / name`` whose bytes differ from ``DIGESTS`` (those it lists), by ID."""
    expected = json.loads(DIGESTS.read_text())[name]
    folder = Path(root) / name
    return [pid for pid, digest in expected.items()
            if (folder / pid).is_dir() and participant_digest(folder / pid) != digest]


FAST_SIZES = {"plane": 4, "cr5": 3}  # LSA_FAST=1: small cohorts, for nbval in `make test`


def study_data(name: str) -> Path:
    """The kit-format logs a notebook analyses for study ``name``: the folder in
    ``LSA_<NAME>_LOGS`` when set (a class's own sessions, say), else the synthetic cohort,
    simulated first if missing. In fast mode the cohort is small and goes under ``LSA_OUT``."""
    given = settings.get(f"LSA_{name.upper()}_LOGS")
    if given is not None:
        return given
    if paths.fast():
        root = paths.out_root() / "data" / "raw" / "synthetic"
        generate(name, root, participants=FAST_SIZES[name], progress=False)
    else:
        root = SYNTHETIC_ROOT
        generate(name, root)
    return root / name
