"""lsa.sim.sweep: local processes and a Dask LocalCluster give the same tidy table."""

import numpy as np
import pandas as pd
import pytest

from lsa.core.presets import PAPER_2D
from lsa.sim.studies import simulate_plane_study
from lsa.sim.sweep import PHASE1_MEASURES, cohort_measures, sweep

GRID = {"lam": [0.0, 10.0], "beta_min": [0.2, 0.4], "observer_beta_r": [1.5]}


@pytest.fixture(scope="module")
def local_table():
    return sweep(GRID, seeds=[3, 4], participants=2, per_condition=2, workers=2, progress=False)


def test_the_table_is_tidy_in_grid_order_and_labelled_synthetic(local_table):
    t = local_table
    assert list(t.columns[:5]) == ["beta_min", "observer_beta_r", "seed", "lam", "n_participants"]
    assert set(PHASE1_MEASURES) <= set(t.columns) and (t.data == "synthetic").all()
    assert len(t) == 2 * 2 * 2  # lam × beta_min × seeds, one row each
    assert t[["lam", "beta_min", "seed"]].drop_duplicates().shape[0] == len(t)
    assert t.lam.tolist() == [0.0] * 4 + [10.0] * 4 and t.seed.tolist() == [3.0, 4.0] * 4


def test_a_row_is_the_cohort_it_summarises(local_table):
    row = local_table.query("lam == 10 and beta_min == 0.4 and seed == 4").iloc[0]
    trials = simulate_plane_study(PAPER_2D.replace(lambdas=(10.0,), beta_min=0.4), participants=2, seed=4,
                                  per_condition=2, phases=(1,)).trials
    per_person = trials.groupby("participant").control_effort.mean()
    assert row.control_effort == pytest.approx(per_person.mean(), rel=1e-12)
    assert row.understanding_rate == pytest.approx(trials.groupby("participant").understood.mean().mean())


def test_legibility_changes_what_the_cohort_measures(local_table):
    by_lam = local_table.groupby("lam").control_effort.mean()
    assert by_lam[10.0] < by_lam[0.0]  # the robot's legible help lets simulated users push less


def test_the_same_sweep_on_a_dask_cluster_gives_the_same_table(local_table):
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        remote = sweep(GRID, seeds=[3, 4], participants=2, per_condition=2, address=cluster.scheduler_address,
                       progress=False)
    pd.testing.assert_frame_equal(remote, local_table)


def test_bad_grids_are_named():
    with pytest.raises(ValueError, match=r"unknown sweep parameter\(s\) \['lambda'\]"):
        sweep({"lambda": [1.0]}, progress=False)
    with pytest.raises(ValueError, match="'beta_min' has no values"):
        sweep({"beta_min": []}, progress=False)
    with pytest.raises(ValueError, match="beta_min"):
        cohort_measures({"beta_min": 0.9}, 1, participants=1, per_condition=1, phases=(1,), preset=PAPER_2D)


def test_phase_two_adds_the_ratings():
    t = sweep({"lam": [5.0]}, seeds=[1], participants=2, per_condition=1, phases=(1, 2), workers=1, progress=False)
    assert np.isfinite(t[["intuitiveness", "collaboration"]].to_numpy()).all()
