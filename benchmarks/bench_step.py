"""Time one shared-autonomy step, the kit's two ways, against a plain numpy reference.

The kit's paths: ``SharedAutonomy.step`` (the per-equation numpy specification) and
``BatchSharedAutonomy.step`` with one trial (a thin wrapper of the compiled ``Engine.step``, tabulated log Z).
The reference is the obvious vectorised transcription of Eqs. 2-13 that
recomputes everything on every call (np.linalg.norm, scipy's logsumexp, the
cone rebuilt each step). All of them must agree before anything is timed.

The specification's targets (issue 24): at most 250 us on PAPER_2D with 2 goals and
400 us on PAPER_CR5, on an idle machine. Each is printed next to the plain reference of
the same run, so that a loaded or slower machine can be read as a ratio.

    .venv/bin/python benchmarks/bench_step.py
"""

import time
import timeit

import numpy as np
from machine import describe
from scipy.special import logsumexp

import lsa
from lsa.sim.batch import BatchSharedAutonomy


def plain_candidates(P, u):
    """The cone of Eq. 8's candidates around the unit vector u (2D: angles; 3D: a Fibonacci cap)."""
    if P.dim == 2:
        angles = np.arctan2(u[1], u[0]) + np.linspace(-P.cone_half_angle, P.cone_half_angle, P.n_candidates)
        return P.vmax * np.column_stack([np.cos(angles), np.sin(angles)])
    i = np.arange(P.n_candidates)
    cos_polar = 1 - (1 - np.cos(P.cone_half_angle)) * i / (P.n_candidates - 1)
    sin_polar, azimuth = np.sqrt(1 - cos_polar**2), np.pi * (3 - np.sqrt(5)) * i
    e1 = np.cross(u, np.eye(3)[np.argmin(np.abs(u))])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(u, e1)
    return P.vmax * (cos_polar[:, None] * u + (sin_polar * np.cos(azimuth))[:, None] * e1
                     + (sin_polar * np.sin(azimuth))[:, None] * e2)


def plain_step(s, a_h, belief, goals, lam, P=lsa.PAPER_2D):
    actions = lsa.action_grid(P.vmax, P.dim, P.n_directions, P.n_speeds)

    def reward(a, h):  # Eq. 5 over the horizon h
        return (np.linalg.norm(goals - s, axis=-1)
                - np.linalg.norm(goals[None] - (s + h * a)[:, None], axis=-1)
                - P.lambda_e * np.linalg.norm(a, axis=-1)[:, None])

    def log_pi(a, h=P.h_reward, beta_r=P.beta_r):  # Eq. 4
        return beta_r * reward(a, h) - logsumexp(beta_r * reward(actions, h), axis=0)

    target = int(np.argmax(belief))
    to_goal = goals[target] - s
    cands = plain_candidates(P, to_goal / np.linalg.norm(to_goal))
    lp = log_pi(cands, P.h_legibility, P.beta_r * P.h_reward / P.h_legibility)  # Eq. 7 over its own move
    legib = lp[:, target] - np.delete(lp, target, axis=1).max(axis=1)
    q = -np.linalg.norm(goals[target] - (s + P.h_q * cands), axis=-1)
    a_r = cands[np.argmax(lam * legib + q / P.q_unit)]
    d = np.linalg.norm(goals[target] - s)
    alpha = np.clip((belief[target] - P.b_thresh) / (1 - P.b_thresh), 0, 1)
    gamma = np.clip((P.d_max - d) / (P.d_max - P.d_min), 0, 1)
    beta = P.beta_base - alpha * gamma * (P.beta_base - P.beta_min)
    action = a_r if np.linalg.norm(a_h) < P.eps else beta * a_h + (1 - beta) * a_r
    log_post = np.log(belief) + log_pi(a_h[None])[0]
    post = np.exp(log_post - logsumexp(log_post))
    return action, (1 - len(goals) * P.belief_floor) * post + P.belief_floor


def per_call(fn, repeat=7, seconds=0.1):
    """Best of ``repeat`` runs of about ``seconds`` each, per call, in CPU time of this process: on an idle
    machine the wall time, and on a loaded one far steadier than it (the waits for a core are left out)."""
    timer = timeit.Timer(fn, timer=time.process_time)
    number = max(10, int(seconds / timer.timeit(number=3) * 3))
    return min(timer.repeat(repeat=repeat, number=number)) / number


def bench(P, n_goals: int, target: float | None, aim: float | None, rng) -> str:
    """One line: the plain reference, SharedAutonomy against its ``target``, the engine against its ``aim``."""
    goals = P.goals_array() if n_goals == 2 else rng.uniform(P.workspace_lo, P.workspace_hi, (n_goals, P.dim))
    preset = P.replace(goals=tuple(map(tuple, goals)))
    system = lsa.SharedAutonomy.from_preset(preset, lam=5.0)
    start = P.start_array()
    s = start + 0.3 * (goals[0] - start)
    a_h = 0.9 * P.vmax * (goals[1] - s) / np.linalg.norm(goals[1] - s)
    belief = rng.dirichlet(np.ones(n_goals))
    system.reset(belief)
    rec = system.step(s, a_h)
    ref_action, ref_belief = plain_step(s, a_h, belief, goals, 5.0, P)
    np.testing.assert_allclose(rec.action, ref_action, atol=1e-9 * P.vmax)
    np.testing.assert_allclose(system.belief, ref_belief, atol=1e-12)

    def kit():
        system.belief = belief
        system.step(s, a_h)

    t_ref = per_call(lambda: plain_step(s, a_h, belief, goals, 5.0, P))
    t_kit = per_call(kit)
    line = (f"{P.name:>9}, {n_goals:>3} goals, {len(system.model.actions)} actions, {P.n_candidates} candidates: "
            f"plain reference {t_ref * 1e6:7.1f} us; SharedAutonomy {t_kit * 1e6:6.1f} us (x{t_ref / t_kit:4.1f})")
    if target is not None:
        line += f", target {target * 1e6:.0f} us ({'met' if t_kit <= target else 'not met'} in this run)"
    if aim is not None:
        engine = BatchSharedAutonomy(preset, [5.0])
        engine.reset(belief)
        fast = engine.step(s[None], a_h[None])
        np.testing.assert_allclose(fast.action[0], rec.action, atol=1e-12)
        np.testing.assert_allclose(engine.belief[0], system.belief, atol=1e-12)
        states, sticks = s[None].copy(), a_h[None].copy()

        def compiled():
            engine.belief[:] = belief
            engine.step(states, sticks)

        t_fast = per_call(compiled)
        line += (f"; compiled engine {t_fast * 1e6:5.1f} us (x{t_ref / t_fast:5.1f}), aim {aim * 1e6:.0f} us "
                 f"({'met' if t_fast <= aim else 'not met'})")
    return line


def main():
    print(describe())
    rng = np.random.default_rng(0)
    for P, n_goals, target, aim in ((lsa.PAPER_2D, 2, 250e-6, 25e-6), (lsa.PAPER_CR5, 2, 400e-6, None),
                                    (lsa.PAPER_2D, 100, None, 150e-6)):
        print(bench(P, n_goals, target, aim, rng))


if __name__ == "__main__":
    main()
