"""From a stick's deflection to the user's input a_H: the dead zone, as each preset maps it.

``StudyPreset.stick_mapping`` names the rule, ``dead_zone`` its width (fraction of
full deflection):

* ``"radial"`` (the kit): below the dead zone the stick reads zero; above it the
  magnitude is rescaled so the output still spans 0..1 smoothly, and clipped at 1.
* ``"either-axis"`` (the authors' 2D code): the deflection passes unchanged when
  either axis exceeds the dead zone, else zero.
* ``"per-axis"`` (the authors' CR5 code): each axis below the dead zone is zeroed
  on its own; nothing is rescaled or clipped (a diagonal reaches √2 of full speed).
"""

from __future__ import annotations

import numpy as np

from lsa.core.presets import STICK_MAPPINGS, StudyPreset


def apply_dead_zone(stick, dead_zone: float, mapping: str = "radial") -> np.ndarray:
    """The stick deflection after the dead zone of ``mapping``."""
    stick = np.asarray(stick, dtype=float)
    if mapping == "radial":
        mag = float(np.linalg.norm(stick))
        if mag <= dead_zone:
            return np.zeros_like(stick)
        return stick / mag * min(1.0, (mag - dead_zone) / (1.0 - dead_zone))
    if mapping == "either-axis":
        return stick if np.any(np.abs(stick) > dead_zone) else np.zeros_like(stick)
    if mapping == "per-axis":
        return np.where(np.abs(stick) > dead_zone, stick, 0.0)
    raise ValueError(f"stick mapping must be one of {STICK_MAPPINGS}, got {mapping!r}")


def user_input(stick, preset: StudyPreset) -> np.ndarray:
    """a_H for a stick deflection under ``preset``'s dead zone and speed."""
    return preset.vmax * apply_dead_zone(stick, preset.dead_zone, preset.stick_mapping)
