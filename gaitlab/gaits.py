"""The gait of an evaluation's recorded trial, from its per-step trace (``eval*/trace.csv``).

Evaluation writes it beside the trials as ``gait_summary.csv`` (one row, :data:`GAIT_COLUMNS`
then :data:`TERRAIN_COLUMNS`); analysis computes the same row from a trace, or reads it where
the trace is not committed. After the random start gait has been replaced (:func:`settled`):
the mean of each filtered CPG parameter, the parameters that sit on a bound of the run's CPG
ranges (within ``BOUND_FRACTION`` of their range for at least ``ON_BOUND_SHARE`` of the steps),
the forward speed and the stride length (speed / f); and, when the trial spends at least
``MIN_TERRAIN_S`` on both platforms and ramps, the parameters and speed on each and their shift.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Optional

import numpy as np
import pandas as pd

from gaitlab import cpg

SETTLE_S = 2.0  # the start gait is random (cpg.init_ranges); by 2 s the policy's gait has taken over
BOUND_FRACTION = 0.02
ON_BOUND_SHARE = 0.5
MIN_TERRAIN_S = 0.5  # a terrain needs this much of the settled trace (a quarter-stride at 2 Hz is 0.125 s)
FLAT, RAMP = "flat", "ramp"  # trace.csv's terrain column (gaitlab.sim.terrain's kinds of ground)

FILE_NAME = "gait_summary.csv"
GAIT_COLUMNS = ("traced_reached_goal", "traced_settled_s", "speed_mps", *cpg.PARAM_NAMES, "stride_m", "on_bounds")
TERRAIN_COLUMNS = ("flat_s", "ramp_s", "speed_flat_mps", "speed_ramp_mps",
                   *(f"{name}_{part}" for name in cpg.PARAM_NAMES for part in ("flat", "ramp", "shift")),
                   "largest_shift", "largest_shift_share")


def settled(trace: pd.DataFrame) -> pd.DataFrame:
    """The trace after ``SETTLE_S``, or its second half when the trial ended sooner."""
    later = trace[trace["t_s"] >= SETTLE_S]
    return later if len(later) >= 2 else trace.iloc[len(trace) // 2:]


def parameters_on_bounds(steps: pd.DataFrame, low: np.ndarray, high: np.ndarray) -> list[str]:
    """``name=low`` / ``name=high`` for each CPG parameter that sits on a bound in ``steps``."""
    found = []
    for name, lo, hi in zip(cpg.PARAM_NAMES, low, high):
        margin = BOUND_FRACTION * (hi - lo)
        values = steps[name].to_numpy()
        if np.mean(values <= lo + margin) >= ON_BOUND_SHARE:
            found.append(f"{name}=low")
        elif np.mean(values >= hi - margin) >= ON_BOUND_SHARE:
            found.append(f"{name}=high")
    return found


def trace_gait(trace: pd.DataFrame, low: np.ndarray, high: np.ndarray, goal_m: float) -> dict[str, Any]:
    """The :data:`GAIT_COLUMNS` of a trace whose CPG parameters range over [low, high]."""
    steps = settled(trace)
    span_s = float(steps["t_s"].iloc[-1] - steps["t_s"].iloc[0])
    speed = float(steps["x_m"].iloc[-1] - steps["x_m"].iloc[0]) / span_s if span_s > 0 else math.nan
    gait: dict[str, Any] = {
        "traced_reached_goal": bool(trace["x_m"].iloc[-1] >= goal_m - 1e-6),
        "traced_settled_s": round(span_s, 3),
        "speed_mps": speed,
    }
    for name in cpg.PARAM_NAMES:
        gait[name] = float(steps[name].mean())
    gait["stride_m"] = speed / gait["f"] if gait["f"] > 0 else math.nan
    gait["on_bounds"] = " ".join(parameters_on_bounds(steps, low, high))
    return gait


def terrain_speed(steps: pd.DataFrame, kind: str) -> float:
    """Forward speed [m/s] over the steps on ``kind``: the x advanced between consecutive steps
    that are both on it, over the time between them (NaN when there are none)."""
    labels = steps["terrain"].astype(str).to_numpy()
    same = (labels[1:] == kind) & (labels[:-1] == kind)
    dt = np.diff(steps["t_s"].to_numpy())[same]
    dx = np.diff(steps["x_m"].to_numpy())[same]
    return float(dx.sum() / dt.sum()) if dt.sum() > 0 else float("nan")


def terrain_shift(steps: pd.DataFrame, low: np.ndarray, high: np.ndarray) -> Optional[dict[str, Any]]:
    """Per-terrain means of the CPG parameters in ``steps`` and their shifts (ramp minus flat, as
    a share of each parameter's range), or None when either terrain has under ``MIN_TERRAIN_S``."""
    labels = steps["terrain"].astype(str)
    dt_s = float(np.median(np.diff(steps["t_s"].to_numpy()))) if len(steps) > 1 else 0.0
    seconds = {kind: float((labels == kind).sum()) * dt_s for kind in (FLAT, RAMP)}
    if min(seconds.values()) < MIN_TERRAIN_S:
        return None
    row: dict[str, Any] = {"flat_s": seconds[FLAT], "ramp_s": seconds[RAMP],
                           "speed_flat_mps": terrain_speed(steps, FLAT), "speed_ramp_mps": terrain_speed(steps, RAMP)}
    shifts = {}
    for name, lo, hi in zip(cpg.PARAM_NAMES, low, high):
        flat, ramp = (float(steps.loc[labels == kind, name].mean()) for kind in (FLAT, RAMP))
        row[f"{name}_flat"], row[f"{name}_ramp"] = flat, ramp
        shifts[name] = (ramp - flat) / (hi - lo)
        row[f"{name}_shift"] = shifts[name]
    largest = max(shifts, key=lambda name: abs(shifts[name]))
    row["largest_shift"] = largest
    row["largest_shift_share"] = shifts[largest]
    return row


def trace_terrain_gait(trace: pd.DataFrame, low: np.ndarray, high: np.ndarray) -> Optional[dict[str, Any]]:
    """The :data:`TERRAIN_COLUMNS` of a trace, or None (too little of a terrain)."""
    return terrain_shift(settled(trace), low, high)


def summary_row(trace: pd.DataFrame, low: np.ndarray, high: np.ndarray, goal_m: float) -> dict[str, Any]:
    """The gait_summary.csv row of a trace: its gait and terrain columns (the latter None when
    the trial spent too little time on a terrain)."""
    terrain = trace_terrain_gait(trace, low, high)
    return {**trace_gait(trace, low, high, goal_m), **(terrain or dict.fromkeys(TERRAIN_COLUMNS))}


def write_summary(row: dict[str, Any], eval_dir: Path) -> Path:
    """Write ``row`` (:func:`summary_row`'s columns) as ``<eval_dir>/gait_summary.csv``."""
    path = Path(eval_dir) / FILE_NAME
    pd.DataFrame([row], columns=[*GAIT_COLUMNS, *TERRAIN_COLUMNS]).to_csv(path, index=False)
    return path


def read_summary(path: Path) -> tuple[dict[str, Any], Optional[dict[str, Any]]]:
    """A gait_summary.csv as (its :data:`GAIT_COLUMNS`, its :data:`TERRAIN_COLUMNS` or None
    when they are empty), typed as :func:`trace_gait` and :func:`terrain_shift` give them."""
    (row,) = pd.read_csv(path, keep_default_na=False, na_values=[""]).to_dict("records")
    gait = {name: row[name] for name in GAIT_COLUMNS}
    gait["traced_reached_goal"] = bool(gait["traced_reached_goal"])
    gait["on_bounds"] = "" if _missing(gait["on_bounds"]) else str(gait["on_bounds"])
    if any(_missing(row.get(name)) for name in TERRAIN_COLUMNS):
        return gait, None
    return gait, {name: row[name] for name in TERRAIN_COLUMNS}


def _missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))
