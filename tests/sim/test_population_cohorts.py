"""Cohorts whose participants each have their own parameters (issue 25 item 2), and the ``Population``
participant model of lsa.sim.calibrate (item 3). Every cohort here is SYNTHETIC."""

from dataclasses import replace

import numpy as np
import pandas as pd
import pytest

from lsa.sim import behaviour, calibrate, population
from lsa.sim.behaviour import POOLED_CR5, BehaviourParticipant
from lsa.sim.fitted import FITTED_CR5
from lsa.sim.participants import HAND_SET
from lsa.sim.studies import simulate_study

OWN = [POOLED_CR5, replace(POOLED_CR5, release_hazard=(-1.5, 0.0, 0.0), axis_keep=0.5),
       replace(POOLED_CR5, press_hazard=(-1.0, 0.0, 0.0), axis_full=(0.95, 0.95, 0.5))]


def _participant(run, pid):
    return run.trials[run.trials.participant == pid].drop(columns="participant").reset_index(drop=True)


def test_each_participant_plays_its_own_parameters():
    run = simulate_study("cr5", participants=3, params=OWN, per_condition=1, parallel=False)
    for k, params in enumerate(OWN):  # participant k as in a cohort where everyone has k's parameters
        alone = simulate_study("cr5", participants=3, params=params, per_condition=1, parallel=False)
        pid = f"S{k + 1:02d}"
        pd.testing.assert_frame_equal(_participant(run, pid), _participant(alone, pid))
    efforts = run.trials.groupby("participant").control_effort.mean()
    assert efforts.nunique() == 3


def test_participant_params_of_several_kinds_run_in_one_batch_each():
    run = simulate_study("plane", participants=2, params=[HAND_SET, FITTED_CR5], per_condition=1, phases=(1,),
                         parallel=False)
    for k, params in enumerate((HAND_SET, FITTED_CR5)):
        alone = simulate_study("plane", participants=2, params=params, per_condition=1, phases=(1,),
                               parallel=False)
        pid = f"S{k + 1:02d}"
        pd.testing.assert_frame_equal(_participant(run, pid), _participant(alone, pid))


def test_a_params_list_of_the_wrong_length_is_refused():
    with pytest.raises(ValueError, match="params: 2 given for 3 participants"):
        simulate_study("cr5", participants=3, params=OWN[:2])


def test_the_population_model_draws_its_people_from_the_cohort_seed():
    model = calibrate.Population()
    theta = {"log2_observer_beta_r": 1.0, "answer_confidence": 0.7, "direction_sd": 0.25}
    plane = model.people("plane", 11, theta)
    assert len(plane) == 20 and plane == model.people("plane", 11, theta) and plane != model.people("plane", 12, theta)
    assert {(b.onoff, b.pattern, b.direction_sd) for b in plane} == {("hazard", "aim", 0.25)}
    assert len({b.release_hazard for b in plane}) == 20  # everyone their own on/off
    axis = model.people("plane", 11, theta | {"pattern": "axis"})  # the CR5 people's own per-axis driving
    assert [b.pattern for b in axis] == ["axis"] * 20
    assert [replace(b, pattern="aim", direction_sd=0.25) for b in axis] == plane
    gained = model.people("plane", 11, theta | {"press_belief_gain": 3.0})  # the 2D belief slope of pressing
    assert [g.press_hazard for g in gained] == [(b.press_hazard[0], 3.0 * b.press_hazard[1], b.press_hazard[2])
                                                for b in plane]
    assert [replace(g, press_hazard=b.press_hazard) for g, b in zip(gained, plane, strict=True)] == plane
    cr5 = model.people("cr5", 11)
    assert len(cr5) == 15 and {(b.onoff, b.pattern) for b in cr5} == {("hazard", "axis")}
    assert cr5 == population.draw_participants(population.load(), 15, 11)


def test_population_cohorts_spread_more_than_one_person_repeated():
    model = calibrate.Population()
    trials, _ = model.cohort("cr5", 5)
    assert trials.synthetic.all() and trials.participant.nunique() == 15 and len(trials) == 150
    one, _ = calibrate.engine_cohort("cr5", [model.population.base] * 15, 5, perception=HAND_SET)
    spread = [t.groupby("participant").control_effort.mean().std() for t in (trials, one)]
    assert spread[0] > spread[1], spread


def test_population_plane_cohorts_use_the_calibrated_perception():
    model = calibrate.Population()
    theta = {"log2_observer_beta_r": 2.0, "answer_confidence": 0.9, "direction_sd": 0.3}
    trials, frames = model.cohort("plane", 3, theta, phases=(1,), frames=True)
    assert len(trials) == 20 * 15 and set(frames.sim_mode) == {"push", "release"}
    sure, unsure = (model.cohort("plane", 3, theta | {"answer_confidence": c}, phases=(1,))[0] for c in (0.99, 0.5))
    assert sure.understood.mean() < unsure.understood.mean()  # the answers follow the calibrated threshold


def test_the_replay_is_the_population_modules():
    protocol = pd.DataFrame({"participant": ["P2", "P1"], "trial": [1, 1], "lam": [0.0, 1.0], "true_goal": [0, 1]})
    pop = population.load()
    model = replace(calibrate.Population(), clock=(0.0556, 0.2))
    got = model.replay_protocol(protocol, 4)
    want = population.replay(pop, protocol, 4, (0.0556, 0.2))
    pd.testing.assert_frame_equal(got[0], want[0])
    people = dict(zip(["P1", "P2"], population.draw_participants(pop, 2, 4), strict=True))
    assert people["P1"] != people["P2"]
    assert isinstance(behaviour.make_participant(1, people["P1"]), BehaviourParticipant)


def test_the_models_are_available_by_name():
    assert set(calibrate.MODELS) == {"population", "fitted"}
    assert calibrate.MODELS["fitted"]().params == FITTED_CR5
    assert isinstance(calibrate.MODELS["population"](), calibrate.Population)
    assert np.allclose(calibrate.Population().population.mean, population.load().mean)
