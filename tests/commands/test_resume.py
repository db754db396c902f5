"""Interrupted runs resume to the same bytes; lost session files stop; --regenerate deletes only
what the kit marked as its own; every command turns bad input into one line and exit status 2."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from lsa import analysis, cli, fetch, notebooks, study
from lsa import cohorts as cohorts_cli
from lsa.data import logs
from lsa.study import synthetic

ROOT = Path(__file__).resolve().parents[2]


def _tree_bytes(root):
    return {p.relative_to(root): p.read_bytes() for p in sorted(root.rglob("*"))
            if p.is_file() and not p.name.startswith(".")}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """One simulated participant, run without interruption."""
    root = tmp_path_factory.mktemp("ref") / "synthetic"
    synthetic.generate("plane", root, participants=1, progress=False)
    return root


def test_a_cohort_killed_mid_run_resumes_to_the_same_bytes(tmp_path, reference):
    """kill -9 while the participant is at trial 16 of 18 (as in the issue); the rerun gives the
    very same files as an uninterrupted run."""
    killed = tmp_path / "run" / "synthetic"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-m", "lsa.cohorts", "plane", "--root", str(killed),
                             "--participants", "1"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    s01 = killed / "plane" / "S01"
    deadline = time.monotonic() + 300
    while not (s01 / "trial-016.json").exists():
        assert proc.poll() is None and time.monotonic() < deadline, "the run ended before trial 16"
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    assert len(list(s01.glob("trial-*[0-9].json"))) < 18  # it really was interrupted
    assert synthetic.generate("plane", killed, participants=1, progress=False) == ["S01"]
    assert _tree_bytes(killed) == _tree_bytes(reference)


def test_a_second_run_of_the_same_cohort_waits_for_the_first(tmp_path, reference):
    """Two notebooks under nbval ask for the same cohort at once (CI met this): the second waits while the first
    writes, then finds the participant complete, instead of stopping at the participant's lock."""
    root = tmp_path / "shared" / "synthetic"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    first = subprocess.Popen([sys.executable, "-m", "lsa.cohorts", "plane", "--root", str(root),
                              "--participants", "1"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 300
    while not (root / "plane" / "S01" / "trial-002.json").exists():
        assert first.poll() is None and time.monotonic() < deadline, "the first run ended before trial 2"
        time.sleep(0.005)
    assert synthetic.generate("plane", root, participants=1, progress=False) == []  # the first run simulated it
    assert first.wait() == 0
    assert _tree_bytes(root) == _tree_bytes(reference)


def _marked(folder, marker=synthetic.MARKER_TEXT):
    folder.mkdir(parents=True)
    (folder / logs.SYNTHETIC_MARKER).write_text(marker)
    (folder / "trial-001.json").write_text("{}")
    return folder


def test_regenerate_deletes_only_folders_with_the_exact_marker_and_only_the_kits_files(tmp_path, capsys):
    humans = tmp_path / "humans_nonsynthetic"
    (humans / "plane" / "S01").mkdir(parents=True)
    (humans / "plane" / "S01" / "consent.txt").write_text("signed")
    assert cli.run(cohorts_cli.main, ["plane", "--root", str(humans), "--participants", "1", "--regenerate"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "path containing 'synthetic' as a folder name" in err
    assert (humans / "plane" / "S01" / "consent.txt").read_text() == "signed"
    root = tmp_path / "synthetic"
    cases = {"no marker": (root / "plane" / "S01", None),
             "a marker with other bytes": (root / "plane" / "S01", synthetic.MARKER_TEXT.lower()),
             "someone else's file": (root / "plane" / "S01", synthetic.MARKER_TEXT)}
    for what, (folder, marker) in cases.items():
        if marker is None:
            folder.mkdir(parents=True)
            (folder / "trial-001.json").write_text("{}")
        else:
            _marked(folder, marker)
        if what == "someone else's file":
            (folder / "notes.txt").write_text("keep me")
        with pytest.raises(logs.LogError, match="not removed by --regenerate|not a file the kit writes"):
            synthetic.generate("plane", root, participants=1, regenerate=True, progress=False)
        assert (folder / "trial-001.json").exists(), what
        for p in folder.iterdir():
            p.unlink()
        folder.rmdir()
    # with the exact marker and only the kit's own files, the folder goes
    folder = _marked(root / "plane" / "S01")
    for name in ("trial-001-frames.csv", logs.SESSION_FILE, logs.LOCK_FILE, ".trial-002.json.0a1b.tmp",
                 ".trial-002-frames.csv.interrupted-0a1b"):
        (folder / name).write_text("")
    synthetic.remove_synthetic_folder(folder)
    assert not folder.exists()


def test_a_folder_without_the_marker_is_never_written_into(tmp_path):
    folder = tmp_path / "synthetic" / "plane" / "S01"
    folder.mkdir(parents=True)
    (folder / "mine.txt").write_text("x")
    with pytest.raises(logs.LogError, match="exists without the kit's SYNTHETIC.txt"):
        synthetic.generate("plane", tmp_path / "synthetic", participants=1, progress=False)


def test_a_run_killed_while_writing_the_marker_resumes_and_regenerates(tmp_path, reference):
    """The kill leaves write_atomic's temporary marker (part of the kit's text) and nothing else:
    both a resume and --regenerate clean it and go on; a temporary of other bytes stays refused."""
    text = synthetic.MARKER_TEXT.encode()
    for regenerate in (False, True):
        root = tmp_path / f"killed-{regenerate}" / "synthetic"
        folder = root / "plane" / "S01"
        folder.mkdir(parents=True)
        (folder / f".{logs.SYNTHETIC_MARKER}.0123456789ab.tmp").write_bytes(text[:17])
        assert synthetic.generate("plane", root, participants=1, regenerate=regenerate, progress=False) == ["S01"]
        assert _tree_bytes(root) == _tree_bytes(reference)
        assert not [p for p in folder.iterdir() if p.name.endswith(".tmp")]
    folder = tmp_path / "other" / "synthetic" / "plane" / "S01"
    folder.mkdir(parents=True)
    (folder / f".{logs.SYNTHETIC_MARKER}.0123456789ab.tmp").write_bytes(b"not the kit's marker")
    with pytest.raises(logs.LogError, match="exists without the kit's SYNTHETIC.txt"):
        synthetic.generate("plane", folder.parents[1], participants=1, progress=False)
    assert (folder / f".{logs.SYNTHETIC_MARKER}.0123456789ab.tmp").exists()


def test_a_lost_or_corrupt_session_file_stops_and_never_reseeds(tmp_path):
    session = study.StudySession(study.PLANE, tmp_path, "P01", seed=11, per_condition=1)
    study.run_session(session, study.ScriptedParticipant(), max_trials=1)
    path = session.logger.folder / logs.SESSION_FILE
    saved = path.read_bytes()
    path.unlink()
    with pytest.raises(logs.LogError, match="session.json is missing but the folder has logged trials"):
        study.StudySession(study.PLANE, tmp_path, "P01", resume=True)
    assert not path.exists()  # no new seed was written
    path.write_text('{"seed": 11, "per_con')
    with pytest.raises(logs.LogError, match=r"P01/session.json: not valid UTF-8 JSON"):
        study.StudySession(study.PLANE, tmp_path, "P01", resume=True)
    path.write_bytes(saved.replace(b'"per_condition": 1', b'"per_condition": -1'))
    with pytest.raises(logs.LogError, match=r"session.json: field 'per_condition': -1 is less than the minimum"):
        study.StudySession(study.PLANE, tmp_path, "P01", resume=True)
    path.write_bytes(saved)
    resumed = study.StudySession(study.PLANE, tmp_path, "P01", resume=True)
    assert resumed.seed == 11 and resumed.position == 1


def test_an_open_session_keeps_the_folder_to_itself(tmp_path):
    first = study.StudySession(study.PLANE, tmp_path, "P01", seed=3)
    with pytest.raises(logs.LogError, match=r"plane/P01 is being written by another session"):
        study.StudySession(study.PLANE, tmp_path, "P01", resume=True)
    first.close()
    assert study.StudySession(study.PLANE, tmp_path, "P01", resume=True).seed == 3


@pytest.mark.parametrize("command, argv, names", [
    (analysis.main, ["plane", "--data", "{tmp}/nowhere", "--out", "{tmp}/x.csv"], "nowhere: no such folder"),
    (analysis.main, ["cr5", "--data", "{tmp}/bad", "--out", "{tmp}/x.csv"], "P01.json: not valid UTF-8 JSON"),
    (cohorts_cli.main, ["plane", "--root", "{tmp}/raw"], "path containing 'synthetic'"),
    (fetch.main, ["--dest", "{tmp}/ext", "--base-url", "http://127.0.0.1:9"], "could not download http://127.0.0.1:9/"),
    (notebooks.main, ["check", "{tmp}/none.ipynb"], "none.ipynb: no such notebook"),
])
def test_every_command_prints_one_line_and_exits_2(tmp_path, capsys, command, argv, names):
    (tmp_path / "bad").mkdir()
    (tmp_path / "bad" / "P01.json").write_bytes(b"\x89PNG\r\n\x1a\n")
    (tmp_path / "bad" / "Scores_P01.xlsx").write_bytes(b"")
    assert cli.run(command, [a.format(tmp=tmp_path) for a in argv]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and err.count("\n") == 1 and names in err, err


def test_the_module_entry_point_is_the_one_line_one(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-m", "lsa.analysis", "plane", "--data", str(tmp_path),
                           "--out", str(tmp_path / "x.csv")], env=env, capture_output=True, text=True)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "Traceback" not in done.stderr
    assert f"{tmp_path}" in done.stderr


def test_a_modified_copy_is_one_warning_line(tmp_path, capsys):
    from conftest import cr5_data_dir

    data = cr5_data_dir()
    if data is None:
        pytest.skip("needs the published CR5 logs")
    import shutil

    src = tmp_path / "copy"
    shutil.copytree(data, src)
    info = json.loads((src / "P20260225_173757.json").read_text())
    info["completion_time"] = "changed"
    (src / "P20260225_173757.json").write_text(json.dumps(info, indent=1))
    assert cli.run(analysis.main, ["cr5", "--data", str(src), "--out", str(tmp_path / "x.csv")]) == 2
    assert "--allow-modified" in capsys.readouterr().err
    assert cli.run(analysis.main, ["cr5", "--data", str(src), "--out", str(tmp_path / "x.csv"),
                                   "--allow-modified"]) == 0
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("warning: ") and "MODIFIED copy" in err
