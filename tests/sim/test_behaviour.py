"""lsa.sim.behaviour and lsa.sim.population: the behaviour variants, their frame likelihood, their fits
(recovered from SYNTHETIC frames), the participant that plays them and the population's draws."""

import os
from dataclasses import replace

import numpy as np
import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa.core.presets import AUTHORS_CR5
from lsa.data import paperdata
from lsa.sim import behaviour, fitted, population
from lsa.sim.participants import HAND_SET, SimulatedParticipant

DATA = cr5_data_dir()
needs_data = pytest.mark.skipif(DATA is None and not os.environ.get("CI"),
                                reason="published CR5 logs not found (set LSA_CR5_DATA)")


@pytest.fixture(scope="module")
def synthetic():
    """SYNTHETIC frames drawn from the pooled hazard-axis participant."""
    return behaviour.synthetic_stick_table(behaviour.POOLED_CR5, trials=60, frames=120, seed=1)


def test_a_frame_time_keeps_each_hazard_and_kappa_per_second():
    p = replace(behaviour.POOLED_CR5, frame_time=0.05)
    o, d = np.array([0.2, 0.5, 0.9]), np.array([0.9, 0.5, 0.1])
    fitted_rest = {on: behaviour.rest_probability(p, o, d, np.full(3, on)) for on in (True, False)}
    for step in (1 / 30, 0.05, 0.1):
        for on in (True, False):  # P(leaving the state within one second), the same at every step
            stay = 1 - behaviour.rest_probability(p, o, d, np.full(3, on), step) if on else \
                behaviour.rest_probability(p, o, d, np.full(3, on), step)
            fit_stay = 1 - fitted_rest[on] if on else fitted_rest[on]
            np.testing.assert_allclose(stay ** (1 / step), fit_stay ** (1 / 0.05), rtol=1e-12)
        kept = behaviour.axis_pattern_probabilities(p, np.ones((1, 3)), np.ones((1, 3)), np.array([4]), step)[0, 4]
        moving = behaviour.axis_pattern_probabilities(replace(p, axis_keep=0.0), np.ones((1, 3)), np.ones((1, 3)),
                                                      np.array([4]))[0, 4]
        kappa = (kept - moving) / (1 - moving)
        assert kappa ** (1 / step) == pytest.approx(p.axis_keep ** (1 / 0.05), rel=1e-10)
    untimed = behaviour.POOLED_CR5  # frame_time None: per frame of any loop, as fitted (every result so far)
    for on in (True, False):
        assert np.array_equal(behaviour.rest_probability(untimed, o, d, np.full(3, on), 1 / 30),
                              behaviour.rest_probability(untimed, o, d, np.full(3, on)))


def test_pattern_codes_read_each_axis_sign():
    a = np.array([[0.0, 0.0, 0.0], [50.0, 0.0, 0.0], [0.0, -20.0, 0.0], [10.0, 10.0, -10.0]])
    assert behaviour.pattern_code(a).tolist() == [0, 1, 6, 1 + 3 + 18]
    assert (behaviour.PATTERN_SIGNS[behaviour.pattern_code(a)] == np.sign(a)).all()


@pytest.mark.parametrize("variant", list(behaviour.VARIANTS))
def test_every_variants_frame_probabilities_normalise(synthetic, variant):
    onoff, pattern = behaviour.VARIANTS[variant]
    p = replace(behaviour.POOLED_CR5, onoff=onoff, pattern=pattern)
    x = synthetic.iloc[:600].assign(dir_x=0.9, dir_y=0.1, dir_z=-np.sqrt(1 - 0.82))
    probs = behaviour.frame_probabilities(p, x, AUTHORS_CR5)
    assert probs.shape == (len(x), behaviour.N_PATTERNS)
    first = x["first"].to_numpy()
    assert np.allclose(probs.sum(axis=1), 1.0, atol=1e-12)
    assert (probs[:, 1:] > 0).all() and (probs[~first, 0] > 0).all()  # the lapse: no frame impossible
    assert (probs[first, 0] == 0).all()  # a trial starts with the stick on
    ll = behaviour.frame_loglik(p, x, AUTHORS_CR5)
    assert np.allclose(ll, np.log(probs[np.arange(len(x)), x.pattern]))


def test_hazard_axis_fit_recovers_the_parameters_of_synthetic_frames(synthetic):
    true = behaviour.POOLED_CR5
    est = behaviour.fit(synthetic, "hazard-axis")
    names = ["release_hazard_0", "axis_goal_0", "axis_side_0", "axis_side_1", "axis_bias_2", "logit_axis_keep"]
    got, want = behaviour.to_vector(est, names), behaviour.to_vector(true, names)
    assert np.abs(got - want).max() < 0.4, dict(zip(names, got - want, strict=True))
    # the fit is a maximum: the true values score no higher on the frames they made
    assert behaviour.frame_loglik(est, synthetic).sum() >= behaviour.frame_loglik(true, synthetic).sum()


def test_threshold_fit_recovers_its_centre_and_width():
    true = replace(behaviour.POOLED_CR5, onoff="threshold", release_centre=0.6, release_width=0.2)
    x = behaviour.synthetic_stick_table(true, trials=40, frames=100, seed=2)
    est = behaviour.fit(x, "threshold-axis")
    assert est.release_centre == pytest.approx(0.6, abs=0.05)
    assert est.release_width == pytest.approx(0.2, rel=0.25)


def test_a_shrunk_fit_stays_near_the_prior_where_the_frames_say_nothing(synthetic):
    centre = replace(behaviour.POOLED_CR5, axis_side=(-0.197, 0.6559, 3.0))  # z: side_z = 0 in every frame
    est = behaviour.fit(synthetic, "hazard-axis", prior=(centre, 1.0))
    assert est.axis_side[2] == pytest.approx(3.0)


def test_the_fold_split_holds_out_every_participant_once():
    folds = behaviour.folds_by_participant([f"P{k:02d}" for k in range(15)])
    assert [len(f) for f in folds] == [3] * 5
    assert sorted(sum(folds, [])) == [f"P{k:02d}" for k in range(15)]


def _population():
    names = population._coordinate_names("hazard-axis")
    rng = np.random.default_rng(0)
    values = population._coordinates(behaviour.POOLED_CR5, names) + rng.normal(0, 0.3, (15, len(names)))
    cov = np.cov(values, rowvar=False)
    return population.Population("hazard-axis", names, values.mean(axis=0), cov, behaviour.POOLED_CR5,
                                 pd.DataFrame(values, columns=names,
                                              index=pd.Index([f"S{k + 1:02d}" for k in range(15)],
                                                             name="participant")))


def test_population_draws_are_reproducible_by_seed_and_differ_between_people():
    pop = _population()
    a, b = population.draw_participants(pop, 5, seed=3), population.draw_participants(pop, 5, seed=3)
    c = population.draw_participants(pop, 5, seed=4)
    assert a == b and a != c and len(set(a)) == 5
    assert all(isinstance(p, behaviour.BehaviourParams) and 0 < p.axis_keep < 1 for p in a)


def test_coordinates_round_trip():
    names = population._coordinate_names("hazard-axis")
    v = population._coordinates(behaviour.POOLED_CR5, names)
    back = population._from_coordinates(behaviour.POOLED_CR5, names, v)
    assert population._coordinates(back, names) == pytest.approx(v, abs=1e-12)
    assert back.axis_keep == pytest.approx(behaviour.POOLED_CR5.axis_keep)


def test_named_participants_stay_available():
    assert population.named("hand-set") == HAND_SET
    assert population.named("fitted") == fitted.FITTED_CR5
    assert population.named("pooled") == behaviour.POOLED_CR5
    with pytest.raises(ValueError, match="unknown participant model"):
        population.named("nobody")
    assert type(behaviour.make_participant(1, HAND_SET)) is SimulatedParticipant  # today's, unchanged


def test_the_behaviour_participant_plays_seeded_synthetic_trials_on_the_logs_clock():
    protocol = pd.DataFrame({"participant": ["S01", "S01", "S02"], "trial": [1, 2, 1], "lam": [0.0, 1.0, 1.0],
                             "true_goal": [0, 1, 1]})
    people = {"S01": behaviour.POOLED_CR5, "S02": replace(behaviour.POOLED_CR5, axis_keep=0.5)}
    clock = (0.0556, 0.2)
    a, fa = fitted.simulate_trials(people, AUTHORS_CR5, protocol, seed=3, clock=clock)
    b, fb = fitted.simulate_trials(people, AUTHORS_CR5, protocol, seed=3, clock=clock)
    assert a.equals(b) and fa.equals(fb) and a.synthetic.all() and a.reached.all()
    for _, f in fa.groupby(["participant", "trial"]):
        assert f.t.diff().dropna().to_numpy() == pytest.approx(clock[0])
        assert not f.idle.iloc[0]  # the first logged frame is an input, as in the logs
    last = fa.groupby(["participant", "trial"]).t.max().to_numpy()
    assert a.duration.to_numpy() == pytest.approx(last + clock[1])
    assert 0 < fa.idle.mean() < 1


@needs_data
def test_the_pooled_fit_reproduces_the_stored_values():
    trials, frames = paperdata.read_cr5_study(DATA, length_unit="mm")
    x = behaviour.stick_table(frames, trials)
    est = behaviour.fit(x, "hazard-axis")
    names = behaviour.fitted_names("hazard-axis")
    assert behaviour.to_vector(est, names) == pytest.approx(behaviour.to_vector(behaviour.POOLED_CR5, names),
                                                            rel=2e-3, abs=2e-3)
    assert est.axis_full == pytest.approx(behaviour.POOLED_CR5.axis_full, abs=1e-3)


def test_a_population_round_trips_through_its_file(tmp_path):
    pop = _population()
    population.save(pop, tmp_path / "pop.json")
    back = population.load(tmp_path / "pop.json")
    assert back.base == pop.base and back.names == pop.names and back.variant == pop.variant
    assert np.array_equal(back.mean, pop.mean) and np.array_equal(back.cov, pop.cov)
    assert population.draw_participants(back, 4, 9) == population.draw_participants(pop, 4, 9)


def test_the_stored_cr5_population_is_available_by_name():
    pop = population.named("population")
    assert pop.variant == "hazard-axis" and len(pop.people) == 15
    assert np.allclose(pop.cov, pop.cov.T) and (np.linalg.eigvalsh(pop.cov) > -1e-12).all()
    people = population.draw_participants(pop, 20, seed=1)
    keep = np.array([p.axis_keep for p in people])
    assert keep.std() > 0.01  # cohorts spread the way people do, not one person twenty times


@needs_data
def test_refitting_the_population_reproduces_the_stored_one():
    trials, frames = paperdata.read_cr5_study(DATA, length_unit="mm")
    pop = population.fit_population(behaviour.stick_table(frames, trials))
    stored = population.load()
    assert pop.mean == pytest.approx(stored.mean, abs=2e-3)
    assert pop.cov == pytest.approx(stored.cov, abs=2e-3)
