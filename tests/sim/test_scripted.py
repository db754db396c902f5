"""lsa.sim.scripted, and λ's meaning: PAPER presets move as the authors' code did."""

import pytest

import lsa
from lsa.sim.scripted import lambda_table, path_measures, scripted_trial
from lsa.stats.replay import at_geometry

KEYS = ["user", "goal", "lam"]


def _compare(kit, authors):
    m = kit.merge(authors, on=KEYS, suffixes=("_kit", "_authors"))
    assert len(m) == len(kit) == len(authors)
    return m


def test_paper_2d_lambda_means_what_it_did_in_the_authors_experiments():
    """The issue's target: every 2D case (push or release, 2 goals, λ 5 and 10) within 0.06 in
    duration ratio and 30 % + 10 px in the largest distance from the start–goal line."""
    m = _compare(lambda_table(lsa.PAPER_2D), lambda_table(lsa.AUTHORS_2D))
    assert len(m) == 8 and m.reached_kit.all() and m.reached_authors.all()
    assert ((m.duration_ratio_kit - m.duration_ratio_authors).abs() <= 0.06).all(), m
    assert ((m.off_line_kit - m.off_line_authors).abs() <= 0.3 * m.off_line_authors + 10).all(), m


def test_one_period_look_ahead_is_about_three_times_too_strong():
    """With Eq. 9 and Eq. 7 over one 1/30 s period (the kit before), λ = 10 leaves the line far more."""
    before = lsa.PAPER_2D.replace(q_horizon=None, legibility_horizon=None)
    m = _compare(lambda_table(before, lams=[10.0]), lambda_table(lsa.AUTHORS_2D, lams=[10.0]))
    assert (m.off_line_kit > 1.3 * m.off_line_authors).all()


def test_paper_cr5_lambda_one_at_the_authors_geometry():
    m = _compare(lambda_table(at_geometry(lsa.PAPER_CR5), unit="mm"), lambda_table(lsa.AUTHORS_CR5, unit="mm"))
    assert ((m.duration_ratio_kit - m.duration_ratio_authors).abs() <= 0.06).all(), m
    assert ((m.off_line_kit - m.off_line_authors).abs() <= 0.3 * m.off_line_authors + 10).all(), m


def test_measures_of_a_straight_path():
    trial, path = scripted_trial(lsa.PAPER_2D, 0.0, 0, "push")
    measured = path_measures(lsa.PAPER_2D, path, 0)
    assert trial.reached and measured["off_line"] < 1.0 and measured["overshoot"] == 0.0
    with pytest.raises(ValueError, match="'wander'"):
        scripted_trial(lsa.PAPER_2D, 0.0, 0, "wander")
