"""The engine's twin of lsa.sim.behaviour.BehaviourParticipant against the per-step kit (``lsa.sim.suite.run_trial``),
frame by frame, on the paper's presets; each row with its own BehaviourParams. Every trial is SYNTHETIC."""

from dataclasses import replace

import numpy as np
import pytest

import lsa
from lsa.data.logs import frame_columns
from lsa.sim import baselines, engine, suite
from lsa.sim.behaviour import POOLED_CR5, BehaviourParticipant
from lsa.sim.participants import MODES, SimulatedParticipant
from lsa.sim.scenarios import Scenario

VARIANTS = ("hazard-axis", "hazard-aim", "threshold-axis")


def _people(variant):
    """Three participants of ``variant``, each with its own parameters (a cohort's people differ)."""
    onoff, pattern = variant.split("-")
    base = replace(POOLED_CR5, onoff=onoff, pattern=pattern, direction_sd=0.3)
    own = [base, replace(base, axis_keep=0.6, release_hazard=(-2.5, 0.5, 0.2), release_centre=0.5),
           replace(base, press_hazard=(-2.0, 1.0, 0.5), axis_full=(0.9, 0.1, 0.5), noise_time=0.3,
                   release_width=0.2, frame_time=0.05)]  # its hazards and κ at the preset's step
    return [BehaviourParticipant(seed=70 + i, behaviour=b) for i, b in enumerate(own)]


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("preset", [lsa.PAPER_2D, lsa.PAPER_CR5], ids=lambda p: p.name)
def test_behaviour_trials_match_run_trial_frame_by_frame(preset, variant):
    scenario = Scenario(preset.name, "paper", preset, "the paper's layout", tuple(range(len(preset.goals))))
    people = _people(variant)
    rows = [("paper", lam, q, k, goal) for q in people for k, (lam, goal) in
            enumerate(((0.0, 0), (1.0 if preset.dim == 3 else 5.0, 1)), start=1)]
    rows.append(("paper", 0.0, SimulatedParticipant(seed=9), 3, 1))  # today's participant, in the same batch
    summary, store = engine.Engine(preset, "exact").trials(rows, frames=True, parallel=False)
    columns = frame_columns(preset.dim, len(preset.goals))
    modes = set()
    for (method, lam, person, k, goal), got, frames in zip(rows, summary, store, strict=True):
        twin = type(person)(person.seed, person.behaviour) if isinstance(person, BehaviourParticipant) else \
            SimulatedParticipant(person.seed)
        ref = suite.run_trial(scenario, baselines.make(method, preset, lam), twin, trial=k, goal=goal, frames=True)
        table = ref["frames"]
        assert int(got[0]) == len(table), (person.seed, k)
        np.testing.assert_allclose(frames[: len(table), : len(columns)], table[columns].to_numpy(), rtol=0, atol=1e-9)
        mode = np.asarray(MODES)[frames[: len(table), len(columns)].astype(int)]
        assert mode.tolist() == twin.log["sim_mode"], (person.seed, k)
        np.testing.assert_allclose(frames[: len(table), len(columns) + 1:], np.column_stack(
            [twin.log[f"sim_observer_{g}"] for g in range(len(preset.goals))]), rtol=0, atol=1e-9)
        for name in ("control_effort", "duration", "reached"):
            assert abs(got[engine.SUMMARY.index(name)] - float(ref[name])) < 1e-9, name
        if isinstance(person, BehaviourParticipant):
            modes |= set(mode)
    assert modes == {"push", "release"}  # both parts of the variant ran


def test_the_behaviour_row_carries_each_participants_own_parameters():
    b = replace(POOLED_CR5, onoff="threshold", pattern="aim", release_centre=0.4, noise_time=0.5)
    row = engine.behaviour_row(b, 0.05)
    assert row[engine.B_ONOFF] == engine.ONOFF_THRESHOLD and row[engine.B_PATTERN] == engine.PATTERN_AIM
    assert row[engine.B_CENTRE] == 0.4 and row[engine.B_KEEP] == pytest.approx(np.exp(-0.1))
    assert row[engine.B_FULL:engine.B_FULL + 3].tolist() == list(b.axis_full)
    assert engine.behaviour_row(None, 0.05)[engine.B_ONOFF] == engine.ONOFF_NONE
    assert row[engine.B_RATE] == 1.0 and row[engine.B_AXIS_KEEP] == b.axis_keep  # no frame_time: as fitted
    timed = engine.behaviour_row(replace(b, frame_time=0.05), 1 / 30)
    assert timed[engine.B_RATE] == pytest.approx(2 / 3)
    assert timed[engine.B_AXIS_KEEP] == b.axis_keep ** timed[engine.B_RATE]
