"""The live loop's clock: a 30 Hz frame clock for asyncio code that never blocks the kernel, and whether there
is a frontend at all.

The loop is an asyncio task on the kernel's event loop. A ``while`` loop in a cell would block the kernel, so
widget messages (stick, keys, clicks) would never arrive. Each frame simulates exactly one control period
whatever the wall clock says: a late frame is logged as ``lateness`` and never stretches Δt.

Headless runs (nbconvert, nbval, ``make reproduce``; ``LSA_HEADLESS=1``) have no frontend, so no widget can
move. There the apps (``lsa.study.apps``) run their stand-in participant synchronously and log to a temporary
folder, not ``data/raw``.
"""

from __future__ import annotations

import asyncio
import contextvars
import tempfile
from pathlib import Path

from lsa.data import paths, settings


def headless() -> bool:
    """True under nbconvert/nbval/make (``LSA_HEADLESS=1``): no frontend to drive widgets."""
    return settings.get("LSA_HEADLESS")


def log_root() -> Path:
    """Where live sessions log: ``$LSA_LOG_ROOT`` if set, a fresh temporary folder when
    headless, else ``data/raw``."""
    if (root := settings.get("LSA_LOG_ROOT")) is not None:
        return root
    if headless():
        return Path(tempfile.mkdtemp(prefix="lsa-headless-logs-"))
    return paths.ROOT / "data" / "raw"


class FrameClock:
    """Fixed-rate frames for asyncio code: ``async for lateness in clock.frames(): ...``.

    Each frame yields how late it started (s). Waiting happens in ``asyncio.sleep``,
    so the kernel keeps handling widget messages between frames.

    Simulated time never slows: a late frame is followed at once by the next, so the
    loop catches up. A frame that starts a whole period late or more is ``behind``
    (``FrameClock.behind_now()`` inside the loop's task): views skip its picture, so a
    loaded machine shows fewer pictures, never fewer control periods. Only a stall longer
    than ``resync`` (the kernel busy with another cell) is given up, and counted in
    ``lost`` (s of wall time no frame was run for).
    """

    _behind = contextvars.ContextVar("lsa_frame_behind", default=False)

    def __init__(self, period: float, resync: float = 2.0):
        self.period, self.resync = period, resync
        self.starts: list[float] = []
        self.deadline = 0.0
        self.lost = 0.0

    @classmethod
    def behind_now(cls) -> bool:
        """Whether the frame being run (in this task) is a period or more late: its picture may be skipped."""
        return cls._behind.get()

    def restart(self) -> None:
        """Start timing afresh (after a pause, which is not a late frame)."""
        self.deadline = asyncio.get_event_loop().time()
        self.starts = []

    async def frames(self):
        loop = asyncio.get_event_loop()
        self.restart()
        while True:
            now = loop.time()
            self.starts.append(now)
            lateness = max(0.0, now - self.deadline)
            self._behind.set(lateness >= self.period)  # set in the task's own context, so per loop
            yield lateness
            self.deadline += self.period
            if loop.time() - self.deadline > self.resync:  # a stalled kernel: resynchronise, no burst
                self.lost += loop.time() - self.deadline
                self.deadline = loop.time()
            await asyncio.sleep(max(0.0, self.deadline - loop.time()))

    def measured_rate(self) -> float:
        """Frames per second since the last restart (0 before two frames)."""
        t = self.starts
        return (len(t) - 1) / (t[-1] - t[0]) if len(t) > 1 and t[-1] > t[0] else 0.0
