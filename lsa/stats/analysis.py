"""The paper's statistics from logged trials (§IV-B, §V-B), pingouin style.

Every function takes a long trial table (one row per trial, columns as in
``lsa.data.schema.TRIAL_FIELDS``) and returns a DataFrame. Aggregation follows the
paper: trial-level measures are averaged per participant and condition
(binary answers become per-participant rates), then tested with participants
as repeated-measures units.

p-values of the Wilcoxon signed-rank test. The tables use pingouin's
``wilcoxon`` (scipy's rule underneath): the exact null distribution when the
paired differences have no ties or zeros; with ties or zeros, an exact
permutation test up to 13 pairs and the normal approximation with continuity
correction beyond (the exact null no longer applies; the correction keeps the
approximation conservative). Column ``p_alt`` shows the
other standard choice, scipy's normal approximation without continuity
correction (what scipy's default gives on tied data). On the published CR5
logs both round to the paper's values.

Command line::

    python -m lsa.analysis {plane,cr5} --data DIR --out FILE.csv
"""

from __future__ import annotations

import warnings
from itertools import combinations
from pathlib import Path

import numpy as np
import pandas as pd
import pingouin as pg
import scipy.stats

from lsa.data import collect, logs, paperdata

P_METHOD_EXACT = "exact"
P_METHOD_PERMUTATION = "exact permutation (ties or zeros, n <= 13)"
P_METHOD_APPROX = "normal approx., continuity-corrected (ties or zeros, n > 13)"
P_ALT_METHOD = "normal approx., no continuity correction"

CR5_MEASURES = ("intuitiveness", "collaboration", "control_effort", "duration")
PLANE_PHASE1_MEASURES = ("understanding_rate", "prediction_accuracy", "prediction_accuracy_own_goal", "control_effort")
# The two rules for scoring the midpoint answer "which goal did the robot infer?": column -> what it is compared with.
PREDICTION_RULES = {
    "prediction_accuracy": ("robot_goal_at_pause", "θ* the robot held at the pause (the paper's wording, §IV-A)"),
    "prediction_accuracy_own_goal": ("true_goal", "the participant's own goal (the authors' analyze_data.py)"),
}
PLANE_PHASE2_MEASURES = ("intuitiveness", "collaboration")
# The paper reports CR5 effort in mm/s (the authors' unit); the kit logs the arm in metres.
REPORT_SCALE = {"m": ("mm/s", 1000.0), "mm": ("mm/s", 1.0), "px": ("px/s", 1.0)}


def add_derived_measures(trials: pd.DataFrame) -> pd.DataFrame:
    """Add per-trial ``understanding_rate``, the prediction accuracy under both rules of
    ``PREDICTION_RULES`` (0/1, or NaN where the trial had no midpoint questions) and
    report-unit control effort.

    ``prediction_accuracy`` scores the answer against θ* at the pause, as the paper words it;
    ``prediction_accuracy_own_goal`` against the participant's own goal, as the authors'
    analysis script does. They differ on trials where the robot held the wrong goal.
    """
    out = trials.copy()
    out["understanding_rate"] = out["understood"].astype("Float64")
    asked = out["inferred_goal_answer"].notna()
    for column, (against, _) in PREDICTION_RULES.items():
        correct = out["inferred_goal_answer"] == out[against]
        out[column] = correct.astype("Float64").where(asked)
    units = out["length_unit"].unique()
    if len(units) != 1 or units[0] not in REPORT_SCALE:
        raise ValueError(f"trials mix or lack length units: {list(units)}")
    out["control_effort"] = out["control_effort"] * REPORT_SCALE[units[0]][1]
    return out


def per_participant(trials: pd.DataFrame, measures, within: str = "lam") -> pd.DataFrame:
    """Mean of each measure per participant and condition, long format.

    Participants without every condition are excluded with a warning naming
    them. Returns columns ``participant, <within>, measure, value``.

    Examples
    --------
    >>> t = pd.DataFrame({"participant": ["P1"] * 4, "lam": [0, 0, 1, 1], "x": [1.0, 3.0, 5.0, 7.0]})
    >>> per_participant(t, ["x"]).value.tolist()
    [2.0, 6.0]
    """
    missing = [m for m in measures if m not in trials]
    if missing:
        raise ValueError(f"trials lack measure column(s) {missing}")
    conditions = sorted(trials[within].unique())
    have = trials.groupby("participant")[within].agg(lambda c: set(c))
    incomplete = sorted(p for p, c in have.items() if c != set(conditions))
    if incomplete:
        warnings.warn(f"excluded participant(s) missing a {within} condition: {', '.join(incomplete)}",
                      stacklevel=2)
    kept = trials[~trials["participant"].isin(incomplete)]
    means = kept.groupby(["participant", within])[list(measures)].mean().reset_index()
    long = means.melt(id_vars=["participant", within], var_name="measure", value_name="value")
    return long.astype({"value": float})


def _wide(long: pd.DataFrame, measure: str, within: str) -> pd.DataFrame:
    return long[long.measure == measure].pivot(index="participant", columns=within, values="value")


def wilcoxon_test(x, y) -> dict:
    """Paired Wilcoxon signed-rank of x vs y: W, p (pingouin) and p_alt (see module doc)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    d = x - y
    tied = bool(np.any(d == 0) or len(np.unique(np.abs(d))) < len(d))
    res = pg.wilcoxon(x, y)
    alt = scipy.stats.wilcoxon(x, y, method="approx", correction=False)
    return {"statistic": float(res["W_val"].iloc[0]), "p": float(res["p_val"].iloc[0]),
            "p_method": (P_METHOD_EXACT if not tied else P_METHOD_PERMUTATION if len(d) <= 13
                         else P_METHOD_APPROX),
            "p_alt": float(alt.pvalue), "p_alt_method": P_ALT_METHOD, "n": len(x)}


def paired_table(trials: pd.DataFrame, measures, within: str = "lam") -> pd.DataFrame:
    """Two conditions: one Wilcoxon row per measure with means, SDs and % change.

    ``mean_0, sd_0`` belong to the lower condition (e.g. λ = 0), ``mean_1, sd_1``
    to the higher; SDs are across participants' means (ddof 1), as the paper
    reports; ``change_pct`` = (mean_1 − mean_0) / mean_0 · 100.
    """
    long = per_participant(trials, measures, within)
    rows = []
    for m in measures:
        wide = _wide(long, m, within)
        if wide.shape[1] != 2:
            raise ValueError(f"{m}: a paired test needs exactly 2 conditions of {within}, got {list(wide.columns)}")
        c0, c1 = wide.columns
        x0, x1 = wide[c0], wide[c1]
        rows.append({"measure": m, "test": "wilcoxon", **wilcoxon_test(x0, x1),
                     "mean_0": x0.mean(), "sd_0": x0.std(), "mean_1": x1.mean(), "sd_1": x1.std(),
                     "change_pct": 100.0 * (x1.mean() - x0.mean()) / x0.mean(),
                     "condition_0": c0, "condition_1": c1})
    return pd.DataFrame(rows)


def friedman_table(trials: pd.DataFrame, measures, within: str = "lam", alpha: float = 0.05) -> pd.DataFrame:
    """Friedman across conditions; when significant, pairwise Wilcoxon with Bonferroni.

    Rows: one ``friedman`` row per measure (statistic χ², df, p), then, where
    p < alpha, one ``wilcoxon`` row per pair with ``p_corr`` = min(1, p · pairs).
    Every row carries the per-condition means and SDs as ``mean_<c>``/``sd_<c>``.
    """
    long = per_participant(trials, measures, within)
    rows = []
    for m in measures:
        sub = long[long.measure == m]
        wide = _wide(long, m, within)
        stats = {f"mean_{c:g}": wide[c].mean() for c in wide} | {f"sd_{c:g}": wide[c].std() for c in wide}
        fr = pg.friedman(data=sub, dv="value", within=within, subject="participant")
        p = float(fr["p_unc"].iloc[0])
        rows.append({"measure": m, "test": "friedman", "statistic": float(fr["Q"].iloc[0]),
                     "df": int(fr["ddof1"].iloc[0]), "p": p, "n": wide.shape[0], **stats})
        if p < alpha:
            pairs = list(combinations(wide.columns, 2))
            for a, b in pairs:
                res = wilcoxon_test(wide[a], wide[b])
                rows.append({"measure": m, "test": "wilcoxon", "contrast": f"{a:g} vs {b:g}", **res,
                             "p_corr": min(1.0, res["p"] * len(pairs)), **stats})
    return pd.DataFrame(rows)


def correlation_table(trials: pd.DataFrame, x: str = "intuitiveness", y: str = "collaboration",
                      measure: str = "rating_correlation") -> pd.DataFrame:
    """Pearson and Spearman between two columns over all rows that have both."""
    both = trials[[x, y]].dropna().astype(float)
    rows = []
    for method in ("pearson", "spearman"):
        res = pg.corr(both[x], both[y], method=method)
        rows.append({"measure": measure, "test": method, "statistic": float(res["r"].iloc[0]),
                     "p": float(res["p_val"].iloc[0]), "n": int(res["n"].iloc[0])})
    return pd.DataFrame(rows)


def cr5_report(trials: pd.DataFrame) -> pd.DataFrame:
    """Every test of §V-B: Wilcoxon per measure across λ, and the rating correlation."""
    t = add_derived_measures(trials)
    return pd.concat([paired_table(t, CR5_MEASURES), correlation_table(t)], ignore_index=True)


def plane_report(trials: pd.DataFrame) -> pd.DataFrame:
    """Every test of §IV-B: Friedman (+ post hoc) on Phase 1 rates and effort and on
    Phase 2 ratings, and the Phase 2 rating correlation."""
    t = add_derived_measures(trials)
    phase1, phase2 = t[t.phase == 1], t[t.phase == 2]
    return pd.concat([friedman_table(phase1, PLANE_PHASE1_MEASURES),
                      friedman_table(phase2, PLANE_PHASE2_MEASURES),
                      correlation_table(phase2)], ignore_index=True)


def load_study_trials(study: str, data, include=(), allow_modified: bool = False) -> pd.DataFrame:
    """Trials of ``study`` from a folder of kit logs, or (cr5) of the authors' published logs,
    with the loaders' refusals (``include`` and ``allow_modified`` are the ways past them)."""
    data = Path(data)
    if study == "cr5" and data.is_dir() and paperdata.is_cr5_folder(data):
        trials, _ = paperdata.read_cr5_study(data, include=include, allow_modified=allow_modified)
        return trials
    trials = logs.load_trials(data, include=include)
    return trials[trials.study == study]


SUBSET_LABEL = "subset"  # the name of fewer published CR5 participants than the paper analysed


def dataset_label(trials: pd.DataFrame, folder) -> tuple[bool, str | None]:
    """What tables and figures must say about the data: (synthetic, dataset name).

    Synthetic when any trial came from a simulated participant; the name is that of a
    dataset collected by ``lsa.collect`` (``folder`` is the dataset or its study folder),
    ``SUBSET_LABEL`` for some but not all of the published CR5 participants
    (``paperdata.published_subset``: their tests are not the paper's), else None.
    """
    name = collect.dataset_name(folder)
    if name is None and paperdata.published_subset(trials):
        name = SUBSET_LABEL
    return bool(trials["synthetic"].any()), name
