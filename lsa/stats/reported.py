"""The numbers the paper reports (§IV-B, §V-B), for side-by-side comparison.

These are the paper's text, typed in once; the kit's own results always come
from logged trials through ``lsa.stats.analysis``.
"""

import pandas as pd

#: §V-B, CR5 study: mean ± SD per condition (λ = 0, λ = 1), Wilcoxon W and p as printed.
CR5 = pd.DataFrame([
    ("intuitiveness", 5.08, 1.48, 8.25, 2.06, 5.50, "0.003", 62),
    ("collaboration", 5.28, 1.49, 8.17, 1.92, 5.00, "0.003", 55),
    ("control_effort", 19.96, 10.39, 14.50, 13.41, 12.00, "0.004", -27),
    ("duration", 9.91, 1.12, 11.13, 1.46, 0.00, "< 0.001", 12),
], columns=["measure", "mean_0", "sd_0", "mean_1", "sd_1", "statistic", "p", "change_pct"])

#: §V-B rating correlation over the 150 trials.
CR5_CORRELATION = {"pearson": 0.926, "spearman": 0.910}

#: §IV-B, 2D study: Friedman χ²(2) per measure and the per-condition figures as printed
#: (rates in %, ratings mean ± SD; effort has no means in the text).
PLANE = pd.DataFrame([
    ("understanding_rate", 28.10, "38.0 %", "96.0 %", "99.0 %", "< 0.001", "< 0.001", "0.250"),
    ("prediction_accuracy", 29.61, "54.0 %", "96.0 %", "99.0 %", "0.001", "< 0.001", "0.307"),
    ("intuitiveness", 28.97, "3.90 ± 2.10", "6.70 ± 2.03", "8.35 ± 1.73", "", "", ""),
    ("collaboration", 17.94, "4.25 ± 1.80", "7.00 ± 2.15", "6.95 ± 2.24", "", "", ""),
    ("control_effort", 21.70, "", "", "", "< 0.001", "< 0.001", "0.342"),
], columns=["measure", "chi2", "lam_0", "lam_5", "lam_10", "p_corr 0 vs 5", "p_corr 0 vs 10", "p_corr 5 vs 10"])

#: §IV-B Phase 2 rating correlation over 60 observations.
PLANE_CORRELATION = {"pearson": 0.66, "spearman": 0.66}

#: §V-B compares: "more modest than the simulation study's 47 %" effort reduction.
PLANE_EFFORT_REDUCTION_PCT = 47


def _pct(mean: float, sd: float) -> str:  # the paper prints rates without their SD
    return f"{100 * mean:.1f} %"


def _mean_sd(mean: float, sd: float) -> str:
    return f"{mean:.2f} ± {sd:.2f}"


def _p(p: float) -> str:
    return "n/a" if pd.isna(p) else "< 0.001" if p < 0.001 else f"{p:.3f}"


def beside_paper(study: str, tests: pd.DataFrame) -> pd.DataFrame:
    """The kit's results (``lsa.stats.analysis`` report of ``study``) beside the paper's, one row
    per measure, formatted as the paper prints them: ``paper ...`` and ``kit ...`` columns."""
    if study == "cr5":
        kit = tests[tests.test == "wilcoxon"].set_index("measure")
        rows = [{"measure": ref.measure,
                 "paper λ=0": _mean_sd(ref.mean_0, ref.sd_0), "kit λ=0": _mean_sd(*kit.loc[ref.measure, ["mean_0", "sd_0"]]),
                 "paper λ=1": _mean_sd(ref.mean_1, ref.sd_1), "kit λ=1": _mean_sd(*kit.loc[ref.measure, ["mean_1", "sd_1"]]),
                 "paper W": ref.statistic, "kit W": kit.loc[ref.measure, "statistic"],
                 "paper p": ref.p, "kit p": _p(kit.loc[ref.measure, "p"])}
                for ref in CR5.itertuples() if ref.measure in kit.index]
        return pd.DataFrame(rows)
    if study != "plane":
        raise ValueError(f"no reported numbers for study {study!r}")
    friedman = tests[tests.test == "friedman"].set_index("measure")
    posthoc = tests[tests.test == "wilcoxon"].reindex(columns=["measure", "contrast", "p_corr"])
    posthoc = posthoc.set_index(["measure", "contrast"])
    rows = []
    for _, ref in PLANE.iterrows():
        if ref.measure not in friedman.index:
            continue
        kit = friedman.loc[ref.measure]
        fmt = _pct if ref.measure.endswith(("_rate", "_accuracy")) else _mean_sd
        row = {"measure": ref.measure, "paper χ²(2)": ref.chi2, "kit χ²(2)": round(float(kit.statistic), 2),
               "kit p": _p(kit.p)}
        for lam in ("0", "5", "10"):
            row[f"paper λ={lam}"] = ref[f"lam_{lam}"]
            row[f"kit λ={lam}"] = fmt(kit[f"mean_{lam}"], kit[f"sd_{lam}"])
        for a, b in (("0", "5"), ("0", "10"), ("5", "10")):
            key = (ref.measure, f"{a} vs {b}")
            row[f"paper p_corr {a} vs {b}"] = ref[f"p_corr {a} vs {b}"]
            row[f"kit p_corr {a} vs {b}"] = _p(posthoc.loc[key, "p_corr"]) if key in posthoc.index else "(no post hoc)"
        rows.append(row)
    return pd.DataFrame(rows)


PLANE_LAMS, CR5_LAMS = ("0", "5", "10"), ("0", "1")


def paper_numbers() -> pd.DataFrame:
    """Every number of §IV-B and §V-B that the kit predicts, one row each: ``study, measure, lam, paper``.

    ``measure`` is a measure (a mean per condition, rates as fractions) or ``measure:statistic``
    (``friedman_chi2``, ``change_pct``, ``pearson_r``, ``spearman_rho``); ``lam`` is a condition, a
    contrast like ``0->1`` (the change from the first to the second), the conditions a test spans
    (``0,5,10``) or ``all`` (every rated trial).
    """
    rows = []
    for ref in PLANE.itertuples():
        for lam in PLANE_LAMS:
            text = getattr(ref, f"lam_{lam}")
            if text:
                value = float(text.split()[0]) / (100 if text.endswith("%") else 1)
                rows.append(("plane", ref.measure, lam, value))
        rows.append(("plane", f"{ref.measure}:friedman_chi2", ",".join(PLANE_LAMS), ref.chi2))
    rows.append(("plane", "control_effort:change_pct", "0->5,10", -PLANE_EFFORT_REDUCTION_PCT))
    rows += [("plane", f"ratings:{k}_{'r' if k == 'pearson' else 'rho'}", "all", v)
             for k, v in PLANE_CORRELATION.items()]
    for ref in CR5.itertuples():
        rows += [("cr5", ref.measure, "0", ref.mean_0), ("cr5", ref.measure, "1", ref.mean_1),
                 ("cr5", f"{ref.measure}:change_pct", "0->1", float(ref.change_pct))]
    rows += [("cr5", f"ratings:{k}_{'r' if k == 'pearson' else 'rho'}", "all", v)
             for k, v in CR5_CORRELATION.items()]
    return pd.DataFrame(rows, columns=["study", "measure", "lam", "paper"])
