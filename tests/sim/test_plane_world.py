"""PlaneWorld (pymunk): motion, walls, goals, determinism, agreement with free-space kinematics."""

import numpy as np
import pytest

import lsa
from lsa.sim.trial import Trial, run, straight_user
from lsa.sim.worlds import KinematicWorld
from lsa.sim.worlds.plane import PlaneWorld

P = lsa.PAPER_2D


def test_one_second_at_50_px_s_moves_50_px():
    world = PlaneWorld(P)
    s0 = world.reset(seed=0)
    for _ in range(30):
        s = world.step(np.array([50.0, 0.0]))
    np.testing.assert_allclose(s - s0, [50.0, 0.0], atol=1e-9)


def test_velocities_are_clipped_to_50_px_s():
    world = PlaneWorld(P)
    s0 = world.reset()
    s = world.step(np.array([300.0, 400.0]))
    assert np.linalg.norm(s - s0) == pytest.approx(50.0 / 30)


def test_walls_stop_the_agent_at_its_rim_and_it_slides_along():
    world = PlaneWorld(P)
    world.reset()
    ys = [world.step(np.array([0.0, -50.0]))[1] for _ in range(30 * 8)]
    assert min(ys) > P.agent_radius - 0.5  # hitting the top wall at full speed barely overlaps it
    assert ys[-1] == pytest.approx(P.agent_radius, abs=0.15)  # rests at its rim (pymunk's 0.1 px slop)
    x0 = world.state[0]
    for _ in range(30):
        s = world.step(np.array([50.0, -50.0]))
    assert s[0] - x0 == pytest.approx(50.0 / np.sqrt(2), rel=0.02)  # the free component survives


def test_goal_regions_are_detected():
    world = PlaneWorld(P)
    world.reset()
    assert world.inside_goals == []
    g0 = P.goals_array()[0]
    while np.linalg.norm(world.state - g0) > 1.0:
        world.step(30.0 * (g0 - world.state) / max(np.linalg.norm(g0 - world.state), 1.0))
    assert 0 in world.inside_goals


def test_same_seed_same_trajectory():
    def once():
        trial = Trial(PlaneWorld(P), lsa.SharedAutonomy.from_preset(P, lam=5.0), true_goal=0, seed=11)
        return run(trial, straight_user()).frames()

    assert once().equals(once())


@pytest.mark.parametrize("lam", P.lambdas)
def test_agrees_with_kinematic_world_in_free_space(lam):
    """Away from the walls pymunk integrates the commanded velocity exactly."""
    frames = [run(Trial(W(P), lsa.SharedAutonomy.from_preset(P, lam=lam), true_goal=1), straight_user()).frames()
              for W in (PlaneWorld, KinematicWorld)]
    np.testing.assert_allclose(frames[0][["s_x", "s_y"]], frames[1][["s_x", "s_y"]], atol=1e-6)


def test_plane_world_needs_2d():
    with pytest.raises(ValueError, match="PlaneWorld needs a 2D preset, got 3-D 'paper-cr5'"):
        PlaneWorld(lsa.PAPER_CR5)
