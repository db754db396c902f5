"""How much faster than real time a headless CR5 trial runs, IK and physics included.

Each trial: SharedAutonomy (3D), the kit's resolved-rate IK, pybullet position control
and physics substeps, a scripted user pushing straight at the goal. The plain reference
is the wall clock (the ratio is simulated seconds per wall second, aim >= 20). For the IK
alone, one kit step is also timed against pybullet's calculateInverseKinematics in the
same run.

    .venv/bin/python benchmarks/bench_arm.py
"""

import time
import timeit

import numpy as np
import pybullet
from machine import describe

import lsa
from lsa.sim.trial import Trial, run, straight_user
from lsa.sim.worlds import cr5
from lsa.sim.worlds.arm import ArmWorld


def main():
    print(describe())
    preset = lsa.PAPER_CR5
    world = ArmWorld(preset)
    sim = wall = 0.0
    for lam in preset.lambdas:
        for goal in range(len(preset.goals)):
            trial = Trial(world, lsa.SharedAutonomy.from_preset(preset, lam=lam), true_goal=goal)
            start = time.perf_counter()
            run(trial, straight_user())
            wall += time.perf_counter() - start
            sim += trial.time
    print(f"CR5 headless trials: {sim:.1f} s simulated in {wall:.2f} s wall: x{sim / wall:.1f} real time (aim x20)")
    q = world.q_home
    target = preset.start_array() + np.array([0.0017, 0, 0])
    kit = min(timeit.repeat(lambda: cr5.solve_ik(q, target, cr5.TOOL_DOWN, iterations=1), number=200, repeat=5)) / 200
    down = pybullet.getQuaternionFromEuler([np.pi, 0, 0])
    ref = min(timeit.repeat(lambda: world.client.calculateInverseKinematics(
        world.robot, world.tool_link, list(target), down, maxNumIterations=20), number=200, repeat=5)) / 200
    print(f"one IK step: kit resolved-rate {kit * 1e6:.0f} us, pybullet calculateInverseKinematics "
          f"{ref * 1e6:.0f} us (kit / pybullet x{kit / ref:.1f})")


if __name__ == "__main__":
    main()
