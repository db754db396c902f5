"""Study presets: every parameter with its unit and where it comes from.

A preset is written as one table of ``field=(value, source)`` pairs
(``StudyPreset.of``), so a value and its provenance sit side by side and a field
without a source cannot be built. Sources read "paper §..." (stated by the
paper), "authors' code: ..." (what the authors' published implementation does)
or "chosen: ..." (the paper is silent; the reason follows). ``preset.table()``
lists them all, for notebooks and docs.

Four presets:

* ``PAPER_2D``, ``PAPER_CR5``: the paper's equations, with the paper's values, and
  choices where it is silent. λ keeps the meaning it had in the authors'
  experiments: Eq. 9 looks ahead as far as their code did (``q_horizon``), and
  Eq. 7 judges a candidate over their one-second move (``legibility_horizon``),
  while the belief (Eq. 2) keeps Eq. 5 over one control period, so inference
  stays loop-rate independent. On scripted users (push straight, or release at
  50 %, to each goal, λ 5 and 10) the kit's paths then match ``AUTHORS_2D``'s:
  duration ratios within 0.031 of theirs, the largest distance from the line within 14 %
  (notebook 09).
* ``AUTHORS_2D``, ``AUTHORS_CR5``: the authors' published code, option for option
  (``../shared/reference/authors-code.md``, "The two loops exactly"), in their
  units (px; mm). ``lsa.replay`` feeds the published CR5 frames through them.
  Their code also clips each likelihood below at 1e-10 in L; with β_r = 0.1 and
  rewards above −100 mm (one 50 mm/s step at most) the log-likelihood never falls
  below −10 > log 1e-10, so the clip never acts and the kit has no option for it
  (replaying the published frames without it changes none of them).

Units are data: ``length_unit`` names the unit of every length, and
``length_scale`` says how many of the 2D study's px one length unit stands for
(speeds matched: 50 px/s ↔ 5 cm/s, so 1 m ↔ 1000 px, 1 mm ↔ 1 px). Eqs. 4-9
mix lengths with nats, so a preset in another unit rescales what carries one:

* ``beta_r`` has units 1/length. The PAPER presets keep ``beta_r * vmax`` at
  150 /s, the evidence rate of the authors' code at the paper's 30 Hz.
* ``lambda_e`` (Eq. 5) is in seconds (reward length per unit of speed).
* Eq. 8 adds legibility (nats) to Q (a length). The policy counts Q in
  ``q_unit = 1 / length_scale`` (px in 2D, mm on the arm, as the authors' code
  did), so that λ keeps one meaning across unit systems.
"""

from __future__ import annotations

import dataclasses
from dataclasses import MISSING, dataclass, field, fields

import numpy as np

NORMALISERS = ("actions", "none")  # Eq. 4's Z over the action set (paper), or none (authors)
UPDATE_ORDERS = ("act-then-update", "update-then-act")  # Eq. 1 as written, or the authors' loop
CANDIDATE_LAYOUTS = ("cone", "rings")  # the kit's cone; the authors' CR5 axis + rings of 12
ARRIVALS = ("land", "none")  # near θ*: the move that lands on it (the kit), or Eq. 8 as ever (the authors' code)
FLOOR_KINDS = ("mix", "additive")  # Eq. 2's floor: uniform mix (kit), or log(b + floor) (authors)
STICK_MAPPINGS = ("radial", "either-axis", "per-axis")  # see ``lsa.sim.stick``
LENGTH_UNITS = ("px", "m", "mm")
METRES_PER_UNIT = {"m": 1.0, "mm": 1e-3}  # px have no metric size


def length_factor(from_unit: str, to_unit: str) -> float:
    """The factor that converts lengths in ``from_unit`` to ``to_unit`` (px only to px)."""
    if from_unit == to_unit:
        return 1.0
    if from_unit not in METRES_PER_UNIT or to_unit not in METRES_PER_UNIT:
        raise ValueError(f"cannot convert lengths from {from_unit!r} to {to_unit!r}")
    return METRES_PER_UNIT[from_unit] / METRES_PER_UNIT[to_unit]


def documented(default, unit: str, meaning: str):
    """A dataclass field that carries its unit and meaning (listed by ``parameter_table``)."""
    return field(default=default, metadata={"unit": unit, "meaning": meaning})


def parameter(unit: str, meaning: str):
    """A required documented field: a preset must give it a value (and a source)."""
    return documented(MISSING, unit, meaning)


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

    Build one with ``StudyPreset.of(field=(value, source), ...)``; every field
    needs both. ``sources`` maps every field to its provenance.
    """

    name: str = parameter("", "label")
    length_unit: str = parameter("-", "unit of every length below: px, m or mm")
    length_scale: float = parameter("px / length", "2D-study px one length unit stands for (speeds matched)")
    workspace_lo: tuple = parameter("length", "lower corner of the workspace box")
    workspace_hi: tuple = parameter("length", "upper corner of the workspace box")
    goals: tuple = parameter("length", "goal positions")
    start: tuple = parameter("length", "start position of every trial")
    vmax: float = parameter("length/s", "user and robot speed limit")
    dt: float = parameter("s", "control period")
    lambdas: tuple = parameter("-", "legibility weights of the study's conditions")
    beta_base: float = parameter("-", "baseline user authority (Eq. 11)")
    beta_min: float = parameter("-", "minimum user authority (Eq. 11)")
    b_thresh: float = parameter("-", "confidence threshold (Eq. 12)")
    d_min_frac: float = parameter("× d_workspace", "Eq. 13 lower distance")
    d_max_frac: float = parameter("× d_workspace", "Eq. 13 upper distance")
    beta_r: float = parameter("1/length", "user-model rationality (Eq. 4)")
    lambda_e: float = parameter("s", "effort weight (Eq. 5)")
    normaliser: str = parameter("-", "Eq. 4's Z: 'actions' (sum over the action set) or 'none'")
    reward_horizon: float | None = parameter("s (None: dt)", "h of Eq. 5's s + h·a in the belief update")
    legibility_horizon: float | None = parameter(
        "s (None: reward horizon)", "h of Eq. 5 when Eq. 7 scores a candidate; β_r scaled by h_reward / h")
    q_horizon: float | None = parameter("s (None: dt)", "Δt of Eq. 9: how far Q looks ahead")
    eps: float = parameter("length/s", "input threshold of Eq. 10 (and of the belief update)")
    dead_zone: float = parameter("× full deflection", "stick deflection read as zero")
    stick_mapping: str = parameter("-", "how the dead zone applies: 'radial', 'either-axis' or 'per-axis'")
    wait_for_input: bool = parameter("-", "nothing moves before the user's first input")
    update_order: str = parameter("-", "Eq. 1's order: 'act-then-update' or 'update-then-act'")
    belief_floor: float = parameter("-", "smallest belief share any goal keeps (Eq. 2)")
    floor_kind: str = parameter("-", "how the floor applies: 'mix' (uniform mix) or 'additive' (log(b + floor))")
    candidates: str = parameter("-", "candidate layout of Eq. 8: 'cone' or 'rings'")
    arrival: str = parameter("-", "within one look-ahead of θ*: 'land' (A_R is the move onto θ*) or 'none'")
    cone_half_angle: float = parameter("rad", "half-angle the candidates spread over")
    n_candidates: int = parameter("-", "candidate robot actions per step (Eq. 8)")
    n_directions: int = parameter("-", "directions in the user-model action set")
    n_speeds: int = parameter("-", "non-zero speeds in the user-model action set")
    goal_radius: float = parameter("length", "a trial ends inside this radius of a goal")
    agent_radius: float = parameter("length", "radius of the controlled agent (walls stop its rim)")
    timeout: float = parameter("s", "a trial ends after this long")
    sources: dict = field(default_factory=dict, compare=False, repr=False)

    @classmethod
    def of(cls, **entries) -> StudyPreset:
        """A preset from ``field=(value, source)`` pairs, one for every field."""
        bad = [k for k, v in entries.items() if not (isinstance(v, tuple) and len(v) == 2 and isinstance(v[1], str))]
        if bad:
            raise ValueError(f"preset fields {bad} must be (value, source) pairs")
        return cls(**{k: v for k, (v, _) in entries.items()}, sources={k: s for k, (_, s) in entries.items()})

    def __post_init__(self):
        missing = [f.name for f in fields(self) if f.name != "sources" and not self.sources.get(f.name)]
        if missing:
            raise ValueError(f"preset {self.name!r} gives no source for {missing}")
        dim = len(self.start)
        goals = np.asarray(self.goals, dtype=float)
        if goals.ndim != 2 or goals.shape[1] != dim:
            raise ValueError(f"goals must be (n_goals, {dim}) like start, got shape {goals.shape}")
        if len({tuple(g) for g in goals.tolist()}) < len(goals):
            raise ValueError(f"preset {self.name!r}: two goals are at the same place: {self.goals!r}")
        for name in ("workspace_lo", "workspace_hi"):
            if len(getattr(self, name)) != dim:
                raise ValueError(f"{name}={getattr(self, name)} must have {dim} coordinates")
        for name, allowed in (("normaliser", NORMALISERS), ("update_order", UPDATE_ORDERS),
                              ("candidates", CANDIDATE_LAYOUTS), ("arrival", ARRIVALS), ("floor_kind", FLOOR_KINDS),
                              ("stick_mapping", STICK_MAPPINGS), ("length_unit", LENGTH_UNITS)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, got {getattr(self, name)!r}")
        for name in ("n_candidates", "n_directions", "n_speeds"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | np.integer):
                raise ValueError(f"{name} must be a whole number, got {value!r}")
        for name in ("reward_horizon", "legibility_horizon", "q_horizon"):
            value = getattr(self, name)
            if value is not None and not (np.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be None or > 0 s, got {value!r}")
        if not (np.isfinite(self.length_scale) and self.length_scale > 0):
            raise ValueError(f"length_scale must be > 0, got {self.length_scale!r}")

    def replace(self, **changes) -> StudyPreset:
        """A copy with some values changed; their source records the change.

        A value may also be given as ``(value, source)`` to state a source of its own.
        """
        values, sources = {}, dict(self.sources)
        for key, value in changes.items():
            if isinstance(value, tuple) and len(value) == 2 and isinstance(value[1], str):
                values[key], sources[key] = value
            else:
                values[key] = value
                sources[key] = f"changed from {getattr(self, key)!r} of {self.name}"
        return dataclasses.replace(self, **values, sources=sources)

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

    @property
    def q_unit(self) -> float:
        """The length Q of Eq. 8 is counted in: one 2D-study px (px; mm on the arm)."""
        return 1.0 / self.length_scale

    @property
    def h_reward(self) -> float:
        """Eq. 5's horizon in the belief update, s."""
        return self.dt if self.reward_horizon is None else self.reward_horizon

    @property
    def h_legibility(self) -> float:
        """Eq. 5's horizon when Eq. 7 scores a candidate, s."""
        return self.h_reward if self.legibility_horizon is None else self.legibility_horizon

    @property
    def h_q(self) -> float:
        """Eq. 9's look-ahead Δt, s."""
        return self.dt if self.q_horizon is None else self.q_horizon

    def goals_array(self) -> np.ndarray:
        return np.asarray(self.goals, dtype=float)

    def start_array(self) -> np.ndarray:
        return np.asarray(self.start, dtype=float)

    def table(self) -> list[dict]:
        """Rows of (parameter, value, unit, meaning, source), one per field."""
        return parameter_table(self, self.sources)


# Next to θ*, both kit presets (the paper is silent on it)
_LANDING = ("land", "chosen: (the paper is silent) once θ* is within one look-ahead at full speed, A_R is the one "
            "move that lands on it; with only full-speed candidates Eq. 8 at λ > 0 circles the goal one step "
            "away and never arrives (issue 25 item 7); trials end at goal_radius, far outside, so studies keep "
            "their numbers")

PAPER_2D = StudyPreset.of(
    name=("paper-2d", "label"),
    length_unit=("px", "paper §IV-A: screen pixels"),
    length_scale=(1.0, "paper §IV-A: the 2D study is the unit other presets are matched to"),
    workspace_lo=((0.0, 0.0), "paper §IV-A: 800×600 px workspace; screen coordinates, y grows downward"),
    workspace_hi=((800.0, 600.0), "paper §IV-A: 800×600 px workspace"),
    goals=(((650.0, 290.0), (680.0, 310.0)), "paper §IV-A: Goal 0 [650, 290] (the upper one on screen), Goal 1 [680, 310]"),
    start=((100.0, 300.0), "paper §IV-A: start [100, 300]"),
    vmax=(50.0, "paper §IV-A: both actions limited to 50 px/s"),
    dt=(1 / 30, "paper §IV-A: 30 Hz"),
    lambdas=((0.0, 5.0, 10.0), "paper §IV-A: Standard SA 0, Medium 5, High 10"),
    beta_base=(0.6, "paper §IV-A"),
    beta_min=(0.2, "paper §IV-A"),
    b_thresh=(0.6, "paper §IV-A"),
    d_min_frac=(0.1, "paper §IV-A: d_min = 0.1 d_workspace"),
    d_max_frac=(0.8, "paper §IV-A: d_max = 0.8 d_workspace"),
    beta_r=(3.0, "chosen: the authors' code uses 0.1 with the velocity taken as a one-frame displacement at "
                 "30 Hz; with s + dt·a (Eq. 5) that evidence rate is 0.1 × 30 = 3 /px"),
    lambda_e=(0.01, "chosen: effort of a full-speed push costs 30 % of its 30 Hz progress, so the model prefers "
                    "pushing toward a goal to idling (the authors' 1.0 made them equally likely)"),
    normaliser=("actions", "paper §III-B, Eq. 4: Z sums over the user's actions"),
    reward_horizon=(None, "chosen: the paper's Δt of Eq. 5 is the control period, so inference does not depend on "
                          "the loop rate (10/30/60 Hz agree)"),
    legibility_horizon=(1.0, "chosen: Eq. 7 judges a candidate over a one-second move, as the authors' code did "
                             "(velocity as displacement), with β_r scaled by dt/1 s so a short move carries the same "
                             "evidence; near the goals such a move overshoots both and L saturates, as theirs did "
                             "(with the 1/30 s horizon L kept growing and pinned the choice to the cone's edge)"),
    q_horizon=(0.1, "chosen: the authors' 0.1 s look-ahead (the paper does not fix Eq. 9's Δt): Q then spreads "
                    "2.3 px across the cone, as in their experiments, so λ = 5 and 10 weigh L against Q as they "
                    "did (over one 1/30 s period λ acted ~3× as strongly; notebook 09 measures it)"),
    eps=(1.0, "chosen: 2 % of vmax; the joystick's dead zone already zeroes stick noise, so ε only separates a "
              "released stick from a deliberate push"),
    dead_zone=(0.1, "chosen: 0.1 of full deflection, radial, the magnitude rescaled above it so the output spans "
                    "0..1 smoothly (the authors' code zeroed both axes unless one passed 0.1, not rescaled)"),
    stick_mapping=("radial", "chosen: see dead_zone"),
    wait_for_input=(False, "paper §III-E, Eq. 10: with the stick released the robot acts alone, from the first frame"),
    update_order=("act-then-update", "paper §III-A, Eqs. 1-3: a_R^t = π_R(s^t, b^t), then b^{t+1} from a_H^t"),
    belief_floor=(1e-6, "chosen: a goal never drops below 1e-6, so ~14 nats of contrary evidence (a few seconds "
                        "of pushing at it) bring it back; Eq. 2 alone would lose it to underflow"),
    floor_kind=("mix", "chosen: the posterior is mixed with a uniform share, so the result is a distribution"),
    arrival=_LANDING,
    candidates=("cone", "paper §III-D: candidates sampled uniformly in a cone around the goal direction"),
    cone_half_angle=(float(np.deg2rad(60.0)), "chosen: ±60°, close to the authors' ±57° (1 rad)"),
    n_candidates=(31, "chosen: 31 angles, 4° apart, including the straight-to-goal direction"),
    n_directions=(72, "chosen: 72 directions (5° apart) for the normaliser Z of Eq. 4"),
    n_speeds=(4, "chosen: 4 speeds (¼..1 vmax) plus the zero action"),
    goal_radius=(20.0, "chosen: 20 px, the authors' code (the paper gives no size)"),
    agent_radius=(10.0, "chosen: 10 px, the authors' code (the paper gives no size)"),
    timeout=(60.0, "chosen: 60 s, 3× the slowest straight trial at 50 px/s"),
)

# The goals keep the authors' Goal 0 and their direction of separation, spaced 8 cm
# apart as the paper says (their code had 70.7 mm).
_CR5_GOAL0 = np.array([0.650, 0.000, 0.350])
_CR5_GOAL1 = _CR5_GOAL0 + 0.080 * np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)

PAPER_CR5 = StudyPreset.of(
    name=("paper-cr5", "label"),
    length_unit=("m", "chosen: SI metres in the robot base frame (pybullet's unit)"),
    length_scale=(1000.0, "paper §V-A: 5 cm/s against the 2D study's 50 px/s, so 1 m stands for 1000 px"),
    workspace_lo=((0.20, -0.225, 0.33), "chosen: paper §V-A gives ~60×40×30 cm; the box x 0.20..0.80, "
                  "y -0.225..0.175, z 0.33..0.63 m (robot base frame) holds home and both goals and stays above "
                  "the simulated table top (z = 0.325 m)"),
    workspace_hi=((0.80, 0.175, 0.63), "chosen: see workspace_lo"),
    goals=((tuple(_CR5_GOAL0.round(6)), tuple(_CR5_GOAL1.round(6))),
           "chosen: paper §V-A says two boxes 8 cm apart with nearly identical approach directions; the authors' "
           "Goal 0 (650, 0, 350) mm and their separation direction, spaced 8 cm (their code: 70.7 mm)"),
    start=((0.300, -0.025, 0.500), "authors' code: home (300, -25, 500) mm, the tool point at the home pose"),
    vmax=(0.05, "paper §V-A: 5 cm/s"),
    dt=(1 / 30, "paper §V-A: 30 Hz (the authors' code integrated 0.05 s steps; frames came at ~18 Hz)"),
    lambdas=((0.0, 1.0), "paper §V-A: Standard SA 0, Legible SA 1"),
    beta_base=(0.6, "paper §V-A: identical to §IV-A"),
    beta_min=(0.2, "paper §V-A: identical to §IV-A"),
    b_thresh=(0.6, "paper §V-A: identical to §IV-A"),
    d_min_frac=(0.1, "paper §V-A: identical to §IV-A"),
    d_max_frac=(0.8, "paper §V-A: identical to §IV-A"),
    beta_r=(3000.0, "chosen: 3000 /m keeps beta_r·vmax = 150 /s, the 2D evidence rate"),
    lambda_e=(0.01, "chosen: as in 2D (seconds carry over between units)"),
    normaliser=("actions", "paper §III-B, Eq. 4: Z sums over the user's actions"),
    reward_horizon=(None, "chosen: the control period, as in 2D (loop-rate independent inference)"),
    legibility_horizon=(1.0, "chosen: a one-second move, as in 2D and the authors' code, β_r scaled by dt/1 s"),
    q_horizon=(0.05, "chosen: the authors' CR5 look-ahead of 0.05 s, so λ = 1 weighs L against Q as on their arm"),
    eps=(0.001, "chosen: 2 % of vmax, as in 2D"),
    dead_zone=(0.1, "chosen: 0.1 radial, as in 2D (the authors' CR5 code zeroed each axis below 0.15)"),
    stick_mapping=("radial", "chosen: as in 2D"),
    wait_for_input=(False, "paper §III-E, Eq. 10: with the stick released the robot acts alone"),
    update_order=("act-then-update", "paper §III-A, Eqs. 1-3: a_R^t = π_R(s^t, b^t), then b^{t+1} from a_H^t"),
    belief_floor=(1e-6, "chosen: as in 2D, a goal never drops below 1e-6"),
    floor_kind=("mix", "chosen: as in 2D"),
    arrival=_LANDING,
    candidates=("cone", "paper §III-D: candidates sampled uniformly in a cone around the goal direction"),
    cone_half_angle=(float(np.deg2rad(60.0)), "chosen: ±60°, close to the authors' outer ring (56.3°)"),
    n_candidates=(37, "chosen: 37 directions on the cone, as many as the authors' axis and 3 rings of 12"),
    n_directions=(146, "chosen: 146 directions on a Fibonacci sphere (~17° apart) for Z in 3D"),
    n_speeds=(4, "chosen: 4 speeds (¼..1 vmax) plus the zero action, as in 2D"),
    goal_radius=(0.020, "chosen: 20 mm, the authors' code"),
    agent_radius=(0.0, "chosen: 0, the tool point is a point; the workspace box is its limit"),
    timeout=(60.0, "chosen: 60 s, 4× the slowest straight trial at 5 cm/s"),
)

# The authors' published code, option for option (../shared/reference/authors-code.md,
# "The two loops exactly"); each source says what their code does.
_AUTHORS = "authors' code: "

AUTHORS_2D = StudyPreset.of(
    name=("authors-2d", "label"),
    length_unit=("px", _AUTHORS + "screen pixels"),
    length_scale=(1.0, _AUTHORS + "px, the unit the PAPER presets are matched to"),
    workspace_lo=((0.0, 0.0), _AUTHORS + "the position is clipped to [0, 800] × [0, 600] px"),
    workspace_hi=((800.0, 600.0), _AUTHORS + "the position is clipped to [0, 800] × [0, 600] px"),
    goals=(PAPER_2D.goals, _AUTHORS + "the paper's §IV-A layout, Goal 0 [650, 290], Goal 1 [680, 310]"),
    start=(PAPER_2D.start, _AUTHORS + "start [100, 300], as the paper"),
    vmax=(50.0, _AUTHORS + "robot and stick speed 50 px/s"),
    dt=(1 / 30, _AUTHORS + "a 30 frames/s loop (their step uses the measured frame time; 1/30 s here)"),
    lambdas=((0.0, 5.0, 10.0), _AUTHORS + "λ in {0, 5, 10}"),
    beta_base=(0.6, _AUTHORS + "β_base 0.6"),
    beta_min=(0.2, _AUTHORS + "β_min 0.2"),
    b_thresh=(0.6, _AUTHORS + "b_thresh 0.6"),
    d_min_frac=(0.1, _AUTHORS + "d_min = 0.1 × 1000 px"),
    d_max_frac=(0.8, _AUTHORS + "d_max = 0.8 × 1000 px"),
    beta_r=(0.1, _AUTHORS + "β_r 0.1, per px of a one-second displacement"),
    lambda_e=(1.0, _AUTHORS + "effort weight 1.0 (without Z it cancels in the belief and in L)"),
    normaliser=("none", _AUTHORS + "no normaliser Z"),
    reward_horizon=(1.0, _AUTHORS + "the velocity is used as the displacement: s + a, i.e. h = 1 s"),
    legibility_horizon=(None, _AUTHORS + "L uses the same reward as the belief"),
    q_horizon=(0.1, _AUTHORS + "Q = −‖θ* − (s + 0.1 c)‖"),
    eps=(0.01, _AUTHORS + "the belief update and the blend skip inputs with ‖u‖ < 0.01"),
    dead_zone=(0.1, _AUTHORS + "input (x, y)·50 when either |axis| > 0.1, else zero, not rescaled"),
    stick_mapping=("either-axis", _AUTHORS + "see dead_zone"),
    wait_for_input=(True, _AUTHORS + "nothing moves until the user's first input"),
    update_order=("update-then-act", _AUTHORS + "the belief is updated first; the robot acts on the updated one"),
    belief_floor=(1e-100, _AUTHORS + "log b ← log(b + 1e-100) + β_r R before normalising"),
    floor_kind=("additive", _AUTHORS + "see belief_floor"),
    arrival=("none", _AUTHORS + "always Eq. 8 over the full-speed candidates, also next to θ*"),
    candidates=("cone", _AUTHORS + "11 angles evenly in ±1.0 rad around the direction to θ* (a 2D cone)"),
    cone_half_angle=(1.0, _AUTHORS + "±1.0 rad"),
    n_candidates=(11, _AUTHORS + "11 angles"),
    n_directions=(72, "unused: the authors' code has no Z (kept at PAPER_2D's value)"),
    n_speeds=(4, "unused: the authors' code has no Z (kept at PAPER_2D's value)"),
    goal_radius=(30.0, _AUTHORS + "a trial ends within 30 px of the true goal (its 20 px GOAL_RADIUS only draws)"),
    agent_radius=(0.0, _AUTHORS + "the position itself is clipped to the box"),
    timeout=(60.0, "chosen: 60 s as PAPER_2D (the reference on the authors' code gives none)"),
)

AUTHORS_CR5 = StudyPreset.of(
    name=("authors-cr5", "label"),
    length_unit=("mm", _AUTHORS + "millimetres in the robot base frame"),
    length_scale=(1.0, _AUTHORS + "50 mm/s against the 2D study's 50 px/s: 1 mm stands for 1 px"),
    workspace_lo=((300.0, -200.0, 320.0), _AUTHORS + "workspace clip x 300..700, y -200..150, z 320..600 mm"),
    workspace_hi=((700.0, 150.0, 600.0), _AUTHORS + "see workspace_lo (d_workspace = its diagonal, 600.75 mm)"),
    goals=(((650.0, 0.0, 350.0), (700.0, -50.0, 350.0)), _AUTHORS + "box centres (650, 0, 350), (700, -50, 350) mm"),
    start=((300.0, -25.0, 500.0), _AUTHORS + "home (300, -25, 500) mm"),
    vmax=(50.0, _AUTHORS + "robot and stick speed 50 mm/s"),
    dt=(0.05, _AUTHORS + "a fixed 0.05 s integration step, whatever the real frame time (~55.6 ms, ~18 Hz)"),
    lambdas=((0.0, 1.0), _AUTHORS + "λ in {0, 1}"),
    beta_base=(0.6, _AUTHORS + "β_base 0.6"),
    beta_min=(0.2, _AUTHORS + "β_min 0.2 (β = 0.6 − α γ · 0.4)"),
    b_thresh=(0.6, _AUTHORS + "b_thresh 0.6"),
    d_min_frac=(0.1, _AUTHORS + "d_min = 0.1 of the box diagonal"),
    d_max_frac=(0.8, _AUTHORS + "d_max = 0.8 of the box diagonal"),
    beta_r=(0.1, _AUTHORS + "β_r 0.1, per mm of a one-second displacement"),
    lambda_e=(1.0, _AUTHORS + "effort weight 1.0 (without Z it cancels in the belief and in L)"),
    normaliser=("none", _AUTHORS + "no normaliser Z"),
    reward_horizon=(1.0, _AUTHORS + "the velocity is used as the displacement: s + u, i.e. h = 1 s"),
    legibility_horizon=(None, _AUTHORS + "L uses the same reward as the belief"),
    q_horizon=(0.05, _AUTHORS + "Q = −‖θ* − (s + 0.05 c)‖"),
    eps=(0.01, _AUTHORS + "the belief update and the blend skip inputs with ‖u‖ < 0.01"),
    dead_zone=(0.15, _AUTHORS + "0.15 per axis, not rescaled; input = −axis · 50 per axis, no norm clip"),
    stick_mapping=("per-axis", _AUTHORS + "see dead_zone"),
    wait_for_input=(True, _AUTHORS + "frames before the first input are not logged: the trial starts with it"),
    update_order=("update-then-act", _AUTHORS + "the belief is updated first; the robot acts on the updated one"),
    belief_floor=(1e-100, _AUTHORS + "log b ← log(b + 1e-100) + β_r R before normalising"),
    floor_kind=("additive", _AUTHORS + "see belief_floor"),
    arrival=("none", _AUTHORS + "always Eq. 8 over the full-speed candidates, also next to θ*"),
    candidates=("rings", _AUTHORS + "the unit axis toward θ*, then 3 rings of 12 around it (first strict max wins)"),
    cone_half_angle=(float(np.arctan(1.5)), _AUTHORS + "outer ring at lateral offset 1.5 (56.3°); rings at 0.5, 1, 1.5"),
    n_candidates=(37, _AUTHORS + "37 directions: the axis and 3 rings of 12"),
    n_directions=(146, "unused: the authors' code has no Z (kept at PAPER_CR5's value)"),
    n_speeds=(4, "unused: the authors' code has no Z (kept at PAPER_CR5's value)"),
    goal_radius=(20.0, _AUTHORS + "goal reached within 20 mm"),
    agent_radius=(0.0, _AUTHORS + "the tool point is clipped to the box"),
    timeout=(60.0, "chosen: 60 s as PAPER_CR5 (the reference on the authors' code gives none)"),
)

PRESETS = {p.name.replace("-", "_"): p for p in (PAPER_2D, PAPER_CR5, AUTHORS_2D, AUTHORS_CR5)}
