"""Scenarios, baselines and the suite of the open questions (§VI): layouts, methods, measures, sweeps."""

import itertools
import math

import numpy as np
import pandas as pd
import pytest

import lsa
from lsa.data.logs import frame_columns
from lsa.sim import baselines, scenarios, suite


def _pairwise(goals):
    return [np.linalg.norm(np.subtract(a, b)) for a, b in itertools.combinations(goals, 2)]


@pytest.mark.parametrize("dim", [2, 3])
def test_every_scenario_keeps_its_goals_on_the_table_with_a_source(dim):
    for scenario in scenarios.catalogue(dim).values():
        preset = scenario.preset
        goals = preset.goals_array()
        assert np.all(goals >= preset.workspace_lo) and np.all(goals <= preset.workspace_hi), scenario.name
        assert preset.sources["goals"], scenario.name
        assert set(scenario.targets) <= set(range(scenario.n_goals))


@pytest.mark.parametrize("dim", [2, 3])
def test_layouts_have_the_spacing_they_claim(dim):
    spacing = scenarios.paper_spacing(dim)
    assert spacing == pytest.approx({2: 36.0555, 3: 0.08}[dim], rel=1e-4)
    for n in scenarios.MANY_GOALS:
        assert min(_pairwise(scenarios.many_goals(n, "paper", dim).preset.goals)) == pytest.approx(spacing, rel=1e-4)
    for n in scenarios.CLUTTER_GOALS:
        clutter = scenarios.clutter(n, 0, dim).preset
        assert len(clutter.goals) == n and min(_pairwise(clutter.goals)) >= 2 * clutter.goal_radius
    line = scenarios.collinear(2.0, dim).preset
    near, far = line.goals_array()
    start = line.start_array()
    assert np.linalg.norm(far - near) == pytest.approx(2 * spacing, rel=1e-4)  # goals are rounded to 1e-6
    u, v = near - start, far - start
    assert np.linalg.norm(u - (u @ v) / (v @ v) * v) < 1e-6 and np.linalg.norm(v) > np.linalg.norm(u)


def test_bad_scenario_settings_are_named():
    with pytest.raises(ValueError, match="layout must be 'paper' or 'spread', got 'ring'"):
        scenarios.many_goals(5, "ring")
    with pytest.raises(ValueError, match="unknown scenario family 'crowds'"):
        scenarios.family("crowds")
    with pytest.raises(ValueError, match="cannot place 500 goals"):
        scenarios.clutter(500)
    with pytest.raises(ValueError, match="unknown method 'teleop'"):
        baselines.make("teleop", lsa.PAPER_2D)


def test_the_baselines_assist_as_their_sources_say():
    preset = lsa.PAPER_2D
    s, a_h = np.array([300.0, 300.0]), np.array([0.0, 40.0])
    fixed = baselines.make("blend-fixed", preset).step(s, a_h)
    np.testing.assert_allclose(fixed.action, 0.4 * fixed.a_r + 0.6 * a_h)
    linear = baselines.make("blend-linear", preset).step(s, a_h)  # uniform belief: no confidence, no help
    np.testing.assert_allclose(linear.action, a_h)
    hop = baselines.make("hindsight", preset)
    hop.reset([0.0 + 1e-6, 1.0 - 1e-6])
    rec = hop.step(s, np.zeros(2))  # sure of Goal 1, stick released: straight at it as far as the grid allows
    to_goal = (preset.goals_array()[1] - s) / np.linalg.norm(preset.goals_array()[1] - s)
    assert np.linalg.norm(rec.action) == pytest.approx(preset.vmax)
    assert rec.action @ to_goal / preset.vmax > np.cos(np.deg2rad(2.5))
    assert baselines.make("display", preset).display and not baselines.make("paper", preset).display
    table = pd.DataFrame(baselines.method_table())
    assert set(table.method) == set(baselines.METHODS) and table.source.str.len().min() > 10


def test_trial_measures_on_a_hand_made_trial():
    scenario = scenarios.collinear(1.0, 2)
    dt = scenario.preset.dt
    theta = [0, 1, 1, 0, 1, 1]
    rows = []
    for k, th in enumerate(theta):
        s, a = [100.0 + k, 300.0], [30.0, 0.0]
        rows.append([k * dt, 0.0, *s, 3.0, 4.0, *a, *a, 0.5, 0.5, th, 0.6, 0.0])
    table = pd.DataFrame(rows, columns=frame_columns(2, 2))
    m = suite.trial_measures(table, scenario, 1, final_belief=np.array([0.1, 0.9]), final_state=np.array([106.0, 300.0]),
                             reached=True)
    assert m["t_theta_right"] == pytest.approx(4 * dt)
    assert m["control_effort"] == pytest.approx(5.0) and m["path_length"] == pytest.approx(6.0)
    assert m["duration"] == pytest.approx(6 * dt)
    assert not m["oscillating"] and not m["hit_wall"]  # three changes is not more than OSCILLATION_CHANGES
    m = suite.trial_measures(table, scenario, 1, final_belief=np.array([0.9, 0.1]), final_state=np.array([106.0, 300.0]),
                             reached=False)
    assert math.isnan(m["t_theta_right"]) and m["oscillating"]


def test_a_confident_wrong_trial_switches_and_is_overridden():
    scenario = scenarios.confident_wrong(0.4, 0.9, 2)
    out = suite.run_trial(scenario, baselines.make("paper", scenario.preset, 0.0),
                          suite.default_participant(7), trial=1, goal=1, frames=True)
    assert out["switch_confident"] and out["reached"]
    assert 0 < out["t_switch"] < out["t_theta_right"] <= out["duration"]
    frames = out["frames"]
    before = frames[frames.t < out["t_switch"] - 1e-9]
    assert (before.theta_star.iloc[-1] == 0) and before.belief_0.iloc[-1] >= 0.9  # confidently wrong at the switch


@pytest.fixture(scope="module")
def small_grid():
    return dict(scenario_list=[scenarios.collinear(1.0, 2), scenarios.confident_wrong(0.4, 0.9, 2)],
                methods=["paper", "hindsight"], lams=[0.0, 5.0], participants=2, trials=2, seed=5, progress=False)


def test_the_suite_is_the_same_on_the_kit_the_engine_and_a_dask_cluster(small_grid):
    from distributed import LocalCluster

    local = suite.suite(**small_grid, workers=2)
    assert len(local) == 2 * 3 * 4 and set(local.data) == {"synthetic"}
    assert local[local.method == "hindsight"].lam.unique().tolist() == [0.0]  # λ-free: run once
    kit = pd.concat([suite.run_cell(sc, m, lam, participants=2, trials=2, seed=5, engine=False)
                     for sc, m, lam in suite.cells(small_grid["scenario_list"], small_grid["methods"],
                                                   small_grid["lams"])], ignore_index=True)
    pd.testing.assert_frame_equal(local, kit, check_exact=False, rtol=1e-9, atol=1e-9)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = suite.suite(**small_grid, address=cluster.scheduler_address)
    pd.testing.assert_frame_equal(remote, local)
    summary = suite.summarise(local)
    assert len(summary) == 6 and (summary.n_trials == 4).all()


def test_the_trial_viewer_reruns_and_redraws_on_every_change():
    from lsa.study import openq

    viewer = openq.TrialViewer({s.name: s for s in scenarios.representative(2)})
    first = dict(viewer.last)
    image = viewer.image.value
    viewer.scenario.value = "wrong-m0.4-c0.9-2d"
    assert "t_override" in viewer.last and viewer.last != first and viewer.image.value != image
    viewer.method.value = "hindsight"
    assert "λ unused" in viewer.status.value and "SYNTHETIC" in viewer.status.value
    same = openq.representative_trial(scenarios.confident_wrong(0.4, 0.9, 2), "hindsight", viewer.lam.value)
    assert viewer.last["duration"] == same["duration"]


def test_a_cell_of_the_validated_population_runs_on_the_engine_as_on_the_kit(monkeypatch):
    people = suite.PopulationParticipant()
    assert people(501).behaviour != people(502).behaviour  # each participant its own draw, by its seed
    assert people(501).behaviour == people(501).behaviour
    cell = dict(participants=2, trials=1, seed=5, participant=people)
    scenario = scenarios.representative(3)[1]
    kit = suite.run_cell(scenario, "paper", 1.0, **cell, engine=False)
    monkeypatch.setattr(suite, "run_trial", None)  # so the cell below can only run on the engine
    fast = suite.run_cell(scenario, "paper", 1.0, **cell)  # the engine, picked for BehaviourParticipant
    pd.testing.assert_frame_equal(fast, kit, check_exact=False, rtol=1e-9, atol=1e-9)
