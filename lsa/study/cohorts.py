"""``make data``: SYNTHETIC study cohorts from simulated participants.

Writes through the same ``StudySession`` and logger as real sessions, into
``data/raw/synthetic/<study>/S01 ...``: every path, record (``synthetic: true``)
and table made from them says synthetic. Same seed, same bytes. Participants
already complete are skipped; an interrupted one resumes. ``--regenerate``
rewrites them, and only ever deletes folders under a ``synthetic`` root.

    python -m lsa.cohorts {plane,cr5,all} [--participants N] [--seed S] [--regenerate]
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from tqdm.auto import tqdm

from lsa import study
from lsa.data import __version__, paths
from lsa.sim.participants import ParticipantParams, SimulatedParticipant

SYNTHETIC_ROOT = paths.ROOT / "data" / "raw" / "synthetic"
COHORT_SIZES = {"plane": 20, "cr5": 15}  # §IV-A and §V-A
DEFAULT_PARAMS = ParticipantParams()
SOURCE = f"lsa {__version__} simulated participant (synthetic)"


def designs() -> dict[str, study.StudyDesign]:
    found = {"plane": study.PLANE}
    if hasattr(study, "CR5"):
        found["cr5"] = study.CR5
    return found


def participant_ids(n: int) -> list[str]:
    return [f"S{k:02d}" for k in range(1, n + 1)]


def generate(name: str, root=SYNTHETIC_ROOT, participants: int | None = None, seed: int = 2026,
             regenerate: bool = False, params: ParticipantParams = DEFAULT_PARAMS,
             progress: bool = True) -> list[str]:
    """Simulate one study's cohort; returns the IDs simulated now (skipped ones excluded)."""
    root = Path(root)
    if not any("synthetic" in part for part in root.parts):
        raise ValueError(f"synthetic cohorts go under a path containing 'synthetic', got {root}")
    design = designs()[name]
    n = COHORT_SIZES[name] if participants is None else participants
    done = []
    bar = tqdm(total=n, desc=f"synthetic {name} cohort", unit="participant", disable=not progress)
    for k, pid in enumerate(participant_ids(n)):
        folder = root / design.name / pid
        if regenerate and folder.exists():
            shutil.rmtree(folder)
        resume = folder.exists()
        session = study.StudySession(design, root, pid, seed=seed * 1000 + k, resume=resume, synthetic=True,
                                     source=SOURCE)
        if not session.finished:
            study.run_session(session, SimulatedParticipant(seed=seed * 1000 + 500 + k, params=params))
            done.append(pid)
        bar.update()
    bar.close()
    return done


FAST_SIZES = {"plane": 4, "cr5": 3}  # LSA_FAST=1: small cohorts, for nbval in `make test`


def study_data(name: str) -> Path:
    """The kit-format logs a notebook analyses for study ``name``: the folder in
    ``LSA_<NAME>_LOGS`` when set (a class's own sessions, say), else the synthetic cohort,
    simulated first if missing. In fast mode the cohort is small and goes under ``LSA_OUT``."""
    env = os.environ.get(f"LSA_{name.upper()}_LOGS")
    if env:
        return Path(env)
    if paths.fast():
        root = paths.out_root() / "data" / "raw" / "synthetic"
        generate(name, root, participants=FAST_SIZES[name], progress=False)
    else:
        root = SYNTHETIC_ROOT
        generate(name, root)
    return root / name
