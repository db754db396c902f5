"""The Boltzmann user model (Eqs. 4, 5) and the Bayesian belief update (Eq. 2).

Shapes: a state ``s`` is ``(D,)`` (or a batch ``(..., D)`` broadcastable against
the actions' batch), ``goals`` is ``(G, D)``, actions are ``(..., D)``. Results
over goals come out as ``a.shape[:-1] + (G,)``. D is 2 or 3; nothing below
depends on which.
"""

from __future__ import annotations

import numpy as np

from lsa.core import checks


def action_grid(vmax: float, dim: int, n_directions: int = 72, n_speeds: int = 4) -> np.ndarray:
    """The discrete user action set A_H that normalises Eq. 4.

    ``n_directions`` unit directions (2D: evenly spaced angles; 3D: a Fibonacci
    sphere) times ``n_speeds`` speeds ``vmax * k / n_speeds`` (k = 1..n_speeds),
    plus the zero action. Returns ``(n_directions * n_speeds + 1, dim)``.
    """
    checks.positive("vmax", vmax)
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    if n_directions < 3 or n_speeds < 1:
        raise ValueError(f"need n_directions >= 3 and n_speeds >= 1, got {n_directions}, {n_speeds}")
    dirs = unit_directions(n_directions, dim)
    speeds = vmax * np.arange(1, n_speeds + 1) / n_speeds
    moves = (speeds[:, None, None] * dirs[None]).reshape(-1, dim)
    return np.vstack([np.zeros((1, dim)), moves])


def unit_directions(n: int, dim: int) -> np.ndarray:
    """n evenly spread unit vectors: angles on the circle, or a Fibonacci sphere."""
    if dim == 2:
        ang = 2 * np.pi * np.arange(n) / n
        return np.column_stack([np.cos(ang), np.sin(ang)])
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    r = np.sqrt(1 - z**2)
    phi = np.pi * (1 + 5**0.5) * k
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


def norm(x: np.ndarray) -> np.ndarray:
    """Euclidean norm over the last axis (cheaper per call than np.linalg.norm)."""
    return np.sqrt(np.einsum("...d,...d->...", x, x))


def _logsumexp(x: np.ndarray, axis: int) -> np.ndarray:
    m = np.max(x, axis=axis, keepdims=True)
    return np.squeeze(m, axis) + np.log(np.sum(np.exp(x - m), axis=axis))


class UserModel:
    """Boltzmann-rational user of Eq. 4 with the progress-minus-effort reward of Eq. 5.

    Parameters
    ----------
    beta_r : float
        Rationality, 1/length (Eq. 4). Larger means a more deterministic user.
    lambda_e : float
        Effort weight, seconds (Eq. 5): reward length lost per unit of speed.
    dt : float
        Control period, seconds. The reward looks at ``s + dt * a`` (Eq. 5), so
        the evidence per second does not depend on the loop rate.
    actions : array (M, D)
        The discrete action set over which Eq. 4 is normalised (see ``action_grid``).

    Examples
    --------
    >>> import numpy as np, lsa
    >>> m = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1/30, actions=lsa.action_grid(50.0, 2))
    >>> goals = np.array([[650.0, 290.0], [680.0, 310.0]])
    >>> m.log_prob(np.array([50.0, 0.0]), np.array([100.0, 300.0]), goals).shape
    (2,)
    """

    def __init__(self, beta_r: float, lambda_e: float, dt: float, actions):
        self.beta_r = checks.positive("beta_r", beta_r)
        self.lambda_e = checks.non_negative("lambda_e", lambda_e)
        self.dt = checks.positive("dt", dt)
        self.actions = checks.finite_array("actions", actions, ndim=2)
        if self.actions.shape[0] < 2:
            raise ValueError(f"actions must hold at least 2 actions, got {self.actions.shape[0]}")
        self.action_speeds = norm(self.actions)

    @property
    def dim(self) -> int:
        return self.actions.shape[1]

    def reward(self, a, s, goals) -> np.ndarray:
        """Eq. 5: R(a, s, θ) = ‖θ − s‖ − ‖θ − (s + Δt·a)‖ − λ_e‖a‖, for every goal θ."""
        goals, s, a = self._inputs(a, s, goals)
        return self.reward_kernel(a, s, goals, norm(a))

    def log_normaliser(self, s, goals) -> np.ndarray:
        """log Z(s, θ) of Eq. 4 over the action set; shape ``s.shape[:-1] + (G,)``."""
        goals = checks.goals_array(goals)
        return self.log_normaliser_kernel(checks.finite_array("s", s, dim=goals.shape[1]), goals)

    def log_prob(self, a, s, goals) -> np.ndarray:
        """Eq. 4: log π_H(a | s, θ) = β_r R(a, s, θ) − log Z(s, θ), for every goal θ.

        ``a`` need not belong to the action set: it is scored by the same
        exponent and normalised by the set's Z, a quadrature of the continuous
        normaliser.
        """
        goals, s, a = self._inputs(a, s, goals)
        return self.log_prob_kernel(a, s, goals, self.log_normaliser_kernel(s, goals))

    # Kernels: the same equations without input checks, for callers that checked once.
    def reward_kernel(self, a, s, goals, speed):
        rel = goals - s[..., None, :]  # θ − s
        before = norm(rel)
        # ‖θ−s‖² − ‖θ−s−Δt·a‖² = 2Δt a·(θ−s) − Δt²‖a‖²; dividing by the sum of the two
        # distances gives their difference exactly, without cancelling two large numbers.
        gain = 2.0 * self.dt * np.einsum("...d,...gd->...g", a, rel) - (self.dt * speed[..., None]) ** 2
        after = np.sqrt(np.maximum(before**2 - gain, 0.0))
        progress = gain / np.maximum(before + after, np.finfo(float).tiny)
        return progress - self.lambda_e * speed[..., None]

    def log_normaliser_kernel(self, s, goals):
        r = self.reward_kernel(self.actions, s[..., None, :], goals, self.action_speeds)
        return _logsumexp(self.beta_r * r, axis=-2)

    def log_prob_kernel(self, a, s, goals, log_z):
        return self.beta_r * self.reward_kernel(a, s, goals, norm(a)) - log_z

    def _inputs(self, a, s, goals):
        goals = checks.goals_array(goals)
        d = goals.shape[1]
        if d != self.dim:
            raise ValueError(f"goals are {d}-D but the model's actions are {self.dim}-D")
        return goals, checks.finite_array("s", s, dim=d), checks.finite_array("a", a, dim=d)


def update_belief(belief, model: UserModel, a_h, s, goals, floor: float = 1e-6) -> np.ndarray:
    """Eq. 2: b'(θ) ∝ π_H(a_H | s, θ) b(θ), computed in log space.

    Each goal then keeps at least ``floor`` probability (the update_belief_kernel is mixed
    with a uniform share ``floor`` per goal), so no goal is lost for good to
    underflow and the user can still switch goals after overwhelming evidence.
    The result is always a finite distribution.
    """
    goals = checks.goals_array(goals)
    n = goals.shape[0]
    b = checks.distribution("belief", belief, n)
    checks.in_range("floor", floor, 0.0, 1.0 / n, hi_open=True)
    return update_belief_kernel(b, model.log_prob(a_h, s, goals), floor)


def update_belief_kernel(belief: np.ndarray, log_likelihood: np.ndarray, floor: float) -> np.ndarray:
    """Kernel of Eq. 2 on checked inputs: normalise b·π_H in log space, then floor."""
    with np.errstate(divide="ignore"):
        log_post = np.log(belief) + log_likelihood
    log_post -= _logsumexp(log_post, axis=-1)[..., None]
    return (1.0 - belief.shape[-1] * floor) * np.exp(log_post) + floor
