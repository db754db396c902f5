"""lsa.sim.engine against the numpy specification: each step to 1e-12, each suite trial frame by frame.

The PAPER presets look ahead h_q = 0.1 s (2D) / 0.05 s (CR5) in Eq. 9 and judge Eq. 7 over 1 s, neither the
control period; the ``belief horizon`` cases also move Eq. 5's h_reward off the control period.
"""

import dataclasses
import math

import numpy as np
import pytest

import lsa
from lsa.data.logs import frame_columns
from lsa.sim import baselines, engine, scenarios, suite
from lsa.sim.participants import SimulatedParticipant


def _random_steps(scenario, n, seed):
    preset = scenario.preset
    rng = np.random.default_rng(seed)
    g, dim = scenario.n_goals, preset.dim
    states = rng.uniform(preset.workspace_lo, preset.workspace_hi, (n, dim))
    near = slice(None, None, 3)  # a third within a few steps of a goal, where log Z is summed in 2D too
    states[near] = preset.goals_array()[rng.integers(g, size=len(states[near]))] + rng.normal(
        0, 0.04 * preset.vmax, (len(states[near]), dim))
    a_h = rng.uniform(-preset.vmax, preset.vmax, (n, dim))
    a_h[::7] = 0.0  # released sticks: no belief update
    beliefs = np.maximum(rng.dirichlet(np.full(g, 0.5), n), 1e-6)
    return states, a_h, beliefs / beliefs.sum(axis=1, keepdims=True), rng.choice([0.0, 1.0, 5.0, 10.0], n)


def _horizons(scenario, **horizons):
    """``scenario`` on its preset with other Eq. 5 / 7 / 9 horizons."""
    return dataclasses.replace(scenario, preset=scenario.preset.replace(**horizons))


def _nontrivial(preset):
    """The horizons the test runs are not the control period (else it could not tell them apart)."""
    assert preset.h_q != preset.dt and preset.h_legibility not in (preset.dt, preset.h_reward), preset.name
    return preset


def test_the_paper_presets_horizons_are_not_the_control_period():
    for preset in (lsa.PAPER_2D, lsa.PAPER_CR5):
        _nontrivial(preset)
        engine.check_preset(preset)


@pytest.mark.parametrize("scenario, kind", [
    (scenarios.many_goals(5, "paper", 2), "exact"), (scenarios.many_goals(20, "spread", 2), "table"),
    (scenarios.clutter(4, 0, 3), "exact"), (scenarios.collinear(1.0, 3), "exact"),
    (_horizons(scenarios.many_goals(3, "paper", 2), reward_horizon=0.1), "table"),  # belief horizon
    (_horizons(scenarios.many_goals(3, "paper", 3), reward_horizon=0.2, legibility_horizon=None), "exact")],
    ids=lambda x: x if isinstance(x, str) else f"{x.name}-h{x.preset.h_reward:.3g}")
def test_each_step_of_every_method_matches_the_numpy_kit(scenario, kind):
    if scenario.preset.legibility_horizon is not None:
        _nontrivial(scenario.preset)
    states, a_h, beliefs, lams = _random_steps(scenario, 50, 1)
    methods = [baselines.METHODS[i % len(baselines.METHODS)] for i in range(len(lams))]
    after = beliefs.copy()
    out = engine.Engine(scenario.preset, kind).step(methods, states, a_h, after, lams)
    for i, method in enumerate(methods):
        ref = baselines.make(method, scenario.preset, lams[i])
        ref.reset(beliefs[i])
        rec = ref.step(states[i], a_h[i])
        assert (out["theta_star"][i], out["updated"][i]) == (rec.theta_star, rec.updated)
        for got, want in ((out["action"][i], rec.action), (out["a_r"][i], rec.a_r), (after[i], ref.belief)):
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
        np.testing.assert_allclose([out["legibility"][i], out["distance"][i]], [rec.legibility, rec.distance],
                                   rtol=1e-12, atol=1e-12)
        if method != "hindsight":  # hindsight has no authority β (NaN in both)
            assert abs(out["beta"][i] - rec.beta) < 1e-12


@pytest.mark.parametrize("scenario", [scenarios.confident_wrong(0.4, 0.9, 2), scenarios.many_goals(3, "paper", 3),
                                      _horizons(scenarios.collinear(1.0, 2), reward_horizon=0.1)],  # belief horizon
                         ids=lambda s: f"{s.name}-h{s.preset.h_reward:.3g}")
def test_each_suite_trial_matches_run_trial_frame_by_frame(scenario):
    preset = _nontrivial(scenario.preset)
    rows = [(m, 5.0, SimulatedParticipant(seed=40 + i), i + 1, suite.trial_goal(scenario, 2, i, 1))
            for i, m in enumerate(baselines.METHODS)]
    summary, store = engine.Engine(preset, "exact").trials(rows, switch=scenario.switch, frames=True)
    columns = frame_columns(preset.dim, scenario.n_goals)
    for (method, lam, person, k, goal), got, frames in zip(rows, summary, store, strict=True):
        ref = suite.run_trial(scenario, baselines.make(method, preset, lam), SimulatedParticipant(seed=person.seed),
                              trial=k, goal=goal, frames=True)
        table = ref["frames"]
        assert int(got[0]) == len(table), method
        np.testing.assert_allclose(frames[: len(table), : len(columns)], table[columns].to_numpy(), rtol=0, atol=1e-9)
        measures = dict(zip(engine.SUMMARY, got[: len(engine.SUMMARY)], strict=True))
        for name in suite.MEASURES + ("t_override", "effort_override", "entered_decoy", "wrong_at_end"):
            if name in ref:
                want = float(ref[name])
                assert (math.isnan(want) and math.isnan(measures[name])) or abs(measures[name] - want) < 1e-9, name


def test_options_it_does_not_follow_are_refused_by_name():
    for option, value in (("update_order", "update-then-act"), ("normaliser", "none"), ("floor_kind", "additive"),
                          ("stick_mapping", "per-axis"), ("wait_for_input", True)):
        with pytest.raises(ValueError, match=f"does not follow {option}="):
            engine.Engine(lsa.PAPER_2D.replace(**{option: value}))
    with pytest.raises(ValueError, match="does not follow normaliser='none'"):
        engine.Engine(lsa.AUTHORS_2D)
    with pytest.raises(ValueError, match="normaliser must be 'auto', 'table' or 'exact', got 'fast'"):
        engine.Engine(lsa.PAPER_CR5, "fast")


def test_other_participant_models_are_refused_by_name():
    class Fitted(SimulatedParticipant):
        pass

    scenario = scenarios.collinear(1.0, 2)
    with pytest.raises(ValueError, match="SimulatedParticipant and BehaviourParticipant only, got Fitted"):
        engine.Engine(scenario.preset).trials([("paper", 0.0, Fitted(seed=1), 1, 0)])


def test_the_3d_normaliser_depends_on_direction_and_the_2d_one_does_not():
    cr5 = baselines.make("paper", lsa.PAPER_CR5).model
    plane = baselines.make("paper", lsa.PAPER_2D).model
    assert np.all(engine.anisotropy(cr5, [0.02, 0.5]) > 1e-3)  # why 3D sums log Z exactly
    assert np.all(engine.anisotropy(plane, [20.0, 500.0]) < 1e-12)


def test_3d_steps_on_the_table_stay_within_its_bound_of_the_exact_sum():
    scenario = scenarios.many_goals(3, "paper", 3)
    states, a_h, beliefs, lams = _random_steps(scenario, 200, 4)
    methods = ["paper"] * len(lams)
    exact, table = beliefs.copy(), beliefs.copy()
    want = engine.Engine(scenario.preset, "exact").step(methods, states, a_h, exact, lams)
    got = engine.Engine(scenario.preset, "table").step(methods, states, a_h, table, lams)
    # 1e-6 nats per log Z moves each log-likelihood by at most 2e-6, so each belief by at most about that
    np.testing.assert_allclose(table, exact, rtol=0, atol=4e-6)
    assert np.max(np.abs(got["legibility"] - want["legibility"])) <= 4e-6
