"""lsa.sim.worlds: the kinematic world and the goal regions."""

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
