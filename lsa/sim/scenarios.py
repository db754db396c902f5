"""Scenarios for what the paper left open (§VI): named, documented preset families.

The paper tested two closely spaced goals and says (§VI) that "generalization to
cluttered scenes, many candidate goals, or targets arranged along the same approach
direction remains open", and that high-confidence incorrect inference was not
evaluated. Each family below turns one of those sentences into presets of the kit:

========================  =====================================================
family                    what varies
========================  =====================================================
``many-goals``            3, 5, 10, 20 goals; at the paper's spacing (a hexagonal
                          cluster, neighbours as far apart as the paper's two
                          goals) or spread over the table (a sunflower pattern)
``collinear``             a goal behind another on the line from the start, at
                          several gaps
``clutter``               goals at seeded random places, at several densities,
                          never closer than two goal radii
``confident-wrong``       the paper's layout; the simulated participant first
                          heads for the other goal and switches to its own once
                          the robot is confident, at several moments and levels
========================  =====================================================

2D presets derive from ``PAPER_2D``, 3D ones from ``PAPER_CR5`` (the CR5 geometry:
the goals lie in the horizontal plane of the authors' Goal 0, spacing 8 cm). Every
changed field carries its source (``StudyPreset.replace`` records it), and every
scenario says in ``about`` what it is for. All results from them are SYNTHETIC.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from lsa.core.presets import PAPER_2D, PAPER_CR5, StudyPreset

GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))
MANY_GOALS = (3, 5, 10, 20)
COLLINEAR_GAPS = (1.0, 2.0, 4.0)  # × the paper's goal spacing
CLUTTER_GOALS = (4, 8, 16)
SWITCH_MOMENTS = (0.2, 0.4, 0.6)  # progress toward the decoy before the participant may switch
SWITCH_CONFIDENCES = (0.7, 0.9, 0.99)  # robot belief in the decoy that must be reached first
FAMILIES = ("many-goals", "collinear", "clutter", "confident-wrong")


@dataclass(frozen=True)
class Switch:
    """A confident-but-wrong trial: the participant heads for ``decoy`` until it has made
    ``moment`` of the progress toward it *and* the robot's belief in it is at least
    ``confidence``; from that frame on it heads for its true goal.

    The trigger reads the robot's belief, which a person cannot see: it is the
    experimenter's way of making sure the robot is confidently wrong when the person
    changes their mind, not a model of why people change their minds.
    """

    decoy: int
    moment: float
    confidence: float


@dataclass(frozen=True)
class Scenario:
    """One named scenario: a preset, the goals trials aim at, and an optional switch.

    ``targets`` are the true goals trials draw from (all goals unless a family says
    otherwise); ``switch`` makes each trial confident-but-wrong (see ``Switch``).
    """

    name: str
    family: str
    preset: StudyPreset
    about: str
    targets: tuple
    switch: Switch | None = None

    @property
    def n_goals(self) -> int:
        return len(self.preset.goals)

    @property
    def dim(self) -> int:
        return self.preset.dim


def _base(dim: int) -> StudyPreset:
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 or 3, got {dim!r}")
    return PAPER_2D if dim == 2 else PAPER_CR5


def paper_spacing(dim: int) -> float:
    """The distance between the paper's two goals (2D: 36.1 px; CR5: 8 cm)."""
    g = _base(dim).goals_array()
    return float(np.linalg.norm(g[1] - g[0]))


def _in_plane(points2d: np.ndarray, base: StudyPreset) -> np.ndarray:
    """Lift (n, 2) plane points to the preset's dimension (3D: at Goal 0's height)."""
    if base.dim == 2:
        return points2d
    z = np.full((len(points2d), 1), base.goals_array()[0, 2])
    return np.hstack([points2d, z])


def _plane_box(base: StudyPreset, margin: float) -> tuple[np.ndarray, np.ndarray]:
    lo = np.asarray(base.workspace_lo[:2], dtype=float) + margin
    hi = np.asarray(base.workspace_hi[:2], dtype=float) - margin
    return lo, hi


def hex_cluster(n: int, spacing: float, centre) -> np.ndarray:
    """The n points of a hexagonal lattice of ``spacing`` nearest ``centre`` (ties by angle)."""
    k = int(np.ceil(np.sqrt(n))) + 2
    i, j = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
    pts = np.column_stack([i.ravel() + 0.5 * j.ravel(), j.ravel() * np.sqrt(3) / 2]) * spacing
    order = np.lexsort((np.round(np.arctan2(pts[:, 1], pts[:, 0]), 9), np.round(np.hypot(*pts.T), 9)))
    return pts[order[:n]] + np.asarray(centre, dtype=float)


def sunflower(n: int, lo, hi) -> np.ndarray:
    """n points spread evenly over the ellipse inscribed in the box [lo, hi] (Vogel's spiral)."""
    k = np.arange(n) + 0.5
    r = np.sqrt(k / n)
    ang = GOLDEN_ANGLE * np.arange(n)
    centre, half = (np.asarray(lo) + hi) / 2, (np.asarray(hi) - lo) / 2
    return centre + half * np.column_stack([r * np.cos(ang), r * np.sin(ang)])


def _far_region(base: StudyPreset) -> tuple[np.ndarray, np.ndarray]:
    """The plane box of the table's far part, away from the start: where goals go when spread.
    2D: x from 40 % of the width on; 3D: x from 45 % on (the home pose sits at x = 0.30 m)."""
    lo, hi = _plane_box(base, 2 * base.goal_radius)
    frac = 0.40 if base.dim == 2 else 0.45
    lo = lo.copy()
    lo[0] = base.workspace_lo[0] + frac * (base.workspace_hi[0] - base.workspace_lo[0])
    return lo, hi


def _with_goals(base: StudyPreset, name: str, goals: np.ndarray, why: str) -> StudyPreset:
    lo, hi = np.asarray(base.workspace_lo), np.asarray(base.workspace_hi)
    if np.any(goals < lo) or np.any(goals > hi):
        raise ValueError(f"scenario {name!r} puts goals outside the workspace")
    preset = base.replace(name=name, goals=tuple(map(tuple, np.round(goals, 6).tolist())))
    return dataclasses.replace(preset, sources=dict(preset.sources, goals=why, name="label"))


def many_goals(n: int, layout: str = "paper", dim: int = 2) -> Scenario:
    """``n`` goals: ``layout="paper"`` packs them hexagonally at the paper's spacing around the
    midpoint of its two goals; ``"spread"`` spreads them over the table's far part."""
    base = _base(dim)
    if int(n) < 2:
        raise ValueError(f"n must be >= 2 goals, got {n!r}")
    if layout == "paper":
        pts = hex_cluster(int(n), paper_spacing(dim), (0.0, 0.0))
        lo, hi = _plane_box(base, base.goal_radius)
        # around the midpoint of the paper's goals, moved just enough for the cluster to fit the table
        centre = np.clip(base.goals_array()[:, :2].mean(axis=0), lo - pts.min(axis=0), hi - pts.max(axis=0))
        pts = pts + centre
        why = (f"scenario: {n} goals on a hexagonal lattice at the paper's spacing ({paper_spacing(dim):.4g}) "
               f"around {np.round(centre, 4).tolist()}, the midpoint of its two goals moved to fit the table")
    elif layout == "spread":
        pts = sunflower(int(n), *_far_region(base))
        why = f"scenario: {n} goals spread over the table's far part (Vogel's sunflower spiral)"
    else:
        raise ValueError(f"layout must be 'paper' or 'spread', got {layout!r}")
    name = f"many-{n}-{layout}-{dim}d"
    about = (f"{n} goals {'as close as the paper’s two' if layout == 'paper' else 'spread over the table'}: "
             "does legibility still single out one goal among many?")
    return Scenario(name, "many-goals", _with_goals(base, name, _in_plane(pts, base), why), about,
                    tuple(range(int(n))))


def collinear(gap: float = 1.0, dim: int = 2) -> Scenario:
    """Two goals on the line from the start through the paper's Goal 0: the near one at Goal 0's
    distance minus ``gap`` × the paper's spacing, the far one at Goal 0. Heading for the far goal
    means passing over the near one: no direction tells them apart, only the stopping point."""
    base = _base(dim)
    start, far = base.start_array(), base.goals_array()[0].copy()
    direction = (far - start) / np.linalg.norm(far - start)
    near = far - gap * paper_spacing(dim) * direction
    name = f"collinear-{gap:g}-{dim}d"
    why = (f"scenario: Goal 0 on the line from the start, {gap:g} × the paper's spacing in front of "
           "the paper's Goal 0 (Goal 1)")
    about = f"one goal {gap:g} spacing(s) behind another along the approach: the case §VI names"
    return Scenario(name, "collinear", _with_goals(base, name, np.vstack([near, far]), why), about, (0, 1))


def clutter(n: int, seed: int = 0, dim: int = 2) -> Scenario:
    """``n`` goals at seeded random places over the table's far part, each at least two goal
    radii from the others (rejection sampling), so no two goal regions overlap."""
    base = _base(dim)
    lo, hi = _far_region(base)
    gap = 2 * base.goal_radius
    too_many = ValueError(f"cannot place {n} goals {gap:g} apart in the far part of {base.name}")
    # discs of radius gap/2 about the goals are disjoint and lie in the region grown by gap/2: past that area no
    # sampling can succeed, so say so at once instead of after every draw
    if n * np.pi * (gap / 2) ** 2 > np.prod(hi - lo + gap):
        raise too_many
    rng = np.random.default_rng([int(seed), int(n), dim])
    pts = np.empty((n, lo.size))
    placed = 0
    for _ in range(100_000):
        p = rng.uniform(lo, hi)
        if placed == 0 or np.min(np.linalg.norm(pts[:placed] - p, axis=1)) >= gap:
            pts[placed] = p
            placed += 1
            if placed == n:
                break
    else:
        raise too_many
    area = float(np.prod(hi - lo))
    unit = 100.0 if dim == 2 else 0.1
    name = f"clutter-{n}-s{seed}-{dim}d"
    why = f"scenario: {n} goals uniformly at random (seed {seed}) over the far part, >= 2 goal radii apart"
    about = f"a cluttered table: {n} goals, {n / area * unit**2:.2f} per ({unit:g})² of table"
    return Scenario(name, "clutter", _with_goals(base, name, _in_plane(pts, base), why), about,
                    tuple(range(n)))


def confident_wrong(moment: float = 0.4, confidence: float = 0.9, dim: int = 2) -> Scenario:
    """The paper's two goals; every trial is toward Goal 1, the participant first heads for
    Goal 0 and switches as ``Switch`` says. Does legible, high-authority assistance make the
    wrong belief harder to override?"""
    base = _base(dim)
    if not 0.0 <= moment < 1.0 or not 0.0 < confidence < 1.0:
        raise ValueError(f"need 0 <= moment < 1 and 0 < confidence < 1, got {moment!r}, {confidence!r}")
    name = f"wrong-m{moment:g}-c{confidence:g}-{dim}d"
    about = (f"heads for Goal 0, switches to Goal 1 after {moment:.0%} of the way and once the robot "
             f"believes Goal 0 at >= {confidence:g}")
    return Scenario(name, "confident-wrong", base.replace(name=name), about, (1,),
                    Switch(decoy=0, moment=float(moment), confidence=float(confidence)))


def family(name: str, dim: int = 2) -> list[Scenario]:
    """Every scenario of a family, in a fixed order (see the module doc)."""
    if name == "many-goals":
        return [many_goals(n, layout, dim) for layout in ("paper", "spread") for n in MANY_GOALS]
    if name == "collinear":
        return [collinear(gap, dim) for gap in COLLINEAR_GAPS]
    if name == "clutter":
        return [clutter(n, 0, dim) for n in CLUTTER_GOALS]
    if name == "confident-wrong":
        return [confident_wrong(m, c, dim) for m in SWITCH_MOMENTS for c in SWITCH_CONFIDENCES]
    raise ValueError(f"unknown scenario family {name!r}; choose from {FAMILIES}")


def catalogue(dim: int = 2) -> dict[str, Scenario]:
    """All scenarios of every family by name."""
    return {s.name: s for f in FAMILIES for s in family(f, dim)}


def representative(dim: int = 2) -> list[Scenario]:
    """One scenario per family: the suite's default (the benchmark's 4 families)."""
    return [many_goals(10, "paper", dim), collinear(1.0, dim), clutter(8, 0, dim), confident_wrong(0.4, 0.9, dim)]
