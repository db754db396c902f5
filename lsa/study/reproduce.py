"""Rerun every notebook, regenerate figures and tables, say where they are (``lsa reproduce``, ``make reproduce``).

Each notebook in ``notebooks/`` is executed with nbconvert into
``build/notebooks/`` (the committed notebooks stay untouched). Figures land
in ``figures/`` (PNG and PDF, identical bytes on rerun) and tables in
``data/processed/``; ``data/processed/summary.md`` sets the kit's numbers
beside the paper's. Notebooks whose inputs are missing (the published CR5
logs) are skipped and listed at the end with the command that fetches them.
"""

from __future__ import annotations

import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

import nbformat
import pandas as pd
from nbconvert.preprocessors import ExecutePreprocessor

from lsa.data import paperdata, paths
from lsa.stats import analysis, reported
from lsa.study import synthetic
from lsa.study.notebooks import invalid, local_kernel

BUILD = paths.ROOT / "build" / "notebooks"
# The order they start in, longest first, as make reproduce timed them on a fresh clone of 6159140 (2-core EPYC,
# idle): 10 231 s, 11 188 s, 08 177 s, 09 150 s, 07 74 s; the rest under 20 s each
LONGEST_FIRST = ("10-learning-from-logs.ipynb", "11-open-questions.ipynb", "08-simulated-participants.ipynb",
                 "09-paper-and-code.ipynb", "07-what-if.ipynb")
# What each notebook reads that may be absent, and how to get it.
NEEDS = {name: ("the authors' published CR5 logs", paperdata.default_data_dir, "make fetch-paper-data")
         for name in ("06-cr5-analysis.ipynb", "08-simulated-participants.ipynb", "09-paper-and-code.ipynb",
                      "10-learning-from-logs.ipynb")}


def run_notebook(path: Path) -> float:
    nb = nbformat.read(path, as_version=4)
    start = time.perf_counter()
    with local_kernel() as km:  # Unix sockets: no "running over TCP without encryption" per notebook
        ExecutePreprocessor(timeout=1800, kernel_name="python3").preprocess(
            nb, {"metadata": {"path": str(path.parent)}}, km=km)
    why = invalid(nb)
    if why:  # the book refuses an invalid notebook: say which, here
        raise ValueError(f"{path}: the executed notebook is not valid: {why[0]}")
    BUILD.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, BUILD / path.name)
    return time.perf_counter() - start


def cr5_summary(tests: pd.DataFrame) -> list[str]:
    lines = ["## CR5 study (§V-B), from the authors' published logs", "",
             "| measure | paper λ=0 | kit λ=0 | paper λ=1 | kit λ=1 | paper W, p | kit W, p (method) |",
             "|---|---|---|---|---|---|---|"]
    kit = tests[tests.test == "wilcoxon"].set_index("measure")
    for _, ref in reported.CR5.iterrows():
        row = kit.loc[ref.measure]
        p = "< 0.001" if row.p < 0.001 else f"{row.p:.3f}"
        lines.append(f"| {ref.measure} | {ref.mean_0:.2f} ± {ref.sd_0:.2f} | {row.mean_0:.2f} ± {row.sd_0:.2f} | "
                     f"{ref.mean_1:.2f} ± {ref.sd_1:.2f} | {row.mean_1:.2f} ± {row.sd_1:.2f} | "
                     f"W = {ref.statistic:.2f}, p {'' if ref.p.startswith('<') else '= '}{ref.p} | "
                     f"W = {row.statistic:.2f}, p {'' if p.startswith('<') else '= '}{p} ({row.p_method}) |")
    cor = tests[tests.measure == "rating_correlation"].set_index("test").statistic
    lines += ["", f"Rating correlation over all trials: paper r = {reported.CR5_CORRELATION['pearson']:.3f}, "
                  f"ρ = {reported.CR5_CORRELATION['spearman']:.3f}; kit r = {cor['pearson']:.3f}, "
                  f"ρ = {cor['spearman']:.3f}.", ""]
    return lines


def replay_summary() -> list[str]:
    """The published frames through AUTHORS_CR5 and PAPER_CR5 (tables written by notebook 09)."""
    lines = []
    for preset in ("authors_cr5", "paper_cr5"):
        path = paths.tables_dir() / f"cr5_replay_{preset}.csv"
        if path.exists():
            table = pd.read_csv(path)
            worst = table[["belief_err", "beta_err", "a_r_err", "action_err"]].max()
            lines.append(f"| {preset} | {len(table)} | {int(table.frames.sum())} | {worst.belief_err:.3g} | "
                         f"{worst.beta_err:.3g} | {worst.a_r_err:.3g} | {worst.action_err:.3g} |")
    if not lines:
        return []
    return ["## The published CR5 frames replayed through a preset (notebook 09)", "",
            "| preset | trials | frames | belief | β | robot action (mm/s) | combined action (mm/s) |",
            "|---|---|---|---|---|---|---|", *lines, ""]


def synthetic_summary(name: str, title: str) -> list[str]:
    path = paths.tables_dir() / f"{name}_tests_synthetic.csv"
    if not path.exists():
        return []
    table = pd.read_csv(path)
    lines = [f"## {title}: SYNTHETIC cohort (simulated participants, not the paper's data)", "",
             "| measure | test | contrast | means per condition | statistic | p | p_corr | n |",
             "|---|---|---|---|---|---|---|---|"]
    mean_cols = [c for c in table.columns if c.startswith("mean_")]
    for _, r in table.iterrows():
        contrast = r.get("contrast") if isinstance(r.get("contrast"), str) else ""
        p_corr = f"{r.p_corr:.4f}" if "p_corr" in r and pd.notna(r.get("p_corr")) else ""
        means = " / ".join(f"{r[c]:.3g}" for c in mean_cols if pd.notna(r[c])) if r.test != "wilcoxon" else ""
        lines.append(f"| {r.measure} | {r.test} | {contrast} | {means} | {r.statistic:.3f} | {r.p:.4g} | {p_corr} "
                     f"| {r.n:.0f} |")
    if table.measure.isin(list(analysis.PREDICTION_RULES)).any():
        lines += ["", "Prediction accuracy is scored two ways: "
                  + "; ".join(f"`{c}` against {why}" for c, (_, why) in analysis.PREDICTION_RULES.items())
                  + ". The paper reports one number; the authors' script computed the second."]
    return lines + [""]


def fitted_summary() -> list[str]:
    """The untuned cohorts of the participant fitted to the CR5 logs (notebook 08), beside the paper's numbers."""
    path = paths.tables_dir() / "fitted_cohorts_synthetic.csv"
    if not path.exists():
        return []
    table = pd.read_csv(path)
    lines = ["## Participant fitted to the CR5 logs: SYNTHETIC cohorts, untuned (notebooks 08, 10)", "",
             "| study | preset | measure | λ | synthetic | paper | change (synthetic) | change (paper) |",
             "|---|---|---|---|---|---|---|---|"]
    for r in table.itertuples():
        show = lambda v, f: "" if pd.isna(v) else format(v, f)  # noqa: E731
        lines.append(f"| {r.study} | {r.preset} | {r.measure} | {r.lam:g} | {r.synthetic:.3g} | {show(r.paper, '.3g')} | "
                     f"{show(r.synthetic_change_pct, '+.0f')} % | {show(r.paper_change_pct, '+.0f')} % |")
    return lines + ["", "Why they differ: notebook 08, section \"A participant fitted to the real CR5 participants\".", ""]


def validation_summary() -> list[str]:
    """Every paper number against the validated population's 90 % interval (``lsa validate``'s table; notebook 08)."""
    from lsa.study import validation

    if not validation.table_path().exists():
        return []
    t = pd.read_csv(validation.table_path(), dtype={"lam": str})
    held = t[t.role == "held-out"]
    lines = ["## Simulated participants validated: SYNTHETIC 90 % intervals against the paper (`lsa validate`, "
             "notebook 08)", "", f"Calibration: {t.calibration.iloc[0]}. Held-out numbers inside their interval: "
             f"{int(held.inside.sum())} of {len(held)}.", "",
             "| study | measure | λ | paper | synthetic median | 90 % interval | role | inside |",
             "|---|---|---|---|---|---|---|---|"]
    lines += [f"| {r.study} | {r.measure} | {r.lam} | {r.paper:.3g} | {r.sim_median:.3g} | {r.sim_lo:.3g} to "
              f"{r.sim_hi:.3g} | {r.role} | {'yes' if r.inside else 'no'} |" for r in t.itertuples()]
    return lines + [""]


def simulate_cohorts() -> None:
    """The synthetic cohorts the notebooks read, simulated only if missing."""
    for name in synthetic.designs():
        done = synthetic.generate(name)
        print(f"synthetic {name} cohort: {'simulated ' + str(len(done)) if done else 'already there'}", flush=True)


def run(jobs: int) -> int:
    """Execute every notebook whose inputs are there, ``jobs`` at a time, then write ``summary.md``."""
    notebooks = sorted((paths.ROOT / "notebooks").glob("*.ipynb"))
    missing = []
    runnable = []
    for nb in notebooks:
        need = NEEDS.get(nb.name)
        if need and need[1]() is None:
            missing.append(f"{nb.name}: needs {need[0]}; run `{need[2]}`")
            print(f"skip {nb.name} (needs {need[0]})", flush=True)
        else:
            runnable.append(nb)
    # Each notebook runs in its own kernel and writes only its own figures and tables, so they may run side by
    # side; the longest start first, so that the cores finish together.
    runnable.sort(key=lambda nb: LONGEST_FIRST.index(nb.name) if nb.name in LONGEST_FIRST else len(LONGEST_FIRST))
    start = time.perf_counter()
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        running = {pool.submit(run_notebook, nb): nb for nb in runnable}
        print(f"run  {len(runnable)} notebooks, {jobs} at a time ...", flush=True)
        for done in as_completed(running):
            print(f"     {running[done].name}: {done.result():.1f} s", flush=True)
    print(f"notebooks: {time.perf_counter() - start:.0f} s", flush=True)
    summary = ["# Reproduced results", "",
               "Regenerated by `make reproduce`; every number comes from logged trials through `lsa.stats.analysis`.", ""]
    cr5 = paths.tables_dir() / "cr5_tests.csv"
    if cr5.exists() and not any(m.startswith("06-") for m in missing):
        summary += cr5_summary(pd.read_csv(cr5))
    if not any(m.startswith("09-") for m in missing):
        summary += replay_summary()
    summary += synthetic_summary("plane", "2D study (§IV-B)")
    summary += synthetic_summary("cr5", "CR5 study (§V-B)")
    summary += fitted_summary()
    summary += validation_summary()
    if missing:
        summary += ["## Not reproduced", ""] + [f"- {m}" for m in missing] + [""]
    out = paths.tables_dir() / "summary.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(summary))
    figures = sorted(p.name for p in paths.figures_dir().glob("*.png"))
    print(f"\nexecuted notebooks: {BUILD}")
    print(f"figures ({len(figures)}): {paths.figures_dir()}  [{', '.join(figures)}]")
    print(f"tables and summary: {paths.tables_dir()}  (summary.md)")
    if missing:
        print("\nCould not reproduce:")
        for m in missing:
            print(f"  - {m}")
    return 0

