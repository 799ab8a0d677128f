"""A CPG evaluation's gait measurements where its per-step trace is not committed:
``<eval dir>/gait_summary.csv``.

.gitignore keeps some traces (``eval*/trace.csv``) on the machine that ran the evaluation; the
gait tables then read the evaluation's ``gait_summary.csv`` instead, which evaluation writes
beside its trials: the columns of the gaits table and of the flat-versus-ramp table that come
from the trace, as :mod:`gaitlab.gaits` computes them (:data:`gaitlab.gaits.GAIT_COLUMNS`,
:data:`gaitlab.gaits.TERRAIN_COLUMNS`). The columns from trials.csv and config.yaml are read
from those files as for a traced evaluation.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional

from analysis.collect import Run
from gaitlab import gaits


class MissingGaitData(FileNotFoundError):
    """A CPG evaluation with neither its trace.csv nor its gait_summary.csv."""

    def __init__(self, run: Run) -> None:
        super().__init__(f"{run.root} ({run.policy}): {run.eval_dir} has neither trace.csv nor {gaits.FILE_NAME}; "
                         "re-evaluate the run to record its gait")


def trace_path(run: Run) -> Path:
    """The evaluation's trace.csv (which may be absent)."""
    return run.eval_dir / "trace.csv"


def summary_path(run: Run) -> Path:
    """The evaluation's gait_summary.csv (which may be absent)."""
    return run.eval_dir / gaits.FILE_NAME


def has_trace(run: Run) -> bool:
    """Whether the evaluation has its trace.csv."""
    return trace_path(run).exists()


def has_gait_data(run: Run) -> bool:
    """Whether the evaluation has its trace.csv or its gait_summary.csv."""
    return has_trace(run) or summary_path(run).exists()


def read_summary(run: Run) -> tuple[dict[str, Any], Optional[dict[str, Any]]]:
    """:func:`gaitlab.gaits.read_summary` of the evaluation's gait_summary.csv;
    :class:`MissingGaitData` when absent."""
    path = summary_path(run)
    if not path.exists():
        raise MissingGaitData(run)
    return gaits.read_summary(path)


def summary_gait(run: Run) -> dict[str, Any]:
    """The gaits table's trace columns from the evaluation's gait_summary.csv."""
    return read_summary(run)[0]


def summary_terrain_gait(run: Run) -> Optional[dict[str, Any]]:
    """The flat-versus-ramp table's trace columns from the evaluation's gait_summary.csv, or None
    when the recorded trial crossed too little of either terrain (its terrain columns empty)."""
    return read_summary(run)[1]
