"""One trial is counted once (issue 22, failure 3): a renamed copy of a session is found by its
content, frames and answers, whatever provenance or timing was edited, in the loaders,
``lsa.analysis`` and ``lsa.collect`` alike (the CR5 importer's case is in test_paperdata.py)."""

from __future__ import annotations

import json
import shutil

import pandas as pd
import pytest
from test_collect import record_session  # sessions that differ as people's do

from lsa import analysis as analysis_cmd
from lsa import cli, study
from lsa import collect as collect_cmd
from lsa.data import logs, schema
from lsa.data.fingerprint import trial_fingerprint


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    """Two real sessions (tiny protocol: 1 trial per condition, then the 3 rated) in one log tree."""
    root = tmp_path_factory.mktemp("room")
    for k, pid in enumerate(("P01", "P02")):
        record_session(root, pid, k)
    return root


def _edit_lateness(frames: bytes) -> bytes:
    """One lateness cell of a frames table changed, every other byte kept."""
    lines = frames.decode().split("\n")
    cells = lines[1].split(",")
    cells[lines[0].split(",").index("lateness")] = "0.25"
    return "\n".join([lines[0], ",".join(cells), *lines[2:]]).encode()


EDITS = {  # what a renamed copy changes in each trial besides the ID; checksums recomputed, as a careful copier would
    "source": lambda rec, frames: ({**rec, "source": "lsa 9.9 (lab B)"}, frames),
    "lateness": lambda rec, frames: (rec, _edit_lateness(frames)),
    "duration and seed": lambda rec, frames: ({**rec, "duration": rec["duration"] + 0.5, "seed": rec["seed"] + 7},
                                              frames),
}


def renamed_copy(folder, root, pid, edit):
    """``folder`` copied as participant ``pid`` below ``root``, each trial passed through ``edit``."""
    dest = root / "plane" / pid
    shutil.copytree(folder, dest)
    for path in sorted(dest.glob("trial-*[0-9].json")):
        frames_path = path.with_name(path.name.replace(".json", "-frames.csv"))
        rec, frames = edit({**json.loads(path.read_text()), "participant": pid}, frames_path.read_bytes())
        frames_path.write_bytes(frames)
        rec["frames_sha256"] = schema.sha256(frames)
        rec["record_sha256"] = schema.record_checksum(rec)
        path.write_text(json.dumps(rec, indent=1))
    return root


def run(module, argv, capsys):
    status = cli.run(module.main, [str(a) for a in argv])
    return status, capsys.readouterr().err.strip().splitlines()


@pytest.mark.parametrize("edit", sorted(EDITS))
def test_the_loaders_and_the_analysis_refuse_a_renamed_copy(room, tmp_path, capsys, edit):
    """`lsa.analysis plane` on a plain log tree holding a renamed copy read n = 3 from 2 sessions."""
    tree = tmp_path / "logs"
    shutil.copytree(room, tree)
    renamed_copy(room / "plane" / "P01", tree, "P09", EDITS[edit])
    with pytest.raises(logs.LogError, match=r"P09/trial-001.json is the same trial as .*P01/trial-001.json "
                                            r"\(same frames and answers\)"):
        logs.load_trials(tree)
    status, err = run(analysis_cmd, ["plane", "--data", tree, "--out", tmp_path / "t.csv"], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1 and "is the same trial as" in err[0], err
    assert not (tmp_path / "t.csv").exists()


@pytest.mark.parametrize("edit", sorted(EDITS))
def test_collect_refuses_a_renamed_copy(room, tmp_path, capsys, edit):
    """A copy whose frames are P01's, only its source text or one lateness cell edited, was accepted."""
    copy = renamed_copy(room / "plane" / "P01", tmp_path / "copy", "P09", EDITS[edit])
    out = tmp_path / "ds"
    status, err = run(collect_cmd, [room, copy, "--study", "plane", "--out", out], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1, err
    assert "P09/trial-001.json is the same trial as" in err[0] and "P01/trial-001.json" in err[0], err[0]
    assert not out.exists()


def test_different_sessions_and_answers_are_not_copies(room, tmp_path, capsys):
    """The rule is content: two people's sessions collect, and a copy with one answer changed is a different trial."""
    out = tmp_path / "ds"
    assert run(collect_cmd, [room, "--study", "plane", "--out", out], capsys)[0] == 0
    assert logs.load_trials(out).participant.nunique() == 2

    def new_rating(rec, frames):
        if rec["intuitiveness"] is not None:
            rec = {**rec, "intuitiveness": rec["intuitiveness"] % 10 + 1}
        elif rec["understood"] is not None:
            rec = {**rec, "understood": not rec["understood"]}
        return rec, frames
    tree = tmp_path / "logs"
    shutil.copytree(room, tree)
    renamed_copy(room / "plane" / "P01", tree, "P09", new_rating)
    assert logs.load_trials(tree).participant.nunique() == 3


def test_a_simulated_stand_in_repeats_itself_without_being_a_copy(tmp_path):
    """The script pushes straight at its goal, so trials of one condition and goal repeat their
    frames and answers exactly; a simulated trial's seed tells such draws apart."""
    session = study.StudySession(study.PLANE, tmp_path, "S01", seed=4, per_condition=2, synthetic=True)
    study.run_session(session, study.ScriptedParticipant())
    files = logs.read_tree(tmp_path)
    assert len(logs.load_trials(tmp_path)) == len(files) == 9
    as_real = {trial_fingerprint({**f.record, "synthetic": False}, f.frames.read_bytes()) for f in files}
    assert len(as_real) < len(files)  # without the seed some would be one trial: the case is real


def test_the_fingerprint_is_frames_and_answers_only():
    frames = pd.DataFrame({"t": [0.0, 0.1], "lateness": [0.0, 0.0], "s_x": [1.0, 2.0], "theta_star": [0, 1]})
    record = {"understood": True, "inferred_goal_answer": 1, "intuitiveness": None, "collaboration": None,
              "source": "kit", "duration": 3.0, "seed": 11, "synthetic": False, "participant": "P01", "trial": 1}
    same = trial_fingerprint(record, frames)
    assert trial_fingerprint({**record, "source": "copy", "duration": 9.0, "seed": 12, "participant": "P02",
                              "trial": 4}, frames.assign(t=[5.0, 5.1], lateness=[0.3, 0.0])) == same
    reordered = frames[["theta_star", "s_x", "lateness", "t"]].astype({"theta_star": float})
    assert trial_fingerprint(record, reordered.assign(participant="P01")) == same  # loader-added identity columns too
    assert trial_fingerprint({**record, "inferred_goal_answer": 0}, frames) != same
    assert trial_fingerprint(record, frames.assign(s_x=[1.0, 2.0000001])) != same
    csv = frames.to_csv(index=False).encode()  # the loaders' form: a frames file's cells
    assert trial_fingerprint(record, csv) == trial_fingerprint(record, reordered.assign(
        lateness=0.5, theta_star=frames.theta_star).to_csv(index=False).encode())
    assert trial_fingerprint(record, csv.replace(b"2.0", b"2.5")) != trial_fingerprint(record, csv)
    assert trial_fingerprint({**record, "synthetic": True}, frames) != trial_fingerprint(
        {**record, "synthetic": True, "seed": 12}, frames)
