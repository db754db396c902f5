"""Action-level legibility (Eq. 7), task value (Eq. 9) and the legible policy (Eq. 8)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core import checks
from lsa.core.model import UserModel, norm
from lsa.core.presets import ARRIVALS

GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))


def legibility(model: UserModel, a, s, goals, target: int) -> np.ndarray:
    """Eq. 7: L(a | s, θ*) = log π_H(a | s, θ*) − max_{θ≠θ*} log π_H(a | s, θ).

    Positive when ``a`` is more typical of goal ``target`` than of any other
    goal. Shape ``a.shape[:-1]``. Needs at least two goals (a competitor).
    """
    goals = checks.goals_array(goals, min_goals=2)
    target = _goal_index(target, goals.shape[0])
    return legibility_kernel(model.log_prob(a, s, goals), target)


def legibility_kernel(log_prob: np.ndarray, target: int) -> np.ndarray:
    """Kernel of Eq. 7 on log π_H over goals (last axis) already computed."""
    others = log_prob.copy()  # the target's column masked out: cheaper than np.delete, and max is exact either way
    others[..., target] = -np.inf
    return log_prob[..., target] - others.max(axis=-1)


def task_value(a, s, goal, dt: float) -> np.ndarray:
    """Eq. 9: Q(a, s, θ*) = −‖θ* − (s + Δt·a)‖, the distance left after a look-ahead Δt.

    The paper writes the same Δt as in Eq. 5 without fixing it; the presets' ``q_horizon``
    chooses it (``lsa.core.presets``).
    """
    goal = checks.finite_array("goal", goal, ndim=1)
    s = checks.finite_array("s", s, dim=goal.shape[0])
    a = checks.finite_array("a", a, dim=goal.shape[0])
    return task_value_kernel(a, s, goal, dt)


def task_value_kernel(a, s, goal, dt: float) -> np.ndarray:
    """Eq. 9 on checked inputs."""
    return -norm(goal - (s + dt * a))


def _goal_index(target, n_goals: int) -> int:
    if not (np.issubdtype(type(target), np.integer) and 0 <= target < n_goals):
        raise ValueError(f"target must be a goal index in 0..{n_goals - 1}, got {target!r}")
    return int(target)


def cone_directions(axis, half_angle: float, n: int) -> np.ndarray:
    """n unit vectors spread uniformly over a cone of ``half_angle`` around ``axis``.

    2D: evenly spaced angles in [−half_angle, +half_angle]. 3D: a Fibonacci
    spiral, uniform in solid angle over the cap, from the axis out to the rim.
    The axis itself is included (2D: for odd n), so λ = 0 can choose the
    straight-to-goal action. ``axis`` need not be a unit vector.

    Examples
    --------
    >>> import numpy as np, lsa
    >>> np.round(lsa.cone_directions([2.0, 0.0], np.pi / 4, 3), 3)
    array([[ 0.707, -0.707],
           [ 1.   ,  0.   ],
           [ 0.707,  0.707]])
    """
    axis = checks.finite_array("axis", axis, ndim=1)
    length = float(np.linalg.norm(axis))
    if length == 0 or axis.shape[0] not in (2, 3):
        raise ValueError(f"axis must be a non-zero 2D or 3D vector, got {axis!r}")
    half_angle = checks.in_range("half_angle", half_angle, 0.0, np.pi)
    return local_cone(axis.shape[0], half_angle, checks.whole("n", n)) @ cone_frame(axis / length)


def local_cone(dim: int, half_angle: float, n: int) -> np.ndarray:
    """The cone of ``cone_directions`` around the first coordinate axis, ``(n, dim)``."""
    if dim == 2:
        ang = np.linspace(-half_angle, half_angle, n)
        return np.column_stack([np.cos(ang), np.sin(ang)])
    i = np.arange(n)
    cos_polar = 1.0 - (1.0 - np.cos(half_angle)) * i / max(n - 1, 1)
    sin_polar = np.sqrt(np.clip(1.0 - cos_polar**2, 0.0, None))
    azimuth = GOLDEN_ANGLE * i
    return np.column_stack([cos_polar, sin_polar * np.cos(azimuth), sin_polar * np.sin(azimuth)])


def cone_frame(u: np.ndarray) -> np.ndarray:
    """Rows: an orthonormal frame whose first row is the unit vector ``u``."""
    if u.shape[0] == 2:
        return np.array([[u[0], u[1]], [-u[1], u[0]]])
    helper = np.eye(3)[np.argmin(np.abs(u))]
    e1 = _cross(u, helper)
    e1 /= np.linalg.norm(e1)
    return np.vstack([u, e1, _cross(u, e1)])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``np.cross`` of two 3-vectors, the same products and differences without its per-call overhead (a live CR5
    frame spent about a tenth of its decision in it)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def local_rings(half_angle: float, n: int) -> np.ndarray:
    """The authors' CR5 layout around the first axis: the axis, then rings of 12.

    (n − 1) / 12 rings at lateral offsets tan(half_angle)·k/rings (k = 1..rings),
    each at azimuths 0°, 30°, ..., 330°: unit vectors (1, r cos φ, r sin φ)/√(1 + r²).
    """
    if n < 1 or (n - 1) % 12:
        raise ValueError(f"a ring layout needs 1 + 12k candidates, got {n!r}")
    rings = (n - 1) // 12
    radii = np.tan(half_angle) * np.arange(1, rings + 1) / rings
    phi = np.deg2rad(30.0) * np.arange(12)
    r, f = np.repeat(radii, 12), np.tile(phi, rings)
    local = np.column_stack([np.ones(n - 1), r * np.cos(f), r * np.sin(f)]) / np.sqrt(1.0 + r * r)[:, None]
    return np.vstack([[1.0, 0.0, 0.0], local])


def rings_frame(u: np.ndarray) -> np.ndarray:
    """The authors' frame for the ring layout: u, p1 = the horizontal normal (−u_y, u_x, 0)
    normalised (or (1, 0, 0) when u is vertical), p2 = u × p1."""
    p1 = np.array([-u[1], u[0], 0.0])
    length = np.linalg.norm(p1)
    p1 = p1 / length if length > 1e-9 else np.array([1.0, 0.0, 0.0])
    return np.vstack([u, p1, np.cross(u, p1)])


# each candidate layout of ``lsa.core.presets.CANDIDATE_LAYOUTS``: its local set around the first axis, and its frame
LAYOUTS = {"cone": (local_cone, cone_frame), "rings": (lambda dim, h, n: local_rings(h, n), rings_frame)}


@dataclass(frozen=True)
class Evaluation:
    """Every candidate of one Eq. 8 decision, with its scores."""

    candidates: np.ndarray  # (K, D)
    legibility: np.ndarray  # (K,) Eq. 7, nats
    task_value: np.ndarray  # (K,) Eq. 9, length
    score: np.ndarray  # (K,) λL + Q/q_unit
    best: int  # index of a_R*
    target: int  # θ*

    @property
    def action(self) -> np.ndarray:
        return self.candidates[self.best]


class LegiblePolicy:
    """Eq. 8: a_R* = argmax_{a ∈ A_R} [λ L(a | s, θ*) + Q(a, s, θ*) / q_unit].

    A_R holds ``n_candidates`` actions of speed ``vmax`` around the direction to
    θ* (§III-D): spread over a cone of ``half_angle`` (``layout="cone"``), or the
    authors' CR5 axis and rings of 12 (``"rings"``). The first strict maximum wins.
    With ``arrival="land"``, once θ* is within one look-ahead at full speed (‖θ* − s‖ ≤ vmax·Δt of Eq. 9),
    A_R is the one move that lands on it, (θ* − s)/Δt: nothing is left to reveal there, and full-speed
    candidates alone would circle the goal a step away (the kit's choice; the paper is silent).

    Parameters
    ----------
    model : UserModel
        The user model L is computed with (Eq. 7).
    lam : float
        λ, the weight of legibility (nats) against Q.
    q_horizon : float
        Δt of Eq. 9, seconds (default: the model's Δt).
    q_unit : float
        The length in which Q is counted (see ``lsa.core.presets``): Eq. 8 adds nats
        to a length, so λ only keeps its meaning across unit systems if Q's unit is fixed.
    dim : int
        2 or 3; only needed when the model has no action set to tell.
    arrival : str
        ``"land"`` or ``"none"`` (Eq. 8 over the full-speed candidates everywhere, as the authors' code).
    """

    def __init__(self, model: UserModel, lam: float, vmax: float, *, half_angle: float = np.deg2rad(60),
                 n_candidates: int = 31, q_unit: float = 1.0, q_horizon: float | None = None,
                 layout: str = "cone", dim: int | None = None, arrival: str = "none"):
        self.model = model
        self.dim = dim or model.dim
        if self.dim not in (2, 3):
            raise ValueError(f"dim must be 2 or 3, got {self.dim!r}")
        self.lam = checks.non_negative("lam", lam)
        self.vmax = checks.positive("vmax", vmax)
        self.half_angle = checks.in_range("half_angle", half_angle, 0.0, np.pi)
        self.n_candidates = checks.whole("n_candidates", n_candidates)
        self.q_unit = checks.positive("q_unit", q_unit)
        self.q_horizon = model.dt if q_horizon is None else checks.positive("q_horizon", q_horizon)
        self.layout = checks.one_of("layout", layout, LAYOUTS)
        self.arrival = checks.one_of("arrival", arrival, ARRIVALS)
        self.landing_reach = self.vmax * self.q_horizon if arrival == "land" else -1.0
        if layout == "rings" and self.dim != 3:
            raise ValueError("layout 'rings' is the authors' 3D layout; a 2D policy uses 'cone'")
        local, self._frame = LAYOUTS[layout]
        self.local_candidates = vmax * local(self.dim, self.half_angle, self.n_candidates)

    def candidates(self, s, goal) -> np.ndarray:
        """The candidate set A_R: ``(n_candidates, D)`` actions of speed vmax."""
        goal = checks.finite_array("goal", goal, dim=self.dim, ndim=1)
        return self.candidates_kernel(checks.finite_array("s", s, dim=goal.shape[0], ndim=1), goal)

    def evaluate(self, s, goals, belief) -> Evaluation:
        """Score every candidate for θ* = argmax belief (Eqs. 7-9)."""
        goals = checks.goals_array(goals, min_goals=2)
        s = checks.finite_array("s", s, dim=self.dim, ndim=1)
        if goals.shape[1] != self.dim:
            raise ValueError(f"goals are {goals.shape[1]}-D but the policy is {self.dim}-D")
        b = checks.distribution("belief", belief, goals.shape[0])
        return self.evaluate_kernel(s, goals, b, self.model.log_normaliser_kernel(s, goals))

    def act(self, s, goals, belief) -> np.ndarray:
        """Eq. 8: a_R* = argmax over the candidates of λ L + Q / q_unit."""
        return self.evaluate(s, goals, belief).action

    def candidates_kernel(self, s, goal):
        offset = goal - s
        return self.candidates_along_kernel(offset, norm(offset))

    def candidates_along_kernel(self, offset, dist):
        """A_R around ``offset`` = θ* − s, whose length ``dist`` is known (the landing move alone when in reach)."""
        if dist <= self.landing_reach:
            return offset[None] / self.q_horizon
        # On the goal itself the direction is undefined; any fixed one keeps results finite.
        axis = offset / dist if dist > 0 else np.eye(offset.shape[0])[0]
        return self.local_candidates @ self._frame(axis)

    def evaluate_kernel(self, s, goals, b, log_z) -> Evaluation:
        """Eqs. 7-9 for every candidate; ``log_z`` is the model's log Z at s (Eq. 4)."""
        target = int(np.argmax(b))
        cands = self.candidates_kernel(s, goals[target])
        return self.choose_kernel(cands, self.model.log_prob_kernel(cands, s, goals, log_z), s, goals[target], target)

    def choose_kernel(self, cands, log_prob, s, goal, target: int) -> Evaluation:
        """Eq. 8 over candidates whose log π_H (K, G) the judge has given: L (Eq. 7), Q (Eq. 9), the best."""
        leg = legibility_kernel(log_prob, target)
        q = task_value_kernel(cands, s, goal, self.q_horizon)
        score = self.lam * leg + q / self.q_unit
        return Evaluation(cands, leg, q, score, int(np.argmax(score)), target)
