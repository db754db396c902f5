"""Properties the equations must keep for any input (hypothesis)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import lsa
from lsa.core.model import update_belief_kernel

coord = st.floats(-1000, 1000, allow_nan=False)
settings.register_profile("lsa", deadline=None, max_examples=60)
settings.load_profile("lsa")


def _model(dim=2, beta_r=3.0, vmax=50.0):
    return lsa.UserModel(beta_r=beta_r, lambda_e=0.01, dt=1 / 30, actions=lsa.action_grid(vmax, dim))


def test_belief_stays_a_finite_distribution_over_1e5_random_updates():
    rng = np.random.default_rng(0)
    model = _model()
    goals = rng.uniform(0, 800, (3, 2))
    n = 100_000
    states, pushes = np.empty((n, 2)), np.empty((n, 2))
    for i in range(n):
        # every tenth state sits exactly on a goal, where distances vanish
        states[i] = goals[i % 3] if i % 10 == 0 else rng.uniform(-100, 900, 2)
        pushes[i] = rng.normal(0, 40, 2) * rng.choice([0.0, 1.0, 10.0])
    # Eq. 2's likelihoods do not depend on the belief, so Eq. 4 scores all updates in batches (the same bits as one
    # call each, checked below); the 1e5 updates then chain one by one through update_belief's own kernel
    log_pi = np.concatenate([model.log_prob(pushes[i:i + 5000], states[i:i + 5000], goals)
                             for i in range(0, n, 5000)])
    b = np.full(3, 1 / 3)
    for i in range(n):
        prior, b = b, update_belief_kernel(b, log_pi[i], 1e-6, "mix")  # update_belief's default floor
        if not (np.all(np.isfinite(b)) and np.all(b >= 1e-6) and abs(b.sum() - 1) < 1e-9):
            raise AssertionError(f"belief {b} after update {i} (s={states[i]}, a={pushes[i]})")
        if i % 50 == 0:  # every 50th update through the public function, input checks included: the same bits
            assert np.array_equal(lsa.update_belief(prior, model, pushes[i], states[i], goals), b), i


@given(b=st.floats(0, 1), d=st.floats(0, 5000), base=st.floats(0, 1), lo=st.floats(0, 1),
       thresh=st.floats(0, 0.99), dmin=st.floats(0, 500), span=st.floats(1e-3, 2000))
def test_beta_stays_between_beta_min_and_beta_base(b, d, base, lo, thresh, dmin, span):
    beta_min = min(lo, base)
    auth = lsa.Authority(beta_base=base, beta_min=beta_min, b_thresh=thresh, d_min=dmin,
                         d_max=dmin + span, eps=1.0)
    beta = auth.beta(b, d)
    assert beta_min - 1e-12 <= beta <= base + 1e-12


@given(s=st.tuples(coord, coord, coord), g=st.lists(st.tuples(coord, coord, coord), min_size=2, max_size=4),
       dim=st.sampled_from([2, 3]), pick=st.integers(0, 3))
def test_lambda_zero_acts_straight_at_the_inferred_goal(s, g, dim, pick):
    s, goals = np.array(s)[:dim], np.array(g)[:, :dim]
    target = pick % len(goals)
    if np.linalg.norm(goals[target] - s) < 1e-3 or len(np.unique(goals, axis=0)) < len(goals):
        return  # on the goal the direction is undefined; two goals in one place are refused
    belief = np.full(len(goals), 0.1 / (len(goals) - 1))
    belief[target] = 0.9
    a = lsa.LegiblePolicy(_model(dim), lam=0.0, vmax=50.0, n_candidates=31).act(s, goals, belief)
    expected = 50.0 * (goals[target] - s) / np.linalg.norm(goals[target] - s)
    np.testing.assert_allclose(a, expected, atol=1e-9)


@given(s=st.tuples(coord, coord), g=st.lists(st.tuples(coord, coord), min_size=3, max_size=3, unique=True),
       a=st.tuples(st.floats(-50, 50), st.floats(-50, 50)), perm=st.permutations([0, 1, 2]))
def test_swapping_goal_order_permutes_every_result(s, g, a, perm):
    s, goals, a = np.array(s), np.array(g), np.array(a)
    perm = np.array(perm)
    model = _model()
    np.testing.assert_allclose(model.log_prob(a, s, goals)[perm], model.log_prob(a, s, goals[perm]), atol=1e-9)
    b = np.array([0.2, 0.3, 0.5])
    np.testing.assert_allclose(lsa.update_belief(b, model, a, s, goals)[perm],
                               lsa.update_belief(b[perm], model, a, s, goals[perm]), atol=1e-12)
    inverse = np.argsort(perm)
    for t in range(3):
        np.testing.assert_allclose(lsa.legibility(model, a, s, goals, t),
                                   lsa.legibility(model, a, s, goals[perm], int(inverse[t])), atol=1e-9)


@given(k=st.floats(1e-3, 1e3), seed=st.integers(0, 2**32 - 1), dim=st.sampled_from([2, 3]))
def test_scaling_lengths_by_k_with_beta_r_over_k_leaves_beliefs_unchanged(k, seed, dim):
    rng = np.random.default_rng(seed)
    goals, s = rng.uniform(0, 800, (2, dim)), rng.uniform(0, 800, dim)
    pushes = rng.normal(0, 30, (20, dim))
    b, b_scaled = np.array([0.5, 0.5]), np.array([0.5, 0.5])
    model, scaled = _model(dim), _model(dim, beta_r=3.0 / k, vmax=50.0 * k)
    for a in pushes:
        b = lsa.update_belief(b, model, a, s, goals)
        b_scaled = lsa.update_belief(b_scaled, scaled, k * a, k * s, k * goals)
        s = s + a / 30
    np.testing.assert_allclose(b_scaled, b, rtol=1e-6, atol=1e-12)


def test_a_one_second_push_gives_the_same_belief_at_10_30_60_hz():
    """Eq. 5 steps by s + dt·a, so the evidence per second is independent of the loop rate."""
    preset = lsa.PAPER_2D
    goals = preset.goals_array()
    beliefs = {}
    for hz in (10, 30, 60):
        model = lsa.UserModel(beta_r=preset.beta_r, lambda_e=preset.lambda_e, dt=1 / hz,
                              actions=lsa.action_grid(preset.vmax, 2))
        s, b = np.array([450.0, 300.0]), np.array([0.5, 0.5])
        for _ in range(hz):
            a = 50.0 * (goals[1] - s) / np.linalg.norm(goals[1] - s)
            b = lsa.update_belief(b, model, a, s, goals)
            s = s + a / hz
        beliefs[hz] = b[1]
    assert beliefs[30] > 0.6, "a 1 s push should move the belief noticeably"
    for hz in (10, 60):
        assert abs(beliefs[hz] - beliefs[30]) / beliefs[30] < 0.01, beliefs


huge = st.floats(-1e300, 1e300, allow_nan=False, allow_infinity=False)


@given(a=st.tuples(huge, huge), s=st.tuples(huge, huge), kind=st.sampled_from(["mix", "additive"]))
def test_the_belief_is_a_finite_distribution_for_any_finite_input(a, s, kind):
    """Up to 1e300: lengths are rescaled before squaring, so nothing overflows to inf or nan."""
    goals = np.array([[650.0, 290.0], [680.0, 310.0]])
    b = lsa.update_belief([0.5, 0.5], _model(), np.array(a), np.array(s), goals, floor=1e-6, floor_kind=kind)
    assert np.all(np.isfinite(b)) and np.all(b >= 0) and abs(b.sum() - 1) < 1e-9, b


@given(a=st.tuples(huge, huge), s=st.tuples(huge, huge))
def test_a_system_never_stays_nan(a, s):
    """One step at any finite input, then an ordinary one: every output finite, the belief a distribution."""
    system = lsa.SharedAutonomy.from_preset(lsa.PAPER_2D, lam=5.0)
    for state, push in ((np.array(s), np.array(a)), (np.array([100.0, 300.0]), np.array([50.0, 0.0]))):
        rec = system.step(state, push)
        assert np.all(np.isfinite(rec.action)) and np.all(np.isfinite(rec.a_r)) and np.isfinite(rec.beta)
        assert np.all(np.isfinite(system.belief)) and abs(system.belief.sum() - 1) < 1e-9


def test_norm_has_the_plain_formula_bits_and_survives_1e300():
    x = np.random.default_rng(3).normal(0, 500, (1000, 3))
    assert np.array_equal(lsa.core.model.norm(x), np.sqrt(np.einsum("...d,...d->...", x, x)))
    assert lsa.core.model.norm(np.array([3e300, 4e300])) == 5e300
