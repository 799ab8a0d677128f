"""The statistics the tables report: intervals over seeds and trials, means, and seed-level tests."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
import pandas as pd
from scipy import stats

BOOTSTRAP_RESAMPLES = 9999
BOOTSTRAP_SEED = 20240613  # fixed: the golden test needs identical intervals on every machine
CONFIDENCE = 0.95


def bootstrap_ci(values: Sequence[float]) -> tuple[float, float]:
    """95 % percentile-bootstrap interval of the mean over seeds; NaNs if fewer than 2 values.

    Percentile rather than BCa: with 2-3 seeds BCa's acceleration estimate is undefined or wild.
    """
    data = np.asarray([v for v in values if v is not None and math.isfinite(v)], dtype=float)
    if len(data) < 2:
        return math.nan, math.nan
    if np.all(data == data[0]):
        return float(data[0]), float(data[0])
    result = stats.bootstrap(
        (data,), np.mean, n_resamples=BOOTSTRAP_RESAMPLES, confidence_level=CONFIDENCE,
        method="percentile", rng=np.random.default_rng(BOOTSTRAP_SEED),
    )
    return float(result.confidence_interval.low), float(result.confidence_interval.high)


def wilson_ci(successes: int, trials: int) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate from pooled trials."""
    if trials == 0:
        return math.nan, math.nan
    ci = stats.binomtest(int(successes), int(trials)).proportion_ci(confidence_level=CONFIDENCE, method="wilson")
    return float(ci.low), float(ci.high)


def finite_mean(values: Sequence[float]) -> float:
    """Mean of the finite values (NaN if none)."""
    data = [v for v in values if v is not None and math.isfinite(v)]
    return float(np.mean(data)) if data else math.nan


def median_cost_of_transport(tables: Sequence[pd.DataFrame]) -> float:
    """Median cost of transport over the pooled trials of ``tables`` that have one (the
    evaluation leaves it NaN for trials that moved 0.1 m or less); NaN if none do."""
    values = [float(v) for t in tables if "cost_of_transport" in t for v in t["cost_of_transport"] if math.isfinite(v)]
    return float(np.median(values)) if values else math.nan
