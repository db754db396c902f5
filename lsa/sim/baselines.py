"""The shared-autonomy methods the paper positions itself against, behind one interface.

Every method is an ``Assistance``: ``reset()`` starts a trial and ``step(s, a_h)``
returns a ``lsa.core.assist.StepRecord``, exactly as ``SharedAutonomy`` does, so
``lsa.sim.trial.Trial`` and the simulated participant run any of them unchanged.
All methods infer the goal the same way (the paper's Eq. 2 belief over the Eq. 4
user model, updated after the robot acts): they differ only in how they assist.
That isolates the question the paper asks, how the assistance *moves*, from how
well the goal is predicted.

=================  ==============================================  ====================
method             robot action and fusion                         source
=================  ==============================================  ====================
``paper``          Eq. 8 at λ, fused by Eqs. 10-13 (λ = 0 is the   the paper (§III)
                   paper's Standard SA, λ > 0 its legible SA)
``blend-fixed``    Eq. 8 at λ for θ* = argmax b, blended with a    Dragan & Srinivasa
                   fixed robot share α: a = α a_R + (1 − α) a_H     2013
``blend-linear``   the same, α rising linearly with confidence     Dragan & Srinivasa
                                                                   2013
``hindsight``      a_R minimises the belief-weighted cost-to-go    Javdani et al. 2015
                   Σ_θ b(θ) ‖θ − s'‖, added to the user's input
``display``        ``paper``, and the simulated participant reads  an upper bound on
                   the robot's belief b directly (an explicit      what motion can
                   belief display) instead of inferring it         communicate
=================  ==============================================  ====================

Each method's ``choices`` names every decision its source leaves to the
implementer and what is taken here, as the presets' ``sources`` do.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lsa.core.assist import SharedAutonomy, StepRecord
from lsa.core.legibility import legibility_kernel
from lsa.core.model import norm, unit_directions
from lsa.core.presets import StudyPreset

METHODS = ("paper", "blend-fixed", "blend-linear", "hindsight", "display")


class Assistance:
    """Base: the paper's system (``SharedAutonomy``) at λ, whose belief every method uses.

    Attributes
    ----------
    name, source : str
        The method and the paper it comes from.
    choices : dict
        Each choice the source leaves open -> what is taken here and why.
    uses_lambda : bool
        Whether λ changes the method (the suite runs λ-free methods at one λ only).
    display : bool
        Whether the participant sees the robot's belief (see ``lsa.sim.suite``).
    """

    name = "paper"
    source = "the paper, §III: Eq. 8 robot action, Eqs. 10-13 adaptive authority"
    choices: dict = {"everything": "the preset's values (see StudyPreset.table())"}
    uses_lambda = True
    display = False

    def __init__(self, preset: StudyPreset, lam: float):
        self.preset = preset
        self.lam = float(lam)
        self.system = SharedAutonomy.from_preset(preset, lam=lam)
        self.goals, self.model = self.system.goals, self.system.model

    @property
    def belief(self) -> np.ndarray:
        return self.system.belief

    def reset(self, belief=None) -> None:
        self.system.reset(belief)

    def step(self, s, a_h) -> StepRecord:
        """Act on b^t, fuse with a_H^t, update the belief to b^{t+1} (as ``SharedAutonomy.step``)."""
        return self.fuse(self.system.step(s, a_h), np.asarray(s, dtype=float))

    def fuse(self, rec: StepRecord, s: np.ndarray) -> StepRecord:
        """The method's own arbitration of the paper's step record (the paper: unchanged)."""
        return rec


class Display(Assistance):
    name = "display"
    source = "explicit belief display: an upper bound on what motion alone can tell (issue 17)"
    choices = {
        "robot motion": "the paper's (Eq. 8 at λ, Eqs. 10-13), so only the display differs",
        "what is shown": "the whole belief b^t the robot acted on, read exactly, after the participant's reaction delay",
        "how it is read": "the participant's own belief about the robot is replaced by the display's",
    }
    display = True


class BlendFixed(Assistance):
    """Policy blending with a fixed arbitration (Dragan & Srinivasa 2013, 'A policy-blending
    formalism for shared control'): predict θ*, plan for it, blend with a constant share."""

    name = "blend-fixed"
    source = "Dragan & Srinivasa 2013, IJRR 32(7): policy blending, constant arbitration α"
    choices = {
        "prediction": "θ* = argmax of the paper's Eq. 2 belief (theirs is a MaxEnt-IOC posterior: the same family)",
        "robot policy": "the paper's Eq. 8 action at λ for θ* (λ = 0: straight at θ*, full speed)",
        "alpha": "0.4 robot share, the paper's baseline robot share 1 − β_base",
        "released stick": "no special case: a = α a_R when a_H = 0 (their blend has no release rule)",
    }

    def robot_share(self, rec: StepRecord) -> float:
        return 1.0 - self.preset.beta_base

    def fuse(self, rec, s):
        alpha = self.robot_share(rec)
        action = alpha * rec.a_r + (1.0 - alpha) * rec.a_h
        return dataclasses.replace(rec, action=action, beta=1.0 - alpha)


class BlendLinear(BlendFixed):
    name = "blend-linear"
    source = "Dragan & Srinivasa 2013, IJRR 32(7): policy blending, arbitration linear in confidence"
    choices = {
        **BlendFixed.choices,
        "alpha": ("(1 − β_min) · c with c = (b(θ*) − 1/G)/(1 − 1/G): no help at a uniform belief, "
                  "the paper's largest robot share 1 − β_min at certainty"),
    }

    def robot_share(self, rec):
        g = len(rec.belief)
        confidence = (rec.belief[rec.theta_star] - 1.0 / g) / (1.0 - 1.0 / g)
        return (1.0 - self.preset.beta_min) * float(np.clip(confidence, 0.0, 1.0))


class Hindsight(Assistance):
    """Hindsight-optimisation assistance (Javdani, Srinivasa & Bagnell 2015, 'Shared autonomy
    via hindsight optimization'): the robot action minimising the belief-weighted cost-to-go
    Q(b, a) = Σ_θ b(θ) Q_θ(s, a), each Q_θ computed as if the goal were known."""

    name = "hindsight"
    source = "Javdani, Srinivasa & Bagnell 2015, RSS: QMDP / hindsight optimisation over the goal belief"
    choices = {
        "cost-to-go": "Q_θ = ‖θ − s'‖, the distance left after the step (the negative of Eq. 9)",
        "belief": "the paper's Eq. 2 belief (theirs: MaxEnt IOC over the same kind of cost)",
        "robot actions": "the zero action and vmax along each direction of the user-model grid (n_directions)",
        "fusion": "user input plus assistance, s' = s + Δt·clip(a_H + a_R, vmax): the user's authority is not capped",
    }
    uses_lambda = False

    def __init__(self, preset, lam=0.0):
        super().__init__(preset, 0.0)
        self.candidates = np.vstack([np.zeros((1, preset.dim)),
                                     preset.vmax * unit_directions(preset.n_directions, preset.dim)])

    def fuse(self, rec, s):
        total = rec.a_h + self.candidates
        speed = norm(total)[:, None]
        total = np.where(speed > self.preset.vmax, total * (self.preset.vmax / np.maximum(speed, 1e-300)), total)
        after = s + self.preset.dt * total
        cost = norm(self.goals[None] - after[:, None]) @ rec.belief  # Σ_θ b(θ) ‖θ − s'‖
        best = int(np.argmin(cost))
        a_r = self.candidates[best]
        log_prob = self.model.log_prob(a_r, s, self.goals)
        return dataclasses.replace(rec, action=total[best], a_r=a_r, beta=float("nan"),
                                   legibility=float(legibility_kernel(log_prob, rec.theta_star)))


_CLASSES = {cls.name: cls for cls in (Assistance, BlendFixed, BlendLinear, Hindsight, Display)}


def make(method: str, preset: StudyPreset, lam: float = 0.0) -> Assistance:
    """The assistance ``method`` (one of ``METHODS``) for ``preset`` at legibility weight ``lam``."""
    if method not in _CLASSES:
        raise ValueError(f"unknown method {method!r}; choose from {METHODS}")
    return _CLASSES[method](preset, lam)


def method_table() -> list[dict]:
    """Rows of (method, source, choice, taken): every method with its source and choices."""
    return [{"method": name, "source": cls.source, "choice": k, "taken": v}
            for name, cls in _CLASSES.items() for k, v in cls.choices.items()]
