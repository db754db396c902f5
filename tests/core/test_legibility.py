"""lsa.core.legibility: Eqs. 7-9, the candidate layouts, cone_directions."""

import numpy as np
import pytest

import lsa

E = np.e


def test_legibility_hand_worked(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0]])
    lp0, lp1 = 1 - np.log(1 + E), -1 - np.log(1 + 1 / E)
    right = np.array([1.0, 0.0])
    assert lsa.legibility(tiny_model, right, np.zeros(2), goals, 0) == pytest.approx(lp0 - lp1)
    assert lsa.legibility(tiny_model, right, np.zeros(2), goals, 1) == pytest.approx(lp1 - lp0)


def test_legibility_takes_the_most_confusable_competitor(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0], [2.0, 0.1]])
    lp = tiny_model.log_prob(np.array([1.0, 0.0]), np.zeros(2), goals)
    leg = lsa.legibility(tiny_model, np.array([1.0, 0.0]), np.zeros(2), goals, 0)
    assert leg == pytest.approx(lp[0] - max(lp[1], lp[2]))


def test_task_value_hand_worked():
    # from the origin, 5 s at (0.6, 0.8) lands on (3, 4): nothing left
    assert lsa.task_value(np.array([0.6, 0.8]), np.zeros(2), np.array([3.0, 4.0]), 5.0) == pytest.approx(0.0)
    assert lsa.task_value(np.array([[0.0, 0.0]]), np.zeros(2), np.array([3.0, 4.0]), 5.0) == pytest.approx([-5.0])


def test_candidates_2d_span_the_cone_at_vmax(paper_system):
    pol, s = paper_system.policy, lsa.PAPER_2D.start_array()
    goal = lsa.PAPER_2D.goals_array()[0]
    c = pol.candidates(s, goal)
    assert c.shape == (31, 2)
    np.testing.assert_allclose(np.linalg.norm(c, axis=1), 50.0)
    to_goal = np.arctan2(*(goal - s)[::-1])
    ang = np.sort(np.arctan2(c[:, 1], c[:, 0]) - to_goal)
    np.testing.assert_allclose(ang, np.linspace(-np.pi / 3, np.pi / 3, 31), atol=1e-12)


def test_candidates_3d_lie_in_the_cone_and_include_the_axis():
    pol = lsa.SharedAutonomy.from_preset(lsa.PAPER_CR5, lam=1.0).policy
    s, goal = lsa.PAPER_CR5.start_array(), lsa.PAPER_CR5.goals_array()[1]
    c = pol.candidates(s, goal)
    u = (goal - s) / np.linalg.norm(goal - s)
    cosines = c @ u / 0.05
    assert c.shape == (37, 3) and cosines.max() == pytest.approx(1.0)
    assert cosines.min() == pytest.approx(np.cos(np.pi / 3))
    np.testing.assert_allclose(np.linalg.norm(c, axis=1), 0.05)


def test_legible_action_leans_away_from_the_competitor(paper_system):
    """At the start, goal 0 (upper on screen, smaller y) is revealed by moving up."""
    s, goals = lsa.PAPER_2D.start_array(), lsa.PAPER_2D.goals_array()
    ev = paper_system.policy.evaluate(s, goals, [0.6, 0.4])
    straight = lsa.LegiblePolicy(paper_system.model, 0.0, 50.0).evaluate(s, goals, [0.6, 0.4])
    assert ev.action[1] < straight.action[1] - 5
    assert ev.legibility[ev.best] > straight.legibility[straight.best] > 0
    assert ev.target == 0


def test_bad_policy_inputs_name_themselves(paper_system, tiny_model):
    with pytest.raises(ValueError, match="lam must be >= 0, got -1"):
        lsa.LegiblePolicy(tiny_model, lam=-1, vmax=1.0)
    with pytest.raises(ValueError, match="beta must be in"):
        paper_system.authority.blend(np.ones(2), np.ones(2), 1.5)
    with pytest.raises(ValueError, match="goals: need at least 2 goals, got 1"):
        lsa.legibility(tiny_model, np.ones(2), np.zeros(2), [[1.0, 0.0]], 0)
    with pytest.raises(ValueError, match="target must be a goal index in 0..1, got 2"):
        lsa.legibility(tiny_model, np.ones(2), np.zeros(2), [[1.0, 0.0], [0.0, 1.0]], 2)
    with pytest.raises(ValueError, match="confidence b must be in"):
        paper_system.authority.beta(1.2, 10.0)


@pytest.mark.parametrize("preset", [lsa.PAPER_2D, lsa.PAPER_CR5], ids=["2d", "cr5"])
def test_state_exactly_on_a_goal_gives_finite_results(preset):
    sa = lsa.SharedAutonomy.from_preset(preset, lam=preset.lambdas[-1])
    goal = preset.goals_array()[0]
    for a_h in (np.zeros(preset.dim), np.full(preset.dim, preset.vmax / 2)):
        rec = sa.step(goal, a_h)
        assert np.all(np.isfinite(rec.action)) and np.isfinite(rec.legibility)
        assert np.all(np.isfinite(sa.belief))


@pytest.mark.parametrize("axis", [[2.0, 0.0], [0.0, -3.0, 4.0]])
def test_cone_directions_are_unit_vectors_around_any_axis(axis):
    dirs = lsa.cone_directions(axis, np.pi / 6, 7)
    np.testing.assert_allclose(np.linalg.norm(dirs, axis=1), 1.0)
    unit_axis = np.asarray(axis) / np.linalg.norm(axis)
    assert np.all(dirs @ unit_axis >= np.cos(np.pi / 6) - 1e-12)
    with pytest.raises(ValueError, match="non-zero"):
        lsa.cone_directions(np.zeros(len(axis)), np.pi / 6, 7)
