"""Throughput of the open-questions engine (``lsa.sim.engine``) against plain references in the same run.

1. 3D at the CR5 geometry, 2 goals, N = 1024 trials: ``Engine.step`` (all cores) with the 3D log Z
   table (``lsa.stats.logz.LogZTable3D``, its error measured when built) and with the exact sum,
   against ``SharedAutonomy.step`` looped over a sample of the trials. Aim: 1 000 000 trial-steps/s.
2. 2D, 20 goals spread over the table, N = 1024: ``Engine.step`` (tabulated log Z) on all cores and on one
   thread (the per-core rate, which travels between machines better), against the looped kit. Aim: 500 000/s.
3. The full suite: 4 scenario families × 5 methods × 3 λ × 20 participants × 15 trials
   (``lsa.sim.suite.suite``; hindsight ignores λ and runs once) against the per-step kit on a
   sample of trials, scaled. Aim: under 60 s.

    .venv/bin/python benchmarks/bench_open.py
"""

import os
import time
import timeit

import numpy as np
from machine import describe

import lsa
from lsa.sim import baselines, engine, scenarios, suite
from lsa.stats.logz import LogZTable3D

N = 1024


def _inputs(preset, rng):
    g = len(preset.goals)
    states = rng.uniform(preset.workspace_lo, preset.workspace_hi, (N, preset.dim))
    sticks = rng.uniform(-preset.vmax, preset.vmax, (N, preset.dim))
    beliefs = rng.dirichlet(np.ones(g), N)
    return states, sticks, beliefs, rng.choice([0.0, 5.0, 10.0], N)


def _engine_rate(fast, preset, states, sticks, beliefs, lams, parallel=None):
    methods = ["paper"] * N
    work = beliefs.copy()
    fast.step(methods, states, sticks, work, lams, parallel=parallel)  # compile / load

    def run():
        work[:] = beliefs
        fast.step(methods, states, sticks, work, lams, parallel=parallel)

    return 1.0 / (min(timeit.repeat(run, repeat=5, number=5)) / 5 / N)


def _kit_rate(preset, states, sticks, beliefs, lams, rng):
    sample = rng.choice(N, 16, replace=False)
    systems = [lsa.SharedAutonomy.from_preset(preset, lam=lams[i]) for i in sample]

    def run():
        for system, i in zip(systems, sample, strict=True):
            system.belief = beliefs[i]
            system.step(states[i], sticks[i])

    return 1.0 / (min(timeit.repeat(run, repeat=3, number=2)) / 2 / len(sample))


def three_d(rng) -> str:
    preset = lsa.PAPER_CR5
    args = _inputs(preset, rng)
    start = time.perf_counter()
    fast = engine.Engine(preset, "table")
    built = time.perf_counter() - start
    errors = [LogZTable3D(m).max_error for m in (fast.model, lsa.SharedAutonomy.from_preset(preset, lam=0.0).policy.model)]
    rate = _engine_rate(fast, preset, *args)
    one = _engine_rate(fast, preset, *args, parallel=False)
    exact = _engine_rate(engine.Engine(preset, "exact"), preset, *args)
    kit = _kit_rate(preset, *args, rng)
    spread = engine.anisotropy(fast.model, [0.005, 0.1, 1e6])
    return (f"3D CR5, 2 goals, N = {N}: engine {rate:,.0f} trial-steps/s with the 3D log Z table (built in "
            f"{built:.1f} s for the engine's four models; measured error {max(errors):.1e} nats, bound 1e-6; log Z "
            f"varies {spread.min():.1e}..{spread.max():.1e} over directions), {one:,.0f}/s on one thread, {exact:,.0f}/s "
            f"with the exact sum; "
            f"SharedAutonomy looped {kit:,.0f}/s (table x{rate / kit:.0f}); "
            f"aim 1,000,000/s ({'met' if rate >= 1e6 else 'not met'})")


def twenty_goals(rng) -> str:
    preset = scenarios.many_goals(20, "spread", 2).preset
    args = _inputs(preset, rng)
    fast = engine.Engine(preset)
    rate = _engine_rate(fast, preset, *args)
    one = _engine_rate(fast, preset, *args, parallel=False)
    kit = _kit_rate(preset, *args, rng)
    return (f"2D, 20 goals, N = {N}: engine {rate:,.0f} trial-steps/s; on one thread {one:,.0f}/s (cores x{rate / one:.2f}); "
            f"SharedAutonomy looped {kit:,.0f}/s (x{rate / kit:.0f}); "
            f"aim 500,000/s ({'met' if rate >= 5e5 else 'not met'})")


def full_suite() -> str:
    start = time.perf_counter()
    table = suite.suite(participants=20, trials=15, progress=False)
    t_suite = time.perf_counter() - start
    cells = suite.cells(scenarios.representative(), baselines.METHODS, (0.0, 5.0, 10.0))
    start = time.perf_counter()
    sample = [suite.run_cell(sc, m, lam, participants=1, trials=1, seed=2026, engine=False) for sc, m, lam in cells[::4]]
    t_kit = (time.perf_counter() - start) / sum(len(s) for s in sample) * len(table)
    return (f"full suite, {len(cells)} cells, {len(table)} trials: {t_suite:.1f} s on {os.cpu_count()} cores; "
            f"per-step kit on a sample, scaled: {t_kit:.0f} s on one core (x{t_kit / t_suite:.0f}); "
            f"aim 60 s ({'met' if t_suite < 60 else 'not met'})")


def main():
    print(describe())
    rng = np.random.default_rng(0)
    print(three_d(rng))
    print(twenty_goals(rng))
    print(full_suite())


if __name__ == "__main__":
    main()
