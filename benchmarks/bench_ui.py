"""What a student waits for in the notebooks: the what-if apps' redraw after a slider release, and the live loop's rate.

The browser tests check that these things happen (tests/e2e/test_browser.py); how fast they happen depends on the
machine, so the aims live here, each printed beside the time measured and the machine line (CPU, load,
a plain reference measured in the same run).

* what-if redraw (notebook 07): the kernel's time from a slider's new value to the new figure (simulate the
  whole synthetic study, test, draw). The browser adds one round trip on top. Aims: 1 s (plane), 3 s (CR5), on
  a machine with one CPU-bound process beside the kernel (``--hogs 1`` starts one: the issue's "under load").
* live 2D loop (notebook 03): frames per second the asyncio loop keeps while nothing else runs in the kernel.
  Aim: at least 25 of the study's 30 frames/s.

    .venv/bin/python benchmarks/bench_ui.py [--hogs 1]
"""

import argparse
import asyncio
import statistics
import sys

from bench_class import hogs
from machine import describe

from lsa import study
from lsa.study import live
from lsa.study.whatif import WhatIfApp

REDRAW_AIMS = {"plane": ("beta_min", 1.0), "cr5": ("lam_1", 3.0)}
LIVE_RATE_AIM = 25.0


def redraw(name: str, repeat: int = 5) -> str:
    """Median and worst kernel-side seconds from a slider change to the new figure, over ``repeat`` changes."""
    slider, aim = REDRAW_AIMS[name]
    app = WhatIfApp(name)  # the first draw compiles nothing new once the cache is warm; it is not timed
    knob = app.sliders[slider]
    totals = []
    for i in range(repeat):
        knob.value = round(knob.value + (knob.step if i % 2 == 0 else -knob.step), 6)
        totals.append(app.timing["total"])
    median = statistics.median(totals)
    return (f"what-if {name}: slider {slider} release to new figure, median {median:.2f} s, "
            f"worst {max(totals):.2f} s over {repeat}; aim {aim:g} s ({'met' if median <= aim else 'not met'})")


async def _run_live(seconds: float) -> float:
    app = live.PlayApp(study.PLANE, lam=5.0, goal=1, seconds=seconds)
    app.start()
    await asyncio.sleep(seconds)
    rate = app.clock.measured_rate()
    app.stop()
    return rate


def live_rate(seconds: float = 3.0) -> str:
    rate = asyncio.run(_run_live(seconds))
    return (f"live 2D loop: {rate:.1f} frames/s over {seconds:g} s; aim {LIVE_RATE_AIM:g} "
            f"({'met' if rate >= LIVE_RATE_AIM else 'not met'})")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hogs", type=int, default=0, help="CPU-bound processes beside the measurement")
    args = parser.parse_args(argv)
    if args.hogs < 0:
        print(f"bench_ui: --hogs must be >= 0, got {args.hogs}", file=sys.stderr)
        return 2
    print(describe())
    with hogs(args.hogs):
        print(f"{args.hogs} CPU-bound process(es) beside the kernel")
        for name in REDRAW_AIMS:
            print(redraw(name))
        print(live_rate())
    return 0


if __name__ == "__main__":
    sys.exit(main())
