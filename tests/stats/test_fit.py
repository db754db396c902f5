"""lsa.stats.fit: maximum-likelihood β_r of Eq. 4, its intervals, recovery on synthetic frames, the command."""

import json
import os
import subprocess
import sys
import types
from pathlib import Path

import numba as nb
import numpy as np
import pytest
import scipy.special
import scipy.stats

import lsa
from lsa import fit as fit_command
from lsa.core.presets import AUTHORS_CR5
from lsa.stats import fit, replay

PAPER = replay.at_geometry(lsa.PAPER_CR5)  # the paper's equations at the logs' geometry, in m
AUTHORS = replay.at_geometry(AUTHORS_CR5)  # mm
GOALS = PAPER.goals_array()
LO, HI = (0.45, -0.15, 0.32), (0.70, 0.10, 0.45)  # m: around the two goals, inside the CR5 box


@pytest.fixture(scope="module")
def small_paper_form():
    # the paper's Eq. 4 with a coarser action set (the test's cost), the preset's Δt, β_r and λ_e
    return fit.form_of(PAPER.replace(n_directions=(32, "test: coarser"), n_speeds=(2, "test: coarser")))


def _data(form, seed, n=300, beta_r=3000.0):
    frames, trials = fit.simulate_frames(form, GOALS, beta_r, form.lambda_e, n, seed, LO, HI)
    return fit.frames_to_fit(frames, trials, form.eps)


def test_beta_r_is_recovered_inside_its_interval_in_at_least_90_percent_of_50_seeds(small_paper_form):
    inside = []
    for seed in range(50):
        est = fit.fit(small_paper_form, _data(small_paper_form, seed), GOALS)
        assert est.converged, est.note
        inside.append(est.beta_r_lo <= 3000.0 <= est.beta_r_hi)
    assert np.mean(inside) >= 0.9, f"covered in {np.mean(inside):.0%} of seeds"


def small_recovery():
    """Notebook 10's recovery, small (three seeds), its numbers as exact hex strings."""
    form = fit.form_of(PAPER.replace(n_directions=(32, "test"), n_speeds=(2, "test")))
    rows = []
    for seed in range(3):
        est = fit.fit(form, _data(form, seed), GOALS)
        rows.append([v.hex() for v in (est.beta_r, est.beta_r_lo, est.beta_r_hi, est.loglik)])
    return rows


def _recovery_elsewhere(**env):
    """``small_recovery`` in a fresh process with ``env`` (numba reads its settings once, at import)."""
    code = f"import json, sys; sys.path.insert(0, {str(Path(__file__).parent)!r}); import test_fit; " \
           "print(json.dumps(test_fit.small_recovery()))"
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**os.environ, **env})
    return json.loads(run.stdout)


def test_the_recovery_has_the_same_bits_at_one_and_two_threads_and_on_a_generic_cpu(tmp_path):
    # issue 29: the recovery figure differed on an AVX-512 machine. The generic CPU (SSE2, no FMA) stands for
    # another SIMD width: a fastmath reduction gave other last bits there, and the optimiser's stopping point
    # turned them into estimates 1e-8 apart. Compiled for it in a folder of its own, so no machine code is reused.
    nb.set_num_threads(min(2, nb.config.NUMBA_NUM_THREADS))  # two threads wherever there are two cores
    try:
        two = small_recovery()
    finally:
        nb.set_num_threads(nb.config.NUMBA_NUM_THREADS)
    assert _recovery_elsewhere(NUMBA_NUM_THREADS="1", OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1") == two
    assert _recovery_elsewhere(NUMBA_CPU_NAME="generic", LSA_NUMBA_CACHE=str(tmp_path)) == two


def _last_bit_off(f):
    """``f`` with 1 ULP more in every 7th element, as numpy's own AVX-512 exp and log loops differ from libm's."""
    def g(*args, **kwargs):
        out = np.array(f(*args, **kwargs), dtype=float)
        flat = out.reshape(-1)
        flat[::7] = np.nextafter(flat[::7], np.inf)
        return out if out.ndim else out[()]
    return g


def test_the_recovery_does_not_depend_on_numpys_exp_and_log(small_paper_form, monkeypatch):
    data = [_data(small_paper_form, seed) for seed in range(3)]
    exact = [fit.fit(small_paper_form, d, GOALS) for d in data]
    other_cpu = types.ModuleType("numpy_on_another_cpu")
    other_cpu.__dict__.update({k: getattr(np, k) for k in dir(np) if not k.startswith("__")})
    other_cpu.exp, other_cpu.log = _last_bit_off(np.exp), _last_bit_off(np.log)
    monkeypatch.setattr(fit, "np", other_cpu)
    monkeypatch.setattr(scipy.special, "logsumexp", _last_bit_off(scipy.special.logsumexp))
    assert [fit.fit(small_paper_form, d, GOALS) for d in data] == exact


def test_the_interval_is_where_twice_the_drop_is_chi2(small_paper_form):
    assert fit.CHI2_95 == scipy.stats.chi2.ppf(0.95, 1)
    data = _data(small_paper_form, 1)
    est = fit.fit(small_paper_form, data, GOALS)
    like = fit.GoalLikelihood(small_paper_form, data, GOALS)
    for bound in (est.beta_r_lo, est.beta_r_hi):
        assert 2 * (est.loglik - like.total(bound, est.lambda_e)) == pytest.approx(fit.CHI2_95, abs=1e-4)
    assert like.total(est.beta_r * 1.01, est.lambda_e) < est.loglik > like.total(est.beta_r / 1.01, est.lambda_e)


def test_a_fold_reads_the_same_bits_from_the_whole_as_it_computes_alone(small_paper_form):
    # the held-out folds read the participant's evaluations (GoalLikelihood.subset) instead of computing them
    data = _data(small_paper_form, 5)
    keep = np.arange(len(data)) % 5 != 2
    whole = fit.GoalLikelihood(small_paper_form, data, GOALS)
    whole.score(2500.0, 0.02)
    alone = fit.GoalLikelihood(small_paper_form, data.subset(keep), GOALS)
    part = whole.subset(keep)
    assert part.per_frame(2500.0, 0.02).tobytes() == alone.per_frame(2500.0, 0.02).tobytes()
    assert part.score(2500.0, 0.02) == alone.score(2500.0, 0.02)
    assert fit.heldout_loglik(small_paper_form, data, GOALS, like=whole, beta_r=2500.0) == pytest.approx(
        fit.heldout_loglik(small_paper_form, data, GOALS), rel=1e-9)  # only the folds' starting point differs


def test_the_likelihood_is_eq_2_from_a_uniform_prior(small_paper_form):
    data = _data(small_paper_form, 2, n=20)
    like = fit.GoalLikelihood(small_paper_form, data, GOALS)
    model = small_paper_form.at(2500.0, 0.02)
    for i in range(len(data)):
        b = lsa.update_belief([0.5, 0.5], model, data.a[i], data.s[i], GOALS, floor=0.0)
        assert like.per_frame(2500.0, 0.02)[i] == pytest.approx(np.log(b[data.goal[i]]), abs=1e-10)


def test_without_z_the_effort_weight_cancels_and_with_z_it_does_not(small_paper_form):
    data = _data(small_paper_form, 3)
    authors = fit.form_of(AUTHORS)
    assert fit.effort_cancels(authors, data, GOALS) < 1e-12
    assert fit.effort_cancels(small_paper_form, data, GOALS) > 1e-3
    with pytest.raises(ValueError, match="cancels"):
        fit.fit(authors, data, GOALS, fit_lambda_e=True)


def test_too_few_frames_names_the_participant(small_paper_form):
    with pytest.raises(fit.FitError, match="participant P07: 5 non-idle frames"):
        fit.fit(small_paper_form, _data(small_paper_form, 4, n=5), GOALS, who="P07")


def test_a_fit_on_its_search_edge_says_so():
    # inputs straight at the true goal from far away: the likelihood keeps rising with β_r
    form, goals = fit.form_of(AUTHORS), AUTHORS.goals_array()
    s = np.tile(AUTHORS.start, (40, 1))
    goal = np.arange(40) % 2
    a = 50.0 * (goals[goal] - s) / np.linalg.norm(goals[goal] - s, axis=1, keepdims=True)
    data = fit.Frames(s, a, goal, np.arange(40), np.full(40, "P01"))
    est = fit.fit(form, data, goals)
    assert not est.converged and ("edge" in est.note or "open" in est.note) and np.isfinite(est.beta_r)


def test_the_command_refuses_a_folder_without_logs_in_one_line(tmp_path, capsys):
    assert fit_command.main.__module__ == "lsa.commands.fit"
    from lsa import cli
    assert cli.run(fit_command.main, ["cr5", "--data", str(tmp_path), "--out", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "no participant files" in err[0]
