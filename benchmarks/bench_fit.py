"""Speed of ``lsa.stats.fit`` and ``lsa.sim.fitted`` on the published CR5 logs, against a plain reference
measured in the same run: one evaluation of the core's ``UserModel.log_normaliser`` (Eq. 4's Z) on every
non-idle frame, the sum every likelihood evaluation of the paper's form needs.

1. β_r of the authors' form (no Z) and of the paper's form (Z over 585 actions), pooled, with intervals.
2. The whole command, ``python -m lsa.fit cr5`` (both forms, every participant and pooled, intervals and
   held-out likelihoods; a fresh process, so imports and reading the logs count). Aim: at most 5 s on 2 cores.
3. The fitted participant end to end (replay, fit on 10, simulate and check the other 5, fitted and
   hand-set). Aim: under 2 minutes.

    LSA_CR5_DATA=../shared/paper-data/cr5-study .venv/bin/python benchmarks/bench_fit.py
"""

import os
import subprocess
import sys
import tempfile
import time
from functools import partial

from machine import describe

from lsa.core.presets import AUTHORS_CR5, PAPER_CR5
from lsa.data import paperdata
from lsa.sim import fitted
from lsa.stats import fit, replay


def timed(fn):
    start = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - start


def whole_command() -> str:
    """``python -m lsa.fit cr5`` in a fresh process, wall time and its CPU time (its compiled code cached)."""
    folder = paperdata.default_data_dir()
    if folder is None:
        raise SystemExit("bench_fit: the published CR5 logs are not found: set LSA_CR5_DATA (see the docstring)")
    with tempfile.TemporaryDirectory() as tmp:
        command = [sys.executable, "-m", "lsa.fit", "cr5", "--data", str(folder), "--out", f"{tmp}/fit.csv"]
        subprocess.run(command, check=True, capture_output=True)  # compile / load the kernels once
        before = os.times()
        _, seconds = timed(lambda: subprocess.run(command, check=True, capture_output=True))
        after = os.times()
    cpu = (after.children_user - before.children_user) + (after.children_system - before.children_system)
    return (f"python -m lsa.fit cr5 (both forms, 15 participants and pooled): {seconds:.1f} s wall, {cpu:.1f} s CPU; "
            f"aim 5 s ({'met' if seconds <= 5 else 'not met'} in this run)")


def main():
    print(describe())
    for base in (AUTHORS_CR5, PAPER_CR5):
        preset = replay.at_geometry(base)
        form = fit.form_of(preset)
        trials, frames = paperdata.read_cr5_study(length_unit=preset.length_unit)
        data = fit.frames_to_fit(frames, trials, form.eps)
        goals = preset.goals_array()
        fit.fit(form, data.subset(slice(0, 50)), goals)  # compile the kernels outside the timing
        paper_model = fit.form_of(replay.at_geometry(PAPER_CR5)).model
        scale = 1e-3 if preset.length_unit == "mm" else 1.0  # the reference runs in the paper preset's metres
        _, reference = timed(partial(paper_model.log_normaliser, data.s * scale, goals * scale))
        est, seconds = timed(partial(fit.fit, form, data, goals))
        print(f"{preset.name}: β_r = {est.beta_r:.4g} [{est.beta_r_lo:.4g}, {est.beta_r_hi:.4g}] on {len(data)} frames "
              f"in {seconds:.2f} s = {seconds / reference:.2f} × one core log Z pass ({reference:.2f} s); aim < 5 s")
    print(whole_command())
    trials, frames = paperdata.read_cr5_study(length_unit="mm")
    _, seconds = timed(lambda: fitted.fit_and_check(trials, frames, progress=False))
    print(f"fitted participant end to end: {seconds:.1f} s; aim < 120 s")


if __name__ == "__main__":
    main()
