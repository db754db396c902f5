"""Ratings learned from the published CR5 scores: an ordinal model of each 1-10 rating from what the participant
saw in that trial (statsmodels' ``OrderedModel``, logit link), pingouin style (DataFrame in, DataFrame out).

The published Scores files hold 150 rated CR5 trials (intuitiveness and collaboration). A simulated participant's
ratings can then be *predicted* from its trial instead of being set by a hand-written experience model.

What the participant saw is summarised by ``FEATURES``, declared before the model was fitted or scored and kept
fixed since (choosing them by their fit on the 150 trials would make the held-out scores below optimistic):

``agreement``
    share of frames in which the robot's inferred goal θ* was the participant's goal (the motion they watched
    went where they wanted);
``pushing``
    share of frames in which the participant's own command was non-zero (how much they had to steer);
``log_duration``, ``log_effort``
    the trial's duration and control effort on a log scale, each standardised *within the study* (z-score over
    the study's trials). Standardising is the kit's choice, not the paper's: the CR5 arm and the 2D plane use
    other units and speeds, and only a relative scale can carry from one to the other.

λ is deliberately not a feature: a person does not see λ, only what it does.

``cross_validate`` scores the model on participants it was not fitted to (folds by participant) against two
references: the ratings' marginal distribution (no information) and a model on λ alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

RATINGS = ("intuitiveness", "collaboration")
FEATURES = ("agreement", "pushing", "log_duration", "log_effort")
LEVELS = np.arange(1, 11)  # the 1-10 scale of both questions


def trial_features(trials: pd.DataFrame, frames: pd.DataFrame) -> pd.DataFrame:
    """One row per trial of ``trials`` with ``FEATURES`` computed from its ``frames``.

    ``frames`` needs ``participant, trial, theta_star`` and the command columns ``a_h_*``; ``trials`` needs
    ``participant, trial, true_goal, duration, control_effort``. Keeps the trial table's index and columns.
    """
    command = [c for c in frames.columns if c.startswith("a_h_")]
    if not command:
        raise ValueError("frames have no a_h_* columns (the participant's command)")
    per_frame = pd.DataFrame({
        "participant": frames["participant"].to_numpy(), "trial": frames["trial"].to_numpy(),
        "theta_star": frames["theta_star"].to_numpy(),
        "pushing": (np.abs(frames[command].to_numpy(float)).max(axis=1) > 1e-12).astype(float)})
    keyed = per_frame.merge(trials[["participant", "trial", "true_goal"]], on=["participant", "trial"], how="left")
    keyed["agreement"] = (keyed["theta_star"] == keyed["true_goal"]).astype(float)
    shares = keyed.groupby(["participant", "trial"], sort=False)[["agreement", "pushing"]].mean()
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


def cross_validate(table: pd.DataFrame, rating: str, folds: int = 5, features=FEATURES) -> pd.DataFrame:
    """Held-out mean log-loss per trial (nats) of three models of ``rating``, folds by participant.

    ``table`` is ``trial_features``' output with the ``rating`` and ``lam`` columns. Rows: ``model`` (marginal,
    λ only, features), ``log_loss`` (lower is better) and ``mae`` (mean absolute error of the expected rating).
    """
    people = np.array(sorted(table["participant"].unique()))
    if len(people) < folds:
        raise ValueError(f"{len(people)} participants cannot make {folds} folds")
    fold_of = {p: i % folds for i, p in enumerate(people)}
    scored = {"marginal": [], "lambda only": [], "features": []}
    errors = {name: [] for name in scored}
    for k in range(folds):
        test = table["participant"].map(fold_of) == k
        train_t, test_t = table[~test], table[test]
        y = test_t[rating].astype(float).to_numpy()
        scored["marginal"].append(_marginal_log_loss(train_t[rating], test_t[rating]) * len(y))
        counts = train_t[rating].astype(int).value_counts().reindex(LEVELS, fill_value=0)
        errors["marginal"].append(np.abs(y - np.average(LEVELS, weights=counts)).sum())
        for name, cols in (("lambda only", ("lam",)), ("features", tuple(features))):
            model = fit_rating(train_t, rating, cols)
            p = model.probabilities(test_t)
            scored[name].append(-np.log(np.clip(p[np.arange(len(y)), y.astype(int) - 1], 1e-300, None)).sum())
            errors[name].append(np.abs(y - model.expected(test_t)).sum())
    n = len(table)
    return pd.DataFrame({"rating": rating, "model": list(scored),
                         "log_loss": [sum(v) / n for v in scored.values()],
                         "mae": [sum(v) / n for v in errors.values()]})
