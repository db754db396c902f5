"""The Boltzmann user model (Eqs. 4, 5) and the Bayesian belief update (Eq. 2).

Shapes: a state ``s`` is ``(D,)`` (or a batch ``(..., D)`` broadcastable against
the actions' batch), ``goals`` is ``(G, D)``, actions are ``(..., D)``. Results
over goals come out as ``a.shape[:-1] + (G,)``. D is 2 or 3; nothing below
depends on which.
"""

from __future__ import annotations

import math

import numpy as np

from lsa.core import checks
from lsa.core.presets import FLOOR_KINDS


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


TINY = np.finfo(float).tiny
# Squared lengths between these bounds come out of the plain formula with the bits of the rescaled one:
# every term that could overflow, or round differently when rescaled, is far too small to move the sum.
PLAIN_SQUARES = (2.0**-1000, 2.0**1000)


def norm(x: np.ndarray) -> np.ndarray:
    """Euclidean norm over the last axis, finite for every finite input up to 1e300.

    Each row is divided by a power of two near its largest component before
    squaring: exact, so the result has the bits of the plain formula wherever
    that one does not overflow. (When no squared length is near the ends of the
    float range, the plain formula is used: the same bits, fewer steps.)
    """
    x = np.asarray(x, dtype=float)
    squares = np.einsum("...d,...d->...", x, x)
    if squares.size and PLAIN_SQUARES[0] <= squares.min() and squares.max() <= PLAIN_SQUARES[1]:
        return np.sqrt(squares)
    scale = _power_of_two(np.abs(x).max(axis=-1, initial=0.0))
    y = x / scale[..., None]
    return scale * np.sqrt(np.einsum("...d,...d->...", y, y))


def _max_abs(x) -> float:
    return float(np.max(np.abs(x), initial=0.0))


def _power_of_two(x):
    """The power of two nearest above ``x``, elementwise (1 for 0): dividing by it is exact."""
    return np.ldexp(1.0, np.frexp(x)[1])


def _logsumexp(x: np.ndarray, axis: int) -> np.ndarray:
    m = np.max(x, axis=axis, keepdims=True)
    return np.squeeze(m, axis) + np.log(np.sum(np.exp(x - m), axis=axis))


def _logsumexp_last(x: np.ndarray) -> np.ndarray:
    """log Σ exp over the last axis, each sum in the order ``_logsumexp`` adds the action axis of an (M, G)
    array: numpy adds the rows of an (M, C) array in order, so the terms go in as (M, everything else)."""
    m = np.max(x, axis=-1)
    terms = np.exp(x - m[..., None])
    sums = np.ascontiguousarray(terms.reshape(-1, terms.shape[-1]).T).sum(axis=0)
    return m + np.log(sums.reshape(m.shape))


def _progress(gain, before, scale):
    """‖θ − s‖ − ‖θ − (s + Δt·a)‖ from gain = ‖θ − s‖² − ‖θ − (s + Δt·a)‖² and before = ‖θ − s‖, both in units of
    ``scale``: dividing the gain by the sum of the two distances gives their difference exactly, without
    cancelling two large numbers."""
    after = np.sqrt(np.maximum(before**2 - gain, 0.0))
    return scale * (gain / np.maximum(before + after, TINY))


class UserModel:
    """Boltzmann-rational user of Eq. 4 with the progress-minus-effort reward of Eq. 5.

    Parameters
    ----------
    beta_r : float
        Rationality, 1/length (Eq. 4). Larger means a more deterministic user.
    lambda_e : float
        Effort weight, seconds (Eq. 5): reward length lost per unit of speed.
    dt : float
        Δt of Eq. 5, seconds: the reward looks at ``s + dt * a``. The PAPER presets
        use the control period, so the evidence per second does not depend on the
        loop rate; the authors' code used the velocity as a displacement (1 s).
    actions : array (M, D), optional
        The discrete action set over which Eq. 4 is normalised (see ``action_grid``).
        ``None`` means no normaliser (``normalised=False``).
    normalised : bool
        Divide by Z(s, θ) as Eq. 4 does (True), or not, as the authors' code did.
        Without Z the effort term is the same for every goal and cancels in Eqs. 2 and 7.

    Examples
    --------
    >>> import numpy as np, lsa
    >>> m = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1/30, actions=lsa.action_grid(50.0, 2))
    >>> goals = np.array([[650.0, 290.0], [680.0, 310.0]])
    >>> m.log_prob(np.array([50.0, 0.0]), np.array([100.0, 300.0]), goals).shape
    (2,)
    """

    def __init__(self, beta_r: float, lambda_e: float, dt: float, actions=None, *, normalised: bool = True):
        self.beta_r = checks.positive("beta_r", beta_r)
        self.lambda_e = checks.non_negative("lambda_e", lambda_e)
        self.dt = checks.positive("dt", dt)
        self.normalised = bool(normalised)
        if actions is None:
            if self.normalised:
                raise ValueError("actions: a normalised model (Eq. 4's Z) needs an action set")
            self.actions = self.action_speeds = None
            return
        self.actions = checks.finite_array("actions", actions, ndim=2)
        if self.actions.shape[0] < 2:
            raise ValueError(f"actions must hold at least 2 actions, got {self.actions.shape[0]}")
        self.action_speeds = norm(self.actions)

    def scaled(self, dt: float) -> UserModel:
        """The same user judged over another Δt, with β_r scaled by self.dt / dt.

        To first order in the step the evidence of a move is unchanged; only how
        a long look-ahead saturates (overshooting a goal) differs.
        """
        beta_r = self.beta_r * self.dt / checks.positive("dt", dt)
        return UserModel(beta_r, self.lambda_e, dt, self.actions, normalised=self.normalised)

    @property
    def dim(self) -> int | None:
        """2 or 3; None for an unnormalised model, which works in any dimension."""
        return None if self.actions is None else self.actions.shape[1]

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
        # Lengths are divided by one power of two near the largest of them before squaring:
        # exact in floating point, so ordinary inputs give the same bits, and 1e300 stays finite.
        scale = _power_of_two(max(_max_abs(rel), self.dt * _max_abs(speed)))
        rel, a, reach = rel / scale, a / scale, self.dt * (speed[..., None] / scale)
        # ‖θ−s‖² − ‖θ−s−Δt·a‖² = 2Δt a·(θ−s) − Δt²‖a‖²
        gain = 2.0 * self.dt * np.einsum("...d,...gd->...g", a, rel) - reach**2
        return _progress(gain, norm(rel), scale) - self.lambda_e * speed[..., None]

    def log_normaliser_kernel(self, s, goals):
        if not self.normalised:
            return np.zeros(s.shape[:-1] + (goals.shape[0],))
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


class ModelStack:
    """User models that share one action set, stacked on a leading axis so that Eqs. 4-5 score them in one pass.

    They may differ in β_r, Δt and λ_e: the robot's model of the user (Eq. 2) and the judge of Eq. 7, who looks
    over its own horizon (``UserModel.scaled``). Results are (models, goals, moves), moves last, so that the sums
    over the action set run along contiguous memory.

    Examples
    --------
    >>> import numpy as np, lsa
    >>> model = lsa.UserModel(beta_r=3.0, lambda_e=0.01, dt=1/30, actions=lsa.action_grid(50.0, 2))
    >>> stack = lsa.core.model.ModelStack([model, model.scaled(1.0)])
    >>> log_pi, log_z = stack.log_likelihoods(np.array([[50.0, 0.0]]), np.array([100.0, 300.0]),
    ...                                       np.array([[650.0, 290.0], [680.0, 310.0]]))
    >>> log_pi.shape, log_z.shape
    ((2, 2, 1), (2, 2))
    """

    def __init__(self, models):
        self.models = tuple(models)
        if not self.models:
            raise ValueError("models: need at least one user model")
        first = self.models[0]
        for m in self.models[1:]:
            same_set = m.normalised == first.normalised and (
                not first.normalised or m.actions is first.actions or np.array_equal(m.actions, first.actions))
            if not same_set:
                raise ValueError("models: all must normalise over one action set (or none normalise)")
        self.dt, self.beta_r, self.lambda_e = (np.array([getattr(m, k) for m in self.models])[:, None, None]
                                               for k in ("dt", "beta_r", "lambda_e"))
        self.normalised = first.normalised
        self.two_dt, self.max_dt = 2.0 * self.dt, float(self.dt.max())

    def log_likelihoods(self, a, s, goals) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 4 for every model, goal and move: log π_H(a | s, θ) as (H, G, N), and each model's log Z (H, G).

        ``a`` is (N, D) and ``s`` (D,); each model's entries are those of its own ``log_prob`` and
        ``log_normaliser``.
        """
        goals, s, a = self.models[0]._inputs(a, s, goals)
        if s.ndim != 1 or a.ndim != 2:
            raise ValueError(f"need one state (D,) and moves (N, D), got shapes {s.shape} and {a.shape}")
        rel = goals - s
        return self.log_likelihoods_kernel(a, norm(a), rel, norm(rel))

    def log_likelihoods_kernel(self, a, speed, rel, dist, log_z=None) -> tuple[np.ndarray, np.ndarray]:
        """Kernel of ``log_likelihoods``, given ‖a‖, θ − s and ‖θ − s‖.

        Each model's log Z is summed over the action set in the same array operation as the moves' rewards,
        unless ``log_z`` (H, G) is given.
        """
        n_actions = 0
        if log_z is None and self.normalised:
            first = self.models[0]
            n_actions = first.actions.shape[0]
            a, speed = np.concatenate([first.actions, a]), np.concatenate([first.action_speeds, speed])
        exponent = self.beta_r * self.rewards_kernel(a, speed, rel, dist)  # β_r R, (H, G, M + N)
        if log_z is None:
            log_z = _logsumexp_last(exponent[..., :n_actions]) if n_actions else np.zeros(exponent.shape[:2])
        return exponent[..., n_actions:] - log_z[..., None], log_z

    def rewards_kernel(self, a, speed, rel, dist) -> np.ndarray:
        """Kernel of Eq. 5 for every model (its Δt and λ_e), goal and move: R as (H, G, N).

        ``a`` (N, D) are the moves and ``speed`` their norms, ``rel`` = θ − s (G, D) and ``dist`` its norms:
        the numbers of ``UserModel.reward_kernel``, moves last.
        """
        # Each move's lengths are divided by a power of two near the largest of them (‖θ − s‖, Δt‖a‖) before
        # squaring: exact, so ordinary inputs keep their bits, and a push of 1e300 does not flush the others to 0.
        farthest = dist.max()
        scale = _power_of_two(np.maximum(farthest, self.max_dt * speed))  # (N,)
        unit = math.ldexp(1.0, math.frexp(farthest)[1])  # _power_of_two of one number; no larger than any move's scale
        # a·(θ − s) in units of scale²: the offsets divided by ``unit``, then the exact factor unit / scale
        dot = np.einsum("nd,gd->gn", a / scale[:, None], rel / unit) * (unit / scale)
        reach = self.dt * (speed / scale)  # Δt‖a‖, (H, 1, N)
        gain = self.two_dt * dot - reach**2
        return _progress(gain, dist[:, None] / scale, scale) - self.lambda_e * speed


def update_belief(belief, model: UserModel, a_h, s, goals, floor: float = 1e-6, floor_kind: str = "mix") -> np.ndarray:
    """Eq. 2: b'(θ) ∝ π_H(a_H | s, θ) b(θ), computed in log space.

    ``floor_kind="mix"`` (the kit): each goal then keeps at least ``floor``
    probability (the posterior is mixed with a uniform share ``floor`` per goal),
    so no goal is lost for good to underflow and the user can still switch goals
    after overwhelming evidence. ``"additive"`` (the authors' code): log(b + floor)
    replaces log b before the update. The result is always a finite distribution.
    """
    goals = checks.goals_array(goals)
    n = goals.shape[0]
    b = checks.distribution("belief", belief, n)
    checks.one_of("floor_kind", floor_kind, FLOOR_KINDS)
    checks.in_range("floor", floor, 0.0, 1.0 / n, hi_open=True)
    return update_belief_kernel(b, model.log_prob(a_h, s, goals), floor, floor_kind)


def update_belief_kernel(belief: np.ndarray, log_likelihood: np.ndarray, floor: float,
                         floor_kind: str = "mix") -> np.ndarray:
    """Kernel of Eq. 2 on checked inputs: normalise b·π_H in log space, then floor.

    The posterior is exp(log b + log π − max), divided by its sum: exact to rounding even
    when the log-likelihoods are of order 1e300, where subtracting a log-sum would not be.
    """
    with np.errstate(divide="ignore"):
        log_post = np.log(belief + floor if floor_kind == "additive" else belief) + log_likelihood
    weights = np.exp(log_post - np.max(log_post, axis=-1, keepdims=True))
    post = weights / np.sum(weights, axis=-1, keepdims=True)
    if floor_kind == "additive":
        return post
    return (1.0 - belief.shape[-1] * floor) * post + floor
