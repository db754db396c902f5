"""lsa.core.assist: one step of Eq. 1."""

import numpy as np
import pytest

import lsa


def test_step_follows_the_papers_order(paper_system):
    s, push = lsa.PAPER_2D.start_array(), np.array([50.0, 0.0])
    rec = paper_system.step(s, push)
    np.testing.assert_array_equal(rec.belief, [0.5, 0.5])  # acted on b^t
    expected = lsa.update_belief([0.5, 0.5], paper_system.model, push, s, paper_system.goals)
    np.testing.assert_allclose(paper_system.belief, expected, atol=1e-12)  # then b^{t+1}
    assert rec.updated and rec.theta_star == 0
    assert rec.beta == pytest.approx(0.6)  # b = 0.5 < b_thresh: baseline authority
    np.testing.assert_allclose(rec.action, 0.6 * push + 0.4 * rec.a_r)
    assert rec.legibility == pytest.approx(
        float(lsa.legibility(paper_system.policy.model, rec.a_r, s, paper_system.goals, 0)))  # Eq. 7's judge


def test_idle_stick_hands_over_and_leaves_the_belief(paper_system):
    s = lsa.PAPER_2D.start_array()
    paper_system.reset([0.3, 0.7])
    rec = paper_system.step(s, np.array([0.5, 0.0]))  # below eps = 1 px/s
    assert not rec.updated
    np.testing.assert_array_equal(paper_system.belief, [0.3, 0.7])
    np.testing.assert_array_equal(rec.action, rec.a_r)


def test_pushing_at_a_goal_reaches_it_and_convinces_the_robot():
    preset = lsa.PAPER_2D
    sa = lsa.SharedAutonomy.from_preset(preset, lam=5.0)
    s, goal = preset.start_array(), preset.goals_array()[1]
    for _ in range(int(30 / preset.dt)):
        a_h = preset.vmax * (goal - s) / np.linalg.norm(goal - s)
        s = s + preset.dt * sa.step(s, a_h).action
        if np.linalg.norm(goal - s) < preset.goal_radius:
            break
    assert np.linalg.norm(goal - s) < preset.goal_radius
    assert sa.belief[1] > 0.9


def test_three_dimensional_system_runs_from_the_cr5_preset():
    sa = lsa.SharedAutonomy.from_preset(lsa.PAPER_CR5, lam=1.0)
    rec = sa.step(lsa.PAPER_CR5.start_array(), np.array([0.05, 0.0, 0.0]))
    assert rec.action.shape == (3,) and np.linalg.norm(rec.a_r) == pytest.approx(0.05)


def test_from_preset_rejects_a_negative_lambda():
    with pytest.raises(ValueError, match="lam must be >= 0, got -1.0"):
        lsa.SharedAutonomy.from_preset(lsa.PAPER_2D, lam=-1.0)


def test_step_rejects_mismatched_dimensions(paper_system):
    with pytest.raises(ValueError, match=r"a_h has shape \(3,\)"):
        paper_system.step(np.zeros(2), np.zeros(3))


def test_the_authors_order_acts_on_the_updated_belief():
    system = lsa.SharedAutonomy.from_preset(lsa.AUTHORS_2D, lam=5.0)
    s, push = lsa.AUTHORS_2D.start_array(), np.array([50.0, 10.0])
    rec = system.step(s, push)
    np.testing.assert_array_equal(rec.belief, system.belief)  # b^{t+1}, the one it acted on
    assert rec.belief[1] > 0.5


@pytest.mark.parametrize("name", ["PAPER_2D", "AUTHORS_2D", "PAPER_CR5", "AUTHORS_CR5"])
def test_a_step_has_the_bits_of_its_equations_called_one_by_one(name):
    """The step's one pass over the push, the candidates and both normalisers changes no number."""
    preset = getattr(lsa, name)
    system = lsa.SharedAutonomy.from_preset(preset, lam=5.0)
    rng = np.random.default_rng(7)
    for _ in range(20):
        b = rng.dirichlet(np.ones(2))
        s = rng.uniform(preset.workspace_lo, preset.workspace_hi)
        a_h = rng.normal(0, preset.vmax / 2, preset.dim)
        system.reset(b)
        rec = system.step(s, a_h)
        after = lsa.update_belief(b, system.model, a_h, s, system.goals, preset.belief_floor, preset.floor_kind)
        after = after if rec.updated else b
        acted_on = after if preset.update_order == "update-then-act" else b
        ev = system.policy.evaluate(s, system.goals, acted_on)
        np.testing.assert_array_equal(rec.a_r, ev.action)
        np.testing.assert_array_equal(rec.evaluation.score, ev.score)
        np.testing.assert_array_equal(system.belief, after)
        beta = system.authority.beta(acted_on[ev.target], np.linalg.norm(system.goals[ev.target] - s))
        np.testing.assert_allclose(rec.action, system.authority.blend(a_h, ev.action, beta), rtol=0, atol=1e-12)


def test_a_judge_with_another_action_set_gets_its_own_pass():
    preset = lsa.PAPER_2D
    model = lsa.core.assist.user_model(preset)
    judge = lsa.UserModel(beta_r=0.1, lambda_e=0.01, dt=1.0, actions=lsa.action_grid(50.0, 2, 36, 2))
    policy = lsa.LegiblePolicy(judge, lam=5.0, vmax=preset.vmax, q_horizon=preset.h_q, q_unit=preset.q_unit)
    authority = lsa.SharedAutonomy.from_preset(preset, lam=5.0).authority
    system = lsa.SharedAutonomy(model, policy, authority, preset.goals_array())
    s, push = preset.start_array(), np.array([40.0, 20.0])
    rec = system.step(s, push)
    np.testing.assert_array_equal(rec.a_r, policy.act(s, system.goals, [0.5, 0.5]))
    np.testing.assert_array_equal(system.belief, lsa.update_belief([0.5, 0.5], model, push, s, system.goals))


def _robot_alone_near(preset, lam, goal, steps=400):
    """The robot alone (stick idle) from 3 s of full speed off ``goal``, the belief held at 0.9 on it: distances left."""
    system = lsa.SharedAutonomy.from_preset(preset, lam)
    held = np.full(len(system.goals), 0.1 / (len(system.goals) - 1))
    held[goal] = 0.9
    away = np.array([0.93, 0.37, 0.0][:preset.dim])
    s, left = system.goals[goal] + 3 * preset.vmax * away / np.linalg.norm(away), []
    for _ in range(steps):
        system.reset(held)
        s = s + preset.dt * system.step(s, np.zeros(preset.dim)).action
        left.append(float(np.linalg.norm(system.goals[goal] - s)))
    return np.array(left)


@pytest.mark.parametrize(("preset", "lam", "goal"), [(lsa.PAPER_2D, 5.0, 1), (lsa.PAPER_2D, 10.0, 0),
                                                    (lsa.PAPER_2D, 0.0, 0), (lsa.PAPER_CR5, 1.0, 0)])
def test_the_legible_policy_arrives_at_its_goal(preset, lam, goal):
    left = _robot_alone_near(preset, lam, goal)
    assert left[-1] < 1e-9 * preset.vmax  # landed (before issue 25 it circled at 1.67 px, one step away, at lam 5 and 10)
    assert np.all(np.diff(left)[np.argmax(left < preset.vmax * preset.h_q):] <= 1e-12)  # and never moved away once in reach


def test_without_landing_the_policy_circles_the_goal_as_the_authors_code_does():
    left = _robot_alone_near(lsa.AUTHORS_2D, 5.0, 1)
    assert left[-100:].min() > 1.0  # a step away, for good
