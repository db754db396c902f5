"""Whole synthetic studies on the engine (lsa.sim.studies) against the per-step kit, trial by trial and frame by frame."""

import numpy as np
import pandas as pd
import pytest

import lsa
from lsa import study
from lsa.data import logs
from lsa.sim.participants import SimulatedParticipant
from lsa.sim.studies import agreement, simulate_cr5_study, simulate_plane_study, simulate_study
from lsa.sim.worlds import KinematicWorld
from lsa.stats import analysis

EXACT_COLUMNS = ["phase", "lam", "true_goal", "reached_goal", "understood", "inferred_goal_answer",
                 "robot_goal_at_pause", "intuitiveness", "collaboration", "seed"]


def _per_step_cohort(tmp_path, design, participants):
    """The kit's own path, as ``make data`` takes it: StudySession + SimulatedParticipant."""
    root = tmp_path / "synthetic"
    for k in range(participants):
        session = study.StudySession(design, root, f"S{k + 1:02d}", seed=2026 * 1000 + k, synthetic=True)
        study.run_session(session, SimulatedParticipant(seed=2026 * 1000 + 500 + k))
    return logs.load_trials(root / design.name), logs.load_frames(root / design.name)


def _assert_same_cohort(run, trials, frames):
    key = ["participant", "trial"]
    got = run.trials.sort_values(key).reset_index(drop=True)
    want = trials.sort_values(key).reset_index(drop=True)
    pd.testing.assert_frame_equal(got[EXACT_COLUMNS], want[EXACT_COLUMNS])
    np.testing.assert_allclose(got.duration, want.duration, rtol=1e-12)
    np.testing.assert_allclose(got.control_effort, want.control_effort, rtol=1e-12)
    f = run.frames
    assert len(f) == len(frames) and (f.sim_mode.to_numpy() == frames.sim_mode.to_numpy()).all()
    numeric = [c for c in f.columns if c not in ("participant", "trial", "sim_mode")]
    assert list(f.columns) == [c for c in frames.columns if c != "study"]
    np.testing.assert_allclose(f[numeric].to_numpy(float), frames[numeric].to_numpy(float), rtol=0, atol=1e-9)


@pytest.mark.parametrize("world", ["kinematic", "pymunk"])
def test_a_plane_cohort_reproduces_the_per_step_cohort_frame_by_frame(tmp_path, world):
    """Same participants, seeds and protocol; the pymunk world agrees because the trials stay in free space."""
    from lsa.sim.worlds.plane import PlaneWorld

    design = study.StudyDesign("plane", lsa.PAPER_2D, KinematicWorld if world == "kinematic" else PlaneWorld,
                               study.plane_protocol)
    trials, frames = _per_step_cohort(tmp_path, design, 1)
    for normaliser in ("exact", "table"):
        _assert_same_cohort(simulate_plane_study(participants=1, normaliser=normaliser, frames=True), trials, frames)


def test_a_cr5_cohort_reproduces_the_per_step_cohort_in_the_kinematic_world_frame_by_frame(tmp_path):
    design = study.StudyDesign("cr5", lsa.PAPER_CR5, KinematicWorld, study.cr5_protocol)
    trials, frames = _per_step_cohort(tmp_path, design, 1)
    assert trials.intuitiveness.notna().all()  # CR5 rates every trial
    _assert_same_cohort(simulate_cr5_study(participants=1, frames=True), trials, frames)


def test_agreement_measures_a_logged_cohort_against_its_engine_twin(tmp_path):
    design = study.StudyDesign("plane", lsa.PAPER_2D, KinematicWorld, study.plane_protocol)
    trials, frames = _per_step_cohort(tmp_path, design, 1)
    same = agreement("plane", trials, frames)
    assert same.trials == same.same_goal == same.same_answers == len(trials) and same.trial_gaps.max() < 1e-9
    assert same.holds() and same.frames == len(frames) and "18 trials" in same.line()
    moved = frames.copy()
    moved.loc[moved.index[5], "s_x"] += 3.0  # one state 3 px off: the gap is measured, not hidden
    off = agreement("plane", trials, moved).trial_gaps
    assert off.max() == pytest.approx(3.0) and (off > 1e-9).sum() == 1
    other = trials.copy()
    other.loc[other.index[0], "reached_goal"] = None  # a trial that ended elsewhere breaks the agreement
    assert not agreement("plane", other, frames).holds()


def test_a_cohort_is_deterministic_and_labelled_synthetic():
    a = simulate_plane_study(participants=3, phases=(1,)).trials
    b = simulate_plane_study(participants=3, phases=(1,)).trials
    pd.testing.assert_frame_equal(a, b)
    assert a.synthetic.all() and a.source.str.contains("synthetic").all()
    assert len(a) == 3 * 15 and set(a.phase) == {1}
    c = simulate_plane_study(participants=3, phases=(1,), seed=7).trials
    assert not np.allclose(a.control_effort, c.control_effort)
    cr5 = simulate_cr5_study(participants=2).trials
    assert len(cr5) == 20 and set(cr5.study) == {"cr5"} and set(cr5.length_unit) == {"m"} and cr5.synthetic.all()


def test_the_full_studies_feed_the_paper_statistics():
    table = analysis.plane_report(simulate_plane_study(participants=6).trials)
    assert {"understanding_rate", "prediction_accuracy", "control_effort", "intuitiveness"} <= set(table.measure)
    cr5 = analysis.cr5_report(simulate_cr5_study(participants=6).trials)
    assert set(cr5.measure) >= set(analysis.CR5_MEASURES)


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="phases"):
        simulate_plane_study(participants=1, phases=(3,))
    with pytest.raises(ValueError, match="study must be one of"):
        simulate_study("mars")
    with pytest.raises(ValueError, match="participants must be >= 1"):
        simulate_cr5_study(participants=0)
    with pytest.raises(ValueError, match="does not follow "):
        simulate_cr5_study(lsa.AUTHORS_CR5, participants=1)


def test_make_data_prints_the_check_and_fails_on_a_cohort_that_drifted(tmp_path, monkeypatch, capsys):
    from lsa.commands import data as command
    from lsa.sim import studies

    root = tmp_path / "synthetic"
    assert command.main(["plane", "--root", str(root), "--participants", "1"]) == 0
    assert "plane: engine vs logged cohort, 18 trials: same goal in 18" in capsys.readouterr().out
    drifted = studies.Agreement("plane", "px", 18, 17, 17, 100, np.zeros(18), 0.0)  # one trial ended elsewhere
    monkeypatch.setattr(command, "agreement", lambda *args, **kwargs: drifted)
    with pytest.raises(SystemExit, match="plane: the logged cohort and the engine disagree beyond the tolerance"):
        command.main(["plane", "--root", str(root), "--participants", "1"])
