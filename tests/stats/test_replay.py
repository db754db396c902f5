"""lsa.stats.replay and the AUTHORS presets: the published robot, frame for frame."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from conftest import cr5_data_dir

from lsa.core.presets import AUTHORS_2D, AUTHORS_CR5, PAPER_CR5
from lsa.data import paperdata
from lsa.stats import replay

DATA = cr5_data_dir()
needs_data = pytest.mark.skipif(DATA is None and os.environ.get("CI") != "true",
                                reason="published CR5 logs missing: run `make fetch-paper-data`")
ERRORS = ["belief_err", "beta_err", "a_r_err", "action_err"]


@pytest.fixture(scope="module")
def published_mm():
    if DATA is None:
        pytest.fail("CI must have the published CR5 logs at ../shared/paper-data/cr5-study")
    return paperdata.read_cr5_study(DATA, length_unit="mm")


@needs_data
def test_authors_cr5_replays_every_published_frame(published_mm):
    trials, frames = published_mm
    table = replay.replay(trials, frames, AUTHORS_CR5)
    assert len(table) == 150 and table.frames.sum() == 28044
    assert table[["belief_err", "beta_err"]].to_numpy().max() < 1e-9
    assert table[["a_r_err", "action_err"]].to_numpy().max() < 1e-9  # mm/s


# Each option changed alone, to the PAPER presets' value (the 30 Hz period for the horizons); each moves frames.
SINGLE_CHANGES = {
    "normaliser": "actions", "reward_horizon": None, "legibility_horizon": 0.05, "q_horizon": 1 / 30,
    "update_order": "act-then-update", "candidates": "cone", "belief_floor": 1e-6,
}


@needs_data
@pytest.mark.parametrize("option", sorted(SINGLE_CHANGES))
def test_no_option_is_inert(published_mm, option):
    trials, frames = published_mm
    first = trials.participant.unique()[:2]  # 20 trials, both λ
    table = replay.replay(trials[trials.participant.isin(first)], frames[frames.participant.isin(first)],
                          AUTHORS_CR5.replace(**{option: SINGLE_CHANGES[option]}))
    assert (table[ERRORS] > 1e-6).any(axis=1).any(), f"changing {option} alone changed no frame"


def test_floor_kind_matters_once_a_goal_is_nearly_lost():
    """With the authors' 1e-100 the two kinds agree on every published frame (documented in
    the presets); at the kit's 1e-6 they differ, so the option is not inert either."""
    beliefs = {}
    for kind in ("mix", "additive"):
        system = lsa_system(AUTHORS_2D.replace(floor_kind=kind, belief_floor=1e-6))
        s = np.array([665.0, 300.0])  # between the goals: a push at Goal 0 is ~3.6 nats against Goal 1
        for _ in range(30):
            rec = system.step(s, 50.0 * (np.array([650.0, 290.0]) - s) / np.linalg.norm([15.0, 10.0]))
        beliefs[kind] = rec.belief[1]
    # mix settles where b = r b + f, additive where b = r (b + f): apart by the factor r per frame
    assert beliefs["additive"] < 0.1 * beliefs["mix"]


def lsa_system(preset, lam=5.0):
    import lsa

    return lsa.SharedAutonomy.from_preset(preset, lam)


def test_authors_2d_matches_hand_worked_frames():
    """Two frames of the authors' 2D loop, worked with plain numpy from authors-code.md: belief
    first (velocity as displacement, no Z, β_r 0.1, log(b + 1e-100)), then 11 angles in ±1 rad
    scored λ·L + Q with Q over 0.1 s, then β and the blend."""
    goals = np.array([[650.0, 290.0], [680.0, 310.0]])
    s, u, lam = np.array([100.0, 300.0]), np.array([50.0, 10.0]), 5.0

    def reward(a, s):  # per goal; the effort term cancels without Z, but is kept as in their code
        return np.linalg.norm(goals - s, axis=1) - np.linalg.norm(goals - (s + a), axis=1) - np.linalg.norm(a)

    b = np.array([0.5, 0.5])
    system = lsa_system(AUTHORS_2D, lam)
    for _ in range(2):
        log_b = np.log(b + 1e-100) + 0.1 * reward(u, s)
        b = np.exp(log_b - np.logaddexp.reduce(log_b))
        target = int(np.argmax(b))
        to_goal = goals[target] - s
        heading = np.arctan2(to_goal[1], to_goal[0])
        angles = heading + np.linspace(-1.0, 1.0, 11)
        cands = 50.0 * np.column_stack([np.cos(angles), np.sin(angles)])
        leg = np.array([0.1 * (reward(c, s)[target] - reward(c, s)[1 - target]) for c in cands])
        q = -np.linalg.norm(goals[target] - (s + 0.1 * cands), axis=1)
        a_r = cands[int(np.argmax(lam * leg + q))]
        d = np.linalg.norm(to_goal)
        alpha = np.clip((b[target] - 0.6) / 0.4, 0, 1)
        gamma = np.clip((800.0 - d) / 700.0, 0, 1)
        beta = 0.6 - alpha * gamma * 0.4
        rec = system.step(s, u)
        np.testing.assert_allclose(rec.belief, b, rtol=0, atol=1e-12)
        np.testing.assert_allclose(rec.a_r, a_r, rtol=0, atol=1e-9)
        assert rec.beta == pytest.approx(beta, abs=1e-12)
        np.testing.assert_allclose(rec.action, beta * u + (1 - beta) * a_r, rtol=0, atol=1e-9)
        s = s + (1 / 30) * rec.action


def test_paper_cr5_replays_at_the_authors_geometry():
    system = replay.at_geometry(PAPER_CR5)
    assert system.length_unit == "m" and system.goals[1] == pytest.approx((0.7, -0.05, 0.35))
    assert system.d_workspace == pytest.approx(AUTHORS_CR5.d_workspace / 1000)
    assert system.beta_r == PAPER_CR5.beta_r  # the equations stay the paper's


def _run(*args):
    return subprocess.run([sys.executable, "-m", "lsa.replay", *args], capture_output=True, text=True)


def test_command_refuses_bad_input_in_one_line(tmp_path):
    bad_folder = _run("cr5", "--data", str(tmp_path), "--out", str(tmp_path / "x.csv"))
    assert bad_folder.returncode == 2 and "no participant files" in bad_folder.stderr
    assert "Traceback" not in bad_folder.stderr and len(bad_folder.stderr.strip().splitlines()) == 1
    (tmp_path / "P01.json").write_text(json.dumps({"participant_info": {"participant_id": "P01"}}))
    missing = _run("cr5", "--data", str(tmp_path), "--out", str(tmp_path / "x.csv"))
    assert missing.returncode == 2 and "P01" in missing.stderr and "Traceback" not in missing.stderr
    unknown = _run("cr5", "--data", str(tmp_path), "--preset", "papr_cr5", "--out", str(tmp_path / "x.csv"))
    assert unknown.returncode == 2 and "papr_cr5" in unknown.stderr and "Traceback" not in unknown.stderr


@needs_data
def test_command_writes_the_table(tmp_path):
    first = sorted(DATA.glob("P*.json"))[0]
    folder = tmp_path / "one"
    folder.mkdir()
    for path in (first, DATA / f"Scores_{first.stem}.xlsx"):
        (folder / path.name).write_bytes(path.read_bytes())
    out = tmp_path / "r.csv"
    refused = _run("cr5", "--data", str(folder), "--preset", "authors_cr5", "--out", str(out))
    assert refused.returncode == 2 and "--allow-modified" in refused.stderr  # one published participant of 15
    done = _run("cr5", "--data", str(folder), "--preset", "authors_cr5", "--out", str(out), "--allow-modified")
    assert done.returncode == 0, done.stderr
    assert len(done.stderr.strip().splitlines()) == 1 and done.stderr.startswith("warning:")
    assert "trials off by more than 1e-9: 0 of 10" in done.stdout
    header = out.read_text().splitlines()[0]
    assert header == "participant,round,lam,frames,belief_err,beta_err,a_r_err,action_err"
