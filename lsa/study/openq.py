"""Figures and the live trial viewer of notebook 11 (what the paper left open). SYNTHETIC.

``TrialViewer``: pick a scenario, a method and λ; one representative trial (simulated
participant S01, trial 1) is run again on every change and redrawn: its path over the
table and the beliefs over time. Headless (nbval), set a control's ``value`` in code and
the same update runs. ``family_figure`` draws a family's suite table.
"""

from __future__ import annotations

import io
import time

import ipywidgets as widgets
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from lsa.sim import baselines, scenarios, suite
from lsa.stats import figures

METHOD_COLOURS = {"paper": "#00798c", "blend-fixed": "#edae49", "blend-linear": "#d1495b", "hindsight": "#66a182",
                  "display": "#2e4057"}


def representative_trial(scenario, method: str, lam: float, *, seed: int = 2026, participant=suite.default_participant):
    """Trial 1 of participant S01 in the suite's seeding, with its frames."""
    goal = suite.trial_goal(scenario, seed, 0, 1)
    return suite.engine_trial(scenario, method, lam, participant(seed * 1000 + 500), trial=1, goal=goal) | {"goal": goal}


def draw_trial(fig: Figure, scenario, method: str, lam: float, out: dict) -> None:
    """Path over the table (x, y; 3D: seen from above) and the robot's belief in the true goal
    (and the decoy) with the outside observer's 80 % mark, for one trial."""
    fig.clear()
    ax, bx = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.2, 1]})
    preset, frames, goal = scenario.preset, out["frames"], out["goal"]
    goals = preset.goals_array()
    lo, hi = preset.workspace_lo, preset.workspace_hi
    ax.add_patch(_box(lo, hi))
    for g, p in enumerate(goals):
        colour = "#00798c" if g == goal else ("#d1495b" if scenario.switch and g == scenario.switch.decoy else "0.6")
        ax.add_patch(_circle(p[:2], preset.goal_radius, colour))
    ax.plot(frames.s_x, frames.s_y, color=METHOD_COLOURS[method], lw=1.5)
    ax.plot(*preset.start_array()[:2], "ko", ms=4)
    if scenario.switch is not None and not np.isnan(out["t_switch"]):
        k = int(round(out["t_switch"] / preset.dt))
        ax.plot(frames.s_x.iloc[k], frames.s_y.iloc[k], "kx", ms=8, label="switch")
        ax.legend(loc="lower left", fontsize=7)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(hi[1], lo[1]) if preset.dim == 2 else ax.set_ylim(lo[1], hi[1])  # 2D: screen y grows downward
    ax.set_aspect("equal")
    ax.set_title(f"{scenario.name}: path", loc="left", fontsize=9)
    bx.plot(frames.t, frames[f"belief_{goal}"], color="#00798c", label="robot b(true goal)")
    if scenario.switch is not None:
        bx.plot(frames.t, frames[f"belief_{scenario.switch.decoy}"], color="#d1495b", label="robot b(decoy)")
    for name, colour in (("t_theta_right", "#00798c"), ("t_observer_80", "0.3")):
        if not np.isnan(out[name]):
            bx.axvline(out[name], color=colour, ls=":", lw=1)
    bx.set_ylim(0, 1)
    bx.set_xlabel("time (s)")
    bx.set_title(f"{method}, λ = {lam:g}\nθ* right for good at {out['t_theta_right']:.1f} s (dotted), "
                 f"observer 80 % at {out['t_observer_80']:.1f} s (grey)", loc="left", fontsize=8)
    bx.legend(loc="lower right", fontsize=7)
    fig.suptitle(figures.title("One representative trial", synthetic=True), fontsize=10)
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.14, top=0.76, wspace=0.25)


def _box(lo, hi):
    from matplotlib.patches import Rectangle

    return Rectangle(lo[:2], hi[0] - lo[0], hi[1] - lo[1], fill=False, lw=0.8, color="0.4")


def _circle(centre, radius, colour):
    from matplotlib.patches import Circle

    return Circle(centre, radius, color=colour, alpha=0.35)


class TrialViewer:
    """Scenario, method and λ controls → one representative trial → its figure, on every change.

    ``timing`` holds the seconds of the last update; ``last`` its measures.
    """

    def __init__(self, catalogue: dict | None = None, *, seed: int = 2026):
        self.catalogue = catalogue or scenarios.catalogue(2)
        self.seed = seed
        first = next(iter(self.catalogue))
        self.scenario = widgets.Dropdown(options=list(self.catalogue), value=first, description="scenario")
        self.method = widgets.Dropdown(options=list(baselines.METHODS), value="paper", description="method")
        self.lam = widgets.FloatSlider(value=5.0, min=0.0, max=20.0, step=0.5, description="λ",
                                       continuous_update=False)
        for name, control in (("scenario", self.scenario), ("method", self.method), ("lam", self.lam)):
            control.add_class(f"lsa-open-{name}")
            control.observe(lambda _change: self.update(), "value")
        self.image = widgets.Image(format="png", layout=widgets.Layout(width="100%"))
        self.image.add_class("lsa-open-figure")
        self.status = widgets.HTML()
        self.status.add_class("lsa-open-status")
        self.fig = Figure(figsize=(11, 4.2), dpi=80)
        self.timing: dict[str, float] = {}
        self.last: dict = {}
        self.update()

    def update(self) -> None:
        start = time.perf_counter()
        scenario = self.catalogue[self.scenario.value]
        method, lam = self.method.value, float(self.lam.value)
        out = representative_trial(scenario, method, lam, seed=self.seed)
        simulated = time.perf_counter()
        draw_trial(self.fig, scenario, method, lam, out)
        buffer = io.BytesIO()
        self.fig.savefig(buffer, format="png")
        self.image.value = buffer.getvalue()
        done = time.perf_counter()
        self.last = {k: v for k, v in out.items() if k != "frames"}
        self.timing = {"simulate": simulated - start, "draw": done - simulated}
        lam_note = "" if baselines.make(method, scenario.preset, lam).uses_lambda else " (λ unused by this method)"
        self.status.value = (f"SYNTHETIC · {scenario.about}{lam_note} · simulated in {self.timing['simulate']:.2f} s, "
                             f"drawn in {self.timing['draw']:.2f} s")

    def widget(self) -> widgets.Widget:
        return widgets.VBox([widgets.HBox([self.scenario, self.method, self.lam]), self.image, self.status])


def family_figure(summary: pd.DataFrame, x: str, measures: dict, title: str):
    """One panel per measure: each method (at each λ it takes) against ``x`` (a summary column)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(measures), figsize=(3.6 * len(measures), 3.2), constrained_layout=True)
    styles = {0.0: ":", 5.0: "-", 10.0: "--"}
    for ax, (measure, label) in zip(np.atleast_1d(axes), measures.items(), strict=True):
        for (method, lam), part in summary.groupby(["method", "lam"], sort=False):
            part = part.sort_values(x)
            ax.plot(part[x], part[measure], styles.get(lam, "-."), marker="o", ms=3, color=METHOD_COLOURS[method],
                    label=f"{method} λ={lam:g}")
        ax.set_xlabel(x)
        ax.set_title(label, loc="left", fontsize=9)
    np.atleast_1d(axes)[-1].legend(fontsize=6, loc="best", ncol=2)
    fig.suptitle(figures.title(title, synthetic=True), fontsize=10)
    return fig
