"""Input checks shared by the core: each error names the bad parameter and value."""

from __future__ import annotations

import numpy as np


def finite_array(name: str, value, *, dim: int | None = None, ndim: int | None = None) -> np.ndarray:
    """``value`` as a float array; ValueError if non-finite or of the wrong dimension."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of numbers, got {value!r}") from None
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension(s), got shape {arr.shape}")
    if dim is not None and (arr.ndim == 0 or arr.shape[-1] != dim):
        raise ValueError(f"{name} has shape {arr.shape}; its last axis must be {dim} to match the goals")
    if not np.isfinite(arr).all():
        raise ValueError(f"{name} must be finite, got {value!r}")
    return arr


def goals_array(goals, *, min_goals: int = 1) -> np.ndarray:
    g = finite_array("goals", goals, ndim=2)
    if g.shape[0] < min_goals:
        raise ValueError(f"goals: need at least {min_goals} goals, got {g.shape[0]}")
    if len(np.unique(g, axis=0)) < g.shape[0]:
        raise ValueError(f"goals: two goals are at the same place, got {goals!r}")
    return g


def number(name: str, value) -> float:
    """A real number (bools and strings are refused by name, not by a cryptic numpy error)."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise ValueError(f"{name} must be a number, got {value!r}")
    return float(value)


def whole(name: str, value, lo: int = 1) -> int:
    """A whole number >= lo (2.7 is refused, not truncated)."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < lo:
        raise ValueError(f"{name} must be a whole number >= {lo}, got {value!r}")
    return int(value)


def one_of(name: str, value, allowed) -> str:
    if value not in allowed:
        raise ValueError(f"{name} must be one of {tuple(allowed)}, got {value!r}")
    return value


def positive(name: str, value: float) -> float:
    value = number(name, value)
    if not (np.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be > 0, got {value!r}")
    return float(value)


def non_negative(name: str, value: float) -> float:
    value = number(name, value)
    if not (np.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be >= 0, got {value!r}")
    return float(value)


def in_range(name: str, value: float, lo: float, hi: float, *, hi_open: bool = False) -> float:
    value = number(name, value)
    ok = np.isfinite(value) and lo <= value and (value < hi if hi_open else value <= hi)
    if not ok:
        bracket = ")" if hi_open else "]"
        raise ValueError(f"{name} must be in [{lo}, {hi}{bracket}, got {value!r}")
    return float(value)


def distribution(name: str, value, n: int) -> np.ndarray:
    """A probability vector of length n (non-negative, finite, sums to 1)."""
    b = np.asarray(value, dtype=float)
    if b.shape != (n,):
        raise ValueError(f"{name} must have shape ({n},) for {n} goals, got {b.shape}")
    if not (np.all(np.isfinite(b)) and np.all(b >= 0) and abs(b.sum() - 1.0) < 1e-6):
        raise ValueError(f"{name} must be a probability distribution (>= 0, sum 1), got {value!r}")
    return b
