"""The simulated participant's behaviours in constructed situations, and the synthetic cohorts."""

from collections import Counter
from types import SimpleNamespace

import numpy as np
import pytest

import lsa
from lsa import study
from lsa.data import logs
from lsa.sim.participants import MODES, ParticipantParams, SimulatedParticipant
from lsa.sim.stick import apply_dead_zone
from lsa.sim.trial import Trial
from lsa.sim.worlds import KinematicWorld
from lsa.study import joystick, synthetic

P = lsa.PAPER_2D


def _play(robot_belief, true_goal=1, lam=10.0, seconds=10.0, seed=0):
    """Run a participant against a robot that starts with ``robot_belief``; return its modes."""
    trial = Trial(KinematicWorld(P), lsa.SharedAutonomy.from_preset(P, lam=lam), true_goal=true_goal)
    trial.system.reset(robot_belief)
    person = SimulatedParticipant(seed=seed)
    person.begin(SimpleNamespace(design=study.PLANE, spec=SimpleNamespace(trial=1)), trial)
    while not trial.done and trial.time < seconds:
        trial.step(P.vmax * apply_dead_zone(person.stick(trial), P.dead_zone))
    return person, trial


def test_releases_the_stick_when_the_robot_clearly_heads_for_its_goal():
    person, trial = _play([0.001, 0.999])
    modes = person.log["sim_mode"]
    assert "release" in modes and "correct" not in modes
    first = modes.index("release")
    assert person.log["sim_observer_1"][first] >= person.release_confidence
    frames = trial.frames()
    assert (np.hypot(frames.a_h_x, frames.a_h_y).to_numpy()[first:] == 0).mean() > 0.5  # it let go


def test_pushes_back_when_it_sees_the_robot_heading_elsewhere():
    person, trial = _play([0.999, 0.001])  # the robot is sure of Goal 0; the person wants Goal 1
    modes = person.log["sim_mode"]
    assert "correct" in modes
    first = modes.index("correct")
    assert person.log["sim_observer_0"][first] >= person.correct_confidence
    a_h = trial.frames()[["a_h_x", "a_h_y"]].to_numpy()[first]
    assert np.linalg.norm(a_h) == pytest.approx(P.vmax)  # a full push ...
    assert a_h[1] > 0  # ... downward on screen, toward Goal 1 and away from Goal 0


def test_answers_follow_its_observer_state():
    person, trial = _play([0.001, 0.999], seconds=4.0)
    understood, goal = person.answer(trial)
    assert goal == int(np.argmax(person.o))
    assert understood == (goal == trial.true_goal and person.o[goal] >= person.params.answer_confidence)
    person.o = np.array([0.9, 0.1])
    assert person.answer(trial) == (False, 0)


def test_ratings_follow_the_stated_experience_model():
    person, trial = _play([0.001, 0.999])
    e = person.experience(trial.true_goal)
    assert 0 <= e["clarity"] <= 1 and e["correcting"] == 0
    quiet = SimulatedParticipant(seed=1, params=ParticipantParams(rating_noise=0.0))
    quiet.log = {"sim_mode": ["release"] * 10, "sim_observer_0": [0.0] * 10, "sim_observer_1": [1.0] * 10}
    assert quiet.rate(trial) == (10, 10)
    quiet.log = {"sim_mode": ["correct"] * 10, "sim_observer_0": [1.0] * 10, "sim_observer_1": [0.0] * 10}
    assert quiet.rate(trial) == (1, 1)


def test_the_same_seed_gives_the_same_participant():
    a, b = _play([0.5, 0.5], seed=3)[1].frames(), _play([0.5, 0.5], seed=3)[1].frames()
    assert a.equals(b) and not a.equals(_play([0.5, 0.5], seed=4)[1].frames())


def test_cohorts_are_balanced_labelled_and_byte_identical(tmp_path):
    assert synthetic.generate("plane", tmp_path / "a" / "synthetic", participants=2, progress=False) == ["S01", "S02"]
    # byte-identical to the bytes the kit committed (a second run here could only repeat this run's process)
    assert synthetic.check_digests("plane", tmp_path / "a" / "synthetic") == []
    trials = logs.load_trials(tmp_path / "a" / "synthetic")
    assert len(trials) == 36 and trials.synthetic.all() and trials.source.str.contains("synthetic").all()
    assert Counter(trials[trials.phase == 1].lam) == {0.0: 10, 5.0: 10, 10.0: 10}
    frames = logs.load_frames(tmp_path / "a" / "synthetic")
    assert set(frames.sim_mode) <= set(MODES)
    # already complete: skipped, nothing rewritten
    assert synthetic.generate("plane", tmp_path / "a" / "synthetic", participants=2, progress=False) == []


def test_cohorts_refuse_a_root_that_is_not_synthetic(tmp_path):
    with pytest.raises(ValueError, match="path containing 'synthetic'"):
        synthetic.generate("plane", tmp_path / "raw", participants=1, progress=False)


def test_replaying_a_logged_trial_reproduces_it():
    """The logged a_H, replayed through the joystick interface, gives the same trial again."""
    _, trial = _play([0.5, 0.5], seed=2)
    logged = trial.frames()
    replay = joystick.ReplayJoystick.from_frames(logged, P.vmax)
    again = Trial(KinematicWorld(P), lsa.SharedAutonomy.from_preset(P, lam=10.0), true_goal=1)
    while not again.done and len(again.frames()) < len(logged):
        again.step(replay.velocity(P.vmax, again))
    np.testing.assert_allclose(again.frames()[["s_x", "s_y"]], logged[["s_x", "s_y"]], atol=1e-9)
