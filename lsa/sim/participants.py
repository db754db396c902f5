"""Simulated participants: SYNTHETIC stand-ins for people, never the paper's data.

The model, in the order it acts each control period:

1. **Perception, delayed.** It sees the fused motion a and knows the command it
   *meant* to give, m (its push toward its goal without its own aiming and strength
   noise, through the stick's dead zone); the robot's visible contribution is what
   moved beyond that, c = a − m (exactly a_R while it lets go). It cannot know its own
   noise: the part of a that the noise made, β(a_H − m), it reads as the robot's,
   and so does the robot, whose belief that same noise moves (Eq. 2). Reading
   c = a − a_H instead, with the noisy a_H it never perceives, would subtract its
   noise, and its belief would move against the robot's. It reacts to what it saw
   ``reaction_delay`` ago.
2. **Observer filter.** A belief o(θ) over goals about where the *robot* is heading,
   updated with the kit's own Boltzmann model (Eq. 4) applied to c, at the
   participant's rationality ``observer_beta_r``. Ambiguous assistance (c small, or
   pointing at both goals) moves it little; legible assistance moves it fast.
3. **Decision.** Its goal is the true goal θ_u.
   * ``release``: once o(θ_u) ≥ ``release_confidence`` it lets the stick go and the
     robot takes over (Eq. 10). This is the effort that legibility saves (failure mode 1).
   * ``correct``: once o(θ) ≥ ``correct_confidence`` for another goal, it pushes back
     at full deflection, toward its goal and away from the one it thinks the robot
     chose (failure mode 2).
   * ``push``: otherwise it pushes toward its goal with noise.
   Each frame's mode is logged in the frame table (``sim_mode``), with o(θ).
   The stick's noise comes from a stream of its own per trial (``stick_noise``), so a
   trial's noise does not depend on what earlier trials drew: the compiled engine
   (``lsa.sim.engine``) runs all trials at once on the very same draws.
4. **Answers** at the 50 % pause come from the observer: "understood" when its most
   likely robot goal is its own with o ≥ ``answer_confidence``; the inferred goal
   is argmax o.
5. **Ratings** (1-10) from a stated experience model (``rate``): how much of the trial
   it was sure the robot understood (clarity), how much it had to correct, and how
   much it pushed, plus rating noise. The rating noise, too, is drawn from the trial's own
   stream (``rating_noise_draws``, from seed and trial), so a session resumed after a
   crash rates its remaining trials exactly as an uninterrupted one.

Every parameter has a default, a unit and a one-line reason (``ParticipantParams``).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from lsa.core.legibility import cone_frame
from lsa.core.model import ModelStack, UserModel, action_grid, norm, update_belief_kernel
from lsa.core.presets import documented, parameter_table
from lsa.data.protocol import Participant
from lsa.sim.stick import user_input
from lsa.sim.trial import Trial, unit


@dataclass(frozen=True)
class ParticipantParams:
    """Defaults of the simulated participant (each: unit and why)."""

    stick_magnitude: float = documented(0.9, "of full deflection", "people rarely hold a stick at its very rim")
    magnitude_sd: float = documented(0.08, "of full deflection", "hand tremor and grip vary the push a little")
    direction_sd: float = documented(np.deg2rad(8.0), "rad", "aiming error of a thumb on a small stick")
    noise_time: float = documented(0.4, "s", "aiming error drifts smoothly, not frame by frame")
    reaction_delay: float = documented(0.25, "s", "visual-motor reaction time of an attentive adult")
    observer_beta_r: float = documented(1.5, "1/length, × 2D preset scale", "people read motion less sharply than the robot's model (β_r = 3)")
    release_confidence: float = documented(0.85, "-", "let go only when fairly sure the robot has it right")
    correct_confidence: float = documented(0.7, "-", "push back once another goal looks likely")
    answer_confidence: float = documented(0.6, "-", "say 'understood' only above a modest certainty")
    rating_noise: float = documented(1.0, "rating points", "people's ratings of the same experience scatter")
    threshold_spread: float = documented(0.05, "-", "people differ in how sure they need to be")

    def table(self) -> list[dict]:
        """Rows of (parameter, value, unit, meaning): each default with its unit and reason."""
        return parameter_table(self)


HAND_SET = ParticipantParams()  # the hand-set defaults by name: the cohorts made before any fit used these
MODES = ("push", "release", "correct")
OBSERVER_FLOOR = 1e-4  # the observer never rules a goal out for good (the Eq. 2 floor of its belief)


RATING_STREAM = 1  # the rating noise's stream, beside the stick's, of each (seed, trial)


def rating_noise_draws(seed: int, trial: int) -> np.ndarray:
    """The two standard-normal draws of one trial's rating noise (intuitiveness, collaboration)."""
    return np.random.default_rng([int(seed), int(trial), RATING_STREAM]).standard_normal(2)


def stick_noise(seed: int, trial: int, preset) -> np.ndarray:
    """The standard-normal draws of one trial's pushing frames, ``(max frames, D)``:
    row k serves the k-th frame spent pushing, D − 1 aiming shocks then the magnitude."""
    frames = int(np.ceil(preset.timeout / preset.dt)) + 1
    return np.random.default_rng([int(seed), int(trial)]).standard_normal((frames, preset.dim))


def ou_gains(dt: float, noise_time: float) -> tuple[float, float]:
    """Per-step keep and shock gain of a stationary Ornstein-Uhlenbeck process of correlation time ``noise_time``
    sampled every ``dt``: x' = keep·x + gain·shock keeps x's variance."""
    keep = float(np.exp(-dt / noise_time))
    return keep, float(np.sqrt(1 - keep**2))


class SimulatedParticipant(Participant):
    """A seeded simulated participant (see the module doc). SYNTHETIC outputs only.

    The preset's ``length_scale`` converts the 2D-calibrated observer rationality
    to its unit (``q_unit``, one 2D px in that unit), as the presets do.
    """

    synthetic = True

    def __init__(self, seed: int, params: ParticipantParams | None = None):
        self.params = params = params or ParticipantParams()
        self.seed = int(seed)
        self.trial_index = 0  # the trial being played (set by begin); its number seeds the rating noise
        self.rng = np.random.default_rng(seed)
        spread = params.threshold_spread
        # This person's thresholds, drawn once: individual differences within the cohort.
        self.release_confidence = float(np.clip(params.release_confidence + self.rng.normal(0, spread), 0.55, 0.99))
        self.correct_confidence = float(np.clip(params.correct_confidence + self.rng.normal(0, spread), 0.55, 0.99))

    # -- per trial -------------------------------------------------------------------
    def observer_model(self, preset) -> UserModel:
        """The Eq. 4 model the participant reads the robot's motion with."""
        # observer_beta_r is per px of the 2D study; q_unit is that px in the preset's unit
        return UserModel(beta_r=self.params.observer_beta_r / preset.q_unit, lambda_e=preset.lambda_e, dt=preset.dt,
                         actions=action_grid(preset.vmax, preset.dim, preset.n_directions, preset.n_speeds))

    def delay_frames(self, preset) -> int:
        """Frames between a motion and the participant acting on it, plus one (the queue's length)."""
        return max(1, int(round(self.params.reaction_delay / preset.dt))) + 1

    def begin(self, session, trial: Trial) -> None:
        preset = session.design.preset
        self.observer = self.observer_model(preset)
        self._observer_pass = ModelStack([self.observer])  # Eq. 4 unchecked, in the step's one pass
        n = len(trial.system.goals)
        self.o = np.full(n, 1.0 / n)
        self.delay = deque(maxlen=self.delay_frames(preset))
        self.aim_error = np.zeros(preset.dim - 1)
        self.trial_index = session.spec.trial
        self.noise = iter(stick_noise(self.seed, self.trial_index, preset))
        self.log: dict[str, list] = {"sim_mode": [], **{f"sim_observer_{i}": [] for i in range(n)}}
        self.mode = "push"
        self.meant = np.zeros(preset.dim)

    def perceive(self, trial: Trial) -> None:
        """Queue the robot's visible share of the last motion, c = a − m (m: the command it
        meant, see the module doc), and update the observer with what it saw ``reaction_delay`` ago."""
        if trial.last is not None:
            rec = trial.last
            self.delay.append((rec.action - self.meant, trial.state - trial.world.preset.dt * rec.action))
        if len(self.delay) == self.delay.maxlen:
            seen, where = self.delay.popleft()
            if norm(seen) > 1e-9:
                rel = trial.system.goals - where
                moves = seen[None]
                log_lik = self._observer_pass.log_likelihoods_kernel(moves, norm(moves), rel, norm(rel))[0][0, :, 0]
                self.o = update_belief_kernel(self.o, log_lik, OBSERVER_FLOOR)

    def decide(self, own: int) -> str:
        """The mode of this frame from the observer belief: correct, release or push."""
        others = np.delete(self.o, own)
        if others.size and others.max() >= self.correct_confidence:
            return "correct"
        return "release" if self.o[own] >= self.release_confidence else "push"

    def stick(self, trial: Trial) -> np.ndarray:
        """Perceive, decide, then the stick deflection of this frame (before the dead zone)."""
        self.perceive(trial)
        own, p = trial.true_goal, self.params
        self.mode = self.decide(own)
        self.log["sim_mode"].append(self.mode)
        for i, oi in enumerate(self.o):
            self.log[f"sim_observer_{i}"].append(float(oi))
        preset = trial.world.preset
        if self.mode == "release":
            self.meant = np.zeros(len(trial.state))
            return self.meant.copy()
        to_own = trial.direction_to_goal()
        if self.mode == "correct":
            wrong = int(np.argmax(np.where(np.arange(len(self.o)) == own, -1.0, self.o)))
            direction, magnitude = unit(to_own + (to_own - trial.direction_to(wrong))), 1.0
            self.meant = user_input(magnitude * direction, preset)
        else:
            z = next(self.noise)
            self.meant = user_input(p.stick_magnitude * to_own, preset)
            direction = self._aim(to_own, preset.dt, p.direction_sd * z[:-1])
            magnitude = float(np.clip(p.stick_magnitude + p.magnitude_sd * z[-1], 0.0, 1.0))
        return magnitude * direction

    def _aim(self, direction: np.ndarray, dt: float, shock: np.ndarray, noise_time: float | None = None) -> np.ndarray:
        """Aim off by a smoothly drifting error: an Ornstein-Uhlenbeck process on the
        D − 1 angles perpendicular to the intended direction (correlation time ``noise_time``, default the params')."""
        keep, gain = ou_gains(dt, self.params.noise_time if noise_time is None else noise_time)
        self.aim_error = keep * self.aim_error + gain * shock
        return unit(direction + np.tan(self.aim_error) @ cone_frame(direction)[1:])

    def answer(self, trial: Trial) -> tuple[bool, int]:
        seen = int(np.argmax(self.o))
        return bool(seen == trial.true_goal and self.o[seen] >= self.params.answer_confidence), seen

    def experience(self, own: int) -> dict:
        """The trial's experience as fractions of its frames: sure the robot understood
        (clarity), correcting it, and pushing at all."""
        modes = np.array(self.log["sim_mode"])
        sure = np.array(self.log[f"sim_observer_{own}"]) >= self.release_confidence
        return {"clarity": float(sure.mean()), "correcting": float(np.mean(modes == "correct")),
                "pushing": float(np.mean(modes != "release"))}

    def rate(self, trial: Trial) -> tuple[int, int]:
        """Ratings model: intuitiveness = 1 + 9·clip(clarity − correcting + 0.3, 0, 1);
        collaboration = 1 + 9·clip(0.5·clarity + 0.5·(1 − pushing) − correcting + 0.3, 0, 1);
        each plus N(0, rating_noise), rounded and clipped to 1..10."""
        return self.rate_experience(self.experience(trial.true_goal), self.trial_index)

    def rate_experience(self, e: dict, trial: int) -> tuple[int, int]:
        """The ratings model of ``rate`` on an experience (see ``experience``) of trial number ``trial``."""
        base_i = np.clip(e["clarity"] - e["correcting"] + 0.3, 0.0, 1.0)
        base_c = np.clip(0.5 * e["clarity"] + 0.5 * (1 - e["pushing"]) - e["correcting"] + 0.3, 0.0, 1.0)
        noisy = 1 + 9 * np.array([base_i, base_c]) + self.params.rating_noise * rating_noise_draws(self.seed, trial)
        i, c = np.clip(np.rint(noisy), 1, 10).astype(int)
        return int(i), int(c)

    def frame_columns(self) -> dict[str, list]:
        """Per-frame model state for the log: ``sim_mode`` and the observer belief."""
        return self.log

