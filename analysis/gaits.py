"""The gait each evaluated CPG policy walks: what RESULTS.md's discussion reads ("speed, drift,
which CPG parameters sit on bounds").

From the recorded trial of an evaluation (``eval*/trace.csv``: the fastest trial that reached
the goal, else the longest; where the trace is not committed, the evaluation's
``gait_summary.csv``, :mod:`analysis.gait_summary`), the gait :mod:`gaitlab.gaits` computes:
after the random start gait has been replaced, the mean of each filtered CPG parameter (Eq 3.2's
output, what the legs follow), the parameters that sit on a bound of the run's CPG ranges
(Table 3.5 with its freq and duty ranges), the forward speed and the stride length. From all
trials of the evaluation (``trials.csv``): success, the mean lateral drift |y| at the end, and
how soon the failed trials end (median duration).
"""

from __future__ import annotations

import math
from collections import Counter
from typing import Any, Callable, Optional, Sequence

import numpy as np

from analysis.collect import Run
from analysis.formatting import fmt, markdown_table
from analysis.gait_summary import has_gait_data, has_trace, summary_gait
from analysis.grouping import Group
from analysis.labels import method_label, uses_cpg
from gaitlab import cpg, gaits
from gaitlab.config import CPGConfig
from gaitlab.gaits import BOUND_FRACTION, ON_BOUND_SHARE, SETTLE_S


def has_trials(run: Run) -> bool:
    """Whether the evaluation has its trials.csv."""
    return (run.eval_dir / "trials.csv").exists()


def untraced_evaluations(groups: Sequence[Group], env: Optional[str] = None) -> list[str]:
    """``<run dir> (<policy>)`` of every CPG evaluation in ``groups`` that has its trials but
    neither its trace.csv nor its gait_summary.csv: .gitignore keeps some traces on the machine
    that ran the evaluation, so the gait tables leave those rows out (re-evaluating the run
    records the gait again). ``env``: only runs of that ``env.name``."""
    return sorted({evaluation_label(run) for group in groups for run in group.runs
                   if uses_cpg(run.get("method.name")) and env in (None, run.get("env.name"))
                   and has_trials(run) and not has_gait_data(run)})


def untraced_note(untraced: Sequence[str]) -> str:
    """The sentence a gait table adds for the ``untraced`` evaluations it leaves out ('' for none)."""
    if not untraced:
        return ""
    per_directory = Counter(label.split("/", 1)[0] for label in untraced)
    counts = ", ".join(f"{top} {n}" for top, n in sorted(per_directory.items()))
    return (f" Left out for want of their recorded trial (trace.csv, kept local by .gitignore on the machine "
            f"that evaluated them; re-evaluating a run writes it again): {len(untraced)} evaluation(s), {counts}.")


def evaluation_label(run: Run) -> str:
    """``<run dir> (<policy>)``: one evaluation of a run, as the gait tables key it."""
    return f"{run_dir_label(run)} ({run.policy})"


def cpg_bounds(run: Run) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the CPG parameters the run's policy could command (its freq/duty ranges)."""
    defaults = CPGConfig()  # saved configs older than a key get its default, as the runs did
    return cpg.param_bounds(tuple(run.get("cpg.freq_range", defaults.freq_range)),
                            tuple(run.get("cpg.duty_range", defaults.duty_range)))


def run_dir_label(run: Run) -> str:
    """The run directory relative to the root searched (absolute when outside it)."""
    return str(run.root.relative_to(run.base)) if run.root.is_relative_to(run.base) else str(run.root)


def goal_m(run: Run) -> float:
    """The run's goal distance (``env.goal_m``)."""
    return float(run.get("env.goal_m", 10.0))


def trace_gait(run: Run) -> dict[str, Any]:
    """:func:`gaitlab.gaits.trace_gait` of the evaluation's trace.csv with the run's CPG ranges and goal."""
    return gaits.trace_gait(run.trace(), *cpg_bounds(run), goal_m(run))


def recorded_gait(run: Run) -> dict[str, Any]:
    """:func:`trace_gait` from trace.csv, else the same columns from gait_summary.csv;
    :class:`analysis.gait_summary.MissingGaitData` (naming the run) when it has neither."""
    return trace_gait(run) if has_trace(run) else summary_gait(run)


def gait_row(run: Run, table: str, label: str) -> Optional[dict[str, Any]]:
    """One evaluation's gait, or None for a method without a CPG;
    :class:`analysis.gait_summary.MissingGaitData` when the evaluation has no gait recorded."""
    if not uses_cpg(run.get("method.name")):
        return None
    gait, trials = recorded_gait(run), run.trials()
    failed = trials[~trials["reached_goal"].astype(bool)]
    return {
        "table": table, "label": label, "method": run.get("method.name"), "seed": run.seed,
        "method_label": method_label(str(run.get("method.name")), run.algo),
        "run_dir": run_dir_label(run),
        "policy": run.policy, "model": run.model, "trials": len(trials),
        "success_rate": float(trials["reached_goal"].astype(bool).mean()),
        "mean_abs_final_y_m": float(trials["final_y_m"].abs().mean()),
        "failed_median_duration_s": float(failed["duration_s"].median()) if len(failed) else math.nan,
        **gait, "run": run.name,
    }


RowFn = Callable[[Run, str, str], Optional[dict[str, Any]]]


def rows_for(groups: Sequence[Group], row_fn: RowFn) -> list[dict[str, Any]]:
    """``row_fn(run, table, label)`` for every run of ``groups`` with its gait recorded (trace or
    summary); the runs given no row are dropped."""
    return [found for group in groups for run in group.runs
            if has_gait_data(run) and (found := row_fn(run, group.table, group.label)) is not None]


def gait_rows(groups: Sequence[Group]) -> list[dict[str, Any]]:
    """One row per evaluation of every CPG run in ``groups`` (tables and ablations alike) that has
    its trace or gait summary."""
    return rows_for(groups, gait_row)


def gaits_markdown(rows: Sequence[dict[str, Any]], untraced: Sequence[str] = ()) -> str:
    """Markdown of the gaits table (``untraced``: evaluations left out, :func:`untraced_evaluations`)."""
    headers = ["Run", "Method", "Policy", "Success", "Mean |y| [m]", "Failed trials end [s]",
               "Speed [m/s]", "f [Hz]", "A_h", "A_st", "A_sw", "d", "o_h", "o_k", "Stride [m]", "On a bound"]
    body = [[r["run_dir"], r["method_label"], f"{r['policy']}, {r['model']}", f"{100 * r['success_rate']:.0f} %",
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
    ) + untraced_note(untraced)
    return "### Gaits of the evaluated CPG policies\n\n" + markdown_table(headers, body) + "\n\n" + note
