"""The live loop in a real kernel: it runs as a task, so the kernel keeps taking messages.

A blocking `while` loop would make the second execute request below wait until the
trial ended; here it runs at once, and the stick it sets moves the agent.
"""

import os
import time

import pytest
from jupyter_client.manager import start_new_kernel


@pytest.fixture
def kernel():
    env = {k: v for k, v in os.environ.items() if k != "LSA_HEADLESS"}
    km, kc = start_new_kernel(kernel_name="python3", env=env)
    yield kc
    kc.stop_channels()
    km.shutdown_kernel(now=True)


def run(kc, code: str, timeout: float = 30.0) -> str:
    msg_id = kc.execute(code)
    out = []
    while True:
        msg = kc.get_iopub_msg(timeout=timeout)
        if msg["parent_header"].get("msg_id") != msg_id:
            continue
        kind, content = msg["msg_type"], msg["content"]
        if kind == "stream":
            out.append(content["text"])
        elif kind == "error":
            raise AssertionError("\n".join(content["traceback"]))
        elif kind == "status" and content["execution_state"] == "idle":
            return "".join(out)


def test_stick_changes_reach_the_running_loop(kernel):
    run(kernel, "import numpy as np\nfrom lsa import study\nfrom lsa.study import live\n"
                "app = live.PlayApp(study.PLANE, lam=0.0, goal=1)\npad = app.joystick.joysticks[2]\n"
                "app.start()")
    time.sleep(0.5)
    # a cell runs while the loop's task is still going: a blocking loop would have run the trial out first
    out = run(kernel, "y0, t0 = float(app.trial.state[1]), app.trial.time; pad.stick = np.array([0.0, 1.0])\n"
                      "print('ok', app.task.done(), app.trial.done)")
    assert out.split() == ["ok", "False", "False"], f"the kernel was blocked by the loop: {out!r}"
    time.sleep(1.5)
    out = run(kernel, "pad.stick = np.zeros(2)\n"
                      "print((float(app.trial.state[1]) - y0) / (app.trial.time - t0), app.clock.measured_rate(),"
                      " app.task.done())")
    down_speed, rate, done = out.split()
    # stick down at β = 0.6 on top of the robot's rightward a_R: ~30 px/s downward, per simulated second
    assert 17.0 < float(down_speed) < 50.0
    # the loop keeps running at about its 30 Hz; how close it comes under load is benchmarks/bench_ui.py's aim
    assert 0.0 < float(rate) < 35.0 and done == "False"
