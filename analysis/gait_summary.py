"""A CPG evaluation's gait measurements where its per-step trace is not committed:
``<eval dir>/gait_summary.csv``.

.gitignore keeps some traces (``eval*/trace.csv``) on the machine that ran the evaluation; the
gait tables then read the evaluation's ``gait_summary.csv`` instead: one row holding the columns
of the gaits table (:data:`GAIT_COLUMNS`) and of the flat-versus-ramp table
(:data:`TERRAIN_COLUMNS`, empty when the recorded trial crossed too little of either terrain)
that come from the trace, as :func:`analysis.gaits.trace_gait` and
:func:`analysis.terrain_gaits.trace_terrain_gait` compute them. The columns from trials.csv and
config.yaml are read from those files as for a traced evaluation.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Optional

import pandas as pd

from analysis.collect import Run
from gaitlab import cpg

FILE_NAME = "gait_summary.csv"
GAIT_COLUMNS = ("traced_reached_goal", "traced_settled_s", "speed_mps", *cpg.PARAM_NAMES, "stride_m", "on_bounds")
TERRAIN_COLUMNS = ("flat_s", "ramp_s", "speed_flat_mps", "speed_ramp_mps",
                   *(f"{name}_{part}" for name in cpg.PARAM_NAMES for part in ("flat", "ramp", "shift")),
                   "largest_shift", "largest_shift_share")


class MissingGaitData(FileNotFoundError):
    """A CPG evaluation with neither its trace.csv nor its gait_summary.csv."""

    def __init__(self, run: Run) -> None:
        super().__init__(f"{run.root} ({run.policy}): {run.eval_dir} has neither trace.csv nor {FILE_NAME}; "
                         "re-evaluate the run to record its gait")


def trace_path(run: Run) -> Path:
    """The evaluation's trace.csv (which may be absent)."""
    return run.eval_dir / "trace.csv"


def summary_path(run: Run) -> Path:
    """The evaluation's gait_summary.csv (which may be absent)."""
    return run.eval_dir / FILE_NAME


def has_trace(run: Run) -> bool:
    """Whether the evaluation has its trace.csv."""
    return trace_path(run).exists()


def has_gait_data(run: Run) -> bool:
    """Whether the evaluation has its trace.csv or its gait_summary.csv."""
    return has_trace(run) or summary_path(run).exists()


def read_summary(run: Run) -> dict[str, Any]:
    """The evaluation's gait_summary.csv as one row; :class:`MissingGaitData` when absent."""
    path = summary_path(run)
    if not path.exists():
        raise MissingGaitData(run)
    (row,) = pd.read_csv(path, keep_default_na=False, na_values=[""]).to_dict("records")
    return row


def summary_gait(run: Run) -> dict[str, Any]:
    """The gaits table's trace columns from the evaluation's gait_summary.csv."""
    row = read_summary(run)
    gait = {name: row[name] for name in GAIT_COLUMNS}
    gait["traced_reached_goal"] = bool(gait["traced_reached_goal"])
    gait["on_bounds"] = "" if _missing(gait["on_bounds"]) else str(gait["on_bounds"])
    return gait


def summary_terrain_gait(run: Run) -> Optional[dict[str, Any]]:
    """The flat-versus-ramp table's trace columns from the evaluation's gait_summary.csv, or None
    when the recorded trial crossed too little of either terrain (its terrain columns empty)."""
    row = read_summary(run)
    if any(_missing(row.get(name)) for name in TERRAIN_COLUMNS):
        return None
    return {name: row[name] for name in TERRAIN_COLUMNS}


def _missing(value: Any) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))
