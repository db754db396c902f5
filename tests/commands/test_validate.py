"""lsa validate (issue 25 items 4-5): the table's shape and roles, `inside` never without a converged
calibration, bad input in one line, and the same seed giving the same bytes. Every cohort here is SYNTHETIC;
the --quick runs are smoke tests of the pipeline, not a validation (their calibration does not converge)."""

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa import cli
from lsa.commands import validate
from lsa.sim import calibrate
from lsa.stats import reported

DATA = cr5_data_dir()
needs_data = pytest.mark.skipif(DATA is None, reason="the published CR5 logs are not here (make fetch-paper-data)")


def _run(tmp, seed=3):
    out, trials_out = tmp / "validate.csv", tmp / "trials.csv"
    status = cli.run(validate.main, ["--data", str(DATA), "--out", str(out), "--trials-out", str(trials_out),
                                     "--quick", "--seed", str(seed)])
    assert status == 0
    return out, trials_out


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    import contextlib
    import io

    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        out = _run(tmp_path_factory.mktemp("quick"))
    return (*out, printed.getvalue())


@needs_data
def test_table_has_a_row_per_paper_number_with_its_role(quick):
    table = pd.read_csv(quick[0], dtype={"lam": str})
    assert list(table.columns) == calibrate.COLUMNS
    paper = reported.paper_numbers()
    assert table[["study", "measure", "lam"]].values.tolist() == paper[["study", "measure", "lam"]].values.tolist()
    assert table.paper.tolist() == pytest.approx(paper.paper.tolist())
    roles = table.set_index(["study", "measure", "lam"]).role
    assert sorted(roles[roles == "calibration"].index) == sorted(calibrate.CALIBRATION_SUBSET)
    held = roles[roles == "held-out"]
    assert len(held) >= 12
    for key in [("plane", "prediction_accuracy", lam) for lam in ("0", "5", "10")] + \
               [("cr5", f"{m}:change_pct", "0->1") for m in ("intuitiveness", "collaboration", "control_effort",
                                                              "duration")]:
        assert roles[key] == "held-out", key
    for needed in ("understanding_rate", "prediction_accuracy", "intuitiveness", "collaboration"):
        assert {("plane", needed, lam) for lam in ("0", "5", "10")} <= set(roles.index)
        assert ("plane", f"{needed}:friedman_chi2", "0,5,10") in roles.index
    assert {("plane", "ratings:pearson_r", "all"), ("plane", "control_effort:change_pct", "0->5,10"),
            ("cr5", "ratings:pearson_r", "all")} <= set(roles.index)
    assert (table.sim_lo <= table.sim_median).all() and (table.sim_median <= table.sim_hi).all()


@needs_data
def test_quick_run_is_not_converged_and_says_so(quick):
    table = pd.read_csv(quick[0])
    assert table.calibration.str.startswith("not converged").all()
    assert not table.inside.any()


@needs_data
def test_the_default_model_is_the_population(quick):
    assert "population of the CR5 participants" in quick[2]


@needs_data
def test_trials_out_columns(quick):
    trials = pd.read_csv(quick[1])
    assert list(trials.columns) == calibrate.TRIAL_COLUMNS
    assert len(trials) == 4 and trials.ks.between(0, 1).all()


@needs_data
def test_same_seed_same_bytes(quick, tmp_path):
    again = _run(tmp_path)
    assert again[0].read_bytes() == quick[0].read_bytes()
    assert again[1].read_bytes() == quick[1].read_bytes()


def _calibration(epsilon):
    particles = pd.DataFrame({k: [(lo + hi) / 2] for k, (lo, hi, _) in calibrate.CALIBRATED.items()})
    return calibrate.Calibration(None, particles.assign(pattern="aim", direction_sd=0.3), np.ones(1), epsilon,
                                 calibrate.EPSILON_TARGET, 3, 100)


def test_the_posterior_gives_each_pattern_its_probability_and_its_own_parameter():
    # SYNTHETIC particles: three of the aiming pattern, one of per-axis driving (no aiming error)
    particles = pd.DataFrame({"log2_observer_beta_r": [1.0, 2.0, 3.0, 4.0], "answer_confidence": 0.7,
                              "direction_sd": [0.1, 0.2, 0.3, np.nan], "pattern": ["aim"] * 3 + ["axis"]})
    weights = np.array([0.2, 0.2, 0.2, 0.4])
    cal = calibrate.Calibration(None, particles, weights, 1.0, calibrate.EPSILON_TARGET, 2, 50, ("aim", "axis"))
    assert cal.pattern_probabilities() == pytest.approx({"aim": 0.6, "axis": 0.4})
    post = cal.posterior().set_index("parameter")
    assert post.loc["direction_sd", "median"] == 0.2  # over the aiming particles only
    assert post.loc["observer_beta_r", "hi"] == 16.0
    assert post.loc["2D stick pattern axis (probability)", "median"] == pytest.approx(0.4)


@needs_data
def test_the_quick_run_compares_both_stick_patterns(quick):
    assert "2D stick pattern (aim, axis)" in quick[2]
    assert "2D stick pattern aim (probability)" in quick[2] and "2D stick pattern axis (probability)" in quick[2]


def test_inside_only_when_converged():
    paper = reported.paper_numbers()
    # SYNTHETIC predictive draws that bracket every paper number
    draws = pd.concat([paper.assign(cohort=j, value=paper.paper + d) for j, d in enumerate((-1.0, 0.0, 1.0))])
    converged = calibrate.table(draws, _calibration(calibrate.EPSILON_TARGET / 2))
    assert converged.inside.all() and (converged.calibration == "converged").all()
    not_converged = calibrate.table(draws, _calibration(calibrate.EPSILON_TARGET * 2))
    assert not not_converged.inside.any()
    assert not_converged.calibration.str.startswith("not converged").all()


def _bad(argv, capsys):
    status = cli.run(validate.main, argv)
    err = capsys.readouterr().err.strip().splitlines()
    return status, err


def test_folder_without_scores_files_is_one_line(tmp_path, capsys):
    (tmp_path / "P20260223_193332.json").write_text("{}")
    status, err = _bad(["--data", str(tmp_path), "--out", str(tmp_path / "o.csv")], capsys)
    assert status == 2 and len(err) == 1 and str(tmp_path) in err[0] and "Scores" in err[0]
    assert not (tmp_path / "o.csv").exists()


def test_unknown_model_is_one_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as stopped:  # argparse's one line (lsa.cli), status 2
        validate.main(["--data", str(tmp_path), "--out", str(tmp_path / "o.csv"), "--model", "crowd"])
    err = capsys.readouterr().err.strip().splitlines()
    assert stopped.value.code == 2 and len(err) == 1 and "crowd" in err[0] and "population" in err[0]


def test_the_population_is_the_default_model_and_the_fitted_participant_stays_by_name():
    assert calibrate.MODELS["fitted"]().name.startswith("fitted participant")
    assert isinstance(calibrate.MODELS["population"](), calibrate.Population)


def test_unknown_address_is_one_line(tmp_path, capsys):
    (tmp_path / "Scores_P1.xlsx").write_bytes(b"")  # passes the folder check: the address is refused first
    status, err = _bad(["--data", str(tmp_path), "--out", str(tmp_path / "o.csv"), "--address",
                        "tcp://127.0.0.1:9"], capsys)
    assert status == 2 and len(err) == 1 and "tcp://127.0.0.1:9" in err[0]


def test_module_runs_as_a_command_without_traceback(tmp_path):
    done = subprocess.run([sys.executable, "-m", "lsa.validate", "--data", str(tmp_path / "nowhere"), "--out",
                           str(tmp_path / "o.csv")], capture_output=True, text=True)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().count("\n") == 0 and "nowhere" in done.stderr
