"""One step of legible shared autonomy (Eq. 1), assembled from the equations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core import checks
from lsa.core.authority import Authority
from lsa.core.legibility import Evaluation, LegiblePolicy
from lsa.core.model import ModelStack, UserModel, action_grid, norm, update_belief_kernel
from lsa.core.presets import FLOOR_KINDS, UPDATE_ORDERS, StudyPreset


@dataclass(frozen=True)
class StepRecord:
    """What one control step decided. ``belief`` is the belief the robot acted on
    (b^t in the paper's order, b^{t+1} in the authors'); the belief after the
    step is ``SharedAutonomy.belief``."""

    action: np.ndarray  # fused a^t (Eq. 10)
    a_h: np.ndarray  # user input a_H^t
    a_r: np.ndarray  # robot action a_R^t (Eq. 8)
    beta: float  # user authority β^t (Eq. 11)
    belief: np.ndarray  # b^t over goals
    theta_star: int  # argmax b^t
    legibility: float  # L(a_R^t | s^t, θ*) (Eq. 7), nats
    distance: float  # d^t = ‖θ* − s^t‖
    updated: bool  # whether a_H^t updated the belief (False while the stick is idle)
    evaluation: Evaluation  # every Eq. 8 candidate scored at s^t, b^t (a_r is its best)


class SharedAutonomy:
    """The per-step loop of Eq. 1 for one trial.

    Each ``step(s, a_h)`` follows the paper's order (``update_order="act-then-update"``):
    the robot acts on the current belief b^t (Eqs. 3, 8, 11), the action is fused
    (Eq. 10), then a_H^t updates the belief to b^{t+1} (Eq. 2). The authors' code
    updates first and acts on the updated belief (``"update-then-act"``).

    Idle stick: when ‖a_H‖ < ε the belief is not updated. The paper is silent;
    a released stick says nothing about the goal (the user may be delegating,
    Eq. 10), while the Boltzmann model would read it as evidence for whichever
    goal makes idling likely. The authors' code skips it too.
    """

    def __init__(self, model: UserModel, policy: LegiblePolicy, authority: Authority, goals,
                 *, belief_floor: float = 1e-6, floor_kind: str = "mix", update_order: str = "act-then-update"):
        self.model = model
        self.policy = policy
        self.authority = authority
        self.goals = checks.goals_array(goals, min_goals=2)
        if self.goals.shape[1] != policy.dim:
            raise ValueError(f"goals are {self.goals.shape[1]}-D but the policy is {policy.dim}-D")
        n = self.goals.shape[0]
        self.belief_floor = checks.in_range("belief_floor", belief_floor, 0.0, 1.0 / n, hi_open=True)
        self.floor_kind = checks.one_of("floor_kind", floor_kind, FLOOR_KINDS)
        self.update_order = checks.one_of("update_order", update_order, UPDATE_ORDERS)
        # Eq. 2's model and Eq. 7's judge, scored in one pass if they share an action set (one model if the judge
        # is the model), else one pass each.
        judges = (model,) if policy.model is model else (model, policy.model)
        try:
            self._passes = (ModelStack(judges),)
        except ValueError:
            self._passes = tuple(ModelStack([m]) for m in judges)
        self.reset()

    @classmethod
    def from_preset(cls, preset: StudyPreset, lam: float) -> SharedAutonomy:
        """Build the system of a study preset at legibility weight ``lam``, every option followed."""
        model = user_model(preset)
        # Eq. 7 judges a candidate over its own horizon, with the evidence per second kept.
        judge = model if preset.h_legibility == preset.h_reward else model.scaled(preset.h_legibility)
        policy = LegiblePolicy(judge, lam=lam, vmax=preset.vmax, half_angle=preset.cone_half_angle,
                               n_candidates=preset.n_candidates, q_unit=preset.q_unit, q_horizon=preset.h_q,
                               layout=preset.candidates, dim=preset.dim, arrival=preset.arrival)
        authority = Authority(beta_base=preset.beta_base, beta_min=preset.beta_min,
                              b_thresh=preset.b_thresh, d_min=preset.d_min, d_max=preset.d_max,
                              eps=preset.eps)
        return cls(model, policy, authority, preset.goals_array(), belief_floor=preset.belief_floor,
                   floor_kind=preset.floor_kind, update_order=preset.update_order)

    def reset(self, belief=None) -> None:
        """Start a trial: uniform belief unless one is given."""
        n = self.goals.shape[0]
        self.belief = np.full(n, 1.0 / n) if belief is None else checks.distribution("belief", belief, n)

    def step(self, s, a_h) -> StepRecord:
        """Eq. 1: one step; act, fuse with a_H^t and update the belief, in ``update_order``."""
        s = checks.finite_array("s", s, dim=self.policy.dim, ndim=1)
        a_h = checks.finite_array("a_h", a_h, dim=self.policy.dim, ndim=1)
        rel = self.goals - s  # θ − s, for Eqs. 5, 8, 9 and 13
        lengths = norm(np.vstack([rel, a_h]))
        dist, speed = lengths[:-1], lengths[-1]  # ‖θ − s‖ per goal, ‖a_H‖
        updated = bool(speed >= self.authority.eps)
        update_first = self.update_order == "update-then-act" and updated
        target = int(np.argmax(self.belief))
        # One pass of Eqs. 4-5 scores the push and, unless the update comes first (θ* may change), the candidates;
        # it sums log Z for the model (Eq. 2) and the judge (Eq. 7), once if they are one model.
        cands = None if update_first else self.policy.candidates_along_kernel(rel[target], dist[target])
        moves = a_h[None] if cands is None else np.vstack([a_h, cands])
        log_prob, log_z = self._log_likelihoods(moves, rel, dist)
        if update_first:
            self._update(log_prob[0, :, 0])
            target = int(np.argmax(self.belief))
            cands = self.policy.candidates_along_kernel(rel[target], dist[target])
            judged, _ = self._log_likelihoods(cands, rel, dist, log_z)
        else:
            judged = log_prob[..., 1:]
        b = self.belief
        ev = self.policy.choose_kernel(cands, judged[-1].T, s, self.goals[target], target)  # the judge is last
        auth = self.authority
        beta = float(auth.beta_kernel(auth.confidence_modulation_kernel(b[target]),
                                      auth.distance_modulation_kernel(dist[target])))
        action = auth.blend_kernel(a_h, ev.action, beta, speed)
        if self.update_order == "act-then-update" and updated:
            self._update(log_prob[0, :, 0])
        return StepRecord(action=action, a_h=a_h, a_r=ev.action, beta=beta, belief=b,
                          theta_star=target, legibility=float(ev.legibility[ev.best]),
                          distance=float(dist[target]), updated=updated, evaluation=ev)

    def _log_likelihoods(self, moves, rel, dist, log_z=None):
        """log π_H of ``moves`` as (models, goals, moves) and log Z as (models, goals): the model first, the judge last."""
        speed, first = norm(moves), 0
        parts = []
        for models in self._passes:
            given = None if log_z is None else log_z[first:first + len(models.models)]
            parts.append(models.log_likelihoods_kernel(moves, speed, rel, dist, given))
            first += len(models.models)
        if len(parts) == 1:
            return parts[0]
        return tuple(np.concatenate(arrays) for arrays in zip(*parts, strict=True))

    def _update(self, log_lik) -> None:
        self.belief = update_belief_kernel(self.belief, log_lik, self.belief_floor, self.floor_kind)


def user_model(preset: StudyPreset) -> UserModel:
    """The robot's user model of a preset (Eqs. 4, 5), with its normaliser and horizon."""
    return UserModel(beta_r=preset.beta_r, lambda_e=preset.lambda_e, dt=preset.h_reward,
                     actions=action_grid(preset.vmax, preset.dim, preset.n_directions, preset.n_speeds),
                     normalised=preset.normaliser == "actions")
