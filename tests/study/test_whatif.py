"""Notebook 07's what-if app, headless: a slider change re-runs the study; a bad one is named, not drawn."""

import pandas as pd
import pytest

from lsa.sim.studies import simulate_plane_study
from lsa.sim.sweep import tuned_lambda
from lsa.stats import analysis
from lsa.study.whatif import KNOBS, WhatIfApp, study_results


@pytest.fixture(scope="module")
def app():
    return WhatIfApp(participants=4)


def test_a_slider_change_re_simulates_the_study_at_the_new_setting(app):
    app.sliders["beta_min"].value = 0.4
    preset, _ = app.settings()
    assert preset.beta_min == 0.4
    expected = study_results(simulate_plane_study(preset, participants=4, phases=(1,)).trials)
    pd.testing.assert_frame_equal(app.results[0], expected[0])
    assert "re-simulated" in app.status.value and bytes(app.image.value).startswith(b"\x89PNG")
    app.reset()


def test_participant_knobs_reach_the_participant_model_in_its_units(app):
    app.sliders["direction_sd"].value = 12.0  # degrees on the slider
    _, params = app.settings()
    assert params.direction_sd == pytest.approx(12.0 * 3.141592653589793 / 180)
    app.reset()
    assert {k.name: app.sliders[k.name].value for k in KNOBS}["direction_sd"] == pytest.approx(8.0)


def test_an_impossible_setting_is_named_and_the_last_figure_kept(app):
    figure = app.image.value
    app.sliders["beta_min"].value = 0.9
    assert "beta_min=0.9" in app.status.value and "beta_base=0.6" in app.status.value
    assert app.image.value == figure
    app.reset()
    assert "re-simulated" in app.status.value


def test_the_panels_show_the_paper_statistics_of_the_cohort(app):
    long, tests = app.results
    trials = simulate_plane_study(participants=4, phases=(1,)).trials
    phase1 = analysis.add_derived_measures(trials)
    effort = phase1.groupby(["participant", "lam"]).control_effort.mean().groupby("lam").mean()
    means = long[long.measure == "control_effort"].groupby("lam").value.mean()
    pd.testing.assert_series_equal(means, effort, check_names=False)
    assert set(tests[tests.test == "friedman"].measure) == {"understanding_rate", "prediction_accuracy",
                                                             "control_effort", "duration"}


def test_one_shared_lambda_draws_without_a_test(app):
    for k in range(3):
        app.sliders[f"lam_{k}"].value = 2.0
    long, tests = app.results
    assert set(long.lam) == {2.0} and tests.empty and "re-simulated" in app.status.value
    app.reset()


def test_tuned_lambda_is_the_smallest_within_tolerance_of_the_best():
    t = pd.DataFrame({"lam": [0.0, 0.0, 2.0, 2.0, 8.0, 8.0], "seed": [1.0, 2.0] * 3,
                      "prediction_accuracy": [0.1, 0.3, 0.84, 0.86, 0.9, 0.86]})
    chosen, means = tuned_lambda(t)
    assert chosen == 2.0 and means.loc[8.0, "prediction_accuracy"] == pytest.approx(0.88)
    assert tuned_lambda(t, within=0.01)[0] == 8.0
    with pytest.raises(ValueError, match="'clarity'"):
        tuned_lambda(t, clarity="clarity")


def test_the_cr5_app_re_simulates_the_cr5_study_with_its_two_conditions():
    from lsa.sim.studies import simulate_cr5_study

    app = WhatIfApp("cr5", participants=3)
    assert [k for k in app.sliders if k.startswith("lam_")] == ["lam_0", "lam_1"]
    app.sliders["lam_1"].value = 2.5
    preset, _ = app.settings()
    assert preset.lambdas == (0.0, 2.5) and preset.dim == 3
    long, tests = app.results
    expected = study_results(simulate_cr5_study(preset, participants=3, phases=(1,)).trials, app.study)
    pd.testing.assert_frame_equal(long, expected[0])
    assert set(tests.test) == {"wilcoxon"} and set(tests.measure) == set(app.study.measures)
    assert app.study.labels()["control_effort"] == "control effort (mm/s, Eq. 14)"
    with pytest.raises(ValueError, match="study must be one of"):
        WhatIfApp("mars")


def test_the_validated_populations_band_is_drawn_beside_the_results_it_covers(tmp_path, monkeypatch):
    from lsa.study import validation

    monkeypatch.setenv("LSA_OUT", str(tmp_path))
    bare = WhatIfApp("cr5", participants=2)  # no table yet: no band, and the status says why
    assert bare.bands is None and "no validation band" in bare.status.value
    rows = [("cr5", "control_effort", "0", 40.0, 30.0, 20.0, 45.0, "held-out", True, "converged"),
            ("cr5", "control_effort", "1", 30.0, 20.0, 12.0, 28.0, "held-out", False, "converged"),
            ("cr5", "control_effort:change_pct", "0->1", -27.0, -40.0, -60.0, -20.0, "held-out", True, "converged"),
            ("cr5", "duration", "1", 9.0, 8.0, 6.5, 9.5, "held-out", True, "converged")]
    validation.table_path().parent.mkdir(parents=True)
    pd.DataFrame(rows, columns=["study", "measure", "lam", "paper", "sim_median", "sim_lo", "sim_hi", "role",
                                "inside", "calibration"]).to_csv(validation.table_path(), index=False)
    app = WhatIfApp("cr5", participants=2)
    def drawn(app):
        return {ax.get_ylabel(): [(seg[0][0], seg[0][1], seg[1][1]) for c in ax.collections
                                  if c.get_gid() == "validation-band" for seg in c.get_segments()]
                for ax in app.fig.axes}

    bands = drawn(app)
    assert bands["control effort (mm/s, Eq. 14)"] == [(0.38, 20.0, 45.0), (1.38, 12.0, 28.0)]  # a contrast: no band
    assert bands["task duration (s)"] == [(1.38, 6.5, 9.5)] and bands["intuitiveness (1-10)"] == []
    assert "validated population" in app.fig.texts[-1].get_text()
    app.sliders["lam_1"].value = 2.5  # the table has no interval at λ = 2.5: that condition loses its band
    assert drawn(app)["task duration (s)"] == [] and drawn(app)["control effort (mm/s, Eq. 14)"] == [(0.38, 20.0, 45.0)]
