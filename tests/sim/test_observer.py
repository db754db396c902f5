"""The simulated observer reads the robot as a person could: its belief moves with the robot's at every λ."""

import numpy as np
import pytest

import lsa
from lsa.sim.participants import SimulatedParticipant
from lsa.sim.studies import simulate_plane_study

LAG = SimulatedParticipant(0).delay_frames(lsa.PAPER_2D) - 1  # frames between a motion and its reading


def _logit(p):
    return np.log(p / (1 - p))


@pytest.fixture(scope="module")
def run():
    return simulate_plane_study(participants=6, phases=(1,), frames=True)


@pytest.mark.parametrize("lam", [0.0, 5.0, 10.0])
def test_observer_belief_moves_with_the_robots(run, lam):
    """Per trial, the change of the robot's belief logit at frame t against the observer's at t + LAG
    (when it reads that frame's motion), over the frames where the robot's belief is not pinned at its floor;
    and across trials, the two beliefs halfway through."""
    frames = run.frames.merge(run.trials[["participant", "trial", "lam"]], on=["participant", "trial"])
    r, pause = [], []
    for _, trial in frames[frames.lam == lam].groupby(["participant", "trial"]):
        b, o = trial.belief_1.to_numpy(), trial.sim_observer_1.to_numpy()
        db, do = np.diff(_logit(b))[:-LAG], np.diff(_logit(o))[LAG:]
        free = ((b > 1e-3) & (b < 1 - 1e-3))[: db.size]
        if free.sum() > 20 and do[free].std() > 0:
            r.append(np.corrcoef(db[free], do[free])[0, 1])
        pause.append(_logit(np.array([b[b.size // 2], o[o.size // 2]])))
    # measured: 0.83 / 0.25 / 0.21 (increments) and 0.55 / 0.79 / 0.73 (mid-trial); reading a − a_H instead
    # (the noisy input it never perceives) gave -0.95 / 0.06 / 0.03 and -0.95 / 0.77 / 0.67
    assert len(r) >= 10
    assert np.median(r) > 0.15, f"median per-trial correlation of belief changes {np.median(r):.2f} at λ = {lam:g}"
    level = np.corrcoef(np.array(pause).T)[0, 1]
    assert level > 0.4, f"mid-trial belief logits correlate {level:.2f} across trials at λ = {lam:g}"
