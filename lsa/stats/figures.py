"""The paper's figures from logged trials (matplotlib/seaborn), with stable bytes.

``save`` writes PNG and PDF without timestamps or version strings, so a rerun
with the locked environment rewrites identical files. Figures drawn from
synthetic cohorts must say so: pass ``synthetic=True`` and the title and file
name carry the label. Figures of a collected dataset (``lsa.collect``) pass its name
as ``dataset``, which the title and file name carry in the same way.
"""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg") if not matplotlib.get_backend().lower().startswith(("module://", "inline")) else None
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
import seaborn as sns  # noqa: E402

from lsa.core.authority import Authority  # noqa: E402
from lsa.stats.analysis import add_derived_measures, per_participant  # noqa: E402

# The paper's colours: Standard SA red, legible teal (medium legibility between them).
CONDITION_COLOURS = {0.0: "#d1495b", 5.0: "#edae49", 10.0: "#00798c", 1.0: "#00798c"}
CONDITION_NAMES = {"cr5": {0.0: "Standard SA", 1.0: "Legible SA"},
                   "plane": {0.0: "Standard SA", 5.0: "Medium", 10.0: "High"}}
SYNTHETIC_TAG = "SYNTHETIC (simulated participants)"


def style() -> None:
    sns.set_theme(context="paper", style="whitegrid", font_scale=1.0)
    plt.rcParams.update({"figure.dpi": 110, "savefig.dpi": 150, "svg.hashsalt": "lsa",
                         "pdf.fonttype": 42})


def save(fig, name: str, folder="figures", *, synthetic: bool = False, dataset: str | None = None) -> list[Path]:
    """Write ``name``.png and .pdf into ``folder`` with deterministic bytes."""
    if dataset:
        name = f"{name}_{re.sub(r'[^A-Za-z0-9._-]+', '-', dataset)}"
    if synthetic and "synthetic" not in name:
        name = f"{name}_synthetic"
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{name}.png", folder / f"{name}.pdf"]
    fig.savefig(paths[0], metadata={"Software": None}, bbox_inches="tight")
    fig.savefig(paths[1], metadata={"CreationDate": None, "Producer": None, "Creator": None},
                bbox_inches="tight")
    return paths


def title(text: str, synthetic: bool, dataset: str | None = None) -> str:
    lines = [text, f"dataset: {dataset}" if dataset else "", SYNTHETIC_TAG if synthetic else ""]
    return "\n".join(line for line in lines if line)


def stars(p: float) -> str:
    """The paper's significance marks: * p < .05, ** p < .01, *** p < .001."""
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else "n.s."


def beta_heatmap(authority: Authority, d_workspace: float, ax=None, n: int = 201):
    """β(b, d) of Eq. 11 over confidence b ∈ [0, 1] and distance d ∈ [0, d_workspace]
    (the paper's `fig:beta_heatmap`). Warm = user authority, cool = robot."""
    ax = ax or plt.subplots(figsize=(5.2, 3.8))[1]
    b = np.linspace(0, 1, n)
    d = np.linspace(0, d_workspace, n)
    beta = authority.beta(b[None, :], d[:, None])
    mesh = ax.pcolormesh(b, d / d_workspace, beta, cmap="coolwarm", shading="auto",
                         vmin=authority.beta_min, vmax=authority.beta_base, rasterized=True)
    ax.contour(b, d / d_workspace, beta, levels=np.linspace(authority.beta_min, authority.beta_base, 5)[1:-1],
               colors="k", linewidths=0.6, alpha=0.6)
    for y in (authority.d_min, authority.d_max):
        ax.axhline(y / d_workspace, color="k", ls=":", lw=0.8)
    ax.axvline(authority.b_thresh, color="k", ls="--", lw=0.8)
    ax.set_xlabel(r"confidence $b^t(\theta^*)$")
    ax.set_ylabel(r"distance to goal $d^t / d_{\mathrm{workspace}}$")
    ax.figure.colorbar(mesh, ax=ax, label=r"user authority $\beta^t$")
    ax.set_title(rf"$\beta$ (Eq. 11): $b_{{thresh}}$={authority.b_thresh:g}, "
                 rf"$d_{{min}}$={authority.d_min / d_workspace:g}, $d_{{max}}$={authority.d_max / d_workspace:g} "
                 r"$\times d_{workspace}$", fontsize=9)
    return ax.figure


def _condition_panel(ax, long: pd.DataFrame, measure: str, study: str, label: str, tests: pd.DataFrame):
    sub = long[long.measure == measure]
    conds = sorted(sub.lam.unique())
    palette = [CONDITION_COLOURS[c] for c in conds]
    names = [CONDITION_NAMES[study][c] for c in conds]
    sns.boxplot(data=sub, x="lam", y="value", hue="lam", palette=palette, ax=ax, width=0.5,
                showfliers=False, legend=False, boxprops={"alpha": 0.55})
    rng = np.random.default_rng(0)  # seeded jitter: same figure bytes on every run
    jitter = {pid: rng.uniform(-0.12, 0.12, len(conds)) for pid in sorted(sub.participant.unique())}
    for pid, g in sub.groupby("participant"):
        xs = np.arange(len(conds)) + jitter[pid]
        ys = g.set_index("lam").value.reindex(conds).to_numpy()
        ax.plot(xs, ys, color="0.6", lw=0.5, alpha=0.5, zorder=1)
        ax.scatter(xs, ys, c=palette, s=16, edgecolor="k", linewidth=0.4, zorder=2)
    ax.set_xticks(range(len(conds)), names)
    ax.set_xlabel("")
    ax.set_ylabel(label)
    _annotate(ax, tests[tests.measure == measure], conds, sub.value.max(), sub.value.min())


def _annotate(ax, rows: pd.DataFrame, conds, top: float, bottom: float):
    step = 0.09 * (top - bottom if top > bottom else 1.0)
    level = top + step
    pairs = rows[rows.test == "wilcoxon"]
    for _, row in pairs.iterrows():
        if "contrast" in row and isinstance(row.get("contrast"), str):
            a, b = (float(x) for x in row.contrast.split(" vs "))
            p = row.p_corr
        else:
            a, b, p = conds[0], conds[-1], row.p
        i, j = conds.index(a), conds.index(b)
        ax.plot([i, i, j, j], [level - step / 3, level, level, level - step / 3], color="k", lw=0.8)
        ax.text((i + j) / 2, level, stars(p), ha="center", va="bottom", fontsize=9)
        level += step * 1.1
    ax.set_ylim(top=level + step * 0.3)


def _correlation_panel(ax, trials: pd.DataFrame, study: str, tests: pd.DataFrame):
    rng = np.random.default_rng(0)  # jitter only separates equal integer ratings
    for lam, g in trials.groupby("lam"):
        jit = rng.uniform(-0.15, 0.15, (2, len(g)))
        ax.scatter(g.intuitiveness + jit[0], g.collaboration + jit[1], s=14, alpha=0.7,
                   color=CONDITION_COLOURS[lam], label=CONDITION_NAMES[study][lam], edgecolor="none")
    x = trials.intuitiveness.astype(float)
    slope, icpt = np.polyfit(x, trials.collaboration.astype(float), 1)
    xs = np.array([1, 10])
    ax.plot(xs, icpt + slope * xs, color="k", lw=1)
    corr = tests[tests.measure == "rating_correlation"].set_index("test")
    ax.text(0.04, 0.96, f"Pearson r = {corr.loc['pearson', 'statistic']:.3f}\n"
                        f"Spearman ρ = {corr.loc['spearman', 'statistic']:.3f}",
            transform=ax.transAxes, va="top", fontsize=8)
    ax.set(xlabel="intuitiveness", ylabel="collaboration", xlim=(0.5, 10.5), ylim=(0.5, 10.5))
    ax.legend(loc="lower right", fontsize=7)


def cr5_results(trials: pd.DataFrame, tests: pd.DataFrame, synthetic: bool = False, dataset: str | None = None):
    """`fig:robot_results`: (a) intuitiveness (b) collaboration (c) correlation
    (d) control effort (e) duration, per-participant means with Wilcoxon stars."""
    t = add_derived_measures(trials)
    long = per_participant(t, ["intuitiveness", "collaboration", "control_effort", "duration"])
    fig, axes = plt.subplots(1, 5, figsize=(15, 3.4), constrained_layout=True)
    panels = [("intuitiveness", "intuitiveness (1-10)"), ("collaboration", "collaboration (1-10)"),
              None, ("control_effort", "control effort (mm/s, Eq. 14)"), ("duration", "task duration (s)")]
    for k, (ax, panel) in enumerate(zip(axes, panels, strict=True)):
        if panel is None:
            _correlation_panel(ax, t, "cr5", tests)
        else:
            _condition_panel(ax, long, panel[0], "cr5", panel[1], tests)
        ax.set_title(f"({'abcde'[k]})", loc="left", fontsize=10)
    fig.suptitle(title("CR5 study results (λ ∈ {0, 1})", synthetic, dataset), fontsize=11)
    return fig


def plane_results(trials: pd.DataFrame, tests: pd.DataFrame, synthetic: bool = False, dataset: str | None = None):
    """`fig:compact_results`: (a) understanding rate (b) prediction accuracy
    (c) rating correlation (Phase 2) (d) control effort (Phase 1)."""
    t = add_derived_measures(trials)
    phase1, phase2 = t[t.phase == 1], t[t.phase == 2]
    long = per_participant(phase1, ["understanding_rate", "prediction_accuracy", "control_effort"])
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.4), constrained_layout=True)
    _condition_panel(axes[0], long, "understanding_rate", "plane", "understanding rate", tests)
    _condition_panel(axes[1], long, "prediction_accuracy", "plane", "prediction accuracy", tests)
    _correlation_panel(axes[2], phase2, "plane", tests)
    _condition_panel(axes[3], long, "control_effort", "plane", "control effort (px/s, Eq. 14)", tests)
    for k, ax in enumerate(axes):
        ax.set_title(f"({'abcd'[k]})", loc="left", fontsize=10)
    fig.suptitle(title("2D study results (λ ∈ {0, 5, 10})", synthetic, dataset), fontsize=11)
    return fig


def trajectories(frames: pd.DataFrame, trials: pd.DataFrame, goals, participant: str, study: str,
                 axes=("x", "y"), goal_radius: float | None = None, ax=None, synthetic: bool = False,
                 scale: float = 1.0, unit: str = "", screen: bool = False, start=None, dataset: str | None = None):
    """Example trajectories of one participant across conditions, on the study's goals.
    ``screen=True`` draws y downward, as the 2D study's participants saw it."""
    ax = ax or plt.subplots(figsize=(6, 4.2))[1]
    mine = trials[(trials.participant == participant) & (trials.phase == 1)]
    seen = set()
    for _, tr in mine.sort_values("trial").iterrows():
        f = frames[(frames.participant == participant) & (frames.trial == tr.trial)]
        lam = float(tr.lam)
        label = CONDITION_NAMES[study][lam] if lam not in seen else None
        seen.add(lam)
        ax.plot(f[f"s_{axes[0]}"] * scale, f[f"s_{axes[1]}"] * scale, color=CONDITION_COLOURS[lam], lw=1.1,
                alpha=0.85, label=label)
    idx = ["xyz".index(a) for a in axes]
    for i, g in enumerate(np.asarray(goals, dtype=float)):
        ax.scatter(g[idx[0]] * scale, g[idx[1]] * scale, marker="s", s=60, color="k", zorder=3)
        ax.annotate(f"Goal {i}", (g[idx[0]] * scale, g[idx[1]] * scale), textcoords="offset points",
                    xytext=(6, 6 if i == 0 else -12), fontsize=8)
        if goal_radius:
            ax.add_patch(plt.Circle((g[idx[0]] * scale, g[idx[1]] * scale), goal_radius * scale,
                                    fill=False, ls=":", color="k"))
    if start is not None:
        ax.plot(start[idx[0]] * scale, start[idx[1]] * scale, "ko", ms=5)
        ax.annotate("start", (start[idx[0]] * scale, start[idx[1]] * scale), textcoords="offset points",
                    xytext=(-8, 8), fontsize=8)
    ax.set_xlabel(f"{axes[0]} {unit}".strip())
    ax.set_ylabel(f"{axes[1]} {unit}{' (down)' if screen else ''}".strip())
    ax.set_aspect("equal", adjustable="datalim")
    if screen:
        ax.invert_yaxis()
    ax.legend(fontsize=7, loc="best")
    ax.set_title(title(f"{participant}: example trajectories", synthetic, dataset), fontsize=9)
    return ax.figure
