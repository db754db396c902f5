"""Measures of a trial computed from its frames (Eq. 14)."""

from __future__ import annotations

import numpy as np


def control_effort(a_h) -> float:
    """Eq. 14: the mean over timesteps of ‖a_H^t‖₂.

    Examples
    --------
    >>> control_effort([[3.0, 4.0], [0.0, 0.0]])
    2.5
    """
    a_h = np.asarray(a_h, dtype=float)
    if a_h.ndim != 2 or len(a_h) == 0:
        raise ValueError(f"a_h must be a non-empty (n_steps, D) array, got shape {a_h.shape}")
    return float(np.linalg.norm(a_h, axis=1).mean())
