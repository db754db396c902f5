"""import lsa puts OpenMP's idle threads to sleep (lsa.sim.cache.WAIT_POLICY) unless the user chose otherwise."""

import os
import subprocess
import sys

import pytest

PROBE = "import os, lsa; print(os.environ.get('OMP_WAIT_POLICY'))"


@pytest.mark.parametrize(("given", "seen"), [(None, "PASSIVE"), ("ACTIVE", "ACTIVE")])
def test_import_lsa_sets_the_wait_policy_unless_set(given, seen):
    env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    if given is not None:
        env["OMP_WAIT_POLICY"] = given
    done = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    assert done.stdout.strip() == seen
