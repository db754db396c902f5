"""The ordinal rating model (lsa.stats.ratings): statsmodels' probabilities, recovery on SYNTHETIC ratings drawn
from known coefficients, and features computed from frames as defined."""

import os

import numpy as np
import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa.data import paperdata
from lsa.stats import ratings

SHOWN = ratings.FEATURE_SETS["shown"]


def _synthetic(n=600, seed=0):
    """SYNTHETIC rated trials: features drawn at random, ratings drawn from a known ordinal model."""
    rng = np.random.default_rng(seed)
    table = pd.DataFrame({"participant": [f"S{i % 30:02d}" for i in range(n)], "lam": rng.integers(0, 2, n) * 1.0,
                          "agreement": rng.random(n), "pushing": rng.random(n),
                          "log_duration": rng.standard_normal(n), "log_effort": rng.standard_normal(n)})
    truth = ratings.RatingModel("intuitiveness", SHOWN, np.array([2.0, -1.0, 0.0, -0.8, -2.0,
                                *np.log(np.full(8, 0.6))]), ratings.LEVELS.astype(float))
    table["intuitiveness"] = truth.sample(table, rng)
    return table, truth


def test_probabilities_match_statsmodels_predict():
    from statsmodels.miscmodels.ordinal_model import OrderedModel

    table, _ = _synthetic()
    model = ratings.fit_rating(table, "intuitiveness", SHOWN)
    codes = pd.Categorical(table["intuitiveness"].astype(int), categories=ratings.LEVELS, ordered=True)
    theirs = OrderedModel(codes, table[list(SHOWN)].to_numpy(float), distr="logit").predict(model.params)
    ours = model.probabilities(table)
    np.testing.assert_allclose(ours, theirs, atol=1e-12)
    np.testing.assert_allclose(ours.sum(axis=1), 1.0, atol=1e-12)


def test_fit_recovers_known_coefficients_from_synthetic_ratings():
    table, truth = _synthetic(n=3000, seed=1)
    fitted = ratings.fit_rating(table, "intuitiveness", SHOWN)
    np.testing.assert_allclose(fitted.params[:4], truth.params[:4], atol=0.25)
    # on fresh features the fitted model expects what the true one does (the training draws' own noise, about
    # 0.1 points here, is the most it may be off by, with room)
    fresh, _ = _synthetic(n=3000, seed=2)
    assert abs(fitted.expected(fresh).mean() - truth.expected(fresh).mean()) < 0.2


def test_trial_features_from_frames():
    trials = pd.DataFrame({"participant": ["A", "A"], "trial": [1, 2], "true_goal": [0, 1],
                           "duration": [1.0, np.e], "control_effort": [2.0, 2.0]})
    frames = pd.DataFrame({"participant": ["A"] * 5, "trial": [1, 1, 1, 2, 2], "theta_star": [0, 1, 0, 1, 1],
                           "a_h_x": [0.0, 0.3, 0.0, 0.0, -0.1], "a_h_y": [0.0, 0.0, 0.0, 0.0, 0.0]})
    out = ratings.trial_features(trials, frames)
    assert out["agreement"].tolist() == pytest.approx([2 / 3, 1.0])
    assert out["pushing"].tolist() == pytest.approx([1 / 3, 0.5])
    assert out["log_duration"].tolist() == pytest.approx([-1.0, 1.0])  # log 1 and log e, standardised
    assert out["log_effort"].isna().all()  # no spread to standardise by
    assert "belief_own" not in out  # the frames carry no o_own
    with_belief = ratings.trial_features(trials, frames.assign(o_own=[0.5, 0.6, 0.7, 0.2, 0.4]))
    assert with_belief["belief_own"].tolist() == pytest.approx([0.6, 0.3])


def test_lambda_change_is_what_the_features_carry():
    """SYNTHETIC: a rating that depends on a feature that λ moves is predicted to change with λ, by about what
    the ratings do; a feature λ does not move predicts no change, however the ratings move."""
    rng = np.random.default_rng(3)
    n = 600
    lam = rng.integers(0, 2, n) * 1.0
    table = pd.DataFrame({"participant": [f"S{i % 40:02d}" for i in range(n)], "lam": lam,
                          "belief_own": np.clip(0.3 + 0.4 * lam + 0.15 * rng.standard_normal(n), 0, 1),
                          "pushing": rng.random(n), "log_effort": rng.standard_normal(n)})
    truth = ratings.RatingModel("intuitiveness", ("belief_own", "pushing", "log_effort"),
                                np.array([6.0, 0.0, 0.0, -1.0, *np.log(np.full(8, 0.6))]), ratings.LEVELS.astype(float))
    for r in ratings.RATINGS:
        table[r] = truth.sample(table, rng)
    carried = ratings.lambda_change(table, ("belief_own", "pushing", "log_effort")).set_index("rating")
    assert carried.real_change_pct.min() > 20
    np.testing.assert_allclose(carried.model_change_pct, carried.real_change_pct, atol=5)
    blind = ratings.lambda_change(table, ("pushing", "log_effort")).set_index("rating")
    assert blind.model_change_pct.abs().max() < 3


def test_bad_input_is_named():
    table, _ = _synthetic(n=12)
    with pytest.raises(ValueError, match="too few"):
        ratings.fit_rating(table, "intuitiveness", SHOWN)
    with pytest.raises(ValueError, match="'collaboration'"):
        ratings.fit_rating(table, "collaboration")
    with pytest.raises(ValueError, match="'belief_own'"):
        ratings.fit_rating(table.assign(intuitiveness=1), "intuitiveness", ratings.FEATURE_SETS["read"])
    with pytest.raises(ValueError, match="a_h_"):
        ratings.trial_features(table, pd.DataFrame({"participant": [], "trial": [], "theta_star": []}))


DATA = cr5_data_dir()


@pytest.mark.skipif(DATA is None and not os.environ.get("CI"), reason="published CR5 logs not found (set LSA_CR5_DATA)")
def test_features_predict_held_out_participants_ratings_better_than_lambda():
    """On the 150 published rated trials, folds by participant: the chosen features predict both ratings better
    than λ alone, and λ alone better than no information (log-loss, nats); the chosen set is the one with the
    lowest held-out log-loss over both ratings, as ``CHOSEN`` says."""
    from lsa.core.presets import AUTHORS_CR5
    from lsa.sim.calibrate import rating_table

    if DATA is None:
        pytest.fail("CI must have the published CR5 logs at ../shared/paper-data/cr5-study")
    trials, frames = paperdata.read_cr5_study(DATA, length_unit=AUTHORS_CR5.length_unit)
    table = rating_table(trials, frames)
    for rating in ratings.RATINGS:
        loss = ratings.cross_validate(table, rating).set_index("model")["log_loss"]
        assert loss["features"] < loss["lambda only"] < loss["marginal"], (rating, loss)
    sets = ratings.compare_feature_sets(table).groupby("features").mean_log_loss.first()
    assert sets.idxmin() == ratings.CHOSEN, sets
