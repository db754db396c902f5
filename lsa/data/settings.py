"""Every ``LSA_*`` environment variable the kit reads, each with its meaning, default and unit: read here only.

A setting is read when it is asked for, not at import, so a test or a notebook may set it
first. An empty value counts as unset. A value that does not parse is a ``SettingError``
(a ValueError) naming the variable and the value; every command checks them all before it
starts (``lsa.cli.run``), so a bad one is one line and exit status 2. ``lsa docs`` prints
``SETTINGS`` as the README's table.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path


class SettingError(ValueError):
    """An ``LSA_*`` variable holds a value the kit cannot use."""


def _flag(text: str) -> bool:
    if text not in ("0", "1"):
        raise ValueError("write 1 (on) or 0 (off)")
    return text == "1"


def _folder(text: str) -> Path:
    return Path(text).expanduser()


def _count(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise ValueError("not a whole number") from None
    if n < 1:
        raise ValueError("must be at least 1")
    return n


def _one_of(*choices: str) -> Callable[[str], str]:
    def parse(text: str) -> str:
        if text not in choices:
            raise ValueError(f"write one of {', '.join(choices)}")
        return text
    return parse


@dataclass(frozen=True)
class Setting:
    """One environment variable: what it does, its value when unset (``shown`` in words when that
    depends on the machine; ``default`` None then), and what a value must be (``unit``, ``parse``)."""

    name: str
    meaning: str
    unit: str
    parse: Callable[[str], object]
    default: object = None
    shown: str = ""

    def default_text(self) -> str:
        return self.shown or ("1" if self.default is True else "0" if self.default is False else str(self.default))


_SETTINGS = (
    Setting("LSA_OUT", "root for outputs (`figures/`, `data/processed/`); `make test` points it at a temporary folder",
            "folder", _folder, shown="the repository"),
    Setting("LSA_FAST", "notebooks shrink long simulations (`make test`, `lsa notebooks refresh`)", "1 or 0", _flag,
            default=False),
    Setting("LSA_HEADLESS", "no frontend: live cells use their scripted stand-in and log to a temporary folder "
            "(`make test`, `make reproduce`)", "1 or 0", _flag, default=False),
    Setting("LSA_CR5_DATA", "folder of the authors' published CR5 logs (`make fetch-paper-data` fills the default)",
            "folder", _folder, shown="`data/external/cr5-study`"),
    Setting("LSA_PLANE_LOGS", "a folder of kit-format 2D logs (a class's sessions) for notebooks 05 and 08 to analyse "
            "instead of the synthetic cohort", "folder", _folder, shown="the synthetic cohort"),
    Setting("LSA_CR5_LOGS", "the same for the CR5 study", "folder", _folder, shown="the synthetic cohort"),
    Setting("LSA_LOG_ROOT", "where live sessions log (the browser tests use a temporary folder)", "folder", _folder,
            shown="`data/raw`; headless: a new temporary folder"),
    Setting("LSA_STUDY", "the study the participant app runs (`lsa study --study` sets it for Voilà)", "plane or cr5",
            _one_of("plane", "cr5"), default="plane"),
    Setting("LSA_PER_CONDITION", "Phase-1 trials per λ condition in the participant app (`lsa study --protocol` "
            "sets it)", "trials", _count, default=5),
    Setting("LSA_ARM_VIEW", "how the CR5 views draw the arm: `picture` is pybullet's camera picture, the fallback "
            "where WebGL is missing", "3d or picture", _one_of("3d", "picture"), default="3d"),
    Setting("LSA_NUMBA_CACHE", "the folder of compiled engines every kernel reads (on a class server one folder for "
            "the class, `deploy/README.md`)", "folder", _folder, shown="`.venv/var/cache/lsa-numba`"),
    Setting("LSA_CLASS_KEY", "the class key, where sessions are recorded and exported and where `lsa collect` runs: "
            "exports are signed (HMAC-SHA256 of their manifest) and `lsa collect` refuses an unsigned or changed one",
            "text (a secret)", str, shown="unset: exports are not signed"),
)
SETTINGS: dict[str, Setting] = {s.name: s for s in _SETTINGS}


def get(name: str):
    """The value of setting ``name`` (one of ``SETTINGS``), parsed; its default when unset or empty."""
    setting = SETTINGS[name]
    text = os.environ.get(name, "")
    if not text:
        return setting.default
    try:
        return setting.parse(text)
    except ValueError as why:
        shown = "(hidden)" if setting.unit.endswith("(a secret)") else repr(text)
        raise SettingError(f"{name}={shown}: {why} ({setting.unit}: {setting.meaning.split(' (')[0]})") from None


def check_environment() -> None:
    """Read every setting that is set: the first bad value raises SettingError."""
    for name in SETTINGS:
        get(name)


def table() -> list[str]:
    """The settings as a Markdown table (the README's, written by ``lsa docs``)."""
    lines = ["| variable | what it does | value | default |", "|---|---|---|---|"]
    lines += [f"| `{s.name}` | {s.meaning} | {s.unit} | {s.default_text()} |" for s in _SETTINGS]
    return lines
