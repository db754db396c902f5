"""One step of legible shared autonomy (Eq. 1), assembled from the equations."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lsa.core import checks
from lsa.core.authority import Authority
from lsa.core.legibility import Evaluation, LegiblePolicy
from lsa.core.model import UserModel, action_grid, norm, update_belief_kernel
from lsa.core.presets import StudyPreset


@dataclass(frozen=True)
class StepRecord:
    """What one control step decided. ``belief`` is b^t, the belief the robot
    acted on; the updated b^{t+1} is ``SharedAutonomy.belief`` afterwards."""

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

    Each ``step(s, a_h)`` follows the paper's order: the robot acts on the
    current belief b^t (Eqs. 3, 8, 11), the action is fused (Eq. 10), then
    a_H^t updates the belief to b^{t+1} (Eq. 2).

    Idle stick: when ‖a_H‖ < ε the belief is not updated. The paper is silent;
    a released stick says nothing about the goal (the user may be delegating,
    Eq. 10), while the Boltzmann model would read it as evidence for whichever
    goal makes idling likely. The authors' code skips it too.
    """

    def __init__(self, model: UserModel, policy: LegiblePolicy, authority: Authority, goals,
                 *, belief_floor: float = 1e-6):
        self.model = model
        self.policy = policy
        self.authority = authority
        self.goals = checks.goals_array(goals, min_goals=2)
        if self.goals.shape[1] != model.dim:
            raise ValueError(f"goals are {self.goals.shape[1]}-D but the model is {model.dim}-D")
        n = self.goals.shape[0]
        self.belief_floor = checks.in_range("belief_floor", belief_floor, 0.0, 1.0 / n, hi_open=True)
        self.reset()

    @classmethod
    def from_preset(cls, preset: StudyPreset, lam: float) -> SharedAutonomy:
        """Build the system of a study preset at legibility weight ``lam``."""
        model = UserModel(
            beta_r=preset.beta_r, lambda_e=preset.lambda_e, dt=preset.dt,
            actions=action_grid(preset.vmax, preset.dim, preset.n_directions, preset.n_speeds),
        )
        policy = LegiblePolicy(model, lam=lam, vmax=preset.vmax, half_angle=preset.cone_half_angle,
                               n_candidates=preset.n_candidates, q_unit=preset.q_unit)
        authority = Authority(beta_base=preset.beta_base, beta_min=preset.beta_min,
                              b_thresh=preset.b_thresh, d_min=preset.d_min, d_max=preset.d_max,
                              eps=preset.eps)
        return cls(model, policy, authority, preset.goals_array(), belief_floor=preset.belief_floor)

    def reset(self, belief=None) -> None:
        """Start a trial: uniform belief unless one is given."""
        n = self.goals.shape[0]
        self.belief = np.full(n, 1.0 / n) if belief is None else checks.distribution("belief", belief, n)

    def step(self, s, a_h) -> StepRecord:
        """Act on b^t, fuse with a_H^t, then update the belief to b^{t+1}."""
        s = checks.finite_array("s", s, dim=self.model.dim, ndim=1)
        a_h = checks.finite_array("a_h", a_h, dim=self.model.dim, ndim=1)
        b = self.belief
        log_z = self.model.log_normaliser_kernel(s, self.goals)  # shared by Eqs. 7 and 2 at this state
        ev = self.policy.evaluate_kernel(s, self.goals, b, log_z)
        target = ev.target
        distance = float(norm(self.goals[target] - s))
        auth = self.authority
        beta = float(auth.beta_kernel(auth.confidence_modulation_kernel(b[target]), auth.distance_modulation_kernel(distance)))
        action = auth.blend_kernel(a_h, ev.action, beta)
        updated = bool(norm(a_h) >= auth.eps)
        if updated:
            log_lik = self.model.log_prob_kernel(a_h, s, self.goals, log_z)
            self.belief = update_belief_kernel(b, log_lik, self.belief_floor)
        return StepRecord(action=action, a_h=a_h, a_r=ev.action, beta=beta, belief=b,
                          theta_star=target, legibility=float(ev.legibility[ev.best]),
                          distance=distance, updated=updated, evaluation=ev)
