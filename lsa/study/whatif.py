"""Notebook 07's live what-if studies: sliders re-run a whole SYNTHETIC study, 2D or CR5.

Each slider release re-simulates every trial of the cohort on the compiled engine
(``lsa.sim.studies``: the 2D study's 20 simulated participants × 15 Phase-1 trials, or the
CR5 study's 15 × 10), reruns the paper's tests (§IV-B Friedman across three λ, §V-B
Wilcoxon across two) and redraws the results panels. Nothing here is the paper's data;
every figure says so.
"""

from __future__ import annotations

import io
import time
from dataclasses import dataclass

import ipywidgets as widgets
import numpy as np
import pandas as pd
import seaborn as sns
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba_array
from matplotlib.figure import Figure

from lsa.core.presets import PAPER_2D, PAPER_CR5, StudyPreset
from lsa.data.protocol import COHORT_SIZES
from lsa.sim.participants import ParticipantParams
from lsa.sim.studies import simulate_study
from lsa.sim.sweep import configure
from lsa.stats import analysis, figures
from lsa.study import validation

FONT = 12  # pt at the figure's 96 dpi: 16 px, legible on a laptop and from the back of a room


@dataclass(frozen=True)
class Study:
    """What a what-if app simulates and shows of one study: its protocol (``lsa.sim.studies``), preset,
    the four measures it panels (Phase 1 where the protocol has phases) and the range of its λ sliders."""

    name: str  # "plane" or "cr5"
    preset: StudyPreset
    measures: tuple[str, ...]
    lam_max: float
    lam_step: float
    title: str

    def labels(self) -> dict[str, str]:
        unit = analysis.REPORT_SCALE[self.preset.length_unit][0]  # add_derived_measures' report unit
        return {"understanding_rate": "understanding rate", "prediction_accuracy": "prediction accuracy",
                "control_effort": f"control effort ({unit}, Eq. 14)", "duration": "task duration (s)",
                "intuitiveness": "intuitiveness (1-10)", "collaboration": "collaboration (1-10)"}


# The paper's λ ranges: 0/5/10 in 2D (sliders to 20), 0/1 on the CR5 (sliders to 5).
STUDIES = {"plane": Study("plane", PAPER_2D, ("understanding_rate", "prediction_accuracy", "control_effort",
                                             "duration"), 20.0, 0.5, "2D study, Phase 1"),
           "cr5": Study("cr5", PAPER_CR5, ("control_effort", "duration", "intuitiveness", "collaboration"), 5.0, 0.1,
                        "CR5 study")}


@dataclass(frozen=True)
class Knob:
    """One slider: what it sets, its range and how a slider value maps to the parameter."""

    name: str  # preset field, ParticipantParams field, or lam_<k> (the k-th condition's λ)
    label: str
    lo: float
    hi: float
    step: float
    scale: float = 1.0  # parameter = slider value × scale (degrees shown, radians used)


KNOBS = (
    Knob("beta_base", "β_base (Eq. 11)", 0.0, 1.0, 0.05),
    Knob("beta_min", "β_min (Eq. 11)", 0.0, 1.0, 0.05),
    Knob("b_thresh", "b_thresh (Eq. 12)", 0.0, 0.95, 0.05),
    Knob("observer_beta_r", "participant's β_r (1/px)", 0.25, 6.0, 0.25),
    Knob("release_confidence", "lets go at o ≥", 0.55, 0.99, 0.01),
    Knob("correct_confidence", "pushes back at o ≥", 0.55, 0.99, 0.01),
    Knob("reaction_delay", "reaction delay (s)", 0.0, 0.6, 0.05),
    Knob("direction_sd", "aiming noise (°)", 0.0, 20.0, 1.0, scale=float(np.pi / 180)),
)


def knobs(study: Study) -> tuple[Knob, ...]:
    """The sliders of ``study``: one λ per condition of its preset, then ``KNOBS``."""
    return tuple(Knob(f"lam_{k}", f"λ, condition {k + 1}", 0.0, study.lam_max, study.lam_step)
                 for k in range(len(study.preset.lambdas))) + KNOBS


def study_results(trials: pd.DataFrame, study: Study = STUDIES["plane"]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Per-participant means of the study's Phase-1 measures (long) and their tests: Friedman
    across three or more λ (§IV-B), Wilcoxon signed-rank across two (§V-B)."""
    phase1 = analysis.add_derived_measures(trials[trials.phase == 1])
    names = list(study.measures)
    conditions = phase1.lam.nunique()
    if conditions < 2:  # all conditions at one λ: nothing to compare
        return analysis.per_participant(phase1, names), pd.DataFrame(columns=["measure", "test", "p"])
    test = analysis.friedman_table if conditions > 2 else analysis.paired_table
    return analysis.per_participant(phase1, names), test(phase1, names)


def draw_results(fig: Figure, long: pd.DataFrame, tests: pd.DataFrame, study: Study = STUDIES["plane"],
                 bands: tuple[dict, str] | None = None) -> None:
    """The four results panels, redrawn into ``fig``: each participant's condition means
    (dots, joined per participant), the cohort mean (bar) and the test's p-value. ``bands``
    (``lsa.study.validation.bands``): the validated population's 90 % interval of a measure at a
    λ, drawn as a band beside that condition's dots, and its label.
    Lighter than ``lsa.stats.figures``' panels (one scatter per panel, no layout engine), to
    redraw well within a second."""
    fig.clear()
    conds = sorted(long.lam.unique())
    colours = to_rgba_array([figures.CONDITION_COLOURS.get(c, sns.color_palette("deep")[k])
                             for k, c in enumerate(conds)])
    people = sorted(long.participant.unique())
    jitter = np.random.default_rng(0).uniform(-0.12, 0.12, (len(people), len(conds)))  # same jitter every redraw
    omnibus = "friedman" if len(conds) > 2 else "wilcoxon"
    p_values = tests[tests.test == omnibus].set_index("measure").p
    labels = study.labels()
    axes = fig.subplots(2, 2).ravel()  # 2 × 2, not 1 × 4: each panel wide enough to read on a laptop
    for k, (ax, measure) in enumerate(zip(axes, study.measures, strict=True)):
        label = labels[measure]
        wide = long[long.measure == measure].pivot(index="participant", columns="lam", values="value")
        wide = wide.reindex(index=people, columns=conds).to_numpy()
        xs = np.arange(len(conds)) + jitter
        ax.add_collection(LineCollection(np.stack([xs, wide], axis=-1), colors="0.7", linewidths=0.5))
        ax.scatter(xs.ravel(), wide.ravel(), c=np.tile(colours, (len(people), 1)), s=30, edgecolor="k",
                   linewidth=0.3, zorder=2)
        means = np.nanmean(wide, axis=0)
        ax.hlines(means, np.arange(len(conds)) - 0.3, np.arange(len(conds)) + 0.3, colors="k", lw=2, zorder=3)
        shown = [(i, *bands[0][(measure, float(c))]) for i, c in enumerate(conds)
                 if bands is not None and (measure, float(c)) in bands[0]]
        if shown:
            i, lo, hi = np.array(shown).T
            ax.vlines(i + 0.38, lo, hi, colors="#6a4c93", lw=7, alpha=0.45, zorder=1, gid="validation-band")
        ax.set_xticks(range(len(conds)), [f"λ = {c:g}" for c in conds])
        ax.set_xlim(-0.5, len(conds) - 0.5)
        ax.set_ylabel(label, fontsize=FONT)
        ax.tick_params(labelsize=FONT)
        test = f"{omnibus.capitalize()} p = {p_values[measure]:.2g}" if measure in p_values else "one λ: no test"
        ax.set_title(f"({'abcd'[k]}) {test}", loc="left", fontsize=FONT, y=1.01)  # fixed y: no title layout pass
    n = len(people)
    fig.suptitle(figures.title(f"What if? {study.title}, {n} participants", synthetic=True), fontsize=FONT + 3)
    if bands is not None:
        fig.text(0.99, 0.005, f"purple {bands[1]}", ha="right", va="bottom", fontsize=FONT - 3, color="#6a4c93")
    fig.subplots_adjust(left=0.08, right=0.99, bottom=0.07, top=0.86, wspace=0.25, hspace=0.45)


class WhatIfApp:
    """Sliders → ``simulate_study`` → the paper's tests → panels, on every slider release.

    ``study`` is "plane" (§IV, three λ) or "cr5" (§V, two λ); ``preset`` defaults to the study's.
    ``timing`` holds the seconds the last update spent simulating, testing and drawing.
    Headless (nbval), set a slider's ``value`` in code: the same update runs.
    """

    def __init__(self, study: str = "plane", preset: StudyPreset | None = None,
                 params: ParticipantParams | None = None, *, participants: int | None = None, seed: int = 2026):
        if study not in STUDIES:
            raise ValueError(f"study must be one of {sorted(STUDIES)}, got {study!r}")
        self.study = STUDIES[study]
        self.preset, self.params = preset or self.study.preset, params or ParticipantParams()
        self.participants = COHORT_SIZES[study] if participants is None else participants
        self.seed = seed
        self.knobs = knobs(self.study)
        self.sliders = {k.name: widgets.FloatSlider(value=self._default(k), min=k.lo, max=k.hi, step=k.step,
                                                    description=k.label, continuous_update=False,
                                                    style={"description_width": "150px"},
                                                    layout=widgets.Layout(width="360px"))
                        for k in self.knobs}
        for name, slider in self.sliders.items():
            slider.add_class(f"lsa-whatif-{name}")
        self.reset_button = widgets.Button(description="back to defaults", icon="undo")
        self.reset_button.on_click(lambda _: self.reset())
        # full width under the sliders, never squeezed beside them; at most its own pixel size
        self.image = widgets.Image(format="png", layout=widgets.Layout(width="100%", max_width="960px"))
        self.image.add_class("lsa-whatif-figure")
        self.status = widgets.HTML()
        self.status.add_class("lsa-whatif-status")
        self.fig = Figure(figsize=(10, 6.25), dpi=96)  # 960 × 600 px, shown at that size
        self.timing: dict[str, float] = {}
        self.results: tuple[pd.DataFrame, pd.DataFrame] | None = None
        self.bands = validation.bands(study)  # None until `lsa validate` has written its table
        self._hold = False
        for slider in self.sliders.values():
            slider.observe(self._changed, "value")
        self.update()

    def _default(self, knob: Knob) -> float:
        if knob.name.startswith("lam_"):
            return float(self.preset.lambdas[int(knob.name[4:])])
        source = self.preset if hasattr(self.preset, knob.name) else self.params
        return float(getattr(source, knob.name)) / knob.scale

    def settings(self) -> tuple[StudyPreset, ParticipantParams]:
        """The preset and participant parameters the sliders describe."""
        values = {k.name: self.sliders[k.name].value * k.scale for k in self.knobs}
        values["lambdas"] = tuple(values.pop(f"lam_{i}") for i in range(len(self.preset.lambdas)))
        return configure(values, self.preset, self.params)

    def reset(self) -> None:
        """All sliders back to the preset's and the participant model's defaults, one update."""
        self._hold = True
        try:
            for k in self.knobs:
                self.sliders[k.name].value = self._default(k)
        finally:
            self._hold = False
        self.update()

    def _changed(self, _change) -> None:
        if not self._hold:
            self.update()

    def update(self) -> None:
        """Re-simulate the study at the sliders' settings and redraw; a bad setting is reported, not drawn."""
        start = time.perf_counter()
        try:
            preset, params = self.settings()
            trials = simulate_study(self.study.name, preset, participants=self.participants, seed=self.seed,
                                    params=params, phases=(1,)).trials
        except ValueError as err:
            self.status.value = f"<b>Not simulated:</b> {err}"
            return
        simulated = time.perf_counter()
        self.results = study_results(trials, self.study)
        tested = time.perf_counter()
        draw_results(self.fig, *self.results, self.study, self.bands)
        buffer = io.BytesIO()
        self.fig.savefig(buffer, format="png")
        self.image.value = buffer.getvalue()
        done = time.perf_counter()
        self.timing = {"simulate": simulated - start, "test": tested - simulated, "draw": done - tested,
                       "total": done - start}
        self.status.value = (f"{len(trials)} synthetic trials re-simulated in {self.timing['simulate']:.2f} s, "
                             f"tested in {self.timing['test']:.2f} s, drawn in {self.timing['draw']:.2f} s "
                             f"(total {self.timing['total']:.2f} s)"
                             + ("" if self.bands is not None else "; no validation band: `lsa validate` has not "
                                "written data/processed/" + validation.TABLE))

    def widget(self) -> widgets.Widget:
        controls = widgets.GridBox([*self.sliders.values(), self.reset_button],
                                   layout=widgets.Layout(grid_template_columns="repeat(auto-fill, 370px)"))
        app = widgets.VBox([controls, self.status, self.image])
        app.add_class(f"lsa-whatif-{self.study.name}")  # two apps in one notebook: a browser test tells them apart
        return app


def sweep_figure(table: pd.DataFrame, chosen: float):
    """Clarity, effort and duration against λ (mean ± SD over the sweep's seeds), ``chosen`` marked."""
    import matplotlib.pyplot as plt

    stats = table.select_dtypes("number").groupby("lam").agg(["mean", "std"])
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.4), constrained_layout=True)
    panels = [(("understanding_rate", "understanding rate"), ("prediction_accuracy", "prediction accuracy")),
              (("control_effort", "control effort (px/s, Eq. 14)"),), (("duration", "task duration (s)"),)]
    for k, (ax, panel) in enumerate(zip(axes, panels, strict=True)):
        for measure, label in panel:
            ax.errorbar(stats.index, stats[measure]["mean"], yerr=stats[measure]["std"].fillna(0), marker="o",
                        ms=4, capsize=2, label=label)
        ax.axvline(chosen, color="k", ls="--", lw=0.8)
        ax.set(xlabel="λ (every trial of the cohort)", ylabel=panel[0][1] if len(panel) == 1 else "rate")
        ax.set_title(f"({'abc'[k]})", loc="left", fontsize=10)
        if len(panel) > 1:
            ax.legend(fontsize=8, loc="lower right")
    n = int(table.n_participants.iloc[0])
    seeds = table.seed.nunique()
    fig.suptitle(figures.title(f"λ sweep: {seeds} cohorts of {n} per λ; dashed: tuned λ = {chosen:g}", True),
                 fontsize=11)
    return fig
