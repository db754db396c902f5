"""BatchSharedAutonomy (SharedAutonomy over N trials, on Engine.step) and the normalisers (2D and 3D tables)
against the specification."""

import numpy as np
import pytest

import lsa
from lsa.sim.batch import BatchSharedAutonomy
from lsa.stats.logz import (
    TABLE_TOLERANCE,
    TABLE_TOLERANCE_3D,
    LogZTable,
    LogZTable3D,
    action_axes,
    log_z_kernel,
    log_z_work,
)

P = lsa.PAPER_2D


def _random_case(rng, n_goals, n):
    goals = rng.uniform([0, 0], [800, 600], (n_goals, 2))
    preset = P.replace(goals=tuple(map(tuple, goals)))
    near = n // 2  # half the states within a few px of a goal, where log Z is summed exactly
    states = np.vstack([rng.uniform([0, 0], [800, 600], (n - near, 2)),
                        goals[rng.integers(n_goals, size=near)] + rng.normal(0, 2.0, (near, 2))])
    a_h = rng.uniform(-50, 50, (n, 2))
    a_h[::7] = 0.0  # idle sticks: no belief update
    a_h[1::11] *= 0.01  # just below and around ε
    beliefs = rng.dirichlet(np.full(n_goals, 0.5), n)
    beliefs = np.maximum(beliefs, 1e-6) / np.maximum(beliefs, 1e-6).sum(axis=1, keepdims=True)
    return preset, rng.choice([0.0, 1.0, 5.0, 10.0], n), states, a_h, beliefs


@pytest.mark.parametrize("normaliser", ["exact", "table"])
@pytest.mark.parametrize("n_goals", [2, 5, 100])
def test_each_step_matches_shared_autonomy_on_random_inputs(normaliser, n_goals):
    rng = np.random.default_rng(n_goals)
    preset, lams, states, a_h, beliefs = _random_case(rng, n_goals, 200)
    batch = BatchSharedAutonomy(preset, lams, normaliser=normaliser)
    batch.reset(beliefs)
    out = batch.step(states, a_h)
    for i in range(len(lams)):
        ref = lsa.SharedAutonomy.from_preset(preset, lam=lams[i])
        ref.reset(beliefs[i])
        rec = ref.step(states[i], a_h[i])
        assert (out.theta_star[i], out.updated[i]) == (rec.theta_star, rec.updated)
        np.testing.assert_allclose(out.action[i], rec.action, rtol=0, atol=1e-12)
        np.testing.assert_allclose(out.a_r[i], rec.a_r, rtol=0, atol=1e-12)
        np.testing.assert_allclose(batch.belief[i], ref.belief, rtol=0, atol=1e-12)
        np.testing.assert_allclose(out.belief[i], beliefs[i], rtol=0, atol=0)
        np.testing.assert_allclose([out.beta[i], out.distance[i]], [rec.beta, rec.distance], rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(out.legibility[i], rec.legibility, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("beta_r", [0.3, 1.5, 3.0, 10.0])
def test_the_table_stays_within_its_stated_bound_at_fresh_points(beta_r):
    model = lsa.UserModel(beta_r, P.lambda_e, P.dt, lsa.action_grid(P.vmax, 2, P.n_directions, P.n_speeds))
    table = LogZTable(model)
    assert table.max_error <= TABLE_TOLERANCE
    rng = np.random.default_rng(99)
    d = np.concatenate([table.d_exact * (1 + rng.uniform(0, 1e-3, 300)), rng.uniform(table.d_exact, 50, 300),
                        10 ** rng.uniform(1.5, 6, 300)])
    angle = rng.uniform(0, 2 * np.pi, d.size)
    exact = model.log_normaliser(-np.column_stack([d * np.cos(angle), d * np.sin(angle)]), np.zeros((1, 2)))[:, 0]
    assert np.max(np.abs(table(d) - exact)) <= TABLE_TOLERANCE


def test_a_table_that_misses_its_bound_is_refused_and_short_distances_are_not_served():
    model = lsa.UserModel(3.0, P.lambda_e, P.dt, lsa.action_grid(P.vmax, 2))
    with pytest.raises(ValueError, match="tabulated log Z is off by"):
        LogZTable(model, size=8)
    table = LogZTable(model)
    with pytest.raises(ValueError, match="holds d >="):
        table([table.d_exact / 2])
    with pytest.raises(ValueError, match="2D model"):
        LogZTable(lsa.UserModel(3.0, 0.01, 1 / 30, lsa.action_grid(0.05, 3)))


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="does not follow normaliser='none'"):
        BatchSharedAutonomy(lsa.AUTHORS_2D, [0.0])
    with pytest.raises(ValueError, match="lams must be >= 0"):
        BatchSharedAutonomy(P, [1.0, -2.0])
    batch = BatchSharedAutonomy(P, [0.0, 5.0])
    with pytest.raises(ValueError, match="need 2 rows"):
        batch.step(np.zeros((3, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="normaliser"):
        BatchSharedAutonomy(P, [0.0], normaliser="fast")


def test_a_3d_batch_steps_as_the_specification_does():
    """One engine for both: the wrapper runs the CR5 preset through the same Engine.step."""
    cr5 = lsa.PAPER_CR5
    rng = np.random.default_rng(3)
    states = rng.uniform(cr5.workspace_lo, cr5.workspace_hi, (40, 3))
    a_h = rng.uniform(-cr5.vmax, cr5.vmax, (40, 3))
    lams = rng.choice([0.0, 1.0], 40)
    batch = BatchSharedAutonomy(cr5, lams, normaliser="exact")
    out = batch.step(states, a_h)
    for i in range(len(lams)):
        ref = lsa.SharedAutonomy.from_preset(cr5, lam=lams[i])
        rec = ref.step(states[i], a_h[i])
        np.testing.assert_allclose(out.action[i], rec.action, rtol=0, atol=1e-12)
        np.testing.assert_allclose(batch.belief[i], ref.belief, rtol=0, atol=1e-12)


@pytest.mark.parametrize("option, value", [("normaliser", "none"), ("update_order", "update-then-act"),
                                           ("floor_kind", "additive"), ("wait_for_input", True)])
def test_the_engine_refuses_an_option_it_does_not_follow(option, value):
    with pytest.raises(ValueError, match=f"does not follow {option}="):
        BatchSharedAutonomy(P.replace(**{option: value}), [0.0])


def test_the_3d_table_stays_within_its_stated_bound_at_fresh_points_and_refuses_a_coarse_grid():
    cr5 = lsa.PAPER_CR5
    model = lsa.SharedAutonomy.from_preset(cr5, lam=0.0).policy.model  # Eq. 7's judge: the larger d_exact
    table = LogZTable3D(model)
    assert table.max_error <= TABLE_TOLERANCE_3D
    rng = np.random.default_rng(5)
    d = np.concatenate([table.d_exact * (1 + rng.uniform(0, 1e-3, 100)), rng.uniform(table.d_exact, 1.0, 200)])
    u = rng.standard_normal((d.size, 3))
    u[:10] = [0.0, 0.0, -1.0]  # the poles and the azimuth seam, where the angles wrap
    u[10:20] = [1.0, -1e-12, 0.0]
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    want = model.log_normaliser_kernel(-(d[:, None] * u), np.zeros((1, 3)))[:, 0]
    norm_, axes, work = table.normaliser(), action_axes(model.actions), log_z_work(action_axes(model.actions))
    got = [log_z_kernel(np.zeros(3), d[m] * u[m], d[m], axes, model.action_speeds, norm_, model.dt, model.lambda_e,
                        work) for m in range(d.size)]
    assert np.max(np.abs(np.array(got) - want)) <= TABLE_TOLERANCE_3D
    with pytest.raises(ValueError, match="tabulated 3D log Z is off by"):
        LogZTable3D(model, steps=8, w_points=8)
    with pytest.raises(ValueError, match="3D model"):
        LogZTable3D(lsa.SharedAutonomy.from_preset(P, lam=0.0).model)
