"""Time one shared-autonomy step, the kit's two ways, against a plain numpy reference.

The kit's paths: ``SharedAutonomy.step`` (the per-equation numpy specification) and
``BatchSharedAutonomy.step`` with one trial (the compiled engine, tabulated log Z).
The reference is the obvious vectorised transcription of Eqs. 2-13 that
recomputes everything on every call (np.linalg.norm, scipy's logsumexp, the
cone rebuilt each step). All three must agree before anything is timed.

    .venv/bin/python benchmarks/bench_step.py
"""

import os
import platform
import timeit

import numpy as np
from scipy.special import logsumexp

import lsa
from lsa.sim.batch import BatchSharedAutonomy

P = lsa.PAPER_2D


def plain_step(s, a_h, belief, goals, lam):
    actions = lsa.action_grid(P.vmax, 2, P.n_directions, P.n_speeds)

    def reward(a, h):  # Eq. 5 over the horizon h
        return (np.linalg.norm(goals - s, axis=-1)
                - np.linalg.norm(goals[None] - (s + h * a)[:, None], axis=-1)
                - P.lambda_e * np.linalg.norm(a, axis=-1)[:, None])

    def log_pi(a, h=P.h_reward, beta_r=P.beta_r):  # Eq. 4
        return beta_r * reward(a, h) - logsumexp(beta_r * reward(actions, h), axis=0)

    target = int(np.argmax(belief))
    to_goal = goals[target] - s
    angles = np.arctan2(to_goal[1], to_goal[0]) + np.linspace(-P.cone_half_angle, P.cone_half_angle, P.n_candidates)
    cands = P.vmax * np.column_stack([np.cos(angles), np.sin(angles)])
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


def per_call(fn, repeat=7, number=300):
    return min(timeit.repeat(fn, repeat=repeat, number=number)) / number


def bench(n_goals: int, aim: float, rng) -> str:
    goals = P.goals_array() if n_goals == 2 else rng.uniform(P.workspace_lo, P.workspace_hi, (n_goals, 2))
    preset = P.replace(goals=tuple(map(tuple, goals)))
    system = lsa.SharedAutonomy.from_preset(preset, lam=5.0)
    engine = BatchSharedAutonomy(preset, [5.0])
    s, a_h = np.array([300.0, 280.0]), np.array([45.0, 10.0])
    belief = rng.dirichlet(np.ones(n_goals))
    system.reset(belief)
    engine.reset(belief)
    rec = system.step(s, a_h)
    fast = engine.step(s[None], a_h[None])
    ref_action, ref_belief = plain_step(s, a_h, belief, goals, 5.0)
    np.testing.assert_allclose(rec.action, ref_action, atol=1e-9)
    np.testing.assert_allclose(system.belief, ref_belief, atol=1e-12)
    np.testing.assert_allclose(fast.action[0], rec.action, atol=1e-12)
    np.testing.assert_allclose(engine.belief[0], system.belief, atol=1e-12)

    def kit():
        system.belief = belief
        system.step(s, a_h)

    states, sticks = s[None].copy(), a_h[None].copy()

    def compiled():
        engine.belief[:] = belief
        engine.step(states, sticks)

    t_kit, t_fast = per_call(kit), per_call(compiled, number=3000)
    t_ref = per_call(lambda: plain_step(s, a_h, belief, goals, 5.0))
    return (f"{n_goals:>3} goals, {len(system.model.actions)} actions, {P.n_candidates} candidates: "
            f"plain reference {t_ref * 1e6:7.1f} us; SharedAutonomy {t_kit * 1e6:6.1f} us (x{t_ref / t_kit:4.1f}); "
            f"compiled engine {t_fast * 1e6:5.1f} us (x{t_ref / t_fast:5.1f}); aim {aim * 1e6:.0f} us "
            f"({'met' if t_fast <= aim else 'not met'})")


def main():
    print(f"machine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    rng = np.random.default_rng(0)
    for n_goals, aim in ((2, 25e-6), (100, 150e-6)):
        print(bench(n_goals, aim, rng))


if __name__ == "__main__":
    main()
