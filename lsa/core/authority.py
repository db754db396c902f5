"""Confidence- and distance-aware authority allocation (Eqs. 10-13)."""

from __future__ import annotations

import numpy as np

from lsa.core import checks
from lsa.core.model import norm


class Authority:
    """User authority β(b, d) (Eqs. 11-13) and the blend of Eq. 10.

    Parameters
    ----------
    beta_base, beta_min : float
        Baseline and minimum user authority, 0 <= beta_min <= beta_base <= 1.
    b_thresh : float
        Confidence below which the robot takes no extra authority, in [0, 1).
    d_min, d_max : float
        Distances (length) between which robot authority ramps up, d_min < d_max.
    eps : float
        Speed below which the stick counts as released (Eq. 10).

    Examples
    --------
    >>> import lsa
    >>> auth = lsa.Authority(beta_base=0.6, beta_min=0.2, b_thresh=0.6, d_min=100, d_max=800, eps=1.0)
    >>> float(auth.beta(1.0, 50.0))
    0.2
    """

    def __init__(self, beta_base: float, beta_min: float, b_thresh: float, d_min: float,
                 d_max: float, eps: float):
        self.beta_base = checks.in_range("beta_base", beta_base, 0.0, 1.0)
        self.beta_min = checks.in_range("beta_min", beta_min, 0.0, 1.0)
        if beta_min > beta_base:
            raise ValueError(f"beta_min={beta_min!r} must not exceed beta_base={beta_base!r}")
        self.b_thresh = checks.in_range("b_thresh", b_thresh, 0.0, 1.0, hi_open=True)
        self.d_min = checks.non_negative("d_min", d_min)
        self.d_max = checks.non_negative("d_max", d_max)
        if d_min >= d_max:
            raise ValueError(f"d_min={d_min!r} must be less than d_max={d_max!r}")
        self.eps = checks.non_negative("eps", eps)

    def confidence_modulation(self, b):
        """Eq. 12: α(b) = clip((b − b_thresh) / (1 − b_thresh), 0, 1)."""
        b = np.asarray(b, dtype=float)
        if not np.all((b >= 0) & (b <= 1)):
            raise ValueError(f"confidence b must be in [0, 1], got {b!r}")
        return self.confidence_modulation_kernel(b)

    def distance_modulation(self, d):
        """Eq. 13: γ(d) = clip((d_max − d) / (d_max − d_min), 0, 1)."""
        d = np.asarray(d, dtype=float)
        if not np.all(np.isfinite(d) & (d >= 0)):
            raise ValueError(f"distance d must be finite and >= 0, got {d!r}")
        return self.distance_modulation_kernel(d)

    def beta(self, b, d):
        """Eq. 11: β = β_base − α(b) γ(d) (β_base − β_min); broadcasts over b and d."""
        return self.beta_kernel(self.confidence_modulation(b), self.distance_modulation(d))

    # Kernels of Eqs. 10-13 on checked inputs.
    def confidence_modulation_kernel(self, b):
        return np.clip((b - self.b_thresh) / (1.0 - self.b_thresh), 0.0, 1.0)

    def distance_modulation_kernel(self, d):
        return np.clip((self.d_max - d) / (self.d_max - self.d_min), 0.0, 1.0)

    def beta_kernel(self, alpha, gamma):
        return self.beta_base - alpha * gamma * (self.beta_base - self.beta_min)

    def blend(self, a_h, a_r, beta):
        """Eq. 10: a = a_R if ‖a_H‖ < ε, else β a_H + (1 − β) a_R (row-wise)."""
        a_h = checks.finite_array("a_h", a_h)
        a_r = checks.finite_array("a_r", a_r, dim=a_h.shape[-1])
        beta = np.asarray(beta, dtype=float)
        if not np.all((beta >= 0) & (beta <= 1)):
            raise ValueError(f"beta must be in [0, 1], got {beta!r}")
        return self.blend_kernel(a_h, a_r, beta)

    def blend_kernel(self, a_h, a_r, beta, speed=None):
        """Eq. 10 on checked inputs; ``speed`` is ‖a_H‖ when the caller has it."""
        if a_h.ndim == 1 and speed is not None:  # one step: a branch, not a row-wise np.where
            return a_r.copy() if speed < self.eps else beta * a_h + (1.0 - beta) * a_r
        beta = np.asarray(beta)[..., None]
        released = (norm(a_h) if speed is None else np.asarray(speed))[..., None] < self.eps
        return np.where(released, a_r, beta * a_h + (1.0 - beta) * a_r)
