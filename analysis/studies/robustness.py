"""Robustness table: success and final pose of each method and training setting under
the perturbations of its robustness evaluations (``task=evaluate eval.tag=<name> eval.noise.* ...``,
kept in ``<run>/robustness/<tag>/``), beside its nominal evaluation, pooled over seeds and, since
whether a run learns at all depends on its seed (RESULTS §2), seed by seed too.
"""

from __future__ import annotations

import json
import math
from typing import Any, Sequence

import pandas as pd

from analysis.collect import Run
from analysis.grouping import table_of
from analysis.formatting import fmt
from analysis.labels import method_label, method_rank
from analysis.summary_stats import bootstrap_ci, finite_mean, median_cost_of_transport, wilson_ci
from gaitlab import runs

NOMINAL = "nominal"


def describe(settings: dict[str, Any]) -> str:
    """A short text of the active noise / randomisation / push settings ('none' when clean)."""
    parts = []
    noise = settings.get("noise") or {}
    shape_only = {"imu_bias_tau_s"} | ({"motor_target_clip_rad"} if not noise.get("motor_target_std_rad") else set())
    noise = {k: v for k, v in noise.items() if k not in shape_only and v}
    parts += [f"{k}={v:g}" for k, v in noise.items()]
    randomize = {k: v for k, v in (settings.get("randomize") or {}).items() if k != "payload_offset_m" and v is not None}
    parts += [f"{k}={list(v)}" for k, v in randomize.items()]
    push = settings.get("push") or {}
    if push.get("impulse_ns"):
        parts.append(f"push={push['impulse_ns']:g}Ns@{push.get('direction_deg')}deg")
    reward = settings.get("reward") or {}
    if reward.get("energy_weight"):
        parts.append(f"energy_weight={reward['energy_weight']:g}")
    if reward.get("v_max_mps") is not None:
        parts.append(f"v_max_mps={reward['v_max_mps']:g}")
    if settings.get("latent", "live") != "live":
        parts.append(f"latent={settings['latent']}")
    if settings.get("residuals", "policy") != "policy":
        parts.append(f"residuals={settings['residuals']}")
    return ", ".join(parts) or "none"


def training_setting(run: Run) -> str:
    """What the run trained under, in the same words: its ablation row when it has one (a run in
    the thesis code's env, ``variant=code_env_slope``, is not pooled with gaitlab's), then its
    perturbations and the reward terms beyond the thesis's (nor is an energy-weighted run)."""
    setting = describe({key: run.get(f"env.{key}") or {} for key in ("noise", "randomize", "push", "reward")})
    variant = str(run.get("variant", "default") or "default")
    if variant == "default":
        return setting
    return f"ablation={variant}" + ("" if setting == "none" else f", {setting}")


def robustness_rows(loaded: Sequence[Run], by_seed: bool = False) -> list[dict[str, Any]]:
    """One row per table, method, training setting, evaluation setting and policy (and seed, when
    ``by_seed``)."""
    buckets: dict[tuple, list[pd.DataFrame]] = {}
    seeds: dict[tuple, set[int]] = {}
    for run in loaded:
        if run.task != "train" or run.evaluation is not None:
            continue
        evaluations = []
        for summary_file in sorted((run.root / "robustness").glob("*/evaluation.json")):
            record = json.loads(summary_file.read_text())
            root = summary_file.parent
            for policy in (record.get("evaluations") or {}):
                trials = root / ("eval" if policy == record["evaluation"].get("policy") else f"eval_{policy}") / "trials.csv"
                if trials.exists():
                    evaluations.append((record.get("tag") or root.name, describe(record.get("settings") or {}),
                                        policy, pd.read_csv(trials)))
        if not evaluations:
            continue
        nominal = [(NOMINAL, "as trained", run.policy, run.trials())]
        for extra in runs.extra_evaluations(run.root):
            nominal.append((NOMINAL, "as trained", extra, runs.load_trials(run.root, extra)))
        table = table_of(run) or "other"
        for tag, setting, policy, trials in nominal + evaluations:
            key = (table, str(run.get("method.name")), training_setting(run), tag, setting, policy,
                   run.seed if by_seed else None)
            buckets.setdefault(key, []).append(trials)
            seeds.setdefault(key, set()).add(run.seed)
    rows = []
    for key in sorted(buckets, key=lambda k: (k[0], method_rank(k[1]),
                                              k[2], k[6] or 0, k[3] != NOMINAL, k[3], k[5])):
        frames = buckets[key]
        final_x = [float(t["final_x_m"].mean()) for t in frames]
        successes = sum(int(t["reached_goal"].astype(bool).sum()) for t in frames)
        n = sum(len(t) for t in frames)
        low, high = wilson_ci(successes, n)
        x_low, x_high = bootstrap_ci(final_x)
        rows.append({
            "table": key[0], "method": key[1], "trained_with": key[2], "evaluation": key[3], "evaluated_with": key[4],
            "policy": key[5], "seeds": ", ".join(str(s) for s in sorted(seeds[key])), "trials": n,
            "mean_final_x_m": finite_mean(final_x), "mean_final_x_m_ci_low": x_low, "mean_final_x_m_ci_high": x_high,
            "successes": successes, "success_rate": successes / n if n else math.nan,
            "success_rate_ci_low": low, "success_rate_ci_high": high,
            "median_cost_of_transport": median_cost_of_transport(frames),
        })
    return rows


def robustness_markdown(rows: list[dict[str, Any]]) -> str:
    """Markdown of the robustness table."""
    headers = ["Table", "Method", "Trained with", "Evaluation", "Evaluated with", "Policy", "Seeds", "Trials",
               "Mean final pose [m]", "Success rate [95% Wilson]", "Median CoT"]
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    for r in rows:
        pose = f"{r['mean_final_x_m']:.2f}"
        if math.isfinite(r["mean_final_x_m_ci_low"]):
            pose += f" [{r['mean_final_x_m_ci_low']:.2f}, {r['mean_final_x_m_ci_high']:.2f}]"
        success = (f"{100 * r['success_rate']:.0f}% ({r['successes']}/{r['trials']}) "
                   f"[{100 * r['success_rate_ci_low']:.0f}%, {100 * r['success_rate_ci_high']:.0f}%]")
        lines.append("| " + " | ".join([r["table"], method_label(r["method"]), r["trained_with"],
                                         r["evaluation"], r["evaluated_with"], r["policy"], r["seeds"], str(r["trials"]),
                                         pose, success, fmt(r["median_cost_of_transport"])]) + " |")
    note = ("Each run's nominal evaluation (as trained) beside its robustness evaluations (task=evaluate eval.tag=...); "
            "seeds pooled per row: final pose is the mean over seeds (95 % percentile bootstrap), success pools the "
            "trials (95 % Wilson); CoT: median cost of transport of the pooled trials that moved more than 0.1 m.")
    return "\n\n".join(["### Robustness", "\n".join(lines), note])


def robustness_pivot_markdown(rows: list[dict[str, Any]], title: str = "Robustness at a glance",
                              note: str = "Success rate (mean final pose, trials pooled over the seeds) of each training "
                                          "setting and evaluation policy under each robustness evaluation; the last "
                                          "table spells out each setting, with intervals.") -> str:
    """The robustness rows at a glance: one line per table, method, training setting, policy and
    seeds, one column per evaluation (nominal first), each cell the success rate and mean final pose."""
    columns = [NOMINAL] + sorted({r["evaluation"] for r in rows} - {NOMINAL})
    lines: dict[tuple, dict[str, str]] = {}
    for r in rows:
        key = (r["table"], method_label(r["method"]), r["trained_with"], r["policy"], r["seeds"])
        lines.setdefault(key, {})[r["evaluation"]] = (f"{100 * r['success_rate']:.0f} % "
                                                       f"({fmt(r['mean_final_x_m'], 1)} m, n={r['trials']})")
    headers = ["Table", "Method", "Trained with", "Policy", "Seeds", *columns]
    body = [list(key) + [cells.get(column, "—") for column in columns] for key, cells in lines.items()]
    table = "\n".join(["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
                      + ["| " + " | ".join(cells) + " |" for cells in body])
    return "\n\n".join([f"### {title}", table, note])

