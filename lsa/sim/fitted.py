"""A simulated participant fitted to the 15 real CR5 participants' frames. Its outputs are SYNTHETIC.

The published logs show, frame by frame, how hard people push, where they aim and
when they let go. Four behaviour parameters of ``ParticipantParams`` are read
from them; the others keep their hand-set values (``HAND_SET``), said per row:

* ``stick_magnitude``, ``magnitude_sd``: the median and spread of the commanded
  speed while pushing, as a fraction of vmax, mapped back through the preset's
  radial dead zone to a deflection (people reach 1.04 vmax on the diagonal of the
  authors' per-axis stick; the model's stick stops at 1).
* ``direction_sd``, ``noise_time``: the aiming error, the horizontal angle between
  the input and the direction to the true goal (the stick moves x and y; z was used
  on 1 % of frames), its RMS and its frame-to-frame correlation (an OU process).
* ``release_confidence``, ``threshold_spread``: a probit of "stick idle" on the
  observer belief in the own goal, o(θ_u), replayed on each real trial with the
  model's own observer (``SimulatedParticipant.observer_model``), the logged input
  standing in for the command the person meant.

Fitted on 10 participants, checked on the other 5 (``check``): KS distances of
per-trial effort and duration and of the first-release time, and the share of idle
frames, between the held-out participants' real trials and simulated trials of
the same protocol against the robot they used (``AUTHORS_CR5``).

Its successor for issue 25 is ``lsa.sim.behaviour`` (variants chosen by held-out likelihood of the frames) and
``lsa.sim.population`` (one parameter set per simulated person); ``simulate_trials`` plays either, on the
logs' clock when given one (``log_clock``). ``FITTED_CR5`` stays by name.
"""

from __future__ import annotations

from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pandas as pd
import scipy.optimize
import scipy.stats

from lsa.core.assist import SharedAutonomy
from lsa.core.measures import control_effort
from lsa.core.model import norm, update_belief_kernel
from lsa.core.presets import AUTHORS_CR5, StudyPreset, length_factor
from lsa.sim.participants import (
    HAND_SET,
    OBSERVER_FLOOR,
    ParticipantParams,
    SimulatedParticipant,
)
from lsa.sim.stick import user_input
from lsa.sim.trial import Trial
from lsa.sim.worlds import KinematicWorld

FITTED_FIELDS = ("stick_magnitude", "magnitude_sd", "direction_sd", "noise_time", "release_confidence",
                 "threshold_spread")
# ``fit_and_check`` on the published logs (split seed 0: the 10 fitting participants), to 4 digits, so that
# cohorts can be built without the logs; tests/sim/test_fitted.py refits and compares.
FITTED_CR5 = replace(HAND_SET, stick_magnitude=1.0, magnitude_sd=0.1414, direction_sd=1.104, noise_time=1.976,
                     release_confidence=0.3132, threshold_spread=0.8352)


def behaviour_frames(frames: pd.DataFrame, trials: pd.DataFrame, preset: StudyPreset = AUTHORS_CR5,
                     params: ParticipantParams = HAND_SET) -> pd.DataFrame:
    """Per real frame: participant, trial, t, speed (fraction of vmax), idle, aim (rad, horizontal, pushing
    frames), and o_own, the model observer's belief in the true goal replayed on the trial (``preset``'s unit)."""
    observer = SimulatedParticipant(0, params).observer_model(preset)
    goals = preset.goals_array()
    own = trials.set_index(["participant", "trial"]).true_goal
    parts = []
    for (pid, k), f in frames.groupby(["participant", "trial"], sort=False):
        s = f[["s_x", "s_y", "s_z"]].to_numpy()
        u = f[["a_h_x", "a_h_y", "a_h_z"]].to_numpy()
        a = f[["a_x", "a_y", "a_z"]].to_numpy()
        g = int(own[(pid, k)])
        speed = norm(u)
        idle = speed < preset.eps
        to_goal = goals[g] - s
        aim = np.arctan2(u[:, 1], u[:, 0]) - np.arctan2(to_goal[:, 1], to_goal[:, 0])
        aim = np.where(idle, np.nan, (aim + np.pi) % (2 * np.pi) - np.pi)
        t = f["t"].to_numpy()
        lag = max(1, int(round(params.reaction_delay / max(np.median(np.diff(t)) if len(t) > 1 else 1.0, 1e-3))))
        seen = a - u  # the robot's visible share, the logged input standing in for what the person meant
        log_lik = observer.log_prob(seen, s, goals)
        o, o_own = np.full(len(goals), 1.0 / len(goals)), np.empty(len(f))
        for i in range(len(f)):
            j = i - lag
            if j >= 0 and norm(seen[j]) > 1e-9:
                o = update_belief_kernel(o, log_lik[j], OBSERVER_FLOOR)
            o_own[i] = o[g]
        parts.append(pd.DataFrame({"participant": pid, "trial": k, "t": t, "speed": speed / preset.vmax,
                                   "idle": idle, "aim": aim, "o_own": o_own}))
    return pd.concat(parts, ignore_index=True)


def fit_behaviour(beh: pd.DataFrame, preset: StudyPreset = AUTHORS_CR5, base: ParticipantParams = HAND_SET):
    """The fitted ``ParticipantParams`` (``base`` for everything not fitted) and a table of what was fitted, how."""
    push = beh[~beh.idle]
    frac = np.minimum(push.speed.to_numpy(), 1.0)
    dz = preset.dead_zone
    magnitude = dz + (1 - dz) * float(np.median(frac))
    magnitude_sd = (1 - dz) * float(np.std(frac))
    aim = push.aim.to_numpy()
    direction_sd = float(np.sqrt(np.nanmean(aim**2)))
    # OU correlation between consecutive pushing frames of a trial
    same = (beh.participant.shift() == beh.participant) & (beh.trial.shift() == beh.trial)
    pairs = beh.assign(prev=beh.aim.shift(), dt=beh.t.diff()).loc[same].dropna(subset=["aim", "prev"])
    rho = float(np.clip(np.corrcoef(pairs.aim, pairs.prev)[0, 1], 1e-3, 0.999))
    noise_time = float(-np.median(pairs.dt) / np.log(rho))
    # probit of the idle stick on o(θ_u): P(idle) = Φ((o − c) / σ)
    o, idle = beh.o_own.to_numpy(), beh.idle.to_numpy()

    def nll(p):
        z = (o - p[0]) / np.exp(p[1])
        return -float(np.sum(np.where(idle, scipy.stats.norm.logcdf(z), scipy.stats.norm.logsf(z))))

    res = scipy.optimize.minimize(nll, [base.release_confidence, np.log(0.1)], method="Nelder-Mead",
                                  options={"xatol": 1e-6, "fatol": 1e-6, "maxiter": 2000})
    if not res.success:
        raise RuntimeError(f"release probit did not converge: {res.message}")
    release, spread = float(res.x[0]), float(np.exp(res.x[1]))
    values = {"stick_magnitude": min(magnitude, 1.0), "magnitude_sd": magnitude_sd, "direction_sd": direction_sd,
              "noise_time": noise_time, "release_confidence": release, "threshold_spread": spread}
    how = {"stick_magnitude": "median commanded speed / vmax while pushing, through the radial dead zone",
           "magnitude_sd": "SD of commanded speed / vmax while pushing, through the dead zone",
           "direction_sd": "RMS horizontal angle between input and the direction to the true goal",
           "noise_time": "−Δt / log ρ, ρ the correlation of consecutive aiming errors",
           "release_confidence": "probit of the idle stick on the replayed observer belief o(θ_u): its centre",
           "threshold_spread": "same probit: its width"}
    table = pd.DataFrame([{"parameter": k, "hand_set": getattr(base, k), "fitted": v, "how": how[k]}
                          for k, v in values.items()]
                         + [{"parameter": k, "hand_set": getattr(base, k), "fitted": getattr(base, k),
                             "how": "not fitted: hand-set value kept"}
                            for k in ParticipantParams.__dataclass_fields__ if k not in values])
    return replace(base, **values), table


def simulate_trials(params, preset: StudyPreset, protocol: pd.DataFrame, seed: int = 2026,
                    progress=None, clock: tuple[float, float] | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """SYNTHETIC trials of ``protocol`` (rows: participant, trial, lam, true_goal) by simulated participants in
    ``preset``'s kinematic world; one participant per protocol participant, seeded from ``seed``.

    ``params``: a ``ParticipantParams`` (today's participant), a ``BehaviourParams`` (``lsa.sim.behaviour``)
    or a dict from protocol participant to either (a population's draws). ``clock`` = (period, offset): the
    logs' clock (``log_clock``), so that frame times and durations are in the seconds the real logs count;
    None keeps the simulation's own Δt per frame.
    Returns (trials with duration and control_effort, frames with participant, trial, t, speed ‖a_H‖, idle)."""
    from lsa.sim.behaviour import make_participant

    rows, frames = [], []
    chosen = params if isinstance(params, dict) else dict.fromkeys(pd.unique(protocol.participant), params)
    people = {p: make_participant(seed * 1000 + 500 + k, chosen[p])
              for k, p in enumerate(pd.unique(protocol.participant))}
    for spec in protocol.itertuples():
        person = people[spec.participant]
        trial = Trial(KinematicWorld(preset), SharedAutonomy.from_preset(preset, lam=spec.lam),
                      true_goal=int(spec.true_goal))
        person.begin(SimpleNamespace(design=SimpleNamespace(preset=preset), spec=SimpleNamespace(trial=spec.trial)),
                     trial)
        while not trial.done:
            trial.step(user_input(person.stick(trial), preset))
        f = trial.frames()
        a_h = f[[c for c in f.columns if c.startswith("a_h_")]].to_numpy()
        t = f.t if clock is None else pd.Series(np.arange(len(f)) * clock[0])
        duration = trial.time if clock is None else float(t.iloc[-1] + clock[1])
        rows.append({"participant": spec.participant, "trial": spec.trial, "lam": spec.lam,
                     "true_goal": spec.true_goal, "duration": duration, "control_effort": control_effort(a_h),
                     "reached": trial.reached, "synthetic": True})
        frames.append(pd.DataFrame({"participant": spec.participant, "trial": spec.trial, "t": t,
                                    "speed": norm(a_h), "idle": norm(a_h) < preset.eps}))
        if progress is not None:
            progress.update()
    return pd.DataFrame(rows), pd.concat(frames, ignore_index=True)


def log_clock(trials: pd.DataFrame, frames: pd.DataFrame) -> tuple[float, float]:
    """The real logs' clock: (median seconds between logged frames, median of a trial's duration minus its
    last frame's time). The authors' loop steps the position 0.05 s per frame while frames come about every
    55 ms (authors-code.md), so a simulated frame stands for ``period`` seconds of a real trial."""
    period = float(frames.groupby(["participant", "trial"]).t.diff().median())
    last = frames.groupby(["participant", "trial"]).t.max()
    offset = float((trials.set_index(["participant", "trial"]).duration.loc[last.index] - last).median())
    return period, offset


def first_release(frames: pd.DataFrame) -> pd.Series:
    """Per trial, the time of the first idle frame after the first push (NaN if the stick never rests)."""
    def one(f):
        pushed = (~f.idle).cummax()
        rest = f.t[pushed & f.idle]
        return rest.iloc[0] if len(rest) else np.nan
    return frames.groupby(["participant", "trial"]).apply(one, include_groups=False)


def check(real_trials: pd.DataFrame, real_frames: pd.DataFrame, sim_trials: pd.DataFrame,
          sim_frames: pd.DataFrame) -> pd.DataFrame:
    """Goodness of fit on held-out participants: KS distance (and its p) per measure, real vs simulated."""
    real_idle = real_frames.assign(idle=norm(real_frames[["a_h_x", "a_h_y", "a_h_z"]].to_numpy()) < AUTHORS_CR5.eps)
    pairs = {"control_effort (per trial)": (real_trials.control_effort, sim_trials.control_effort),
             "duration (per trial)": (real_trials.duration, sim_trials.duration),
             "first release time (per trial)": (first_release(real_idle).dropna(), first_release(sim_frames).dropna()),
             "idle share (per trial)": (real_idle.groupby(["participant", "trial"]).idle.mean(),
                                        sim_frames.groupby(["participant", "trial"]).idle.mean())}
    rows = []
    for name, (x, y) in pairs.items():
        x, y = np.asarray(x, float), np.asarray(y, float)
        ks = scipy.stats.ks_2samp(x, y) if len(x) and len(y) else None
        rows.append({"measure": name, "real_median": np.median(x) if len(x) else np.nan,
                     "synthetic_median": np.median(y) if len(y) else np.nan, "n_real": len(x), "n_synthetic": len(y),
                     "ks": ks.statistic if ks else np.nan, "ks_p": ks.pvalue if ks else np.nan})
    return pd.DataFrame(rows)


def split(participants, n_train: int = 10, seed: int = 0) -> tuple[list, list]:
    """A seeded split of participant IDs into a fitting set of ``n_train`` and a check set of the rest."""
    order = list(np.random.default_rng(seed).permutation(sorted(participants)))
    return sorted(order[:n_train]), sorted(order[n_train:])


def fit_and_check(trials: pd.DataFrame, frames: pd.DataFrame, preset: StudyPreset = AUTHORS_CR5,
                  n_train: int = 10, seed: int = 0, progress: bool = True, check_trials: int | None = None) -> dict:
    """Item 4 end to end: replay, fit on ``n_train`` participants, simulate the others' protocol, compare.

    ``trials``, ``frames``: the published CR5 logs in ``preset``'s unit (``read_cr5_study(length_unit=...)``).
    ``check_trials`` limits the check to the first trials of each held-out participant (a quick look).
    Returns params (fitted), table (what was fitted), train/test IDs, check (KS table; SYNTHETIC vs real),
    the simulated trials and frames, and the behaviour frames of the replay.
    """
    from tqdm.auto import tqdm

    train, test = split(trials.participant.unique(), n_train, seed)
    held = trials[trials.participant.isin(test)]
    if check_trials is not None:
        held = held.groupby("participant").head(int(check_trials))
    protocol = held[["participant", "trial", "lam", "true_goal"]]
    bar = tqdm(total=len(pd.unique(frames.participant)) + 2 * len(protocol), desc="fitted participant",
               disable=not progress)
    parts = []
    for pid, f in frames.groupby("participant", sort=True):
        parts.append(behaviour_frames(f, trials[trials.participant == pid], preset))
        bar.update()
    beh = pd.concat(parts, ignore_index=True)
    params, table = fit_behaviour(beh[beh.participant.isin(train)], preset)
    sim_trials, sim_frames = simulate_trials(params, preset, protocol, seed, progress=bar)
    hand_trials, hand_frames = simulate_trials(HAND_SET, preset, protocol, seed, progress=bar)
    bar.close()
    keys = pd.MultiIndex.from_frame(protocol[["participant", "trial"]])
    real = held
    real_frames = frames[pd.MultiIndex.from_frame(frames[["participant", "trial"]]).isin(keys)]
    checked = pd.concat([check(real, real_frames, sim_trials, sim_frames).assign(participant_model="fitted"),
                         check(real, real_frames, hand_trials, hand_frames).assign(participant_model="hand-set")],
                        ignore_index=True)
    return {"params": params, "table": table, "train": train, "test": test, "behaviour": beh, "check": checked,
            "sim_trials": sim_trials, "sim_frames": sim_frames, "real_trials": real, "real_frames": real_frames}


def cohort_changes(trials: pd.DataFrame, measures=("control_effort", "duration")) -> pd.DataFrame:
    """Per λ, the mean over participants of their per-condition means, and the change from the lowest λ (%)."""
    means = trials.groupby(["participant", "lam"])[list(measures)].mean().groupby("lam").mean()
    rows = []
    for m in measures:
        base = means[m].iloc[0]
        rows += [{"measure": m, "lam": lam, "mean": v, "change_pct": 100 * (v / base - 1)} for lam, v in means[m].items()]
    return pd.DataFrame(rows)


def cr5_cohort(params: ParticipantParams, preset: StudyPreset, protocol: pd.DataFrame, seed: int = 2026,
               progress: bool = True) -> pd.DataFrame:
    """A SYNTHETIC CR5 cohort of ``protocol`` (the real participants' λ and goals) under ``preset``:
    effort in mm/s (converted from the preset's unit) and duration, per λ (``cohort_changes``)."""
    from tqdm.auto import tqdm

    with tqdm(total=len(protocol), desc=f"synthetic cohort {preset.name}", disable=not progress) as bar:
        sim, _ = simulate_trials(params, preset, protocol, seed, progress=bar)
    sim["control_effort"] *= length_factor(preset.length_unit, "mm")
    return cohort_changes(sim).assign(preset=preset.name, data="synthetic")


def comparison(params: ParticipantParams, *, cr5_participants: int = 15, plane_participants: int = 20,
               seed: int = 2026, progress: bool = True) -> pd.DataFrame:
    """SYNTHETIC cohorts of ``params`` against the paper's numbers, untuned: CR5 (the §V-A protocol) under
    AUTHORS_CR5 and PAPER_CR5, and the 2D study (§IV-A Phase 1, batched engine) under PAPER_2D, out of sample.

    Rows: study, preset, measure, lam, synthetic (mean over participants), paper (the reported value, or NaN
    where the paper prints none), and the change from the lowest λ in % for both.
    """
    from lsa.core.presets import PAPER_2D, PAPER_CR5
    from lsa.data.protocol import cr5_protocol
    from lsa.sim.studies import simulate_plane_study
    from lsa.stats import analysis, reported

    rows = []
    ref = reported.CR5.set_index("measure")
    for preset in (AUTHORS_CR5, PAPER_CR5):
        protocol = pd.DataFrame([{"participant": f"S{k + 1:02d}", "trial": sp.trial, "lam": sp.lam,
                                  "true_goal": sp.goal}
                                 for k in range(cr5_participants) for sp in cr5_protocol(seed * 1000 + k, preset)])
        for r in cr5_cohort(params, preset, protocol, seed, progress).itertuples():
            paper = ref.loc[r.measure, "mean_0" if r.lam == 0 else "mean_1"]
            rows.append({"study": "cr5", "preset": preset.name, "measure": r.measure, "lam": r.lam,
                         "synthetic": r.mean, "paper": paper, "synthetic_change_pct": r.change_pct,
                         "paper_change_pct": 100 * (paper / ref.loc[r.measure, "mean_0"] - 1)})
    run = simulate_plane_study(PAPER_2D, participants=plane_participants, seed=seed, params=params, phases=(1,))
    derived = analysis.add_derived_measures(run.trials)
    measures = ["understanding_rate", "prediction_accuracy", "prediction_accuracy_own_goal", "control_effort"]
    means = analysis.per_participant(derived, measures).groupby(["measure", "lam"]).value.mean()
    printed = reported.PLANE.set_index("measure")
    for m in measures:
        base = means[(m, 0.0)]
        for lam in (0.0, 5.0, 10.0):
            key = "prediction_accuracy" if m.startswith("prediction") else m
            text = printed.loc[key, f"lam_{lam:g}"] if key in printed.index else ""
            paper = float(text.rstrip(" %")) / 100 if text.endswith("%") else np.nan
            change = -reported.PLANE_EFFORT_REDUCTION_PCT if m == "control_effort" and lam > 0 else np.nan
            rows.append({"study": "plane", "preset": PAPER_2D.name, "measure": m, "lam": lam,
                         "synthetic": means[(m, lam)], "paper": paper,
                         "synthetic_change_pct": 100 * (means[(m, lam)] / base - 1) if base else np.nan,
                         "paper_change_pct": 0.0 if m == "control_effort" and lam == 0 else change})
    return pd.DataFrame(rows).assign(data="synthetic", participant_model="fitted to the CR5 logs")
