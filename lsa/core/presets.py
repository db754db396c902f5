"""Study presets: every parameter with its unit and where it comes from.

Each field's metadata holds its ``unit`` and ``meaning``; each preset's
``sources`` maps every field to its provenance, either "paper §..." (stated by
the paper) or "chosen: ..." (the paper is silent; the reason follows).
``preset.table()`` lists them all, for notebooks and docs.

Units. Eqs. 4-9 mix lengths with nats, so a preset that changes its length
unit must rescale the parameters that carry one:

* ``beta_r`` has units 1/length. Both presets keep ``beta_r * vmax`` at
  150 /s, the evidence rate of the authors' code at the paper's 30 Hz, so a
  full-speed push yields the same nats per second in px and in metres.
* ``lambda_e`` (Eq. 5) is in seconds (reward length per unit of speed), so it
  carries over unchanged.
* ``q_unit``: Eq. 8 adds legibility (nats) to Q (a length). The policy divides
  Q by ``q_unit`` so that lambda keeps one meaning: the 2D study measures Q in
  px, the CR5 study in mm, as the authors' code did for each (so the paper's
  lambda = 1 on the arm means what it meant in their mm-based code).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field, fields

import numpy as np


def documented(default, unit: str, meaning: str):
    """A dataclass field that carries its unit and meaning (listed by ``parameter_table``)."""
    return field(default=default, metadata={"unit": unit, "meaning": meaning})


def parameter_table(obj, sources: dict | None = None) -> list[dict]:
    """Rows of (parameter, value, unit, meaning[, source]) for a dataclass of documented fields."""
    rows = []
    for f in fields(obj):
        if "unit" not in f.metadata:
            continue
        row = {"parameter": f.name, "value": getattr(obj, f.name), **f.metadata}
        if sources is not None:
            row["source"] = sources.get(f.name, "")
        rows.append(row)
    return rows


@dataclass(frozen=True)
class StudyPreset:
    """All parameters of one study's world and shared-autonomy system.

    ``sources`` maps every field to its provenance; a preset built with sources
    must name one for each field, so no value goes unexplained.
    """

    name: str = documented("custom", "", "label")
    workspace_lo: tuple = documented((0.0, 0.0), "length", "lower corner of the workspace box")
    workspace_hi: tuple = documented((800.0, 600.0), "length", "upper corner of the workspace box")
    goals: tuple = documented(((650.0, 290.0), (680.0, 310.0)), "length", "goal positions")
    start: tuple = documented((100.0, 300.0), "length", "start position of every trial")
    vmax: float = documented(50.0, "length/s", "user and robot speed limit")
    dt: float = documented(1 / 30, "s", "control period")
    lambdas: tuple = documented((0.0, 5.0, 10.0), "-", "legibility weights of the study's conditions")
    beta_base: float = documented(0.6, "-", "baseline user authority (Eq. 11)")
    beta_min: float = documented(0.2, "-", "minimum user authority (Eq. 11)")
    b_thresh: float = documented(0.6, "-", "confidence threshold (Eq. 12)")
    d_min_frac: float = documented(0.1, "x d_workspace", "Eq. 13 lower distance")
    d_max_frac: float = documented(0.8, "x d_workspace", "Eq. 13 upper distance")
    beta_r: float = documented(3.0, "1/length", "user-model rationality (Eq. 4)")
    lambda_e: float = documented(0.01, "s", "effort weight (Eq. 5)")
    eps: float = documented(1.0, "length/s", "input threshold of Eq. 10")
    dead_zone: float = documented(0.1, "× full deflection", "stick deflection read as zero (radial, rescaled above)")
    cone_half_angle: float = documented(float(np.deg2rad(60.0)), "rad", "candidate cone half-angle")
    n_candidates: int = documented(31, "-", "candidate robot actions per step (Eq. 8)")
    n_directions: int = documented(72, "-", "directions in the user-model action set")
    n_speeds: int = documented(4, "-", "non-zero speeds in the user-model action set")
    belief_floor: float = documented(1e-6, "-", "smallest belief any goal keeps (Eq. 2)")
    q_unit: float = documented(1.0, "length", "length unit of Q in Eq. 8")
    goal_radius: float = documented(20.0, "length", "a trial ends inside this radius of a goal")
    agent_radius: float = documented(10.0, "length", "radius of the controlled agent (walls stop its rim)")
    timeout: float = documented(60.0, "s", "a trial ends after this long")
    sources: dict = field(default_factory=dict, compare=False, repr=False)

    def __post_init__(self):
        dim = len(self.start)
        goals = np.asarray(self.goals, dtype=float)
        if goals.ndim != 2 or goals.shape[1] != dim:
            raise ValueError(f"goals must be (n_goals, {dim}) like start, got shape {goals.shape}")
        for name in ("workspace_lo", "workspace_hi"):
            if len(getattr(self, name)) != dim:
                raise ValueError(f"{name}={getattr(self, name)} must have {dim} coordinates")
        if self.sources:
            missing = [f.name for f in fields(self) if f.name != "sources" and f.name not in self.sources]
            if missing:
                raise ValueError(f"preset {self.name!r} gives no source for {missing}")

    def replace(self, **changes) -> StudyPreset:
        """A copy with some values changed; their source records the change."""
        sources = dict(self.sources)
        for key in changes:
            sources[key] = f"changed from {getattr(self, key)!r} of {self.name}"
        return dataclasses.replace(self, **changes, sources=sources)

    @property
    def dim(self) -> int:
        return len(self.start)

    @property
    def d_workspace(self) -> float:
        """Workspace diagonal (paper §IV-A: sqrt(800² + 600²) = 1000 px)."""
        return float(np.linalg.norm(np.subtract(self.workspace_hi, self.workspace_lo)))

    @property
    def d_min(self) -> float:
        return self.d_min_frac * self.d_workspace

    @property
    def d_max(self) -> float:
        return self.d_max_frac * self.d_workspace

    def goals_array(self) -> np.ndarray:
        return np.asarray(self.goals, dtype=float)

    def start_array(self) -> np.ndarray:
        return np.asarray(self.start, dtype=float)

    def table(self) -> list[dict]:
        """Rows of (parameter, value, unit, meaning, source), one per field."""
        return parameter_table(self, self.sources)


# Provenance is part of the preset: `PAPER_2D.table()` reports these sources.
_2D_SOURCES = {
    "name": "label",
    "workspace_lo": "paper §IV-A: 800×600 px workspace; screen coordinates, y grows downward",
    "workspace_hi": "paper §IV-A: 800×600 px workspace",
    "goals": "paper §IV-A: Goal 0 [650, 290] (the upper one on screen), Goal 1 [680, 310]",
    "start": "paper §IV-A: start [100, 300]",
    "vmax": "paper §IV-A: both actions limited to 50 px/s",
    "dt": "paper §IV-A: 30 Hz",
    "lambdas": "paper §IV-A: Standard SA 0, Medium 5, High 10",
    "beta_base": "paper §IV-A",
    "beta_min": "paper §IV-A",
    "b_thresh": "paper §IV-A",
    "d_min_frac": "paper §IV-A: d_min = 0.1 d_workspace",
    "d_max_frac": "paper §IV-A: d_max = 0.8 d_workspace",
    "beta_r": (
        "chosen: the authors' code uses 0.1 with the velocity taken as a one-frame "
        "displacement at 30 Hz; with s + dt·a (Eq. 5) that evidence rate is 0.1 × 30 = 3 /px"
    ),
    "lambda_e": (
        "chosen: effort of a full-speed push costs 30 % of its 30 Hz progress, so the model "
        "prefers pushing toward a goal to idling (the authors' 1.0 made them equally likely)"
    ),
    "eps": (
        "chosen: 2 % of vmax; the joystick's dead zone already zeroes stick noise, "
        "so ε only separates a released stick from a deliberate push"
    ),
    "dead_zone": (
        "chosen: 0.1 of full deflection, radial, the magnitude rescaled above it so the output "
        "spans 0..1 smoothly (the authors' code zeroed each axis below 0.1, not rescaled)"
    ),
    "cone_half_angle": (
        "chosen: ±60°, close to the authors' ±57°; it bounds how far a legible action may turn "
        "from the goal (at λ = 10 near the goals the best candidate sits at this edge, so the "
        "robot circles before entering; see notebook 08)"
    ),
    "n_candidates": "chosen: 31 angles, 4° apart, including the straight-to-goal direction",
    "n_directions": "chosen: 72 directions (5° apart) for the normaliser Z of Eq. 4",
    "n_speeds": "chosen: 4 speeds (¼..1 vmax) plus the zero action",
    "belief_floor": (
        "chosen: a goal never drops below 1e-6, so ~14 nats of contrary evidence "
        "(a few seconds of pushing at it) bring it back; Eq. 2 alone would lose it to underflow"
    ),
    "q_unit": "chosen: Q in px, the paper's 2D unit",
    "goal_radius": "chosen: 20 px, the authors' code (the paper gives no size)",
    "agent_radius": "chosen: 10 px, the authors' code (the paper gives no size)",
    "timeout": "chosen: 60 s, 3× the slowest straight trial at 50 px/s",
}

PAPER_2D = StudyPreset(
    **dict(
        name="paper-2d",
        workspace_lo=(0.0, 0.0),
        workspace_hi=(800.0, 600.0),
        goals=((650.0, 290.0), (680.0, 310.0)),
        start=(100.0, 300.0),
        vmax=50.0,  # px/s
        dt=1 / 30,  # s
        lambdas=(0.0, 5.0, 10.0),
        beta_base=0.6,
        beta_min=0.2,
        b_thresh=0.6,
        d_min_frac=0.1,
        d_max_frac=0.8,
        beta_r=3.0,  # 1/px
        lambda_e=0.01,  # s
        eps=1.0,  # px/s
        dead_zone=0.1,
        cone_half_angle=float(np.deg2rad(60.0)),  # rad
        n_candidates=31,
        n_directions=72,
        n_speeds=4,
        belief_floor=1e-6,
        q_unit=1.0,  # px
        goal_radius=20.0,  # px
        agent_radius=10.0,  # px
        timeout=60.0,  # s
    ),
    sources=_2D_SOURCES,
)

# The goals keep the authors' Goal 0 and their direction of separation, spaced 8 cm
# apart as the paper says (their code had 70.7 mm).
_CR5_GOAL0 = np.array([0.650, 0.000, 0.350])
_CR5_GOAL1 = _CR5_GOAL0 + 0.080 * np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)

_CR5_SOURCES = {
    **_2D_SOURCES,
    "workspace_lo": (
        "chosen: paper §V-A gives ~60×40×30 cm; the box x 0.20..0.80, y -0.225..0.175, "
        "z 0.33..0.63 m (robot base frame) holds home and both goals and stays above the "
        "simulated table top (z = 0.325 m)"
    ),
    "workspace_hi": "chosen: see workspace_lo",
    "goals": (
        "chosen: paper §V-A says two boxes 8 cm apart with nearly identical approach "
        "directions; the authors' Goal 0 (650, 0, 350) mm and their separation direction, "
        "spaced 8 cm (their code: 70.7 mm)"
    ),
    "start": "authors' code: home (300, -25, 500) mm, the tool point at the home pose",
    "vmax": "paper §V-A: 5 cm/s",
    "dt": "paper §V-A: 30 Hz (the authors' code ran 20 Hz)",
    "lambdas": "paper §V-A: Standard SA 0, Legible SA 1",
    "beta_base": "paper §V-A: identical to §IV-A",
    "beta_min": "paper §V-A: identical to §IV-A",
    "b_thresh": "paper §V-A: identical to §IV-A",
    "d_min_frac": "paper §V-A: identical to §IV-A",
    "d_max_frac": "paper §V-A: identical to §IV-A",
    "beta_r": "chosen: 3000 /m keeps beta_r·vmax = 150 /s, the 2D evidence rate",
    "eps": "chosen: 2 % of vmax, as in 2D",
    "dead_zone": "chosen: 0.1 radial, as in 2D (the authors' CR5 code zeroed each axis below 0.15)",
    "q_unit": "chosen: Q in mm (0.001 m), the authors' CR5 unit, so λ = 1 keeps its meaning",
    "goal_radius": "chosen: 20 mm, the authors' code",
    "agent_radius": "chosen: 0, the tool point is a point; the workspace box is its limit",
    "timeout": "chosen: 60 s, 4× the slowest straight trial at 5 cm/s",
    "n_directions": (
        "chosen: 146 directions on a Fibonacci sphere (~17° apart) for Z in 3D"
    ),
    "n_candidates": "chosen: 37 directions on the cone (axis and 3 rings)",
}

PAPER_CR5 = StudyPreset(
    **dict(
        name="paper-cr5",
        workspace_lo=(0.20, -0.225, 0.33),  # m
        workspace_hi=(0.80, 0.175, 0.63),  # m
        goals=(tuple(_CR5_GOAL0.round(6)), tuple(_CR5_GOAL1.round(6))),  # m
        start=(0.300, -0.025, 0.500),  # m
        vmax=0.05,  # m/s
        dt=1 / 30,  # s
        lambdas=(0.0, 1.0),
        beta_base=0.6,
        beta_min=0.2,
        b_thresh=0.6,
        d_min_frac=0.1,
        d_max_frac=0.8,
        beta_r=3000.0,  # 1/m
        lambda_e=0.01,  # s
        eps=0.001,  # m/s
        dead_zone=0.1,
        cone_half_angle=float(np.deg2rad(60.0)),  # rad
        n_candidates=37,
        n_directions=146,
        n_speeds=4,
        belief_floor=1e-6,
        q_unit=0.001,  # m
        goal_radius=0.020,  # m
        agent_radius=0.0,  # m
        timeout=60.0,  # s
    ),
    sources=_CR5_SOURCES,
)
