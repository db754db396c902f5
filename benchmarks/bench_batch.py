"""Throughput of the batched engine against plain references, measured in the same run.

1. N = 1024 independent 2D trials, 2 goals: ``BatchSharedAutonomy.step`` (all cores, tabulated
   log Z) against the plain numpy step of ``bench_step.py`` looped over the trials, and
   against the kit's own ``SharedAutonomy.step`` looped likewise. Aim: 1 000 000 trial-steps/s.
2. Whole synthetic studies on the engine (``lsa.sim.studies``): the 2D study (20 simulated
   participants × 18 trials) against ``make data``'s per-step path (StudySession +
   SimulatedParticipant) in the kinematic world, which gives the same trials
   (``tests/sim/test_studies.py``); and the CR5 study (15 × 10) against ``make data``'s own path in
   pybullet's ArmWorld. The per-step paths run one participant, scaled. Aim for the CR5
   cohort on the engine: under 5 s.

    .venv/bin/python benchmarks/bench_batch.py
"""

import tempfile
import time
import timeit

import numpy as np
from bench_step import plain_step
from machine import describe

import lsa
from lsa import study
from lsa.data.protocol import COHORT_SIZES
from lsa.sim.batch import BatchSharedAutonomy
from lsa.sim.participants import SimulatedParticipant
from lsa.sim.studies import simulate_study
from lsa.sim.worlds import KinematicWorld

P = lsa.PAPER_2D
N = 1024
AIM = 1e6  # trial-steps per second


def batched_throughput(rng) -> str:
    states = rng.uniform(P.workspace_lo, P.workspace_hi, (N, 2))
    sticks = rng.uniform(-P.vmax, P.vmax, (N, 2))
    beliefs = rng.dirichlet([1.0, 1.0], N)
    lams = rng.choice(P.lambdas, N)
    engine = BatchSharedAutonomy(P, lams)
    engine.reset(beliefs)
    out = engine.step(states, sticks)
    sample = rng.choice(N, 32, replace=False)  # the references are too slow to run on all 1024 per repeat
    for i in sample[:8]:
        action, _ = plain_step(states[i], sticks[i], beliefs[i], P.goals_array(), lams[i])
        np.testing.assert_allclose(out.action[i], action, atol=1e-9)

    def compiled():
        engine.belief[:] = beliefs
        engine.step(states, sticks)

    t_fast = min(timeit.repeat(compiled, repeat=7, number=50)) / 50 / N
    systems = [lsa.SharedAutonomy.from_preset(P, lam=lams[i]) for i in sample]

    def kit():
        for system, i in zip(systems, sample, strict=True):
            system.belief = beliefs[i]
            system.step(states[i], sticks[i])

    t_kit = min(timeit.repeat(kit, repeat=5, number=3)) / 3 / len(sample)
    t_ref = min(timeit.repeat(lambda: [plain_step(states[i], sticks[i], beliefs[i], P.goals_array(), lams[i])
                                       for i in sample], repeat=5, number=3)) / 3 / len(sample)
    rate = 1.0 / t_fast
    return (f"N = {N} trials, 2 goals: compiled engine {rate:,.0f} trial-steps/s; SharedAutonomy looped "
            f"{1 / t_kit:,.0f}/s (engine x{t_kit / t_fast:.0f}); plain reference looped {1 / t_ref:,.0f}/s "
            f"(engine x{t_ref / t_fast:.0f}); aim {AIM:,.0f}/s ({'met' if rate >= AIM else 'not met'})")


def whole_study(name: str) -> str:
    size = COHORT_SIZES[name]
    simulate_study(name, participants=1)  # load the compiled code
    start = time.perf_counter()
    run = simulate_study(name, participants=size)
    t_engine = time.perf_counter() - start
    design = study.StudyDesign("plane", P, KinematicWorld, study.plane_protocol) if name == "plane" else study.CR5
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        session = study.StudySession(design, f"{tmp}/synthetic", "S01", seed=2026 * 1000, synthetic=True)
        study.run_session(session, SimulatedParticipant(seed=2026 * 1000 + 500))
        t_one = time.perf_counter() - start
    t_step = size * t_one
    world = "kinematic world" if name == "plane" else "pybullet ArmWorld, as make data"
    aim = "" if name == "plane" else f"; aim 5 s ({'met' if t_engine < 5 else 'not met'})"
    return (f"whole synthetic {name} study, {size} participants, {len(run.trials)} trials: engine {t_engine:.2f} s; "
            f"per-step kit in the {world} (1 participant x {size}) {t_step:.1f} s; engine x{t_step / t_engine:.0f}{aim}")


def main():
    print(describe())
    print(batched_throughput(np.random.default_rng(0)))
    print(whole_study("plane"))
    print(whole_study("cr5"))


if __name__ == "__main__":
    main()
