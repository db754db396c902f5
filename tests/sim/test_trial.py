"""lsa.sim.trial: one trial's steps, frames and summary."""

import numpy as np
import pytest

import lsa
from lsa.sim.trial import Trial, run, straight_user
from lsa.sim.worlds import KinematicWorld


def test_trial_frames_summary_and_progress():
    preset = lsa.PAPER_2D
    trial = Trial(KinematicWorld(preset), lsa.SharedAutonomy.from_preset(preset, lam=5.0), true_goal=0)
    assert trial.progress == 0.0
    push = straight_user(speed=25.0)  # half speed: a_H differs from the robot's vmax a_R
    for k in range(60):
        trial.step(push(trial) if k % 2 else np.zeros(2), lateness=0.002)
    f = trial.frames()
    assert len(f) == 60 and list(f.columns) == lsa.data.logs.frame_columns(2, 2)
    assert (f.lateness == 0.002).all() and f.t.iloc[-1] == pytest.approx(59 / 30)
    assert trial.summary()["control_effort"] == pytest.approx(12.5)  # Eq. 14: half the frames at 25
    assert 0 < trial.progress < 0.5 and trial.summary()["reached_goal"] is None


def test_trial_is_deterministic_and_refuses_steps_after_the_end():
    preset = lsa.PAPER_2D
    runs = [run(Trial(KinematicWorld(preset), lsa.SharedAutonomy.from_preset(preset, lam=10.0), true_goal=1,
                      seed=3), straight_user()) for _ in range(2)]
    assert runs[0].frames().equals(runs[1].frames())
    with pytest.raises(RuntimeError, match="the trial is over"):
        runs[0].step(np.zeros(2))


def test_the_same_loop_runs_in_3d():
    preset = lsa.PAPER_CR5
    trial = run(Trial(KinematicWorld(preset), lsa.SharedAutonomy.from_preset(preset, lam=1.0), true_goal=0),
                straight_user())
    assert trial.reached and trial.time < preset.timeout
