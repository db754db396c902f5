"""Action-level legibility (Eq. 7), task value (Eq. 9) and the legible policy (Eq. 8)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core import checks
from lsa.core.model import UserModel, norm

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
    others = np.delete(log_prob, target, axis=-1)
    return log_prob[..., target] - others.max(axis=-1)


def task_value(a, s, goal, dt: float) -> np.ndarray:
    """Eq. 9: Q(a, s, θ*) = −‖θ* − (s + Δt·a)‖, the distance left after one step."""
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
    straight-to-goal action.
    """
    axis = np.asarray(axis, dtype=float)
    return local_cone(axis.shape[0], half_angle, n) @ cone_frame(axis)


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
    e1 = np.cross(u, helper)
    e1 /= np.linalg.norm(e1)
    return np.vstack([u, e1, np.cross(u, e1)])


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

    A_R holds ``n_candidates`` actions of speed ``vmax`` spread over a cone of
    ``half_angle`` around the direction to θ* (§III-D). ``q_unit`` is the length
    in which Q is counted (see ``lsa.core.presets``): Eq. 8 adds nats to a length, so
    λ only keeps its meaning across unit systems if Q's unit is fixed.
    """

    def __init__(self, model: UserModel, lam: float, vmax: float, *, half_angle: float = np.deg2rad(60),
                 n_candidates: int = 31, q_unit: float = 1.0):
        self.model = model
        self.lam = checks.non_negative("lam", lam)
        self.vmax = checks.positive("vmax", vmax)
        self.half_angle = checks.in_range("half_angle", half_angle, 0.0, np.pi)
        if int(n_candidates) < 1:
            raise ValueError(f"n_candidates must be >= 1, got {n_candidates!r}")
        self.n_candidates = int(n_candidates)
        self.q_unit = checks.positive("q_unit", q_unit)
        self.local_candidates = vmax * local_cone(model.dim, self.half_angle, self.n_candidates)

    def candidates(self, s, goal) -> np.ndarray:
        """The candidate set A_R: ``(n_candidates, D)`` actions of speed vmax."""
        goal = checks.finite_array("goal", goal, dim=self.model.dim, ndim=1)
        return self.candidates_kernel(checks.finite_array("s", s, dim=goal.shape[0], ndim=1), goal)

    def evaluate(self, s, goals, belief) -> Evaluation:
        """Score every candidate for θ* = argmax belief (Eqs. 7-9)."""
        goals = checks.goals_array(goals, min_goals=2)
        s = checks.finite_array("s", s, dim=self.model.dim, ndim=1)
        if goals.shape[1] != self.model.dim:
            raise ValueError(f"goals are {goals.shape[1]}-D but the model is {self.model.dim}-D")
        b = checks.distribution("belief", belief, goals.shape[0])
        return self.evaluate_kernel(s, goals, b, self.model.log_normaliser_kernel(s, goals))

    def act(self, s, goals, belief) -> np.ndarray:
        """The best candidate a_R* of Eq. 8."""
        return self.evaluate(s, goals, belief).action

    def candidates_kernel(self, s, goal):
        offset = goal - s
        dist = norm(offset)
        # On the goal itself the direction is undefined; any fixed one keeps results finite.
        axis = offset / dist if dist > 0 else np.eye(goal.shape[0])[0]
        return self.local_candidates @ cone_frame(axis)

    def evaluate_kernel(self, s, goals, b, log_z) -> Evaluation:
        target = int(np.argmax(b))
        cands = self.candidates_kernel(s, goals[target])
        leg = legibility_kernel(self.model.log_prob_kernel(cands, s, goals, log_z), target)
        q = task_value_kernel(cands, s, goals[target], self.model.dt)
        score = self.lam * leg + q / self.q_unit
        return Evaluation(cands, leg, q, score, int(np.argmax(score)), target)
