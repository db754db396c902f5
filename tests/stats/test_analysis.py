"""The statistics against scipy (an independent reference) and the paper's published values."""

import numpy as np
import pandas as pd
import pytest
import scipy.stats

from lsa.stats import analysis


def _trials(rng, n=12, lams=(0.0, 5.0, 10.0), per=5, shift=(0.0, 1.0, 1.5)):
    rows = []
    for p in range(n):
        for lam, sh in zip(lams, shift, strict=True):
            for k in range(per):
                rows.append(dict(participant=f"P{p:02d}", lam=lam, trial=k,
                                 x=rng.normal(sh, 1.0), y=float(rng.integers(1, 11))))
    return pd.DataFrame(rows)


def test_per_participant_means_and_exclusion_warning_names_them():
    rng = np.random.default_rng(0)
    t = _trials(rng, n=4)
    t = t[~((t.participant == "P02") & (t.lam == 10.0))]
    with pytest.warns(UserWarning, match="missing a lam condition: P02"):
        long = analysis.per_participant(t, ["x"])
    assert set(long.participant) == {"P00", "P01", "P03"}
    expected = t[(t.participant == "P01") & (t.lam == 5.0)].x.mean()
    got = long[(long.participant == "P01") & (long.lam == 5.0)].value.item()
    assert got == pytest.approx(expected)


def test_paired_table_matches_scipy():
    rng = np.random.default_rng(1)
    t = _trials(rng, lams=(0.0, 1.0), shift=(0.0, 0.8))
    row = analysis.paired_table(t, ["x"]).iloc[0]
    wide = t.groupby(["participant", "lam"]).x.mean().unstack()
    ref = scipy.stats.wilcoxon(wide[0.0], wide[1.0])  # continuous data: exact
    assert row.statistic == ref.statistic and row.p == pytest.approx(ref.pvalue, rel=1e-12)
    assert row.p_method == analysis.P_METHOD_EXACT
    assert row.mean_1 == pytest.approx(wide[1.0].mean()) and row.sd_0 == pytest.approx(wide[0.0].std(ddof=1))
    assert row.change_pct == pytest.approx(100 * (wide[1.0].mean() / wide[0.0].mean() - 1))


def test_friedman_and_bonferroni_post_hoc_match_scipy():
    rng = np.random.default_rng(2)
    t = _trials(rng)
    table = analysis.friedman_table(t, ["x"])
    wide = t.groupby(["participant", "lam"]).x.mean().unstack()
    ref = scipy.stats.friedmanchisquare(wide[0.0], wide[5.0], wide[10.0])
    fr = table[table.test == "friedman"].iloc[0]
    assert fr.statistic == pytest.approx(ref.statistic) and fr.p == pytest.approx(ref.pvalue)
    assert fr.df == 2 and fr.n == 12
    post = table[table.test == "wilcoxon"].set_index("contrast")
    assert list(post.index) == ["0 vs 5", "0 vs 10", "5 vs 10"]
    pair = scipy.stats.wilcoxon(wide[0.0], wide[10.0])
    assert post.loc["0 vs 10", "p_corr"] == pytest.approx(min(1.0, 3 * pair.pvalue))


def test_no_post_hoc_when_friedman_is_not_significant():
    rng = np.random.default_rng(3)
    t = _trials(rng, shift=(0.0, 0.0, 0.0))
    table = analysis.friedman_table(t, ["x"])
    assert table.iloc[0].p > 0.05 and list(table.test) == ["friedman"]


def test_tied_ratings_name_their_p_method_and_show_the_other():
    x, y = np.array([1, 2, 2, 3, 5, 5, 4, 1.0]), np.array([3, 4, 4, 6, 9, 8, 8, 2.0])
    small = analysis.wilcoxon_test(x, y)  # 8 pairs with tied differences
    assert small["p_method"] == analysis.P_METHOD_PERMUTATION
    assert small["p"] == pytest.approx(scipy.stats.wilcoxon(x, y).pvalue)
    x, y = np.tile(x, 2), np.tile(y, 2) + np.r_[np.zeros(8), np.full(8, 0.5)]  # 16 pairs, ties
    large = analysis.wilcoxon_test(x, y)
    assert large["p_method"] == analysis.P_METHOD_APPROX
    assert large["p"] == pytest.approx(scipy.stats.wilcoxon(x, y, method="approx", correction=True).pvalue)
    assert large["p_alt"] == pytest.approx(scipy.stats.wilcoxon(x, y, method="approx").pvalue)
    assert large["p_alt"] < large["p"]  # the correction is the conservative choice


def test_correlations_match_scipy():
    rng = np.random.default_rng(4)
    t = _trials(rng)
    t["intuitiveness"], t["collaboration"] = t.y, t.y + rng.integers(0, 3, len(t))
    table = analysis.correlation_table(t).set_index("test")
    assert table.loc["pearson", "statistic"] == pytest.approx(scipy.stats.pearsonr(t.intuitiveness, t.collaboration)[0])
    assert table.loc["spearman", "statistic"] == pytest.approx(scipy.stats.spearmanr(t.intuitiveness, t.collaboration)[0])
    assert (table.n == len(t)).all()


def test_prediction_accuracy_is_scored_both_ways():
    """Against θ* at the pause (the paper's wording) and against the participant's own goal (the authors' script)."""
    base = dict(study="plane", participant="P01", phase=1, lam=0.0, understood=True, length_unit="px",
                control_effort=1.0)
    t = pd.DataFrame([{**base, "trial": 1, "true_goal": 1, "robot_goal_at_pause": 0, "inferred_goal_answer": 0},
                      {**base, "trial": 2, "true_goal": 1, "robot_goal_at_pause": 1, "inferred_goal_answer": 1},
                      {**base, "trial": 3, "true_goal": 0, "robot_goal_at_pause": 1, "inferred_goal_answer": 0},
                      {**base, "trial": 4, "true_goal": 0, "robot_goal_at_pause": None, "inferred_goal_answer": None,
                       "understood": None}])
    d = analysis.add_derived_measures(t)
    assert d.prediction_accuracy.tolist()[:3] == [1.0, 1.0, 0.0] and pd.isna(d.prediction_accuracy.iloc[3])
    assert d.prediction_accuracy_own_goal.tolist()[:3] == [0.0, 1.0, 1.0] and pd.isna(d.prediction_accuracy_own_goal[3])
    assert set(analysis.PREDICTION_RULES) <= set(analysis.PLANE_PHASE1_MEASURES)
