"""Where a live CR5 student's CPU goes: bench_class.py's CR5 study trial, its kernel's CPU split by part of a frame.

One real kernel (as bench_class.py starts it, no frontend) plays ``--trials`` CR5 study trials, each its STUDY
cell verbatim. Before them, a cell wraps the parts of a frame in thread-CPU clocks (``time.thread_time``; almost
all the kernel's CPU is its main thread): the robot's decision (``SharedAutonomy.step``, Eqs. 2-13), the world
step (IK and the pybullet substeps), the rest of the control period (the frame's log row, the trial's checks),
the stick, the view (``Arm3DView.draw``, and of it the frame sent), and the trial's set-up (``begin_trial``: the
pybullet world is built for each trial). What is left of the process's CPU time
is the asyncio loop, ipykernel and its threads.

The stick is bench_class's scripted one, pushed at the goal: it is the first code a frame runs after the clock's
sleep, so its share is mostly that of a cold start (caches refilled after the sleep), not of its own arithmetic.

    .venv/bin/python benchmarks/profile_live.py --trials 3
"""

from __future__ import annotations

import argparse
import os
import sys

from bench_class import SETUP, STUDY, run_cell
from machine import describe

# The wrapped parts, as (module, class, method, name); a part inside another is named "outer/inner".
PARTS = (("lsa.study.session", "StudySession", "tick", "control period"),
         ("lsa.core.assist", "SharedAutonomy", "step", "control period/decision"),
         ("lsa.sim.worlds.base", "World", "step", "control period/world"),
         ("lsa.sim.worlds.arm", "ArmWorld", "_advance", "control period/world/IK and physics"),
         ("lsa.study.joystick", "Joystick", "velocity", "stick"),
         ("lsa.study.arm3d", "Arm3DView", "draw", "view"),
         ("lsa.study.arm3d", "Arm3DView", "_send", "view/frame sent"),
         ("lsa.study.session", "StudySession", "begin_trial", "trial set-up"))

WRAP = """
import collections, functools, importlib
_acc = collections.Counter()
def _clocked(owner, method, name):
    inner = getattr(owner, method)
    @functools.wraps(inner)
    def clocked(*args, **kwargs):
        start = time.thread_time()
        try:
            return inner(*args, **kwargs)
        finally:
            _acc[name] += time.thread_time() - start
    setattr(owner, method, clocked)
for _module, _cls, _method, _name in {parts!r}:
    _clocked(getattr(importlib.import_module(_module), _cls), _method, _name)
"""

# after each trial: the parts' CPU, then clear them for the next
TAKE = """
print("RESULT", json.dumps({"parts": dict(_acc)}))
_acc.clear()
"""


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trials", type=int, default=3)
    parser.add_argument("--limit", type=float, default=120.0, help="seconds a trial may take")
    args = parser.parse_args(argv)
    if args.trials < 1 or args.limit <= 0:
        print(f"profile_live: --trials must be ≥ 1 and --limit > 0 (got {args.trials}, {args.limit})", file=sys.stderr)
        return 2
    from jupyter_client.manager import start_new_kernel

    print(describe())
    print(f"(load average {', '.join(f'{x:.2f}' for x in os.getloadavg())}; timings on a loaded machine vary)")
    env = {k: v for k, v in os.environ.items() if k != "LSA_HEADLESS"}
    km, kc = start_new_kernel(kernel_name="python3", env=env, startup_timeout=args.limit)
    cpu = wall = frames = 0.0
    parts: dict[str, float] = {}
    try:
        run_cell(kc, SETUP, args.limit)
        run_cell(kc, WRAP.format(parts=PARTS), args.limit)
        run_cell(kc, TAKE, args.limit)  # nothing clocked yet: clears
        for index in range(args.trials):
            trial, _ = run_cell(kc, STUDY.format(index=index + 1, limit=args.limit), args.limit * 2)
            took, _ = run_cell(kc, TAKE, args.limit)
            cpu, wall, frames = cpu + trial["cpu"], wall + trial["wall"], frames + trial["frames"]
            for name, seconds in took["parts"].items():
                parts[name] = parts.get(name, 0.0) + seconds
            print(f"trial {index + 1}: {trial['cpu'] / trial['wall']:.1%} of a core over {trial['wall']:.1f} s, "
                  f"{trial['frames']} frames")
    finally:
        kc.stop_channels()
        km.shutdown_kernel(now=True)
    print(f"\n{args.trials} CR5 study trial(s): {cpu / wall:.1%} of a core, {cpu / frames * 1000:.2f} ms of CPU per "
          f"frame ({frames / wall:.1f} frames/s). Per frame, and as a share of the kernel's CPU:")
    top = sum(seconds for name, seconds in parts.items() if "/" not in name)
    for name, seconds in sorted(parts.items()):
        depth = name.count("/")
        print(f"  {'  ' * depth}{name.rsplit('/', 1)[-1]:<{32 - 2 * depth}} {seconds / frames * 1000:6.3f} ms "
              f"{seconds / cpu:6.1%}")
    print(f"  {'the rest (asyncio, ipykernel)':<32} {(cpu - top) / frames * 1000:6.3f} ms {(cpu - top) / cpu:6.1%}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
