"""The kinematic world and the Trial loop that every world and participant shares."""

import numpy as np
import pytest

import lsa
from lsa.sim.trial import Trial, run, straight_user
from lsa.sim.worlds import KinematicWorld, clip_speed


def test_one_second_at_50_px_s_moves_50_px():
    world = KinematicWorld(lsa.PAPER_2D)
    s0 = world.reset(seed=0)
    for _ in range(30):
        s = world.step(np.array([50.0, 0.0]))
    np.testing.assert_allclose(s - s0, [50.0, 0.0], atol=1e-9)
    assert world.time == pytest.approx(1.0)


def test_speed_is_clipped_to_vmax_and_walls_hold():
    np.testing.assert_allclose(clip_speed(np.array([300.0, 400.0]), 50.0), [30.0, 40.0])
    world = KinematicWorld(lsa.PAPER_2D)
    world.reset()
    for _ in range(30 * 20):
        s = world.step(np.array([-500.0, 0.0]))
    assert s[0] == pytest.approx(lsa.PAPER_2D.agent_radius)  # the rim touches the left wall


def test_bad_actions_are_refused():
    world = KinematicWorld(lsa.PAPER_2D)
    world.reset()
    with pytest.raises(ValueError, match="action must be a finite"):
        world.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match=r"action must be a finite \(2,\) velocity"):
        world.step(np.zeros(3))


def test_the_goal_regions_overlap_so_only_the_true_goal_ends_a_trial():
    preset = lsa.PAPER_2D
    g = preset.goals_array()
    assert np.linalg.norm(g[0] - g[1]) < 2 * preset.goal_radius
    trial = run(Trial(KinematicWorld(preset), lsa.SharedAutonomy.from_preset(preset, lam=0.0), true_goal=1),
                straight_user())
    assert trial.summary()["reached_goal"] == 1
    f = trial.frames()
    passed_goal0 = np.hypot(f.s_x - g[0, 0], f.s_y - g[0, 1]).min() < preset.goal_radius
    assert passed_goal0  # it crossed Goal 0's region on the way without ending there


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
