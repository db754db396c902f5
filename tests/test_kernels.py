"""The compiled helpers every engine shares (lsa.sim.kernels) against numpy and the per-equation kit."""

import numpy as np
import pytest

import lsa
from lsa.sim.batch import exact_normaliser
from lsa.sim.kernels import EXP_FLOOR, action_axes, exp_kernel, log_z_kernel, log_z_work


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
