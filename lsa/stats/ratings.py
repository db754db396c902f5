"""Ratings learned from the published CR5 scores: an ordinal model of each 1-10 rating from what the participant
saw in that trial (statsmodels' ``OrderedModel``, logit link), pingouin style (DataFrame in, DataFrame out).

The published Scores files hold 150 rated CR5 trials (intuitiveness and collaboration). A simulated participant's
ratings can then be *predicted* from its trial instead of being set by a hand-written experience model.

What the participant saw is summarised by one of ``FEATURE_SETS``:

``agreement``
    share of frames in which the robot's inferred goal θ* was the participant's goal (the motion they watched
    went where they wanted);
``pushing``
    share of frames in which the participant's own command was non-zero (how much they had to steer);
``log_duration``, ``log_effort``
    the trial's duration and control effort on a log scale, each standardised *within the study* (z-score over
    the study's trials). Standardising is the kit's choice, not the paper's: the CR5 arm and the 2D plane use
    other units and speeds, and only a relative scale can carry from one to the other;
``belief_own``
    the trial's mean of o(θ_u), the participant's own reading of the robot's goal (the kit's model observer,
    Eq. 4 on the robot's visible share of the motion): how plainly the motion showed *their* goal. It needs an
    ``o_own`` column in the frames (``lsa.sim.calibrate`` adds it: replayed on real frames, the simulated
    participant's own observer on simulated ones).

``shown`` (the first four) was declared before any model was fitted. ``read`` and ``shown+read`` were added
after the validation table showed the CR5 ratings' λ change missing, and an experiment (``lambda_change``) showed
that ``shown`` misses it on the real trials themselves. The set in use, ``CHOSEN``, is the one with the lowest
held-out log-loss over both ratings on the 150 real trials (``compare_feature_sets``, folds by participant); it was
not chosen on any 2D number, and the 2D ratings stay held out. ``tests/stats/test_ratings.py`` checks the choice.

λ is deliberately not a feature: a person does not see λ, only what it does.

``cross_validate`` scores the model on participants it was not fitted to (folds by participant) against two
references: the ratings' marginal distribution (no information) and a model on λ alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

RATINGS = ("intuitiveness", "collaboration")
FEATURE_SETS = {"shown": ("agreement", "pushing", "log_duration", "log_effort"),
                "shown+read": ("agreement", "pushing", "log_duration", "log_effort", "belief_own"),
                "read": ("belief_own", "pushing", "log_effort")}
CHOSEN = "read"  # lowest held-out log-loss on the real trials: see the module doc and compare_feature_sets
FEATURES = FEATURE_SETS[CHOSEN]
LEVELS = np.arange(1, 11)  # the 1-10 scale of both questions


def trial_features(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """One row per trial of ``trials`` with the features computed from its ``frames``.

    ``frames`` needs ``participant, trial, theta_star`` and the command columns ``a_h_*`` (and ``o_own`` for
    ``belief_own``, which is left out without it); ``trials`` needs ``participant, trial, true_goal, duration,
    control_effort``. Keeps the trial table's index and columns.
    """
    command = [c for c in frames.columns if c.startswith("a_h_")]
    if not command:
        raise ValueError("frames have no a_h_* columns (the participant's command)")
    per_frame = pd.DataFrame({
        "participant": frames["participant"].to_numpy(), "trial": frames["trial"].to_numpy(),
        "theta_star": frames["theta_star"].to_numpy(),
        "pushing": (np.abs(frames[command].to_numpy(float)).max(axis=1) > 1e-12).astype(float)})
    shared = ["agreement", "pushing"]
    if "o_own" in frames:
        per_frame["belief_own"] = frames["o_own"].to_numpy(float)
        shared.append("belief_own")
    keyed = per_frame.merge(trials[["participant", "trial", "true_goal"]], on=["participant", "trial"], how="left")
    keyed["agreement"] = (keyed["theta_star"] == keyed["true_goal"]).astype(float)
    shares = keyed.groupby(["participant", "trial"], sort=False)[shared].mean()
    out = trials.join(shares, on=["participant", "trial"])
    if out[["agreement", "pushing"]].isna().any().any():
        missing = out.loc[out["agreement"].isna(), ["participant", "trial"]].iloc[0].tolist()
        raise ValueError(f"trial {missing} has no frames")
    for column, source in (("log_duration", "duration"), ("log_effort", "control_effort")):
        logged = np.log(out[source].astype(float).clip(lower=1e-12))
        out[column] = (logged - logged.mean()) / logged.std(ddof=0)
    return out


@dataclass(frozen=True)
class RatingModel:
    """A fitted ordinal model of one rating: ``P(rating = k | features)`` for k = 1..10."""

    rating: str
    features: tuple[str, ...]
    params: np.ndarray  # the features' coefficients, then the 9 cut-point parameters (statsmodels' form)
    levels: np.ndarray  # the rating values the fitted categories stand for

    def probabilities(self, table: pd.DataFrame) -> np.ndarray:
        """Rows of category probabilities, one row per row of ``table``, columns in ``levels`` order."""
        x = table[list(self.features)].to_numpy(float)
        k = len(self.features)
        cuts = _thresholds(self.params[k:])
        eta = x @ self.params[:k]
        cdf = 1.0 / (1.0 + np.exp(-(cuts[None, :] - eta[:, None])))
        return np.diff(np.concatenate([np.zeros((len(x), 1)), cdf, np.ones((len(x), 1))], axis=1), axis=1)

    def expected(self, table: pd.DataFrame) -> np.ndarray:
        """The mean rating each row's features predict."""
        return self.probabilities(table) @ self.levels

    def sample(self, table: pd.DataFrame, rng: np.random.Generator) -> np.ndarray:
        """One rating per row, drawn from its predicted distribution."""
        p = self.probabilities(table)
        u = rng.random(len(p))[:, None]
        return self.levels[np.minimum((np.cumsum(p, axis=1) < u).sum(axis=1), len(self.levels) - 1)]


def _thresholds(raw: np.ndarray) -> np.ndarray:
    """statsmodels' cut points: the first as is, then positive increments through exp."""
    return np.concatenate([raw[:1], raw[0] + np.cumsum(np.exp(raw[1:]))])


def fit_rating(table: pd.DataFrame, rating: str, features=FEATURES) -> RatingModel:
    """Fit ``OrderedModel(rating ~ features)`` with a logit link to ``table`` (one row per rated trial)."""
    from statsmodels.miscmodels.ordinal_model import OrderedModel

    if rating not in table:
        raise ValueError(f"no {rating!r} column: the trials carry no ratings")
    missing = [f for f in features if f not in table]
    if missing:
        raise ValueError(f"no feature column {missing[0]!r} (belief_own needs frames with o_own)")
    y = table[rating].astype(float)
    keep = y.notna()
    if keep.sum() < 2 * len(LEVELS):
        raise ValueError(f"{int(keep.sum())} rated trials are too few to fit an ordinal model of {rating}")
    # every level of the scale stays a category, seen or not, so predictions cover 1..10
    codes = pd.Categorical(y[keep].astype(int), categories=LEVELS, ordered=True)
    model = OrderedModel(codes, table.loc[keep, list(features)].to_numpy(float), distr="logit")
    result = model.fit(method="bfgs", disp=False, maxiter=2000)
    if not result.mle_retvals.get("converged", True):
        raise RuntimeError(f"the ordinal model of {rating} did not converge")
    return RatingModel(rating, tuple(features), np.asarray(result.params, float), LEVELS.astype(float))


def _marginal_log_loss(train: pd.Series, test: pd.Series) -> float:
    counts = train.astype(int).value_counts().reindex(LEVELS, fill_value=0).to_numpy(float) + 0.5  # Jeffreys
    p = counts / counts.sum()
    return float(-np.mean(np.log(p[test.astype(int).to_numpy() - 1])))


def _folds(table: pd.DataFrame, folds: int) -> np.ndarray:
    """Each row's fold, by participant (sorted IDs dealt round)."""
    people = np.array(sorted(table["participant"].unique()))
    if len(people) < folds:
        raise ValueError(f"{len(people)} participants cannot make {folds} folds")
    fold_of = {p: i % folds for i, p in enumerate(people)}
    return table["participant"].map(fold_of).to_numpy()


def cross_validate(table: pd.DataFrame, rating: str, folds: int = 5, features=FEATURES,
                   references: bool = True) -> pd.DataFrame:
    """Held-out mean log-loss per trial (nats) of three models of ``rating``, folds by participant.

    ``table`` is ``trial_features``' output with the ``rating`` and ``lam`` columns. Rows: ``model`` (marginal,
    λ only, features; only the last without ``references``), ``log_loss`` (lower is better) and ``mae`` (mean
    absolute error of the expected rating).
    """
    fold = _folds(table, folds)
    fitted_models = ((("lambda only", ("lam",)),) if references else ()) + (("features", tuple(features)),)
    scored = ({"marginal": []} if references else {}) | {name: [] for name, _ in fitted_models}
    errors = {name: [] for name in scored}
    for k in range(folds):
        test = fold == k
        train_t, test_t = table[~test], table[test]
        y = test_t[rating].astype(float).to_numpy()
        if references:
            scored["marginal"].append(_marginal_log_loss(train_t[rating], test_t[rating]) * len(y))
            counts = train_t[rating].astype(int).value_counts().reindex(LEVELS, fill_value=0)
            errors["marginal"].append(np.abs(y - np.average(LEVELS, weights=counts)).sum())
        for name, cols in fitted_models:
            model = fit_rating(train_t, rating, cols)
            p = model.probabilities(test_t)
            scored[name].append(-np.log(np.clip(p[np.arange(len(y)), y.astype(int) - 1], 1e-300, None)).sum())
            errors[name].append(np.abs(y - model.expected(test_t)).sum())
    n = len(table)
    return pd.DataFrame({"rating": rating, "model": list(scored),
                         "log_loss": [sum(v) / n for v in scored.values()],
                         "mae": [sum(v) / n for v in errors.values()]})


def compare_feature_sets(table: pd.DataFrame, folds: int = 5, sets=None) -> pd.DataFrame:
    """``cross_validate``'s held-out log-loss and MAE of the features model for each of ``sets`` (default
    ``FEATURE_SETS``) and rating, with ``mean_log_loss`` over both ratings: the criterion ``CHOSEN`` follows."""
    rows = []
    for name, features in (sets or FEATURE_SETS).items():
        for rating in RATINGS:
            scored = cross_validate(table, rating, folds, features, references=False).iloc[0]
            rows.append({"features": name, "rating": rating, "log_loss": scored.log_loss, "mae": scored.mae})
    out = pd.DataFrame(rows)
    return out.assign(mean_log_loss=out.groupby("features").log_loss.transform("mean"))


def out_of_fold_expected(table: pd.DataFrame, rating: str, features=FEATURES, folds: int = 5) -> np.ndarray:
    """Each rated trial's expected rating under the model fitted without its participant's fold."""
    fold = _folds(table, folds)
    out = np.empty(len(table))
    for k in range(folds):
        test = fold == k
        out[test] = fit_rating(table[~test], rating, features).expected(table[test])
    return out


def lambda_change(table: pd.DataFrame, features=FEATURES, folds: int = 5) -> pd.DataFrame:
    """How much of the ratings' λ effect the features carry, on the rated trials of ``table`` themselves: per
    rating, the mean rating per λ (mean of the participants' means, as §V-B) of the real ratings and of their
    out-of-fold expectation, and the change between the first and last λ in per cent (``real`` and
    ``model``). The model can give a change only through the features, since λ is not one of them."""
    rows = []
    for rating in RATINGS:
        scored = table.assign(model=out_of_fold_expected(table, rating, features, folds), real=table[rating])
        means = scored.groupby(["participant", "lam"])[["real", "model"]].mean().groupby("lam").mean()
        first, last = means.index[0], means.index[-1]
        row = {"rating": rating}
        for col in ("real", "model"):
            row |= {f"{col}_lam_{first:g}": means.loc[first, col], f"{col}_lam_{last:g}": means.loc[last, col],
                    f"{col}_change_pct": 100 * (means.loc[last, col] / means.loc[first, col] - 1)}
        rows.append(row)
    return pd.DataFrame(rows)
