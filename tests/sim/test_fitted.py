"""lsa.sim.fitted: the participant fitted to the real CR5 frames, its check and its synthetic cohorts."""

import os

import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa.core.presets import AUTHORS_CR5
from lsa.data import paperdata
from lsa.sim import fitted
from lsa.sim.participants import HAND_SET, ParticipantParams

DATA = cr5_data_dir()
needs_data = pytest.mark.skipif(DATA is None and not os.environ.get("CI"),
                                reason="published CR5 logs not found (set LSA_CR5_DATA)")


def test_hand_set_defaults_stay_available_by_name():
    assert HAND_SET == ParticipantParams()
    assert fitted.FITTED_CR5 != HAND_SET
    assert {k for k in ParticipantParams.__dataclass_fields__
            if getattr(fitted.FITTED_CR5, k) != getattr(HAND_SET, k)} <= set(fitted.FITTED_FIELDS)


def test_simulated_trials_are_synthetic_and_seeded():
    protocol = pd.DataFrame({"participant": ["S01", "S01"], "trial": [1, 2], "lam": [0.0, 1.0], "true_goal": [0, 1]})
    a, fa = fitted.simulate_trials(fitted.FITTED_CR5, AUTHORS_CR5, protocol, seed=3)
    b, _ = fitted.simulate_trials(fitted.FITTED_CR5, AUTHORS_CR5, protocol, seed=3)
    assert a.equals(b) and a.synthetic.all() and a.reached.all()
    assert set(fa.idle.unique()) <= {True, False} and len(fa) == len(fa.drop_duplicates(["participant", "trial", "t"]))


@needs_data
def test_refitting_on_the_ten_reproduces_the_stored_values():
    trials, frames = paperdata.read_cr5_study(DATA, length_unit="mm")
    train, test = fitted.split(trials.participant.unique())
    assert len(train) == 10 and len(test) == 5 and not set(train) & set(test)
    beh = pd.concat([fitted.behaviour_frames(frames[frames.participant == p], trials[trials.participant == p])
                     for p in train], ignore_index=True)
    params, table = fitted.fit_behaviour(beh)
    for k in fitted.FITTED_FIELDS:
        assert getattr(params, k) == pytest.approx(getattr(fitted.FITTED_CR5, k), rel=2e-3), k
    assert set(table.parameter) == set(ParticipantParams.__dataclass_fields__)
