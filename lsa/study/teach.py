"""Exercises with self-checks for the notebooks: a pass, or a hint. Solutions only on request.

In a notebook::

    def my_reward(a, s, goal, dt, lambda_e):
        ...                                   # the student's numpy
    teach.check("eq5-reward", my_reward)      # ✔, or a hint that names what is off
    teach.solution("eq5-reward")              # only if asked: one solution's code

An unfinished answer (``None``, ``...``, or a function still returning ``None``) gets the
exercise's first hint. Headless (``LSA_HEADLESS=1``: nbval, ``make reproduce``) there is no
student, so ``check`` runs the reference solution through the same test and raises if it
fails: every exercise in a notebook is itself tested by ``make test``.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from lsa.core.authority import Authority
from lsa.core.model import UserModel, action_grid, update_belief_kernel
from lsa.core.presets import PAPER_2D
from lsa.data import settings

P = PAPER_2D
LAMBDA_SWING_PX = 50.0  # the swing the λ exercise asks about
LAMBDA_STEP = 0.1  # ... found to this resolution


@dataclass(frozen=True)
class Exercise:
    """One exercise: ``test(answer)`` returns None on a pass or a hint; ``reference()`` is the
    solution (a function for function exercises, the value for predictions)."""

    name: str
    task: str
    first_hint: str
    test: Callable[[Any], str | None]
    reference: Callable[..., Any]
    kind: str = "function"  # or "value": the answer is a number, reference() computes it
    revealed: Callable[[], str] | None = None  # shown after a pass (e.g. how the value comes about)

    def reference_answer(self):
        return self.reference if self.kind == "function" else self.reference()


def _rng():
    return np.random.default_rng(16)


# --- Eq. 5: the reward -------------------------------------------------------------------------

def _reward_solution(a, s, goal, dt, lambda_e):
    """Mirrors lsa.core.model.UserModel.reward (Eq. 5)."""
    a, s, goal = (np.asarray(v, dtype=float) for v in (a, s, goal))
    progress = np.linalg.norm(goal - s) - np.linalg.norm(goal - (s + dt * a))
    return progress - lambda_e * np.linalg.norm(a)


def _reward_cases():
    rng = _rng()
    model = UserModel(beta_r=P.beta_r, lambda_e=P.lambda_e, dt=P.dt, actions=action_grid(P.vmax, 2))
    for _ in range(20):
        a, s, goal = rng.uniform(-P.vmax, P.vmax, 2), rng.uniform(0, 800, 2), rng.uniform(0, 800, 2)
        yield a, s, goal, float(model.reward(a, s, goal[None, :])[0])


def _test_reward(fn) -> str | None:
    for a, s, goal, want in _reward_cases():
        got = fn(a, s, goal, P.dt, P.lambda_e)
        if got is None:
            return "your function returns None: end it with `return ...`."
        got = float(np.asarray(got).squeeze())
        if np.isclose(got, want, atol=1e-9):
            continue
        effort = P.lambda_e * np.linalg.norm(a)
        step = np.linalg.norm(goal - s) - np.linalg.norm(goal - (s + a))
        if np.isclose(got, -want, atol=1e-9):
            return "the sign is flipped: progress is the distance before the step minus the distance after it."
        if np.isclose(got, want + effort, atol=1e-9):
            return "the effort term is missing: subtract λ_e‖a‖ (lambda_e times the speed)."
        if np.isclose(got, step - effort, atol=1e-6):
            return "a is a velocity (px/s): one control period moves the agent by Δt·a, not by a."
        return (f"for a = {np.round(a, 1)}, s = {np.round(s, 1)}, θ = {np.round(goal, 1)} the reward is "
                f"{want:.4f}, yours gives {got:.4f}. Compute ‖θ − s‖ − ‖θ − (s + Δt·a)‖ − λ_e‖a‖.")
    return None


# --- Eq. 2: the belief update ------------------------------------------------------------------

def _belief_solution(belief, log_likelihood):
    """Mirrors lsa.core.model.update_belief (Eq. 2)."""
    log_post = np.log(belief) + log_likelihood
    log_post = log_post - log_post.max()  # in log space: exp() of -1000 is 0 for every goal
    post = np.exp(log_post)
    return post / post.sum()


def _test_belief(fn) -> str | None:
    rng = _rng()
    cases = [(np.array([0.5, 0.5]), np.array([-1.0, -2.0]))]
    cases += [(rng.dirichlet([1, 1, 1]), rng.normal(0, 3, 3)) for _ in range(10)]
    cases += [(np.array([0.3, 0.7]), np.array([-1000.0, -1001.0]))]  # a long trial's summed evidence
    for k, (b, log_l) in enumerate(cases):
        got = fn(b.copy(), log_l.copy())
        if got is None:
            return "your function returns None: end it with `return ...`."
        got = np.asarray(got, dtype=float)
        want = update_belief_kernel(b, log_l, 0.0)
        if got.shape != want.shape:
            return f"return one probability per goal: shape {want.shape}, yours is {got.shape}."
        if np.allclose(got, want, atol=1e-9):
            continue
        if not np.all(np.isfinite(got)):
            return ("with log-likelihoods near −1000, exp() underflows to 0 for every goal and 0/0 is NaN. "
                    "Subtract the largest log value before exp (log space).")
        if not np.isclose(got.sum(), 1.0):
            return f"the result sums to {got.sum():.3f}: divide by the sum so it is a distribution again."
        if np.allclose(got, np.exp(log_l - log_l.max()) / np.exp(log_l - log_l.max()).sum(), atol=1e-9):
            return "the prior b is missing: the new belief is proportional to π_H(a_H | s, θ) · b(θ)."
        return f"case {k}: expected {np.round(want, 4)}, got {np.round(got, 4)}."
    return None


# --- Eqs. 11-13: predict β ---------------------------------------------------------------------

BETA_POINT = (0.9, 300.0)  # (b, d in px) at which the student predicts β


def _authority() -> Authority:
    return Authority(beta_base=P.beta_base, beta_min=P.beta_min, b_thresh=P.b_thresh,
                     d_min=P.d_min, d_max=P.d_max, eps=P.eps)


def _beta_solution():
    """Mirrors lsa.core.authority.Authority.beta (Eq. 11), at one point.
    Mirrors lsa.core.authority.Authority.confidence_modulation (Eq. 12).
    Mirrors lsa.core.authority.Authority.distance_modulation (Eq. 13)."""
    b, d = BETA_POINT
    alpha = np.clip((b - P.b_thresh) / (1 - P.b_thresh), 0, 1)  # Eq. 12
    gamma = np.clip((P.d_max - d) / (P.d_max - P.d_min), 0, 1)  # Eq. 13
    return float(P.beta_base - alpha * gamma * (P.beta_base - P.beta_min))  # Eq. 11


def _test_beta(value) -> str | None:
    want = float(_authority().beta(*BETA_POINT))
    got = float(value)
    if abs(got - want) <= 0.01:
        return None
    if not P.beta_min <= got <= P.beta_base:
        return f"β always lies between β_min = {P.beta_min} and β_base = {P.beta_base}."
    if got > want:
        return "too high: the robot takes more than that here. Work out α(b) (Eq. 12) and γ(d) (Eq. 13) first."
    return "too low: at this distance the robot's share is not yet full. Work out γ(d) with d_min and d_max."


def _beta_revealed() -> str:
    b, d = BETA_POINT
    auth = _authority()
    alpha, gamma = float(auth.confidence_modulation(b)), float(auth.distance_modulation(d))
    return (f"α({b}) = {alpha:.3f}, γ({d:g} px) = {gamma:.3f}, so β = {P.beta_base} − {alpha:.3f}·{gamma:.3f}·"
            f"({P.beta_base} − {P.beta_min}) = {float(auth.beta(b, d)):.3f}.")


# --- Eqs. 11-13 in numpy -----------------------------------------------------------------------

def _authority_solution(b, d, b_thresh, d_min, d_max, beta_base, beta_min):
    """Mirrors lsa.core.authority.Authority.beta (Eq. 11).
    Mirrors lsa.core.authority.Authority.confidence_modulation (Eq. 12).
    Mirrors lsa.core.authority.Authority.distance_modulation (Eq. 13)."""
    alpha = np.clip((b - b_thresh) / (1.0 - b_thresh), 0.0, 1.0)
    gamma = np.clip((d_max - d) / (d_max - d_min), 0.0, 1.0)
    return beta_base - alpha * gamma * (beta_base - beta_min)


def _test_authority(fn) -> str | None:
    auth = _authority()
    b, d = np.meshgrid(np.linspace(0, 1, 21), np.linspace(0, 1000, 21))
    got = fn(b, d, P.b_thresh, P.d_min, P.d_max, P.beta_base, P.beta_min)
    if got is None:
        return "your function returns None: end it with `return ...`."
    got = np.broadcast_to(np.asarray(got, dtype=float), b.shape)
    want = auth.beta(b, d)
    if np.allclose(got, want, atol=1e-9):
        return None
    low_b = b < P.b_thresh
    if not np.allclose(got[low_b], P.beta_base):
        return "below b_thresh the user keeps β_base: clip α(b) at 0 (np.clip)."
    far = d > P.d_max
    if not np.allclose(got[far], P.beta_base):
        return "beyond d_max the user keeps β_base: clip γ(d) at 0."
    if got.min() < P.beta_min - 1e-9:
        return "β drops below β_min: clip α and γ at 1 as well."
    i = np.unravel_index(np.argmax(np.abs(got - want)), b.shape)
    return f"at b = {b[i]:.2f}, d = {d[i]:.0f} px expected β = {want[i]:.3f}, yours gives {got[i]:.3f}."


# --- λ: when does the path swing out more than 50 px? -------------------------------------------

@cache
def swing(lam: float, goal: int = 1) -> float:
    """Widest |y − 300| px of the scripted straight user's path (notebook 01's kinematic trials)."""
    from lsa.core.assist import SharedAutonomy
    from lsa.sim.trial import Trial, run, straight_user
    from lsa.sim.worlds import KinematicWorld

    trial = run(Trial(KinematicWorld(P), SharedAutonomy.from_preset(P, lam=lam), true_goal=goal), straight_user())
    return float(np.abs(trial.frames().s_y - P.start[1]).max())


def _lambda_solution():
    lam = 0.0  # step up until the swing passes 50 px (it grows with λ)
    while swing(round(lam, 1)) <= LAMBDA_SWING_PX:
        lam += LAMBDA_STEP
    return round(lam, 1)


def _test_lambda(value) -> str | None:
    lam = round(float(value), 1)
    if lam < 0:
        return "λ weighs legibility against progress: it is never negative."
    at, below = swing(lam), swing(round(lam - LAMBDA_STEP, 1)) if lam >= LAMBDA_STEP else 0.0
    if at <= LAMBDA_SWING_PX:
        return f"at λ = {lam:g} the widest swing is {at:.1f} px: not past {LAMBDA_SWING_PX:g} px yet. Look higher."
    if below > LAMBDA_SWING_PX:
        return (f"already at λ = {lam - LAMBDA_STEP:g} the swing is {below:.1f} px: the smallest such λ is lower. "
                f"Step λ by {LAMBDA_STEP:g} from 0.")
    return None


def _lambda_revealed() -> str:
    lam = _lambda_solution()
    return (f"λ = {lam - LAMBDA_STEP:.1f}: {swing(round(lam - LAMBDA_STEP, 1)):.1f} px; λ = {lam:.1f}: "
            f"{swing(lam):.1f} px.")


EXERCISES = {e.name: e for e in (
    Exercise("eq5-reward", "Write Eq. 5's reward R(a, s, θ) for one action, state and goal.",
             "R = ‖θ − s‖ − ‖θ − (s + Δt·a)‖ − λ_e‖a‖; np.linalg.norm gives ‖·‖.",
             _test_reward, _reward_solution),
    Exercise("eq2-belief", "Write Eq. 2: the new belief from the old one and log π_H(a_H | s, θ) per goal.",
             "b'(θ) ∝ π_H(a_H | s, θ) · b(θ). Add logs, exponentiate, divide by the sum.",
             _test_belief, _belief_solution),
    Exercise("beta-predict", f"Predict β at b = {BETA_POINT[0]}, d = {BETA_POINT[1]:g} px before revealing it.",
             "Eq. 12 gives α(b), Eq. 13 γ(d); then β = β_base − α γ (β_base − β_min).",
             _test_beta, _beta_solution, kind="value", revealed=_beta_revealed),
    Exercise("eq11-13-authority", "Write β(b, d) of Eqs. 11–13 in numpy, for arrays b and d.",
             "α = clip((b − b_thresh)/(1 − b_thresh), 0, 1), γ = clip((d_max − d)/(d_max − d_min), 0, 1).",
             _test_authority, _authority_solution),
    Exercise("lambda-50px", f"Find the smallest λ (to {LAMBDA_STEP:g}) at which the straight user's path to "
             f"Goal 1 swings more than {LAMBDA_SWING_PX:g} px from the line y = 300.",
             "Run the trial of the table above for λ = 0, 0.1, 0.2, ... and stop at the first swing above 50 px.",
             _test_lambda, _lambda_solution, kind="value", revealed=_lambda_revealed),
)}


def _unfinished(exercise: Exercise, answer) -> bool:
    if answer is None or answer is Ellipsis:
        return True
    if exercise.kind == "function" and callable(answer):
        try:
            params = list(inspect.signature(answer).parameters)
            dummy = [np.zeros(2)] * len(params)
            with np.errstate(all="ignore"):
                return answer(*dummy) is None
        except NotImplementedError:
            return True
        except Exception:  # noqa: BLE001 - a real attempt that fails on zeros: let the test judge it
            return False
    return False


def _get(name: str) -> Exercise:
    if name not in EXERCISES:
        raise ValueError(f"no exercise {name!r}; the exercises are {', '.join(EXERCISES)}")
    return EXERCISES[name]


def check(name: str, answer) -> bool:
    """Check ``answer`` to exercise ``name``; prints ✔ or a hint and returns whether it passed.

    Headless, an unfinished answer is replaced by the reference solution, which must pass."""
    exercise = _get(name)
    if _unfinished(exercise, answer):
        if settings.get("LSA_HEADLESS"):
            hint = exercise.test(exercise.reference_answer())
            if hint is not None:
                raise AssertionError(f"exercise {name}: the reference solution fails its own check: {hint}")
            print(f"✔ {name}: headless run, so the reference solution was checked, and it passes.")
            return True
        print(f"Not answered yet. {exercise.task}\nHint: {exercise.first_hint}")
        return False
    try:
        with np.errstate(all="ignore"):  # a NaN in the answer gets a hint, not a warning
            hint = exercise.test(answer)
    except Exception as err:  # noqa: BLE001 - a student's code may fail in any way; say how
        hint = f"your answer raised {type(err).__name__}: {err}"
    if hint is None:
        extra = f" {exercise.revealed()}" if exercise.revealed else ""
        print(f"✔ {name}: correct.{extra}")
        return True
    print(f"Not yet: {hint}")
    return False


def solution(name: str) -> None:
    """Print one solution to exercise ``name`` (its code, for a value its computation too)."""
    exercise = _get(name)
    print(inspect.getsource(exercise.reference))
    if exercise.kind == "value":
        print(f"# → {exercise.reference()}")
