"""The gait each evaluated CPG policy walks: what RESULTS.md's discussion reads ("speed, drift,
which CPG parameters sit on bounds").

From the recorded trial of an evaluation (``eval*/trace.csv``: the fastest trial that reached
the goal, else the longest), after the random start gait has been replaced (``t >= SETTLE_S``):
the mean of each filtered CPG parameter (Eq 3.2's output, what the legs follow), the parameters
that sit on a bound of the run's CPG ranges (Table 3.5 with its freq and duty ranges; within ``BOUND_FRACTION`` of their range for at least
``ON_BOUND_SHARE`` of the steps), the forward speed and the stride length (speed / f). From all
trials of the evaluation (``trials.csv``): success, the mean lateral drift |y| at the end, and
how soon the failed trials end (median duration).
"""

from __future__ import annotations

import math
from collections import Counter
from pathlib import Path
from typing import Any, Callable, Optional, Sequence

import numpy as np
import pandas as pd

from analysis.collect import Run
from analysis.grouping import Group
from analysis.formatting import fmt, markdown_table
from analysis.labels import method_label, uses_cpg
from gaitlab import cpg
from gaitlab.config import CPGConfig
from gaitlab.runs import RunPaths

SETTLE_S = 2.0  # the start gait is random (cpg.init_ranges); by 2 s the policy's gait has taken over
BOUND_FRACTION = 0.02
ON_BOUND_SHARE = 0.5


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


def has_cpg_trace(run: Run) -> bool:
    """Whether ``run`` is a CPG run whose evaluation kept its recorded trial (trace.csv)."""
    return uses_cpg(run.get("method.name")) and (RunPaths(run.root).eval_dir(run.evaluation) / "trace.csv").exists()


def untraced_evaluations(groups: Sequence[Group], env: Optional[str] = None) -> list[str]:
    """``<run dir> (<policy>)`` of every CPG evaluation in ``groups`` that has its trials but no
    trace.csv here: .gitignore keeps some traces on the machine that ran the evaluation, so a
    clone's gait tables leave those rows out (re-evaluating the run writes the trace again).
    ``env``: only runs of that ``env.name``."""
    return sorted({evaluation_label(run) for group in groups for run in group.runs
                   if uses_cpg(run.get("method.name")) and env in (None, run.get("env.name"))
                   and (RunPaths(run.root).eval_dir(run.evaluation) / "trials.csv").exists()
                   and not has_cpg_trace(run)})


def untraced_note(untraced: Sequence[str], carried: int = 0, csv_name: str = "gaits.csv") -> str:
    """The sentences a gait table adds for evaluations without their trace here: ``carried`` rows
    taken from the table's previous build (``csv_name``), the ``untraced`` ones left out."""
    note = ""
    if carried:
        note += (f" † {carried} row(s) carried from this table's previous build (analysis/out/{csv_name}): their "
                 "trace.csv is not on this machine, and their trials.csv still has the trials and success rate the "
                 "row was built from.")
    if untraced:
        per_directory = Counter(label.split("/", 1)[0] for label in untraced)
        counts = ", ".join(f"{top} {n}" for top, n in sorted(per_directory.items()))
        note += (f" Left out for want of their recorded trial (trace.csv, kept local by .gitignore on the machine "
                 f"that evaluated them; re-evaluating a run writes it again): {len(untraced)} evaluation(s), {counts}.")
    return note


def evaluation_label(run: Run) -> str:
    """``<run dir> (<policy>)``: one evaluation of a run, as the gait tables key it."""
    return f"{run_dir_label(run)} ({run.policy})"


def row_label(row: dict[str, Any]) -> str:
    """:func:`evaluation_label` of a gait-table row."""
    return f"{row['run_dir']} ({row['policy']})"


def previous_rows(csv: Path) -> dict[str, dict[str, Any]]:
    """The rows of a gait table's previous build (its CSV), by :func:`row_label` ({} when absent)."""
    if not csv.exists():
        return {}
    table = pd.read_csv(csv)
    if "on_bounds" in table:
        table["on_bounds"] = table["on_bounds"].fillna("")
    return {row_label(row): row for row in table.to_dict("records")}


def carried_row(run: Run, table: str, label: str, previous: dict[str, dict[str, Any]],
                check: Callable[[Run, dict[str, Any]], bool]) -> Optional[dict[str, Any]]:
    """The previous build's row of a CPG evaluation that has its trials but no trace here, when
    ``check(run, row)`` accepts it (None otherwise); its table and label are the current ones."""
    if not uses_cpg(run.get("method.name")) or has_cpg_trace(run):
        return None
    if not (RunPaths(run.root).eval_dir(run.evaluation) / "trials.csv").exists():
        return None
    old = previous.get(evaluation_label(run))
    if old is None or not check(run, old):
        return None
    return {**old, "table": table, "label": label, "carried": True}


def same_trials(run: Run, row: dict[str, Any]) -> bool:
    """Whether the run's trials.csv still has the trial count and success rate ``row`` was built from."""
    trials = run.trials()
    return (int(row["trials"]) == len(trials)
            and math.isclose(float(row["success_rate"]), float(trials["reached_goal"].astype(bool).mean()), abs_tol=1e-6))


def cpg_bounds(run: Run) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the CPG parameters the run's policy could command (its freq/duty ranges)."""
    defaults = CPGConfig()  # saved configs older than a key get its default, as the runs did
    return cpg.param_bounds(tuple(run.get("cpg.freq_range", defaults.freq_range)),
                            tuple(run.get("cpg.duty_range", defaults.duty_range)))


def run_dir_label(run: Run) -> str:
    """The run directory relative to the root searched (absolute when outside it)."""
    return str(run.root.relative_to(run.base)) if run.root.is_relative_to(run.base) else str(run.root)


def gait_row(run: Run, table: str, label: str) -> Optional[dict[str, Any]]:
    """One evaluation's gait, or None for a method without a CPG or an evaluation without a trace."""
    if not has_cpg_trace(run):
        return None
    trace, trials = run.trace(), run.trials()
    steps = settled(trace)
    low, high = cpg_bounds(run)
    span_s = float(steps["t_s"].iloc[-1] - steps["t_s"].iloc[0])
    speed = float(steps["x_m"].iloc[-1] - steps["x_m"].iloc[0]) / span_s if span_s > 0 else math.nan
    failed = trials[~trials["reached_goal"].astype(bool)]
    row: dict[str, Any] = {
        "table": table, "label": label, "method": run.get("method.name"), "seed": run.seed,
        "method_label": method_label(str(run.get("method.name")), run.algo),
        "run_dir": run_dir_label(run),
        "policy": run.policy, "model": run.model, "trials": len(trials),
        "success_rate": float(trials["reached_goal"].astype(bool).mean()),
        "mean_abs_final_y_m": float(trials["final_y_m"].abs().mean()),
        "failed_median_duration_s": float(failed["duration_s"].median()) if len(failed) else math.nan,
        "traced_reached_goal": bool(trace["x_m"].iloc[-1] >= float(run.get("env.goal_m", 10.0)) - 1e-6),
        "traced_settled_s": round(span_s, 3),
        "speed_mps": speed,
    }
    for name in cpg.PARAM_NAMES:
        row[name] = float(steps[name].mean())
    row["stride_m"] = speed / row["f"] if row["f"] > 0 else math.nan
    row["on_bounds"] = " ".join(parameters_on_bounds(steps, low, high))
    row["run"] = run.name
    row["carried"] = False
    return row


def carried_mark(row: dict[str, Any]) -> str:
    """The Run cell: the run directory, marked † when the row was carried from the previous build."""
    return f"{row['run_dir']} †" if row.get("carried") else str(row["run_dir"])


RowFn = Callable[[Run, str, str], Optional[dict[str, Any]]]


def rows_for(groups: Sequence[Group], row_fn: RowFn) -> list[dict[str, Any]]:
    """``row_fn(run, table, label)`` for every run of ``groups``, the runs it gives no row dropped."""
    return [row for group in groups for run in group.runs if (row := row_fn(run, group.table, group.label)) is not None]


def gait_rows(groups: Sequence[Group], previous: Optional[dict[str, dict[str, Any]]] = None) -> list[dict[str, Any]]:
    """One row per evaluation of every CPG run in ``groups`` (tables and ablations alike); an
    evaluation without its trace here keeps its row from ``previous`` (:func:`previous_rows`)
    while its trials are unchanged (``carried`` true)."""
    previous = previous or {}
    return rows_for(groups, lambda run, table, label: gait_row(run, table, label)
                    or carried_row(run, table, label, previous, same_trials))


def gaits_markdown(rows: Sequence[dict[str, Any]], untraced: Sequence[str] = ()) -> str:
    """Markdown of the gaits table (``untraced``: evaluations left out, :func:`untraced_evaluations`)."""
    headers = ["Run", "Method", "Policy", "Success", "Mean |y| [m]", "Failed trials end [s]",
               "Speed [m/s]", "f [Hz]", "A_h", "A_st", "A_sw", "d", "o_h", "o_k", "Stride [m]", "On a bound"]
    body = [[carried_mark(r), r["method_label"], f"{r['policy']}, {r['model']}", f"{100 * r['success_rate']:.0f} %",
             fmt(r["mean_abs_final_y_m"]), fmt(r["failed_median_duration_s"], 1), fmt(r["speed_mps"]),
             *(fmt(r[name]) for name in cpg.PARAM_NAMES), fmt(r["stride_m"]), r["on_bounds"] or "—"] for r in rows]
    note = (
        f"Run: the run directory under the root searched (its config.yaml says how it differs). "
        f"The gait of each evaluation's recorded trial (its fastest success, else its longest trial) after "
        f"t = {SETTLE_S:g} s: means of the filtered CPG parameters (rad; d a fraction), speed and stride "
        f"(speed / f). \"On a bound\": within {100 * BOUND_FRACTION:g} % of the parameter's range (Table 3.5, with the "
        f"run's cpg.freq_range and cpg.duty_range) from "
        f"a bound for at least {100 * ON_BOUND_SHARE:g} % of those steps. Success, drift and the median "
        "duration of the failed trials are over all trials of the evaluation."
    ) + untraced_note(untraced, sum(bool(r.get("carried")) for r in rows))
    return "### Gaits of the evaluated CPG policies\n\n" + markdown_table(headers, body) + "\n\n" + note
