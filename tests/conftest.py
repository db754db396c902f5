import os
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
