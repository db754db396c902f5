"""The trial-log schema: round trip, locked and validated writes, resume, never overwrite,
loaders that refuse what would change the statistics, clear errors, published schemas."""

import json
import multiprocessing
import os
import shutil
import stat
import time

import numpy as np
import pandas as pd
import pytest

import lsa
from lsa.data import logs, schema

SESSION = {"seed": 1, "per_condition": 1, "synthetic": True, "trials": 2}


def _record(**kw):
    rec = dict(phase=1, lam=5.0, true_goal=1, reached_goal=1, duration=10.5, control_effort=20.0,
               understood=True, inferred_goal_answer=1, robot_goal_at_pause=1, intuitiveness=None,
               collaboration=None, length_unit="px", seed=7, synthetic=True, source="test")
    return rec | kw


def _frames(n=3, mark=0.0):
    cols = logs.frame_columns(2, 2)
    frames = pd.DataFrame(np.arange(n * len(cols), dtype=float).reshape(n, len(cols)) / 7 + mark, columns=cols)
    return frames.assign(theta_star=1)


def _participant(root, pid="P01", trials=2, study="plane"):
    """A complete participant: its session file and ``trials`` trials (seeded by its ID: two
    simulated participants with one seed, frames and answers would be one copied twice)."""
    log = logs.TrialLogger(root, study, pid)
    logs.write_session(log.folder, SESSION | {"trials": trials})
    for k in range(trials):
        log.write(_record(duration=10.0 + k, seed=int(pid[1:]) * 1000 + k + 1), _frames(3 + k))
    log.close()
    return log.folder


def test_round_trip(tmp_path):
    folder = _participant(tmp_path)
    trials = logs.load_trials(tmp_path)
    assert trials.trial.tolist() == [1, 2] and trials.duration.tolist() == [10.0, 11.0]
    assert trials.participant.unique().tolist() == ["P01"] and trials.study.unique().tolist() == ["plane"]
    frames = logs.load_frames(tmp_path)
    pd.testing.assert_frame_equal(frames[frames.trial == 1].drop(columns=["study", "participant", "trial"]),
                                  _frames(), check_exact=True)
    # the same tree from its study folder and from the participant folder itself
    for where in (tmp_path / "plane", folder):
        pd.testing.assert_frame_equal(logs.load_trials(where), trials)


def test_reopening_needs_resume_and_continues(tmp_path):
    logs.TrialLogger(tmp_path, "plane", "P01").write(_record(), _frames())
    with pytest.raises(logs.LogError, match="P01 already has 1 trial.*resume=True to continue at trial 2"):
        logs.TrialLogger(tmp_path, "plane", "P01")
    assert logs.TrialLogger(tmp_path, "plane", "P01", resume=True).next_trial == 2


def test_a_second_writer_is_refused_naming_the_folder(tmp_path):
    first = logs.TrialLogger(tmp_path, "plane", "P01")
    with pytest.raises(logs.LogError, match=r"plane/P01 is being written by another session or process"):
        logs.TrialLogger(tmp_path, "plane", "P01", resume=True)
    first.close()
    second = logs.TrialLogger(tmp_path, "plane", "P01", resume=True)
    second.write(_record(), _frames())
    # the first logger, closed, finds that another wrote meanwhile instead of writing over it
    with pytest.raises(logs.LogError, match="is being written by another"):
        first.write(_record(), _frames())
    second.close()
    with pytest.raises(logs.LogError, match="next trial is 2 on disk but 1 here; trials appeared or vanished"):
        first.write(_record(), _frames())


def _racer(root, name, n, out, start):
    """Write ``n`` trials into P01, opening the participant afresh for each (as two notebooks would)."""
    start.wait()  # both begin together, however long each process took to start
    refused = []
    written = 0
    while written < n:
        try:
            log = logs.TrialLogger(root, "plane", "P01", resume=True)
        except logs.LogError as exc:
            refused.append(str(exc))
            time.sleep(0.001)
            continue
        with log:
            trial = log.next_trial
            log.write(_record(source=f"{name} {trial}"), _frames(2 + trial % 5, mark=trial))
        written += 1
    out.put((name, refused))


def test_two_processes_writing_one_participant_never_mix_records_and_frames(tmp_path):
    ctx = multiprocessing.get_context("spawn")
    out = ctx.Queue()
    start = ctx.Barrier(2)
    procs = [ctx.Process(target=_racer, args=(tmp_path, name, 60, out, start)) for name in ("A", "B")]
    for p in procs:
        p.start()
    results = dict(out.get(timeout=120) for _ in procs)
    for p in procs:
        p.join(timeout=60)
    folder = tmp_path / "plane" / "P01"
    files = logs.read_participant(folder, include=[folder])  # no session file: read as it is
    assert [f.record["trial"] for f in files] == list(range(1, 121))
    for f in files:  # each record carries its own frames: the writer's mark and size for that trial
        n = f.record["trial"]
        assert f.record["source"].endswith(f" {n}")
        frames = logs.read_frames(f)
        assert len(frames) == 2 + n % 5 and frames.t.iloc[0] == n
    assert {f.record["source"].split()[0] for f in files} == {"A", "B"}
    refused = results["A"] + results["B"]
    assert refused and all(str(folder) in msg for msg in refused)  # they did race, and were told where


def test_a_logged_trial_is_never_overwritten(tmp_path):
    path = tmp_path / "trial-001.json"
    logs.write_atomic(path, lambda fh: fh.write("{}"))
    with pytest.raises(logs.LogError, match="trial-001.json already exists"):
        logs.write_atomic(path, lambda fh: fh.write('{"x": 1}'))
    assert path.read_text() == "{}" and os.listdir(tmp_path) == ["trial-001.json"]


def test_a_crash_mid_trial_keeps_earlier_trials_and_deletes_nothing_it_did_not_make(tmp_path):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    log.write(_record(), _frames())

    class Crash(Exception):
        pass

    class Exploding(pd.DataFrame):
        def to_csv(self, *a, **k):
            raise Crash

    with pytest.raises(Crash):
        log.write(_record(), Exploding(_frames()))
    assert log.completed_trials() == [1] and not list(log.folder.glob(".*tmp"))
    # frames of a trial whose record never landed (a kill between the two renames): kept aside
    orphan = log.folder / "trial-002-frames.csv"
    orphan.write_text("t\n1\n")
    log.write(_record(), _frames())
    aside = list(log.folder.glob(".trial-002-frames.csv.interrupted-*"))
    assert len(aside) == 1 and aside[0].read_text() == "t\n1\n"


def test_files_follow_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        folder = _participant(tmp_path / "a")
        modes = {p.name: stat.S_IMODE(p.stat().st_mode) for p in folder.iterdir() if not p.name.startswith(".")}
        assert set(modes.values()) == {0o644}, modes
        os.umask(0o077)
        folder = _participant(tmp_path / "b")
        assert {stat.S_IMODE(p.stat().st_mode) for p in folder.glob("trial-*")} == {0o600}
    finally:
        os.umask(old)


def test_ids_a_name_cannot_pass():
    for good in ("P07", "S12", "P20260223_193332", "AB1_2_3"):
        assert schema.check_participant_id(good) == good
    assert lsa.check_participant_id("P01") == "P01"
    for bad in ("Alice Smith", "alice", "", "P01/../x", "Alice1", "JohnDoe_1990", "Maria_2026", "P01\n",
                "P１２", "p01", "ABCD1", "P", "P01_", "P-01", "P" + "1" * 13, None, 12):
        with pytest.raises(ValueError, match="never a name"):
            schema.check_participant_id(bad)


def test_study_and_participant_cannot_escape_the_root(tmp_path):
    for study, pid in (("../../escape", "P01"), ("Plane", "P01"), ("plane", "P01\n"), ("plane", "../P01")):
        with pytest.raises(ValueError):
            logs.TrialLogger(tmp_path / "root", study, pid)
    assert not (tmp_path / "escape").exists() and not (tmp_path / "root").exists()


@pytest.mark.parametrize("change, message", [
    ({"participant": "Alice Smith"}, r"sets \['participant'\]: the logger writes those itself"),
    ({"study": "other"}, r"sets \['study'\]"),
    ({"trial": -1}, r"sets \['trial'\]"),
    ({"intuitiveness": 99}, r"field 'intuitiveness': 99 is greater than the maximum of 10"),
    ({"collaboration": 2.5}, r"field 'collaboration': 2.5 is not of type 'integer', 'null'"),
    ({"duration": "long"}, r"field 'duration': 'long' is not of type 'number'"),
    ({"duration": float("inf")}, r"field 'duration' is inf; values must be finite"),
    ({"duration": float("nan")}, r"field 'duration': None is not of type 'number'"),
    ({"lam": -1.0}, r"field 'lam': -1.0 is less than the minimum of 0"),
    ({"length_unit": "furlong"}, r"field 'length_unit': 'furlong' is not one of"),
    ({"name": "Alice"}, r"unknown fields \['name'\]"),
])
def test_a_record_is_validated_before_anything_is_written(tmp_path, change, message):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    with pytest.raises(logs.LogError, match=message):
        log.write(_record(**change), _frames())
    assert os.listdir(log.folder) == [logs.LOCK_FILE]


def _corrupt(folder, name, edit, checksum=True):
    """Edit a record; with ``checksum``, as one who knows the scheme would (so the deeper checks are reached)."""
    path = folder / name
    rec = json.loads(path.read_text())
    edit(rec)
    if checksum and "record_sha256" in rec:
        rec["record_sha256"] = schema.record_checksum(rec)
    path.write_text(json.dumps(rec))


@pytest.mark.parametrize("edit, message", [
    (lambda r: r.update(duration="long"), r"trial-001.json: field 'duration': 'long' is not of type 'number'"),
    (lambda r: r.pop("lam"), r"trial-001.json: record: 'lam' is a required property"),
    (lambda r: r.update(trial=2), r"trial-001.json: the file name disagrees with its content \(trial 2\)"),
    (lambda r: r.update(participant="P02"), r"participant 'P02' in a folder named 'P01'"),
    (lambda r: r.update(study="cr5"), r"study 'cr5' in the 'plane' study folder"),
    (lambda r: r.update(frames_sha256="0" * 64), r"trial-001-frames.csv: bytes differ from the sha256"),
])
def test_malformed_records_name_file_and_field(tmp_path, edit, message):
    """Values that break the schema, and values that disagree with where the file is."""
    folder = _participant(tmp_path)
    _corrupt(folder, "trial-001.json", edit)
    with pytest.raises(logs.LogError, match=message):
        logs.load_trials(tmp_path)


def test_an_edited_value_is_caught_by_the_records_own_checksum(tmp_path):
    folder = _participant(tmp_path)
    _corrupt(folder, "trial-002.json", lambda r: r.update(duration=11.5), checksum=False)
    with pytest.raises(logs.LogError, match=r"trial-002.json: its values differ from its record_sha256"):
        logs.load_trials(tmp_path)


def test_frames_without_a_record_are_named(tmp_path):
    folder = _participant(tmp_path)
    shutil.copy(folder / "trial-001-frames.csv", folder / "trial-003-frames.csv")
    with pytest.raises(logs.LogError, match=r"trial-003-frames.csv: frames without their record"):
        logs.load_trials(tmp_path)
    assert len(logs.load_trials(tmp_path, include=[folder / "trial-003-frames.csv"])) == 2


def test_bad_bytes_and_bad_json_name_the_file(tmp_path):
    folder = _participant(tmp_path)
    (folder / "trial-002.json").write_bytes(os.urandom(64) + b"\xff")
    with pytest.raises(logs.LogError, match=r"trial-002.json: not valid UTF-8 JSON"):
        logs.load_trials(tmp_path)
    (folder / "trial-002.json").write_text('{"duration": NaN}')
    with pytest.raises(logs.LogError, match=r"trial-002.json: not valid UTF-8 JSON \(NaN is not a finite"):
        logs.load_trials(tmp_path)
    (folder / logs.SESSION_FILE).write_text("{")
    with pytest.raises(logs.LogError, match=r"P01/session.json: not valid UTF-8 JSON"):
        logs.load_trials(tmp_path)


def test_loaders_refuse_what_would_change_the_statistics(tmp_path):
    s01 = _participant(tmp_path, "S01")
    before = logs.load_trials(tmp_path)
    shutil.copytree(s01, tmp_path / "plane" / "S03")  # a copied participant folder
    with pytest.raises(logs.LogError, match=r"S03/trial-001.json: participant 'S01' in a folder named 'S03'"):
        logs.load_trials(tmp_path)
    shutil.rmtree(tmp_path / "plane" / "S03")
    shutil.copy(s01 / "trial-001.json", s01 / "trial-999.json")  # a stray copy under another name
    with pytest.raises(logs.LogError, match=r"trial-999.json: the file name disagrees with its content"):
        logs.load_trials(tmp_path)
    (s01 / "trial-999.json").unlink()
    shutil.copytree(s01, s01 / "backup")  # a nested backup
    with pytest.raises(logs.LogError, match=r"S01/backup: a folder that is not part of the log layout.*include="):
        logs.load_trials(tmp_path)
    # included, it is read, and then refused as the same trials twice
    with pytest.raises(logs.LogError, match=r"S01 trial 1 of plane twice"):
        logs.load_trials(tmp_path, include=[s01 / "backup"])
    shutil.rmtree(s01 / "backup")
    (tmp_path / "plane" / "notes").mkdir()  # a stray folder that is not a participant
    with pytest.raises(logs.LogError, match=r"plane/notes: a folder whose name is not a participant ID"):
        logs.load_trials(tmp_path)
    (tmp_path / "plane" / "notes").rmdir()
    (tmp_path / "other").mkdir()
    with pytest.raises(logs.LogError, match=r"other: a folder that is not a study"):
        logs.load_trials(tmp_path)
    (tmp_path / "other").rmdir()
    (s01 / "notes.txt").write_text("the participant sneezed")
    with pytest.raises(logs.LogError, match=r"notes.txt: a file that is not part of the log layout"):
        logs.load_trials(tmp_path)
    pd.testing.assert_frame_equal(logs.load_trials(tmp_path, include=[s01 / "notes.txt"]), before)


def test_identical_files_under_two_names_are_refused(tmp_path):
    s01 = _participant(tmp_path, "S01")
    elsewhere = tmp_path / "elsewhere"
    shutil.copytree(s01, elsewhere / "plane" / "S01")
    files = logs.read_tree(tmp_path / "plane") + logs.read_tree(elsewhere)
    with pytest.raises(logs.LogError, match="S01 trial 1 of plane twice"):
        logs.refuse_duplicates(files)
    same_bytes = [files[0], logs.TrialFile({**files[0].record, "trial": 9}, files[2].path, files[2].frames,
                                           files[0].sha256)]
    with pytest.raises(logs.LogError, match="identical content twice"):
        logs.refuse_duplicates(same_bytes)


def test_lost_trials_and_unfinished_sessions_are_named(tmp_path):
    folder = _participant(tmp_path, trials=3)
    for name in ("trial-002.json", "trial-002-frames.csv"):
        (folder / name).unlink()
    with pytest.raises(logs.LogError, match="trial 2 is missing"):
        logs.load_trials(tmp_path)
    folder = _participant(tmp_path, "P02", trials=3)
    for name in ("trial-003.json", "trial-003-frames.csv"):
        (folder / name).unlink()
    with pytest.raises(logs.LogError, match=r"P02: 2 of the session's 3 trials are logged.*include="):
        logs.load_trials(tmp_path / "plane" / "P02")
    assert len(logs.load_trials(tmp_path / "plane" / "P02", include=[folder])) == 2
    (folder / logs.SESSION_FILE).unlink()
    with pytest.raises(logs.LogError, match="P02: trials without a session.json"):
        logs.load_trials(tmp_path / "plane" / "P02")


def test_frames_take_study_and_participant_from_their_record_and_refuse_truncation(tmp_path):
    _participant(tmp_path / "cr5-copy", "P01", study="plane")  # a grandparent named like another study
    frames = logs.load_frames(tmp_path / "cr5-copy" / "plane")
    assert set(frames.study) == {"plane"} and set(frames.participant) == {"P01"}
    path = tmp_path / "cr5-copy" / "plane" / "P01" / "trial-002-frames.csv"
    path.write_bytes(path.read_bytes()[:-9])
    with pytest.raises(logs.LogError, match="trial-002-frames.csv: bytes differ from the sha256"):
        logs.load_frames(tmp_path / "cr5-copy")


def test_published_schemas_are_current(tmp_path):
    published = schema.publish_dir() / "schema"
    for name, written in schema.SCHEMA_FILES.items():
        assert json.loads((published / name).read_text()) == written, \
            f"data/schema/{name} is stale: run python -c 'from lsa.data import schema; schema.write_schemas()'"
    # other tools validate a record file with the published schema alone
    import jsonschema
    folder = _participant(tmp_path)
    jsonschema.validate(json.loads((folder / "trial-001.json").read_text()),
                        json.loads((published / "trial.schema.json").read_text()))


def test_the_data_package_validates_with_frictionless_and_catches_a_changed_byte(tmp_path):
    frictionless = pytest.importorskip("frictionless")
    folder = _participant(tmp_path, "S01")
    (tmp_path / "datapackage.json").write_text(json.dumps(logs.datapackage(tmp_path)))
    assert frictionless.Package(str(tmp_path / "datapackage.json")).validate().valid
    assert len(logs.load_trials(tmp_path)) == 2  # the descriptor is a document, not a stray
    frames = folder / "trial-001-frames.csv"
    frames.write_bytes(frames.read_bytes().replace(b"0.", b"9.", 1))
    report = frictionless.Package(str(tmp_path / "datapackage.json")).validate()
    assert not report.valid
    assert [task.place for task in report.tasks if not task.valid] == ["plane/S01/trial-001-frames.csv"]


def test_a_data_package_in_the_root_is_a_roster_the_tree_must_match(tmp_path):
    _participant(tmp_path, "S01")
    s02 = _participant(tmp_path, "S02")
    (tmp_path / "datapackage.json").write_text(json.dumps(logs.datapackage(tmp_path)))
    assert len(logs.load_trials(tmp_path)) == 4
    shutil.move(s02, tmp_path.parent / f"{tmp_path.name}-S02-away")  # a whole participant gone: only the roster can tell
    with pytest.raises(logs.LogError, match=r"datapackage.json lists .*plane/S02/trial-001-frames.csv, which is "
                                             r"missing; restore it, or remove datapackage.json"):
        logs.load_trials(tmp_path)
    assert len(logs.load_trials(tmp_path / "plane")) == 2  # the study folder alone has no roster
    shutil.move(tmp_path.parent / f"{tmp_path.name}-S02-away", s02)
    _participant(tmp_path, "S03")
    with pytest.raises(logs.LogError, match=r"S03/trial-001.json: not listed in .*datapackage.json"):
        logs.load_trials(tmp_path)


def test_the_published_data_package_describes_the_example_and_validates():
    frictionless = pytest.importorskip("frictionless")
    data = schema.publish_dir()
    published = json.loads((data / "datapackage.json").read_text())
    assert published == logs.datapackage(data / "example-synthetic", basepath=data, schemas="schema")
    assert frictionless.Package(str(data / "datapackage.json")).validate().valid
    trials = logs.load_trials(data / "example-synthetic")
    assert trials.synthetic.all() and trials.source.str.contains("synthetic").all()
