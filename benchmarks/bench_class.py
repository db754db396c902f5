"""A class on one server: N headless students, each in their own kernel, play a live 2D and a live CR5 trial
and move a what-if slider, all at once, as a lesson starts.

Each student is a real kernel (jupyter_client, as tests/study/test_live_kernel.py) with no frontend: the live apps
run their asyncio loop exactly as in JupyterLab, steered by a scripted stick. Reported per student, for each
part of the lesson:

* CPU: the kernel's CPU time over the part's wall time, as a share of one core;
* memory: the kernel's resident set at the end of the lesson (MB);
* to the browser: bytes of widget (comm) messages on the kernel's iopub channel per second of the trial, JSON as
  sent (header, parent header, metadata, content, buffers), counted by the messages' own time stamps from the
  trial's start to its end, and for the CR5 trials the 3D scene's own share; what the cell sent before (building
  the app: its widgets' states and first updates) is reported once, in kB. The previous accounting (every message
  of the cell over the trial's wall time) is printed beside it, as "cell";
* frame lateness: median and 95th percentile over the trial's frames (s), pictures the view dropped, and
  wall time the clock gave up (a stall of more than 2 s; it should stay 0);
* the what-if slider (notebook 07): the first draw, then the kernel's time for each of five releases (median,
  worst), aim 1 s with one CPU-bound process beside it.

After the runs, for the largest class of each load, it prints what deploy/README.md's class sizing states: the
per-student table (CPU share, bytes per second, lateness, each as the range over the students) and the arithmetic
for a class of 30 (cores, memory with each student's JupyterLab server, network, slider bursts).

``--hogs K`` starts K CPU-bound processes (``python -c 'while True: pass'``) beside the class for the time it
plays: the measurement of "live play keeps time under load".

    .venv/bin/python benchmarks/bench_class.py --students 1 4 8
    .venv/bin/python benchmarks/bench_class.py --students 1 --hogs 1 2
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import threading
import time

from machine import describe

# Aims (issue 26): per live CR5 student at most 5 % of a core and 10 kB/s; CR5 lateness at most 40 ms at the
# 95th percentile with one CPU-bound process beside it on 2 cores.
CR5_CPU_AIM, CR5_BYTES_AIM, CR5_P95_AIM = 0.05, 10_000, 0.040
RELEASE_AIM = 1.0  # s: notebook 07's slider release, with one CPU-bound process beside it

SETUP = """
import asyncio, json, time
import numpy as np
from lsa import study
from lsa.study import joystick as js, live
from lsa.study.whatif import WhatIfApp
import psutil
_me = psutil.Process()
"""

# One live trial as PlayApp runs it in JupyterLab, the scripted stick in the joystick's place; the cell awaits
# the loop's task on the kernel's own event loop, so the loop runs as it would with a browser attached.
PLAY = """
app = live.PlayApp(study.{design}, lam=study.{design}.preset.lambdas[-1], goal=1)
app.joystick = js.toward_goal()
_c0, _t0, _e0 = time.process_time(), time.perf_counter(), time.time()
app.start()
try:
    await asyncio.wait_for(asyncio.shield(app.task), {limit})
except asyncio.TimeoutError:
    app.stop()
_wall, _cpu, _e1 = time.perf_counter() - _t0, time.process_time() - _c0, time.time()
_late = app.trial.frames()["lateness"].to_numpy()
_scene = getattr(app.view, "scene", None)
print("RESULT", json.dumps({{"wall": _wall, "cpu": _cpu, "span": [_e0, _e1], "frames": len(_late), "sim_time": app.trial.time,
    "late_median": float(np.median(_late)), "late_p95": float(np.percentile(_late, 95)),
    "late_max": float(_late.max()), "dropped": getattr(app.view, "dropped", 0), "lost": app.clock.lost,
    "scene_comm": _scene.model_id if _scene is not None else None}}))
"""

# A participant's CR5 trial in the study app (what `make study STUDY=cr5` serves): Begin, Start trial, the
# scripted stick to the goal; it ends where the ratings appear.
STUDY = """
import tempfile
app = live.StudyApp(study.CR5, root=tempfile.mkdtemp(prefix="bench-class-"), per_condition=1)
app.joystick = js.toward_goal()
app.start("S{index:02d}")
await asyncio.sleep(0.2)
_c0, _t0, _e0 = time.process_time(), time.perf_counter(), time.time()
app.go.click()
_n = 0
while app.ratings.layout.display == "none" and time.perf_counter() - _t0 < {limit}:
    await asyncio.sleep(0.1)
_wall, _cpu, _e1 = time.perf_counter() - _t0, time.process_time() - _c0, time.time()
_late = app.session.trial.frames()["lateness"].to_numpy()
app.task.cancel()
print("RESULT", json.dumps({{"wall": _wall, "cpu": _cpu, "span": [_e0, _e1], "frames": len(_late), "sim_time": app.session.trial.time,
    "late_median": float(np.median(_late)), "late_p95": float(np.percentile(_late, 95)),
    "late_max": float(_late.max()), "dropped": app.view.dropped, "lost": app.clock.lost,
    "scene_comm": getattr(app.view.scene, "model_id", None)}}))
"""

WHATIF = """
_c0, _t0 = time.process_time(), time.perf_counter()
whatif = WhatIfApp("plane")
_first = time.perf_counter() - _t0
_knob = whatif.sliders["beta_min"]
_releases, _release_cpu = [], []
for _i in range(5):  # up a step and back, as a student tries a value
    _r0 = time.process_time()
    _knob.value = round(_knob.value + (_knob.step if _i % 2 == 0 else -_knob.step), 6)
    _releases.append(whatif.timing["total"])
    _release_cpu.append(time.process_time() - _r0)
_wall, _cpu = time.perf_counter() - _t0, time.process_time() - _c0
print("RESULT", json.dumps({{"wall": _wall, "cpu": _cpu, "first_draw": _first, "releases": _releases,
    "release_cpu": float(np.median(_release_cpu)),
    "release": float(np.median(_releases)), "rss_mb": _me.memory_info().rss / 1e6}}))
"""


def message_bytes(msg: dict) -> int:
    """A message's size as the kernel sends it: its four JSON parts and its binary buffers."""
    parts = (msg["header"], msg["parent_header"], msg["metadata"], msg["content"])
    return sum(len(json.dumps(p, default=str)) for p in parts) + sum(len(b) for b in msg.get("buffers") or [])


def run_cell(kc, code: str, timeout: float) -> tuple[dict | None, list[tuple[float, str, int]]]:
    """Execute ``code``; return the dict it printed after RESULT and the widget messages seen meanwhile, each as
    (its time stamp, its comm id, or "open" for a widget's state sent once, bytes)."""
    msg_id = kc.execute(code)
    result, out, comm = None, [], []
    deadline = time.monotonic() + timeout
    while True:
        msg = kc.get_iopub_msg(timeout=max(1.0, deadline - time.monotonic()))
        kind, content = msg["msg_type"], msg["content"]
        if kind in ("comm_open", "comm_msg"):  # a comm_open is a widget's state: the 3D scene's carries its module
            stamp = msg["header"]["date"].timestamp()
            comm.append((stamp, "open" if kind == "comm_open" else content.get("comm_id", ""), message_bytes(msg)))
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        if kind == "stream":
            out.append(content["text"])
        elif kind == "error":
            raise RuntimeError("\n".join(content["traceback"])[-2000:])
        elif kind == "status" and content["execution_state"] == "idle":
            break
    for line in "".join(out).splitlines():
        if line.startswith("RESULT "):
            result = json.loads(line[7:])
    return result, comm


def traffic(comm: list, span: list[float], scene: str | None, wall: float) -> dict:
    """Bytes per second of the trial (messages stamped within ``span``, the kernel's clock) and of its 3D scene,
    what the cell sent once besides (kB), the trial's message count, and the previous accounting ("cell": every
    update of the cell over the trial's wall time)."""
    start, end = span
    trial = [(key, size) for stamp, key, size in comm if key != "open" and start <= stamp <= end + 0.05]
    seconds = max(end - start, 1e-9)
    return {"bytes_per_s": sum(size for _, size in trial) / seconds,
            "scene_bytes_per_s": sum(size for key, size in trial if key == scene) / seconds,
            "messages": len(trial), "scene_messages": sum(key == scene for key, _ in trial),
            "opened_bytes": sum(size for _, _, size in comm) - sum(size for _, size in trial),
            "cell_bytes_per_s": sum(size for _, key, size in comm if key != "open") / wall}


def student(index: int, barrier: threading.Barrier, results: list, limit: float) -> None:
    from jupyter_client.manager import start_new_kernel

    env = {k: v for k, v in os.environ.items() if k != "LSA_HEADLESS"}
    km = kc = None
    row: dict = {"student": index}
    try:
        km, kc = start_new_kernel(kernel_name="python3", env=env, startup_timeout=limit)
        run_cell(kc, SETUP, limit)
        barrier.wait(timeout=limit)  # the lesson starts for everyone at once
        for part, code in (("2d", PLAY.format(design="PLANE", limit=limit / 4)),
                           ("cr5", PLAY.format(design="CR5", limit=limit / 4)),
                           ("cr5-study", STUDY.format(index=index, limit=limit / 4))):
            res, comm = run_cell(kc, code, limit)
            res.update(traffic(comm, res.pop("span"), res.pop("scene_comm"), res["wall"]))
            row[part] = res
        res, comm = run_cell(kc, WHATIF.format(), limit)
        res["opened_bytes"] = sum(size for _, key, size in comm if key == "open")
        res["bytes_per_s"] = sum(size for _, key, size in comm if key != "open") / res["wall"]
        row["whatif"] = res
    except Exception as err:  # noqa: BLE001 - one student's failure is reported, the others still count
        row["error"] = f"{type(err).__name__}: {str(err)[-300:]}"
        barrier.abort()
    finally:
        if kc is not None:
            kc.stop_channels()
        if km is not None:
            km.shutdown_kernel(now=True)
        results.append(row)


@contextlib.contextmanager
def hogs(n: int):
    """``n`` CPU-bound processes for the time of the block (bench_ui.py uses them too)."""
    procs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(n)]
    try:
        yield
    finally:
        for p in procs:
            p.kill()
            p.wait()


def class_of(n: int, hog_count: int, limit: float) -> list[dict]:
    with hogs(hog_count):
        barrier, results = threading.Barrier(n), []
        threads = [threading.Thread(target=student, args=(i, barrier, results, limit), daemon=True) for i in range(n)]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=limit * 3)
        return sorted(results, key=lambda r: r["student"])


def report(n: int, hog_count: int, rows: list[dict]) -> None:
    print(f"\n{n} student(s), {hog_count} CPU-bound process(es) beside them:")
    good = [r for r in rows if "error" not in r]
    for r in rows:
        if "error" in r:
            print(f"  student {r['student']}: FAILED {r['error']}")
            continue
        line = [f"  student {r['student']}:"]
        for part in ("2d", "cr5", "cr5-study"):
            p = r[part]
            line.append(f"{part} CPU {p['cpu'] / p['wall']:5.1%} of a core, {p['bytes_per_s'] / 1000:5.1f} kB/s"
                        + (f" (scene {p['scene_bytes_per_s'] / 1000:.1f}, {p['scene_messages']} frames)"
                           if part != "2d" else "")
                        + f" + {p['opened_bytes'] / 1000:.0f} kB once (cell {p['cell_bytes_per_s'] / 1000:.1f} kB/s)"
                        + f", lateness median {p['late_median'] * 1000:.1f} ms p95 {p['late_p95'] * 1000:.1f} ms,"
                        f" {p['frames']} frames, dropped {p['dropped']}, lost {p['lost']:.2f} s;")
        wi = r["whatif"]
        line.append(f"what-if first draw {wi['first_draw']:.1f} s, release median {wi['release']:.2f} s worst "
                    f"{max(wi['releases']):.2f} s over {len(wi['releases'])} (each {wi['release_cpu']:.2f} s of CPU),"
                    f" CPU {wi['cpu'] / wi['wall']:.0%};"
                    f" kernel RSS {wi['rss_mb']:.0f} MB")
        print("\n    ".join(line))
    if good:
        cr5 = [r["cr5-study"] for r in good]
        cpu = statistics.median(p["cpu"] / p["wall"] for p in cr5)
        rate = statistics.median(p["bytes_per_s"] for p in cr5)
        scene = statistics.median(p["scene_bytes_per_s"] for p in cr5)
        cell = statistics.median(p["cell_bytes_per_s"] for p in cr5)
        p95 = max(p["late_p95"] for p in cr5)
        rss = max(r["whatif"]["rss_mb"] for r in good)
        release = statistics.median(r["whatif"]["release"] for r in good)
        print(f"  CR5 study trial per student (median): CPU {cpu:.1%} of a core (aim {CR5_CPU_AIM:.0%}), "
              f"{rate / 1000:.1f} kB/s to the browser, of which the 3D scene {scene / 1000:.1f} kB/s "
              f"(aim {CR5_BYTES_AIM / 1000:.0f} kB/s; the whole cell over the trial's time {cell / 1000:.1f} kB/s, as "
              f"counted before); worst CR5 lateness p95 {p95 * 1000:.1f} ms"
              + (f" (aim {CR5_P95_AIM * 1000:.0f} ms with one CPU-bound process)" if hog_count == 1 else "")
              + f"; largest kernel {rss:.0f} MB resident; what-if release median {release:.2f} s"
              + (f" (aim {RELEASE_AIM:g} s with one CPU-bound process)" if hog_count == 1 else ""))


PARTS = (("2d", "live 2D trial (notebook 03)"), ("cr5", "live CR5 free play (notebook 04)"),
         ("cr5-study", "CR5 study trial (`make study STUDY=cr5`)"))
CLASS = 30
SERVER_MB = 100  # each student's JupyterLab server beside the kernel (measured once: 99 MB resident); not run here


def _spread(values, scale: float, unit: str, digits: int = 1) -> str:
    """``a–b unit`` over the students (one value when they agree to the digits shown)."""
    lo, hi = (f"{v * scale:.{digits}f}" for v in (min(values), max(values)))
    return f"{lo} {unit}" if lo == hi else f"{lo}–{hi} {unit}"


def sizing(n: int, hog_count: int, rows: list[dict], size: int = CLASS) -> None:
    """What deploy/README.md's "How big a server a class of 30 needs" states, from this run: the per-student table
    and the arithmetic for ``size`` students (each figure the worst part or student, so an upper bound)."""
    good = [r for r in rows if "error" not in r]
    if not good:
        return
    print(f"\nFor deploy/README.md (a class of {size}), from {n} student(s) at once, {hog_count} CPU-bound "
          f"process(es) beside them:\n")
    print("| part of the lesson | CPU (one core) | to the browser | frame lateness median / p95 |")
    print("| --- | --- | --- | --- |")
    for part, name in PARTS:
        ps = [r[part] for r in good]
        scene = "" if part == "2d" else f", of which the 3D scene {_spread([p['scene_bytes_per_s'] for p in ps], 1e-3, 'kB/s')}"
        print(f"| {name} | {_spread([p['cpu'] / p['wall'] for p in ps], 100, '%')} "
              f"| {_spread([p['bytes_per_s'] for p in ps], 1e-3, 'kB/s')}{scene} "
              f"| {_spread([p['late_median'] for p in ps], 1e3, 'ms')} / {_spread([p['late_p95'] for p in ps], 1e3, 'ms')} |")
    wi = [r["whatif"] for r in good]
    print(f"| what-if slider release (notebook 07) | {_spread([w['release_cpu'] for w in wi], 1, 's', 2)} of a core "
          f"| one PNG | {_spread([w['release'] for w in wi], 1, 's', 2)} with {n} at once |")
    live_cpu = max(r[part]["cpu"] / r[part]["wall"] for r in good for part, _ in PARTS)
    rate = max(r[part]["bytes_per_s"] for r in good for part, _ in PARTS)
    rss = max(w["rss_mb"] for w in wi)
    release = max(w["release_cpu"] for w in wi)
    cores = size * live_cpu
    print(f"\n* memory: a kernel that played both studies and drew the what-if holds {rss:.0f} MB resident; with "
          f"{SERVER_MB} MB for each student's JupyterLab server, {size} × {(rss + SERVER_MB) / 1000:.2f} GB = "
          f"{size * (rss + SERVER_MB) / 1000:.1f} GB")
    print(f"* CPU: {size} students playing live at once need {size} × {live_cpu:.1%} = {cores:.1f} cores (the "
          f"costliest part); {size} slider releases at once take {size} × {release:.2f} s of CPU, "
          + ", ".join(f"{size * release / c:.1f} s on {c} cores" for c in (4, 8, 16)))
    print(f"* network: {size} × {rate / 1000:.1f} kB/s = {size * rate * 8 / 1e6:.1f} Mbit/s while everyone plays "
          "(the costliest part)")
    print(f"* lateness: worst CR5 p95 {max(r['cr5-study']['late_p95'] for r in good) * 1000:.1f} ms, frames lost "
          f"{sum(r[part]['lost'] for r in good for part, _ in PARTS):.2f} s in all")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--students", type=int, nargs="+", default=[1, 4, 8])
    parser.add_argument("--hogs", type=int, nargs="+", default=[0])
    parser.add_argument("--limit", type=float, default=240.0,
                        help="seconds any one step (kernel start, a trial, the what-if) may take")
    parser.add_argument("--json", help="also write every row here")
    args = parser.parse_args(argv)
    if any(n < 1 for n in args.students) or any(h < 0 for h in args.hogs) or args.limit <= 0:
        print(f"bench_class: --students must be ≥ 1, --hogs ≥ 0, --limit > 0 (got {args.students}, {args.hogs}, "
              f"{args.limit})", file=sys.stderr)
        return 2
    print(describe())
    print("(timings on a loaded machine vary; compare students and settings within one run)")
    everything = []
    for hog_count in args.hogs:
        for n in args.students:
            rows = class_of(n, hog_count, args.limit)
            report(n, hog_count, rows)
            everything.append({"students": n, "hogs": hog_count, "rows": rows})
    for hog_count in args.hogs:  # the largest class of each load, as deploy/README.md states it
        largest = max((e for e in everything if e["hogs"] == hog_count), key=lambda e: e["students"])
        sizing(largest["students"], hog_count, largest["rows"])
    if args.json:
        with open(args.json, "w") as out:
            json.dump(everything, out, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
