"""Does the gait change with the terrain? The thesis says of Figure 4.7 that the CPG parameters
adapt at ramp transitions; the table shows it per run, and whether an energy term widens the gap.

From the recorded trial of each evaluated CPG run on a path with ramps (``eval*/trace.csv``
labels the terrain under the base at every step; where the trace is not committed, the
evaluation's ``gait_summary.csv``, :mod:`analysis.gait_summary`), after the start gait has settled
(:func:`gaitlab.gaits.trace_terrain_gait`): the mean of each filtered CPG parameter on platforms and on
ramps, their difference as a share of the parameter's Table 3.5 range, and the forward speed
on each. Runs whose settled trace spends less than ``MIN_TERRAIN_S`` on either terrain (every
plain run) give no row.
"""

from __future__ import annotations

from typing import Any, Optional, Sequence

from analysis.collect import Run
from analysis.formatting import fmt, markdown_table
from analysis.gait_summary import has_trace, summary_terrain_gait
from analysis.gaits import cpg_bounds, rows_for, run_dir_label, untraced_note
from analysis.grouping import Group
from analysis.labels import method_label, uses_cpg
from gaitlab import cpg, gaits
from gaitlab.gaits import MIN_TERRAIN_S


def trace_terrain_gait(run: Run) -> Optional[dict[str, Any]]:
    """:func:`gaitlab.gaits.trace_terrain_gait` of the evaluation's trace.csv with the run's CPG
    ranges, or None (too little of a terrain)."""
    return gaits.trace_terrain_gait(run.trace(), *cpg_bounds(run))


def terrain_gait_row(run: Run, table: str, label: str) -> Optional[dict[str, Any]]:
    """One evaluation's flat-versus-ramp gait, or None (no CPG, or too little of a terrain);
    :class:`analysis.gait_summary.MissingGaitData` when the evaluation has no gait recorded."""
    if not uses_cpg(run.get("method.name")):
        return None
    shift = trace_terrain_gait(run) if has_trace(run) else summary_terrain_gait(run)
    if shift is None:
        return None
    return {
        "table": table, "label": label, "method": run.get("method.name"), "seed": run.seed,
        "method_label": method_label(str(run.get("method.name")), run.algo),
        "run_dir": run_dir_label(run),
        "policy": run.policy, "model": run.model,
        "energy_weight": float(run.get("reward.energy_weight", 0.0) or 0.0), **shift, "run": run.name,
    }


def terrain_gait_rows(groups: Sequence[Group]) -> list[dict[str, Any]]:
    """One row per evaluation of every CPG run in ``groups`` whose recorded trial (trace or gait
    summary) crosses both terrains."""
    return rows_for(groups, terrain_gait_row)


def terrain_gaits_markdown(rows: Sequence[dict[str, Any]], untraced: Sequence[str] = ()) -> str:
    """Markdown of the flat-versus-ramp table: each parameter as 'flat → ramp (shift %)'; ``untraced``:
    evaluations left out for want of their gait (:func:`analysis.gaits.untraced_evaluations`)."""
    headers = ["Run", "Method", "Policy", "Energy weight", "Flat / ramp [s]", "Speed flat → ramp [m/s]",
               *cpg.PARAM_NAMES, "Largest shift"]
    body = [[r["run_dir"], r["method_label"], f"{r['policy']}, {r['model']}", fmt(r["energy_weight"], 1),
             f"{r['flat_s']:.1f} / {r['ramp_s']:.1f}", f"{fmt(r['speed_flat_mps'])} → {fmt(r['speed_ramp_mps'])}",
             *(f"{fmt(r[f'{n}_flat'])} → {fmt(r[f'{n}_ramp'])} ({100 * r[f'{n}_shift']:+.0f} %)" for n in cpg.PARAM_NAMES),
             f"{r['largest_shift']} {100 * r['largest_shift_share']:+.0f} %"] for r in rows]
    note = (
        "The recorded trial of each evaluation (its fastest success, else its longest trial) after the start "
        f"gait has settled: the mean of each filtered CPG parameter on platforms → on ramps, and in brackets the "
        "shift as a share of the parameter's Table 3.5 range. A gait that adapts to the ramps, as Figure 4.7 "
        "suggests, shows shifts of several per cent; one trial per row, so read a shift of a per cent or two as "
        f"noise. Runs that spend under {MIN_TERRAIN_S:g} s on either terrain (all plain runs) are left out."
    ) + untraced_note(untraced)
    return "### Gait on platforms and on ramps\n\n" + markdown_table(headers, body) + "\n\n" + note
