"""Notebook 08's validation support (lsa.study.validation): what a removed cause showed, the misses, the figure."""

import numpy as np
import pandas as pd
import pytest

from lsa.study import validation

ROWS = [("cr5", "control_effort", "0", 19.96, 30.0, 28.0, 32.0, "held-out", False, "converged"),
        ("cr5", "duration:change_pct", "0->1", 12.0, 12.8, 11.5, 13.2, "held-out", True, "converged"),
        ("plane", "understanding_rate", "5", 0.96, 0.9, 0.85, 0.97, "calibration", True, "converged")]


def table():
    return pd.DataFrame(ROWS, columns=["study", "measure", "lam", "paper", "sim_median", "sim_lo", "sim_hi", "role",
                                       "inside", "calibration"])


@pytest.mark.parametrize(("after", "expected"), [
    ((-30.0, -33.0, -25.0), "explains"),                   # the paper's -27 inside once the cause is gone
    ((-44.5, -47.1, -42.0), "explains part (38 % of the way to the paper's number)"),
    ((-54.0, -57.0, -51.0), "refuted"),                     # overlaps the interval before: no shift shown
    ((-70.0, -73.0, -67.0), "refuted"),                     # moved away from the paper
])
def test_a_verdict_is_what_the_measurement_shows(after, expected):
    assert validation.verdict(-27.0, (-55.3, -58.5, -52.2), after) == expected


def test_misses_are_the_held_out_numbers_outside_and_counts_per_role():
    t = table()
    assert list(validation.misses(t).measure) == ["control_effort"]
    assert validation.counts(t) == {"calibration": (1, 1), "held-out": (1, 2)}


def test_bands_come_from_the_command_s_table_and_skip_contrasts(tmp_path, monkeypatch):
    monkeypatch.setenv("LSA_OUT", str(tmp_path))
    assert validation.bands("cr5") is None
    validation.table_path().parent.mkdir(parents=True)
    table().to_csv(validation.table_path(), index=False)
    got, label = validation.bands("cr5")
    assert got == {("control_effort", 0.0): (28.0, 32.0)} and "NOT converged" not in label
    assert validation.load(fast=False).table.lam.tolist() == ["0", "0->1", "5"]  # λ kept as text ("0->1")


def test_load_names_the_command_when_the_table_is_missing(tmp_path, monkeypatch):
    monkeypatch.setenv("LSA_OUT", str(tmp_path))
    with pytest.raises(FileNotFoundError, match="lsa validate --out"):
        validation.load(fast=False)


def test_the_figure_has_one_row_per_number():
    fig = validation.interval_figure(table(), "t")
    assert [t.get_text() for t in fig.axes[0].get_yticklabels()] == [
        "cr5 control_effort λ=0", "cr5 duration:change_pct λ=0->1", "plane understanding_rate λ=5"]
    assert "SYNTHETIC" in fig.axes[0].get_title()


def test_an_experiment_changes_every_drawn_participant_and_nothing_else():
    from dataclasses import replace

    from lsa.sim import calibrate

    model = calibrate.Population()
    changed = validation._changed(model, {"onoff": "threshold"})
    before, after = model.people("cr5", 3), changed.people("cr5", 3)
    assert {b.onoff for b in before} == {"hazard"} and {b.onoff for b in after} == {"threshold"}
    assert [replace(b, onoff="hazard") for b in after] == before  # the same people, drawn by the same seed
    again = validation._changed(changed, {"axis_keep": 0.5})  # a second change keeps the first
    assert {(b.onoff, b.axis_keep) for b in again.people("cr5", 3)} == {("threshold", 0.5)}


def test_each_experiment_measures_its_number_before_and_after_removing_the_cause():
    paper = pd.DataFrame([("plane", "control_effort:change_pct", "0->5,10", -47.0)],
                         columns=["study", "measure", "lam", "paper"])
    done = validation.run_experiments(paper, cohorts=2)  # SYNTHETIC cohorts; the CR5 experiment's number is absent
    plane = [e for e in validation.EXPERIMENTS if (e.study, e.measure) == ("plane", "control_effort:change_pct")]
    assert len(plane) >= 2 and done.number.tolist() == ["plane control_effort:change_pct λ=0->5,10"] * len(plane)
    # the cause was removed from every participant (how it lets go, how it sees), so the cohorts differ
    assert (done.before != done.after).all() and done.after.nunique() == len(plane)
    assert validation.run_experiments(paper.assign(study="cr5"), cohorts=2).empty


def test_the_plane_robot_learns_more_from_per_axis_driving_than_from_aiming():
    belief = validation.plane_robot_belief(cohorts=1)  # SYNTHETIC phase-1 cohorts, the same seed per pattern
    assert list(belief.index.get_level_values("pattern").unique()) == ["aim", "axis"]
    assert list(belief.columns) == [1, 2, 3, 4, 5] and belief.to_numpy().min() > 0
    mid = belief[[2, 3, 4]].mean(axis=1).unstack("lam")
    assert (mid.loc["axis"] > mid.loc["aim"] + 0.1).all(), mid


def test_everyone_alike_draws_every_participant_at_the_population_mean():
    from lsa.sim import calibrate

    model = calibrate.Population()
    alike = validation._changed(model, {"spread": 0.0})
    mean = model.population.params(model.population.mean)
    assert alike.people("cr5", 3) == [mean] * len(alike.people("cr5", 3))
    assert len(set(map(repr, model.people("cr5", 3)))) > 1  # the population itself spreads


def test_lockstep_steps_every_trials_frame_i_together():
    start, steps = validation._lockstep(np.array([True, False, False, True, False]))  # trials of 3 and 2 frames
    assert start.tolist() == [0, 3]
    assert [(live.tolist(), row.tolist()) for live, row in steps] == [([0, 1], [0, 3]), ([0, 1], [1, 4]), ([0], [2])]


def test_by_fifth_averages_each_fifth_of_every_trial_per_lambda():
    keys = pd.DataFrame({"participant": ["A"] * 10 + ["B"] * 5, "trial": [1] * 10 + [1] * 5,
                         "lam": [0.0] * 10 + [1.0] * 5})
    values = list(range(10)) + [10, 20, 30, 40, 50]
    out = validation.by_fifth(keys, values)
    assert out.loc[0.0].tolist() == [0.5, 2.5, 4.5, 6.5, 8.5]  # two frames per fifth
    assert out.loc[1.0].tolist() == [10, 20, 30, 40, 50]
