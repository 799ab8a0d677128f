"""Temporary: gait-table rows carried from the table's previous build (analysis/out/*.csv).

Until every CPG evaluation whose trace.csv is not committed commits its ``gait_summary.csv``
(:mod:`analysis.gait_summary`), such an evaluation keeps its row from the previous build while
its trials are unchanged (``carried`` true, marked † in the tables). This makes those rows
depend on an earlier output rather than on the run's own files; delete this module (and its use
in make_tables.py) once the summaries are committed.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Callable, Optional

import pandas as pd

from analysis.collect import Run
from analysis.gaits import RowFn, evaluation_label, has_trials
from analysis.labels import uses_cpg

Rows = dict[str, dict[str, Any]]


def row_label(row: dict[str, Any]) -> str:
    """:func:`analysis.gaits.evaluation_label` of a gait-table row."""
    return f"{row['run_dir']} ({row['policy']})"


def previous_rows(csv: Path) -> Rows:
    """The rows of a gait table's previous build (its CSV), by :func:`row_label` ({} when absent)."""
    if not csv.exists():
        return {}
    table = pd.read_csv(csv)
    if "on_bounds" in table:
        table["on_bounds"] = table["on_bounds"].fillna("")
    return {row_label(row): row for row in table.to_dict("records")}


def same_trials(run: Run, row: dict[str, Any]) -> bool:
    """Whether the run's trials.csv still has the trial count and success rate ``row`` was built from."""
    trials = run.trials()
    return (int(row["trials"]) == len(trials)
            and math.isclose(float(row["success_rate"]), float(trials["reached_goal"].astype(bool).mean()), abs_tol=1e-6))


def carried_row(run: Run, table: str, label: str, previous: Rows,
                check: Callable[[Run, dict[str, Any]], bool]) -> Optional[dict[str, Any]]:
    """The previous build's row of a CPG evaluation that has its trials but no gait recorded,
    when ``check(run, row)`` accepts it (None otherwise); its table and label are the current ones."""
    if not uses_cpg(run.get("method.name")) or not has_trials(run):
        return None
    old = previous.get(evaluation_label(run))
    if old is None or not check(run, old):
        return None
    return {**old, "table": table, "label": label, "carried": True}


def carrier(previous: Rows, check: Callable[[Run, dict[str, Any]], bool] = same_trials) -> RowFn:
    """A row function for the gait tables' unrecorded evaluations: :func:`carried_row` from ``previous``."""
    return lambda run, table, label: carried_row(run, table, label, previous, check)
