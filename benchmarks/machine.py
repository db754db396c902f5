"""The machine a benchmark ran on, printed first by every script so that its figures can be compared as ratios.

Times differ 3-4x between machines (and drift with load), so each script prints this line and a plain
reference measured in the same run; ``plain_reference_us`` is one such reference every script can share.
"""

import os
import platform
import timeit

import numpy as np


def cpu_model() -> str:
    """The CPU's model name from /proc/cpuinfo (Linux), else what ``platform`` knows."""
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def threads() -> int:
    """The threads numba's parallel loops use (NUMBA_NUM_THREADS, else the cores)."""
    return int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count() or 1))


def plain_reference_us() -> float:
    """Microseconds for a fixed plain-numpy workload (a logsumexp over 289 x 31 numbers), best of 7.

    Dividing a kit figure by this gives a number that travels between machines better than seconds do.
    """
    x = np.random.default_rng(0).standard_normal((31, 289))

    def work():
        m = x.max(axis=1, keepdims=True)
        return m[:, 0] + np.log(np.exp(x - m).sum(axis=1))

    return min(timeit.repeat(work, repeat=7, number=200)) / 200 * 1e6


def describe() -> str:
    """One line: CPU model, cores, threads, load average, Python and numpy, the plain reference."""
    load = " / ".join(f"{x:.2f}" for x in os.getloadavg())
    return (f"machine: {cpu_model()}, {os.cpu_count()} cores, {threads()} threads, load average {load}, "
            f"Python {platform.python_version()}, numpy {np.__version__}, "
            f"plain reference {plain_reference_us():.1f} us")
