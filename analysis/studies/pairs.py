"""Paired comparison: each run of a training preset that adds one term (an energy penalty, or
sensor noise and randomisation) beside the thesis-table run of the same method and seed, which
has the same config without that term.

``experiment=energy_plain`` and ``robust_plain`` train Table 4.3's PPO+CPG+mod setup at seeds 3
and 4, ``robust_slope`` and ``energy_slope`` Table 4.7's at seed 0; whether a run learns at all depends on the seed
(RESULTS §2), so the term's effect is read seed by seed, per evaluation policy.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

from analysis.collect import Run
from analysis.formatting import fmt, markdown_table
from analysis.labels import method_label
from analysis.summary_stats import median_cost_of_transport

# preset adding one term -> the thesis-table experiment its runs are paired with
PAIRED_WITH = {"energy_plain": "table_4_3", "robust_plain": "table_4_3", "robust_slope": "table_4_7",
               "energy_slope": "table_4_7"}


def _summary(run: Run) -> dict[str, float]:
    """Success rate, mean goal time and median cost of transport of one evaluation's trials."""
    trials = run.trials()
    reached = trials["reached_goal"].astype(bool)
    return {
        "trials": float(len(trials)),
        "success_rate": float(reached.mean()) if len(trials) else math.nan,
        "goal_time_s": float(trials.loc[reached, "goal_time_s"].mean()) if reached.any() else math.nan,
        "cost_of_transport": median_cost_of_transport([trials]),
    }


def _change(new: float, old: float) -> float:
    """Relative change new/old - 1 (NaN when either is unknown or old is 0)."""
    if not (math.isfinite(new) and math.isfinite(old)) or old == 0:
        return math.nan
    return new / old - 1.0


def _key(run: Run) -> tuple:
    return (str(run.get("env.name")), str(run.get("method.name")), run.algo, run.seed, run.policy, run.model)


def paired_rows(loaded: Sequence[Run]) -> list[dict[str, Any]]:
    """One row per run of a :data:`PAIRED_WITH` preset and evaluation policy that has a partner evaluation (same env,
    method, algorithm, seed, policy and model) in the paired thesis-table experiment."""
    partners: dict[tuple, Run] = {}
    for run in loaded:
        if run.task == "train" and str(run.get("experiment_name")) in PAIRED_WITH.values():
            partners[(str(run.get("experiment_name")),) + _key(run)] = run
    rows = []
    for run in loaded:
        experiment = str(run.get("experiment_name"))
        if run.task != "train" or experiment not in PAIRED_WITH:
            continue
        partner: Optional[Run] = partners.get((PAIRED_WITH[experiment],) + _key(run))
        if partner is None:
            continue
        new, old = _summary(run), _summary(partner)
        rows.append({
            "experiment": experiment, "paired_with": PAIRED_WITH[experiment], "env": run.get("env.name"),
            "method": run.get("method.name"), "algo": run.algo, "seed": run.seed, "policy": run.policy,
            "model": run.model, "trials": int(new["trials"]), "partner_trials": int(old["trials"]),
            **{f"{name}_default": old[name] for name in ("success_rate", "goal_time_s", "cost_of_transport")},
            **{f"{name}_variant": new[name] for name in ("success_rate", "goal_time_s", "cost_of_transport")},
            "cost_of_transport_change": _change(new["cost_of_transport"], old["cost_of_transport"]),
            "run": run.name, "partner": partner.name,
        })
    order = {"deterministic": 0, "stochastic": 1, "expected": 2}
    return sorted(rows, key=lambda r: (r["experiment"], r["env"], r["method"], r["seed"], order.get(r["policy"], 9)))


def _percent(value: float) -> str:
    return "N/A" if not math.isfinite(value) else f"{100 * value:.0f} %"


def paired_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of the paired table: default -> variant for each seed and policy."""
    headers = ["Preset", "Paired with", "Method", "Seed", "Policy", "Success: default → preset",
               "Goal time [s]: default → preset", "Median CoT: default → preset", "CoT change"]
    body = [[r["experiment"], r["paired_with"], method_label(r["method"], r["algo"]), str(r["seed"]), r["policy"],
             f"{_percent(r['success_rate_default'])} → {_percent(r['success_rate_variant'])}",
             f"{fmt(r['goal_time_s_default'])} → {fmt(r['goal_time_s_variant'])}",
             f"{fmt(r['cost_of_transport_default'])} → {fmt(r['cost_of_transport_variant'])}",
             "N/A" if not math.isfinite(r["cost_of_transport_change"]) else f"{100 * r['cost_of_transport_change']:+.0f} %"]
            for r in rows]
    note = ("Each issue-13 run (experiment=energy_plain, robust_plain, robust_slope, energy_slope) beside the thesis-table run of the "
            "same env, method, seed, evaluation policy and model, trained without the studied term; each side is that "
            "run's own nominal evaluation (as trained: a robust_* run under its training noise and randomisation). "
            "Goal time: mean over the trials that reached the goal; CoT: median cost of transport over trials that "
            "moved more than 0.1 m.")
    return "\n\n".join(["### Issue 13: paired with the default run of the same seed", markdown_table(headers, body), note])
