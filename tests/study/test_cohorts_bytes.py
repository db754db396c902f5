"""Same seed, same bytes: the SYNTHETIC cohorts, simulated on both cores, equal the committed digests
(``lsa/study/synthetic_digests.json``), which the kit wrote one participant at a time."""

import os
from pathlib import Path

import pytest

from lsa import cohorts as cohorts_cli
from lsa.study import synthetic


def _fast_cohorts(tmp_path_factory) -> Path:
    """make test simulates the small cohorts once, on two workers, into $LSA_TEST_OUT; alone, simulate two
    plane participants on two workers here."""
    shared = os.environ.get("LSA_TEST_OUT")
    root = Path(shared) / "data" / "raw" / "synthetic" if shared else None
    if root is None or not (root / "plane").is_dir():
        root = tmp_path_factory.mktemp("bytes") / "synthetic"
        synthetic.generate("plane", root, participants=2, progress=False, workers=2)
    return root


@pytest.fixture(scope="module")
def fast_root(tmp_path_factory):
    return _fast_cohorts(tmp_path_factory)


def test_parallel_cohorts_equal_the_committed_bytes(fast_root):
    checked = [p for p in sorted((fast_root / "plane").iterdir()) if p.is_dir()]
    assert checked, "no simulated participant to check"
    for name in ("plane", "cr5"):
        if (fast_root / name).is_dir():
            assert synthetic.check_digests(name, fast_root) == [], f"{name}: bytes differ from the committed digests"


def test_a_changed_byte_is_caught(fast_root, tmp_path):
    import shutil

    copy = tmp_path / "synthetic" / "plane" / "S01"
    shutil.copytree(fast_root / "plane" / "S01", copy)
    trial = copy / "trial-003.json"
    trial.write_bytes(trial.read_bytes().replace(b"0", b"1", 1))
    assert synthetic.check_digests("plane", tmp_path / "synthetic") == ["S01"]


def test_the_command_stops_on_changed_bytes(fast_root, tmp_path):
    """make data's check: a finished participant whose bytes moved stops the command with one line."""
    import shutil

    root = tmp_path / "synthetic"
    shutil.copytree(fast_root / "plane" / "S01", root / "plane" / "S01")
    frames = root / "plane" / "S01" / "trial-002-frames.csv"
    frames.write_bytes(frames.read_bytes() + b"\n")
    with pytest.raises(SystemExit) as stopped:
        cohorts_cli.main(["plane", "--root", str(root), "--participants", "1"])
    message = str(stopped.value.code)
    assert "\n" not in message and "S01 differ from the bytes" in message, message
