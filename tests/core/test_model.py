"""Eqs. 2, 4, 5 against hand-worked values."""

import numpy as np
import pytest

import lsa

E = np.e


def test_reward_hand_worked():
    m = lsa.UserModel(beta_r=1.0, lambda_e=0.5, dt=1.0, actions=lsa.action_grid(1.0, 2))
    goals = np.array([[3.0, 4.0], [-3.0, -4.0]])
    # one step of (0.6, 0.8) from the origin: 5 -> 4 toward goal 0, 5 -> 6 from goal 1; effort 0.5
    r = m.reward(np.array([0.6, 0.8]), np.zeros(2), goals)
    np.testing.assert_allclose(r, [1.0 - 0.5, -1.0 - 0.5], atol=1e-12)


def test_reward_matches_plain_distance_difference():
    rng = np.random.default_rng(1)
    m = lsa.UserModel(beta_r=0.3, lambda_e=0.02, dt=0.05, actions=lsa.action_grid(50.0, 3))
    goals, s, a = rng.normal(0, 300, (4, 3)), rng.normal(0, 300, 3), rng.normal(0, 50, (7, 3))
    plain = (np.linalg.norm(goals - s, axis=-1)
             - np.linalg.norm(goals - (s + 0.05 * a)[:, None, :], axis=-1)
             - 0.02 * np.linalg.norm(a, axis=-1)[:, None])
    np.testing.assert_allclose(m.reward(a, s, goals), plain, rtol=0, atol=1e-9)


def test_log_prob_hand_worked(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0]])
    # goal 0: R(stay) = 0, R(right) = 1; goal 1: R(stay) = 0, R(right) = -1
    lp = tiny_model.log_prob(np.array([1.0, 0.0]), np.zeros(2), goals)
    np.testing.assert_allclose(lp, [1 - np.log(1 + E), -1 - np.log(1 + 1 / E)], atol=1e-12)


@pytest.mark.parametrize("dim", [2, 3])
def test_log_prob_is_normalised_over_the_action_set(dim):
    rng = np.random.default_rng(dim)
    acts = lsa.action_grid(50.0, dim)
    m = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1 / 30, actions=acts)
    goals, s = rng.uniform(0, 800, (3, dim)), rng.uniform(0, 800, dim)
    total = np.exp(m.log_prob(acts, s, goals)).sum(axis=0)
    np.testing.assert_allclose(total, np.ones(3), rtol=1e-12)


def test_shapes_follow_actions_and_goals():
    m = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1 / 30, actions=lsa.action_grid(50.0, 2))
    goals = np.arange(10.0).reshape(5, 2)
    assert m.log_prob(np.ones((4, 6, 2)), np.zeros(2), goals).shape == (4, 6, 5)
    assert m.reward(np.ones(2), np.zeros(2), goals).shape == (5,)


def test_action_grid_counts_and_speeds():
    grid = lsa.action_grid(50.0, 2, n_directions=72, n_speeds=4)
    assert grid.shape == (289, 2)
    np.testing.assert_allclose(sorted(set(np.round(np.linalg.norm(grid, axis=1), 9))), [0, 12.5, 25, 37.5, 50])
    assert lsa.action_grid(0.05, 3, n_directions=146).shape == (585, 3)


def test_update_belief_hand_worked(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0]])
    b = lsa.update_belief([0.5, 0.5], tiny_model, np.array([1.0, 0.0]), np.zeros(2), goals, floor=0.0)
    p0, p1 = E / (1 + E), (1 / E) / (1 + 1 / E)
    np.testing.assert_allclose(b, [p0 / (p0 + p1), p1 / (p0 + p1)], atol=1e-12)


def test_certain_belief_and_state_on_goal_stay_finite(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0]])
    b = lsa.update_belief([1.0, 0.0], tiny_model, np.array([1.0, 0.0]), goals[0], goals)
    assert np.all(np.isfinite(b)) and b[1] >= 1e-6 and abs(b.sum() - 1) < 1e-12


def test_goal_survives_overwhelming_evidence_and_user_can_switch():
    """After minutes of pushing at goal 0, pushing at goal 1 still wins it back."""
    sa = lsa.SharedAutonomy.from_preset(lsa.PAPER_2D, lam=0.0)
    goals, s = sa.goals, np.array([600.0, 300.0])
    model = sa.model
    b = np.array([0.5, 0.5])
    toward0 = 50 * (goals[0] - s) / np.linalg.norm(goals[0] - s)
    for _ in range(30 * 120):
        b = lsa.update_belief(b, model, toward0, s, goals)
    assert 1e-6 <= b[1] < 1e-5  # pinned near the floor, never below it
    toward1 = 50 * (goals[1] - s) / np.linalg.norm(goals[1] - s)
    for _ in range(30 * 20):
        b = lsa.update_belief(b, model, toward1, s, goals)
        if b[1] > 0.5:
            break
    assert b[1] > 0.5, "the user could not switch goals within 20 s"


@pytest.mark.parametrize("kwargs, match", [
    (dict(beta_r=0.0), "beta_r must be > 0, got 0.0"),
    (dict(beta_r=-1.0), "beta_r must be > 0, got -1.0"),
    (dict(lambda_e=-0.1), "lambda_e must be >= 0, got -0.1"),
    (dict(dt=np.nan), "dt must be > 0"),
])
def test_bad_model_parameters_name_themselves(kwargs, match):
    args = dict(beta_r=1.0, lambda_e=0.0, dt=1.0, actions=lsa.action_grid(1.0, 2)) | kwargs
    with pytest.raises(ValueError, match=match):
        lsa.UserModel(**args)


def test_bad_inputs_name_themselves(tiny_model):
    goals = np.array([[2.0, 0.0], [-2.0, 0.0]])
    with pytest.raises(ValueError, match="goals must be finite"):
        tiny_model.log_prob(np.zeros(2), np.zeros(2), [[np.nan, 0.0], [1.0, 1.0]])
    with pytest.raises(ValueError, match="s must be finite"):
        tiny_model.log_prob(np.zeros(2), [np.inf, 0.0], goals)
    with pytest.raises(ValueError, match="a must be finite"):
        tiny_model.log_prob([np.nan, 0.0], np.zeros(2), goals)
    with pytest.raises(ValueError, match=r"s has shape \(3,\)"):
        tiny_model.log_prob(np.zeros(2), np.zeros(3), goals)
    with pytest.raises(ValueError, match="goals are 3-D but the model's actions are 2-D"):
        tiny_model.log_prob(np.zeros(3), np.zeros(3), np.eye(3)[:2])
    with pytest.raises(ValueError, match="belief must be a probability distribution"):
        lsa.update_belief([0.7, 0.7], tiny_model, np.zeros(2), np.zeros(2), goals)
    with pytest.raises(ValueError, match=r"belief must have shape \(2,\)"):
        lsa.update_belief([1.0], tiny_model, np.zeros(2), np.zeros(2), goals)
    with pytest.raises(ValueError, match="belief must be a probability distribution"):
        lsa.update_belief([1.5, -0.5], tiny_model, np.zeros(2), np.zeros(2), goals)


@pytest.mark.parametrize("dim", [2, 3])
def test_a_model_stack_gives_each_model_its_own_log_prob_and_log_z_bit_for_bit(dim):
    """One pass for the model and Eq. 7's judge: the same numbers as each model's own Eq. 4, to the last bit."""
    rng = np.random.default_rng(dim)
    model = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1 / 30, actions=lsa.action_grid(50.0, dim))
    judge = model.scaled(1.0)
    goals, s, a = rng.uniform(0, 800, (3, dim)), rng.uniform(0, 800, dim), rng.normal(0, 40, (9, dim))
    log_pi, log_z = lsa.core.model.ModelStack([model, judge]).log_likelihoods(a, s, goals)
    assert log_pi.shape == (2, 3, 9) and log_z.shape == (2, 3)
    for i, m in enumerate((model, judge)):
        np.testing.assert_array_equal(log_pi[i], m.log_prob(a, s, goals).T)
        np.testing.assert_array_equal(log_z[i], m.log_normaliser(s, goals))


def test_a_model_stack_needs_one_action_set():
    model = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1 / 30, actions=lsa.action_grid(50.0, 2))
    other = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1 / 30, actions=lsa.action_grid(40.0, 2))
    with pytest.raises(ValueError, match="one action set"):
        lsa.core.model.ModelStack([model, other])
