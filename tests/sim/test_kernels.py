"""The engine's compiled stages (lsa.sim.kernels, lsa.sim.engine) and Eq. 4's normaliser (lsa.stats.logz) against
numpy and the per-equation kit, and the twin each stage names."""

import re

import numpy as np
import pytest

import lsa
from lsa.stats.logz import (
    EXP_FLOOR,
    action_axes,
    exact_normaliser,
    exp_kernel,
    log_z_kernel,
    log_z_moments,
    log_z_work,
)


def test_the_vectorised_exponential_is_within_a_rounding_of_numpys():
    y = np.concatenate([-np.linspace(0.0, -EXP_FLOOR, 200_001), -np.random.default_rng(0).exponential(3.0, 10_000)])
    mantissa, bits = np.empty_like(y), np.empty(y.size, np.int64)
    exp_kernel(y, 0.0, mantissa, bits)
    got = mantissa * bits.view(np.float64)
    np.testing.assert_allclose(got, np.exp(y), rtol=2.3e-16, atol=0)
    exp_kernel(y + 5.0, 5.0, mantissa, bits)  # the shift is subtracted first
    np.testing.assert_allclose(mantissa * bits.view(np.float64), np.exp(y), rtol=1e-15, atol=0)


@pytest.mark.parametrize("preset", [lsa.PAPER_2D, lsa.PAPER_CR5], ids=lambda p: p.name)
@pytest.mark.parametrize("beta_scale", [1e-3, 1.0, 300.0])  # nearly flat, the paper's, so sharp most terms underflow
def test_log_z_matches_the_specification_in_2d_and_3d(preset, beta_scale):
    model = lsa.SharedAutonomy.from_preset(preset, lam=0.0).model
    model = lsa.UserModel(model.beta_r * beta_scale, model.lambda_e, model.dt, model.actions)
    rng = np.random.default_rng(3)
    goal = preset.goals_array()[0]
    reach = model.dt * preset.vmax
    states = np.vstack([rng.uniform(preset.workspace_lo, preset.workspace_hi, (200, preset.dim)),
                        goal + rng.normal(0, reach, (200, preset.dim)), goal[None]])  # the goal itself: d = 0
    want = model.log_normaliser_kernel(states, goal[None])[:, 0]
    norm, axes = exact_normaliser(model), action_axes(model.actions)
    got = [log_z_kernel(s, goal, float(np.linalg.norm(goal - s)), axes, model.action_speeds, norm, model.dt,
                        model.lambda_e, log_z_work(axes)) for s in states]
    np.testing.assert_allclose(got, want, rtol=1e-13, atol=1e-12)


LOOP = '''
import numba as nb
import numpy as np
from lsa.sim.kernels import serial_and_parallel


def _ids(out):
    for i in nb.prange(out.shape[0]):
        out[i] = nb.get_thread_id()


IDS = serial_and_parallel(_ids)
for parallel in (True, False):
    out = np.zeros(4096, np.int64)
    IDS[parallel](out)
    print(parallel, len(set(out.tolist())))
'''


def test_the_serial_and_parallel_twins_stay_apart_in_the_cache(tmp_path):
    """Both compiled in one run, then both loaded from numba's cache in the next: each keeps its own code."""
    import os
    import subprocess
    import sys

    (tmp_path / "loop.py").write_text(LOOP)
    threads = int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count() or 1))
    if threads < 2:
        pytest.skip("one thread: the parallel twin cannot be told apart")
    (tmp_path / "numba").mkdir()
    env = {**os.environ, "LSA_NUMBA_CACHE": str(tmp_path / "numba")}  # lsa.sim.cache's folder, not the kit's
    for run in ("compiled", "from the cache"):
        out = subprocess.run([sys.executable, "loop.py"], cwd=tmp_path, capture_output=True, text=True, check=True,
                             env=env)
        assert out.stdout.split() == ["True", str(threads), "False", "1"], (run, out.stdout, out.stderr)
    assert len(list((tmp_path / "numba").rglob("loop._ids*.nbi"))) == 2


def test_the_fits_log_z_and_its_derivatives_match_the_specification():
    model = lsa.SharedAutonomy.from_preset(lsa.PAPER_CR5, lam=0.0).model
    rng = np.random.default_rng(4)
    goals = lsa.PAPER_CR5.goals_array()
    states = rng.uniform(lsa.PAPER_CR5.workspace_lo, lsa.PAPER_CR5.workspace_hi, (50, 3))
    unit = lsa.UserModel(1.0, 0.0, model.dt, model.actions)  # λ_e = 0: the progress alone
    progress = np.ascontiguousarray(np.moveaxis(unit.reward_kernel(
        model.actions, states[:, None, :], goals, model.action_speeds), 1, 2))
    out = log_z_moments(progress, model.action_speeds, model.beta_r, model.lambda_e)
    np.testing.assert_allclose(out[0], model.log_normaliser_kernel(states, goals), rtol=1e-13, atol=1e-12)
    step = 1e-4 * model.beta_r  # E[r] is d log Z / d β_r and Var[r] its derivative: central differences
    up, down = (log_z_moments(progress, model.action_speeds, model.beta_r + h, model.lambda_e) for h in (step, -step))
    np.testing.assert_allclose((up[0] - down[0]) / (2 * step), out[1], rtol=1e-6, atol=1e-9 * np.abs(out[1]).max())
    np.testing.assert_allclose((up[1] - down[1]) / (2 * step), out[2], rtol=1e-4, atol=1e-9 * np.abs(out[2]).max())


# Stages that mirror no one function: small vector helpers.
HELPERS = {"length_kernel", "distance_kernel", "unit_kernel", "argmax_kernel", "offsets_kernel", "step_scratch",
           "log_z_work", "exp_kernel", "catmull_rom_kernel", "direction_kernel"}
MIRRORS = re.compile(r"^Mirrors ([\w.]+?)(?: \(Eq\. (\d+)\))?\.$")


def _stages():
    from numba.core.registry import CPUDispatcher

    from lsa.sim import engine, kernels
    from lsa.stats import logz

    for module in (kernels, engine, logz):
        for name, obj in vars(module).items():
            if isinstance(obj, CPUDispatcher) and obj.py_func.__module__ == module.__name__ and not name.startswith("_"):
                yield name, obj.py_func


def test_every_compiled_stage_names_its_twin_and_equation_on_one_line():
    """The pattern the equation map is generated from: ``Mirrors lsa.core.<module>.<function> (Eq. N).``"""
    import importlib

    from lsa.core.equations import equation_table

    where = {f"lsa.core.{w}": eq for eq, _, w in equation_table()}
    named = 0
    for name, func in _stages():
        lines = [m for line in (func.__doc__ or "").splitlines() if (m := MIRRORS.match(line.strip()))]
        if name in HELPERS:
            continue
        assert len(lines) == 1, f"{name}: no single 'Mirrors <twin> (Eq. N).' line"
        twin, eq = lines[0].group(1), lines[0].group(2)
        parts = twin.split(".")
        for cut in range(len(parts) - 1, 0, -1):  # the longest importable module, then attributes
            try:
                target = importlib.import_module(".".join(parts[:cut]))
                break
            except ModuleNotFoundError:
                continue
        for attr in parts[cut:]:
            target = getattr(target, attr)
        assert callable(target), twin
        if twin in where:
            assert eq is not None and int(eq) == where[twin], f"{name}: {twin} is Eq. {where[twin]}, not {eq}"
        named += 1
    assert named >= 30


def test_the_twin_check_sees_a_stage_without_its_line():
    """The check itself can fail: a docstring that names no twin, or a wrong equation, is not matched."""
    assert MIRRORS.match("Mirrors lsa.core.model.UserModel.reward (Eq. 5).").groups() == (
        "lsa.core.model.UserModel.reward", "5")
    assert MIRRORS.match("Mirrors ``lsa.core.model.UserModel.reward``") is None
    assert MIRRORS.match("Mirrors lsa.sim.stick.user_input.").groups() == ("lsa.sim.stick.user_input", None)
