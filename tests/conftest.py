import json
import os
import urllib.request
from pathlib import Path

import numpy as np
import pytest

import lsa

SHARED = Path(__file__).resolve().parents[1].parent / "shared"


@pytest.fixture
def tiny_model():
    """Two actions, unit dt and rationality, no effort: every number is hand-workable."""
    return lsa.UserModel(beta_r=1.0, lambda_e=0.0, dt=1.0, actions=np.array([[0.0, 0.0], [1.0, 0.0]]))


def cr5_data_dir() -> Path | None:
    """The published CR5 logs: $LSA_CR5_DATA, else ../shared when present."""
    env = os.environ.get("LSA_CR5_DATA")
    path = Path(env) if env else SHARED / "paper-data" / "cr5-study"
    return path if path.is_dir() else None


@pytest.fixture
def paper_system():
    return lsa.SharedAutonomy.from_preset(lsa.PAPER_2D, lam=5.0)


# End-to-end tests: real servers, browsers, kernels, clusters, `make`, processes killed mid-run. They carry the `e2e`
# marker, so that `pytest -m "not e2e"` (make test-fast) runs the fast tests alone. A file, or one test of a file
# (a file is filed under the layer it tests; tests/e2e holds those that drive the whole kit: browser, hub, make).
E2E = (
    "tests/e2e/test_browser.py",  # Chromium against JupyterLab and Voilà
    "tests/e2e/test_browser_layout.py",
    "tests/e2e/test_hub.py",  # JupyterHub with two students
    "tests/e2e/test_make.py",  # make itself
    "tests/study/test_live_kernel.py",  # a real Jupyter kernel
    # Voilà started and stopped
    "tests/commands/test_serve.py::test_stopping_the_command_stops_voila_and_frees_its_port",
    "tests/e2e/test_lab.py::test_make_lab_starts_here_without_the_news_popup",
    "tests/study/test_book.py::test_the_book_shows_figures_and_formulas_offline",  # Chromium reads the built book
    # kill -9 of a cohort process
    "tests/commands/test_resume.py::test_a_cohort_killed_mid_run_resumes_to_the_same_bytes",
    "tests/commands/test_resume.py::test_a_run_killed_while_writing_the_marker_resumes_and_regenerates",
    "tests/sim/test_sweep.py::test_the_same_sweep_on_a_dask_cluster_gives_the_same_table",  # a local Dask cluster
    "tests/sim/test_open_questions.py::test_the_suite_is_the_same_on_the_kit_the_engine_and_a_dask_cluster",
    # compiles in fresh processes
    "tests/sim/test_cache.py::test_a_missing_shared_cache_compiles_privately_with_one_line",
    "tests/sim/test_cache.py::test_a_read_only_empty_shared_cache_compiles_privately_with_one_line",
    "tests/sim/test_cache.py::test_a_built_read_only_shared_cache_is_read_not_compiled",
    "lsa/sim/sweep.py::lsa.sim.sweep",  # the doctest spawns worker processes
)

# Under `--dist loadgroup` (make test) a file is one unit of work, as with loadfile, except the browser tests: those
# that drive JupyterLab share one server and run on one worker, the Voilà ones may run on the other. Units start
# longest first, so that no long file starts last and leaves one core idle; the seconds are a rough measurement
# (loaded machine) that only orders the start, and a unit not listed starts after these, in collection order.
BROWSER_LAB, BROWSER_VOILA = "browser-lab", "browser-voila"
BROWSER_FILES = ("tests/e2e/test_browser.py", "tests/e2e/test_browser_layout.py")
LONGEST = {BROWSER_LAB: 400, BROWSER_VOILA: 220, "lsa/sim/sweep.py": 140, "tests/sim/test_sweep.py": 125,
           "tests/core/test_properties.py": 100, "tests/sim/test_open_questions.py": 95,
           "tests/sim/test_cache.py": 95, "tests/study/test_book.py": 85, "tests/commands/test_resume.py": 60,
           "tests/data/test_paperdata.py": 55, "tests/sim/test_studies.py": 55,
           "tests/sim/test_participants.py": 50, "tests/stats/test_replay.py": 45, "tests/stats/test_fit.py": 40,
           "tests/data/test_collect.py": 40}


def pytest_configure(config):
    config.addinivalue_line("markers", "e2e: end-to-end (servers, browsers, kernels, clusters, make); "
                                       "deselect with -m 'not e2e'")


def _unit(item) -> str:
    path = item.nodeid.split("::")[0]
    if path in BROWSER_FILES:
        return BROWSER_LAB if "lab" in item.fixturenames else BROWSER_VOILA
    return path


@pytest.hookimpl(tryfirst=True)  # before -m deselects by marker
def pytest_collection_modifyitems(config, items):
    for item in items:
        if any(item.nodeid == e or item.nodeid.startswith((e + "::", e + "[")) for e in E2E):
            item.add_marker(pytest.mark.e2e)
        item.add_marker(pytest.mark.xdist_group(_unit(item)))
    # a stable sort: the same order in every worker, as xdist requires, and each unit's tests stay together
    first = {unit: rank for rank, unit in enumerate(sorted(LONGEST, key=LONGEST.get, reverse=True))}
    seen = {}
    for item in items:
        seen.setdefault(_unit(item), len(seen))
    items.sort(key=lambda item: (first.get(_unit(item), len(first)), seen[_unit(item)]))


@pytest.fixture(scope="session")
def _lab_server():
    from test_browser import running_lab

    with running_lab() as served:
        yield served


@pytest.fixture
def lab(_lab_server):
    """One JupyterLab per worker for every browser test that drives it (starting one took 9-12 s). After each test
    its kernels are shut down, so that the next test opens its notebook in a fresh kernel, as with a server of its
    own."""
    yield _lab_server
    api, auth = f"{_lab_server['url']}/api/kernels", {"Authorization": f"token {_lab_server['token']}"}
    with urllib.request.urlopen(urllib.request.Request(api, headers=auth), timeout=30) as answer:
        kernels = json.load(answer)
    for kernel in kernels:
        urllib.request.urlopen(urllib.request.Request(f"{api}/{kernel['id']}", headers=auth, method="DELETE"),
                               timeout=30).close()


@pytest.fixture(scope="module")
def browser():
    """Headless Chromium for one browser test file (Playwright's sync API allows one at a time in a process)."""
    from test_browser import CHROMIUM, FLAGS, sync_playwright

    with sync_playwright() as pw:
        chromium = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=FLAGS)
        yield chromium
        chromium.close()
