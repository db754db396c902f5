"""The trial-log schema: round trip, atomic writes, resume, never overwrite, clear errors."""

import json

import numpy as np
import pandas as pd
import pytest

from lsa.data import logs


def _record(n, **kw):
    rec = dict(phase=1, trial=n, lam=5.0, true_goal=1, reached_goal=1, duration=10.5, control_effort=20.0,
               understood=True, inferred_goal_answer=1, robot_goal_at_pause=1, intuitiveness=None,
               collaboration=None, length_unit="px", seed=7, synthetic=True, source="test")
    return rec | kw


def _frames(n=3):
    cols = logs.frame_columns(2, 2)
    return pd.DataFrame(np.arange(n * len(cols), dtype=float).reshape(n, len(cols)) / 7, columns=cols)


def test_round_trip(tmp_path):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    log.write(_record(1), _frames())
    log.write(_record(2, understood=False, reached_goal=None), _frames(4))
    trials = logs.load_trials(tmp_path)
    assert trials.trial.tolist() == [1, 2] and trials.understood.tolist() == [True, False]
    assert pd.isna(trials.reached_goal[1]) and trials.participant.unique().tolist() == ["P01"]
    frames = logs.load_frames(tmp_path)
    pd.testing.assert_frame_equal(frames[frames.trial == 1].drop(columns=["study", "participant", "trial"]),
                                  _frames(), check_exact=True)


def test_reopening_needs_resume_and_continues(tmp_path):
    logs.TrialLogger(tmp_path, "plane", "P01").write(_record(1), _frames())
    with pytest.raises(logs.LogError, match="P01 already has 1 trial.*resume=True to continue at trial 2"):
        logs.TrialLogger(tmp_path, "plane", "P01")
    assert logs.TrialLogger(tmp_path, "plane", "P01", resume=True).next_trial == 2


def test_a_logged_trial_is_never_overwritten(tmp_path):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    path = log.write(_record(1), _frames())
    before = path.read_bytes()
    with pytest.raises(logs.LogError, match="trial-001.json already exists"):
        log.write(_record(1, duration=99.0), _frames())
    assert path.read_bytes() == before


def test_a_crash_mid_trial_keeps_earlier_trials(tmp_path):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    log.write(_record(1), _frames())

    class Crash(Exception):
        pass

    class Exploding(pd.DataFrame):
        def to_csv(self, *a, **k):
            raise Crash

    with pytest.raises(Crash):
        log.write(_record(2), Exploding(_frames()))
    assert logs.load_trials(tmp_path).trial.tolist() == [1]
    assert not list(log.folder.glob(".*tmp"))  # no half-written files left behind
    log.write(_record(2), _frames())  # the interrupted trial can be run again


def test_names_are_refused_as_participant_ids(tmp_path):
    for bad in ("Alice Smith", "alice", "", "P01/../x"):
        with pytest.raises(ValueError, match="never a name"):
            logs.TrialLogger(tmp_path, "plane", bad)


def test_malformed_records_name_file_and_field(tmp_path):
    log = logs.TrialLogger(tmp_path, "plane", "P01")
    path = log.write(_record(1), _frames())
    rec = json.loads(path.read_text())
    rec["duration"] = "long"
    path.write_text(json.dumps(rec))
    with pytest.raises(logs.LogError, match=r"trial-001.json: field 'duration' has 'long', expected float64"):
        logs.load_trials(tmp_path)
    del rec["lam"]
    path.write_text(json.dumps(rec))
    with pytest.raises(logs.LogError, match=r"trial-001.json: missing field\(s\) \['lam'\]"):
        logs.load_trials(tmp_path)
    with pytest.raises(logs.LogError, match="unknown fields \\['name'\\]"):
        log.write(_record(2, name="Alice"), _frames())
