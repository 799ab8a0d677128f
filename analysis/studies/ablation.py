"""Ablation sweeps (``experiment=ablation_*``): one row per variant x method x evaluation.

A row pools the seeds of one ``variant`` (conf/ablation/) of one method and names the config
keys in which it differs from the ``default`` variant of that method, so a reader sees which
switch the row tests. Training numbers come from ``train/progress.csv`` (SB3's mean reward and
length of the last 100 training episodes), evaluation numbers from the run's trials.
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any, Optional, Sequence

from scipy import stats

from analysis.collect import Run
from analysis.grouping import comparable_config, format_value, is_ablation
from analysis.labels import method_label, method_rank
from analysis.summary_stats import bootstrap_ci, finite_mean, wilson_ci
from analysis.training_logs import first_reward_crossing
from gaitlab import runs

REFERENCE_VARIANT = "default"
# Sweeps whose default row is another experiment's runs, not repeated in the sweep
# (conf/experiment/ablation_slope.yaml: Table 4.7's own runs are its baseline).
BASELINE_EXPERIMENTS = {"ablation_slope": "table_4_7"}


@dataclass
class AblationGroup:
    """Seeds of one variant and method, evaluated one way."""

    experiment: str
    variant: str
    method: str
    policy: str
    model: str
    runs: list[Run]
    budget: Any = None  # train.total_timesteps: a run extended to another budget is a row of its own

    @property
    def label(self) -> str:
        return f"{self.variant} / {method_label(self.method)}"


def ablation_groups(loaded: Sequence[Run]) -> dict[str, list[AblationGroup]]:
    """Ablation runs grouped per experiment, then by (variant, method, policy, model, budget)."""
    buckets: dict[tuple[str, str, str, str, str, Any], dict[int, Run]] = {}
    ablations = [run for run in loaded if run.task == "train" and is_ablation(run)]
    # a seed found twice (a copy not yet extended) keeps the run under the sweep's own directory
    ablations.sort(key=lambda run: (not run.name.startswith(f"{run.get('experiment_name')}/"), run.name))
    warned: set = set()
    for run in ablations:
        key = (str(run.get("experiment_name")), str(run.get("variant", "default")), str(run.get("method.name")),
               run.policy, run.model, run.get("train.total_timesteps"))
        seeds = buckets.setdefault(key, {})
        if run.seed in seeds:
            if run.root not in warned:  # one warning per run, not per evaluation policy
                warned.add(run.root)
                print(f"analysis: {key[0]} {key[1]} has two runs of seed {run.seed} at one budget "
                      f"({seeds[run.seed].name}, {run.name}); keeping the first", file=sys.stderr)
            continue
        seeds[run.seed] = run
    grouped: dict[str, list[AblationGroup]] = {}
    for key in sorted(buckets, key=lambda k: (k[0], k[1] != REFERENCE_VARIANT, k[1], method_rank(k[2]), k[3], k[4],
                                              budget_order(k[5]))):
        seeds = buckets[key]
        grouped.setdefault(key[0], []).append(
            AblationGroup(*key[:5], runs=[seeds[s] for s in sorted(seeds)], budget=key[5]))
    return grouped


def budget_order(budget: Any) -> float:
    """Sort key of a ``train.total_timesteps`` value (unknown budgets last)."""
    return float(budget) if isinstance(budget, (int, float)) else math.inf


def training_config(run: Run) -> dict[str, Any]:
    """The keys that shape training (evaluation and bookkeeping left out)."""
    return comparable_config(run, ("eval",))


def differing_keys(group: AblationGroup, reference: Optional[AblationGroup]) -> str:
    """``key=value`` for each training key where ``group`` differs from the reference variant."""
    if reference is None or group.variant == reference.variant:
        return ""
    mine, theirs = training_config(group.runs[0]), training_config(reference.runs[0])
    keys = sorted(k for k in set(mine) | set(theirs) if mine.get(k) != theirs.get(k))
    return ", ".join(f"{k}={format_value(mine.get(k))}" for k in keys)


def _progress_numbers(run: Run) -> tuple[float, float, float]:
    """(final ep_rew_mean, best ep_rew_mean, final ep_len_mean) of one run; NaNs without logs."""
    if not runs.RunPaths(run.root).progress.exists():
        return math.nan, math.nan, math.nan
    progress = runs.load_progress(run.root)
    if "rollout/ep_rew_mean" not in progress.columns or progress["rollout/ep_rew_mean"].dropna().empty:
        return math.nan, math.nan, math.nan
    rewards = progress["rollout/ep_rew_mean"].dropna()
    lengths = progress["rollout/ep_len_mean"].dropna()
    return float(rewards.iloc[-1]), float(rewards.max()), float(lengths.iloc[-1]) if len(lengths) else math.nan


def seeds_fisher_p(reached: int, seeds: int, reference_reached: int, reference_seeds: int) -> float:
    """Two-sided Fisher exact p that two variants' seeds reach the reward threshold equally often.

    Seeds, not trials, are the unit: a seed's trials share one policy, so pooling them as
    independent draws would overstate the evidence."""
    table = [[reached, seeds - reached], [reference_reached, reference_seeds - reference_reached]]
    return float(stats.fisher_exact(table, alternative="two-sided").pvalue)


def seeds_rank_p(values: Sequence[float], reference_values: Sequence[float]) -> float:
    """Two-sided exact Mann-Whitney U p that two variants' per-seed values (one number per seed) come from
    one distribution; NaN when either side has no finite value."""
    mine = [v for v in values if math.isfinite(v)]
    theirs = [v for v in reference_values if math.isfinite(v)]
    if not mine or not theirs:
        return math.nan
    return float(stats.mannwhitneyu(mine, theirs, alternative="two-sided", method="exact").pvalue)


def _crossings(group: AblationGroup, reward_threshold: float) -> list[Optional[int]]:
    """Per seed, the first timestep whose ep_rew_mean reaches the threshold (None: never)."""
    return [first_reward_crossing(run, reward_threshold) for run in group.runs]


def ablation_row(group: AblationGroup, reference: Optional[AblationGroup], reward_threshold: float) -> dict[str, Any]:
    """Training and evaluation numbers of one ablation row, pooled over its seeds."""
    final_r, best_r, final_len = zip(*(_progress_numbers(run) for run in group.runs))
    trials = [run.trials() for run in group.runs]
    final_x = [float(t["final_x_m"].mean()) for t in trials]
    drift = [float(t["final_y_m"].abs().mean()) for t in trials]
    successes = sum(int(t["reached_goal"].astype(bool).sum()) for t in trials)
    n_trials = sum(len(t) for t in trials)
    s_low, s_high = wilson_ci(successes, n_trials)
    x_low, x_high = bootstrap_ci(final_x)
    crossings = _crossings(group, reward_threshold)
    steps = sorted({run.timesteps for run in group.runs if run.timesteps is not None})
    reached = sum(c is not None for c in crossings)
    fisher_p = math.nan
    if reference is not None and group.variant != reference.variant:
        reference_reached = sum(c is not None for c in _crossings(reference, reward_threshold))
        fisher_p = seeds_fisher_p(reached, len(group.runs), reference_reached, len(reference.runs))
    return {
        "experiment": group.experiment, "variant": group.variant, "method": group.method,
        "policy": group.policy, "model": group.model,
        "differs_in": differing_keys(group, reference), "has_reference": reference is not None,
        "seeds": ", ".join(str(run.seed) for run in group.runs), "n_seeds": len(group.runs),
        "timesteps": ";".join(str(s) for s in steps),
        "final_ep_rew_mean": finite_mean(final_r), "best_ep_rew_mean": finite_mean(best_r),
        "final_ep_len_mean": finite_mean(final_len),
        "reward_threshold": reward_threshold,
        "reward_seeds_reached": reached,
        "reward_seeds_fisher_p_vs_default": fisher_p,
        "reward_timesteps": finite_mean([float(c) for c in crossings if c is not None]),
        "reward_per_seed": ";".join("never" if c is None else str(c) for c in crossings),
        "mean_final_x_m": finite_mean(final_x), "mean_final_x_m_ci_low": x_low, "mean_final_x_m_ci_high": x_high,
        "mean_abs_final_y_m": finite_mean(drift),
        "successes": successes, "trials": n_trials,
        "success_rate": successes / n_trials if n_trials else math.nan,
        "success_rate_ci_low": s_low, "success_rate_ci_high": s_high,
        "commits": ";".join(sorted({run.commit for run in group.runs})),
        "runs": ";".join(run.name for run in group.runs),
    }


def _fmt(value: float, digits: int = 0) -> str:
    return "N/A" if value is None or not math.isfinite(value) else f"{value:,.{digits}f}"


def ablation_markdown(experiment: str, rows: list[dict[str, Any]], baseline: Optional[str] = None) -> str:
    """Markdown of one ablation sweep; ``baseline``: the experiment whose runs are its default rows."""
    headers = ["Variant", "Method", "Differs from default in", "Eval policy", "Seeds", "Timesteps",
               "Final / best ep_rew_mean", "Final ep_len_mean", "Steps to reward ≥ threshold (seeds)",
               "Seeds reaching it vs default [Fisher p]", "Mean final pose [m] [95% CI]", "Mean lateral drift [m]",
               "Success rate [95% Wilson]"]
    body = []
    for r in rows:
        reached = f"{_fmt(r['reward_timesteps'])} ({r['reward_seeds_reached']}/{r['n_seeds']})"
        pose = _fmt(r["mean_final_x_m"], 2)
        if r["n_seeds"] > 1 and math.isfinite(r["mean_final_x_m_ci_low"]):
            pose += f" [{r['mean_final_x_m_ci_low']:.2f}, {r['mean_final_x_m_ci_high']:.2f}]"
        success = (f"{100 * r['success_rate']:.0f}% ({r['successes']}/{r['trials']}) "
                   f"[{100 * r['success_rate_ci_low']:.0f}%, {100 * r['success_rate_ci_high']:.0f}%]")
        differs = r["differs_in"] or ("—" if r["has_reference"] or r["variant"] == REFERENCE_VARIANT
                                      else "no default run to compare (see conf/ablation/)")
        fisher = "—" if differs == "—" else _fmt(r["reward_seeds_fisher_p_vs_default"], 2)
        body.append([r["variant"], method_label(r["method"]), differs,
                     f"{r['policy']}, {r['model']} model", r["seeds"], r["timesteps"],
                     f"{_fmt(r['final_ep_rew_mean'])} / {_fmt(r['best_ep_rew_mean'])}", _fmt(r["final_ep_len_mean"]),
                     reached, fisher, pose, _fmt(r["mean_abs_final_y_m"], 2), success])
    threshold = rows[0]["reward_threshold"] if rows else math.nan
    lines = ["| " + " | ".join(headers) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(row) + " |" for row in body]
    note = (f"One row per variant (conf/ablation/), method and evaluation policy; seeds pooled. ep_rew_mean is SB3's "
            f"mean over the last 100 training episodes (final: at the end of training; best: the maximum over "
            f"rollouts); steps to reward: first rollout whose ep_rew_mean reaches {threshold:,.0f}, mean over the seeds "
            f"that reached it; Fisher p: two-sided exact test of that seed count against the default variant's (seeds "
            f"as the unit). Mean final pose: mean over seeds of each seed's mean over its trials (95 % percentile "
            f"bootstrap over seeds); success pools the trials (95 % Wilson). Lateral drift: mean |final_y_m|.")
    if baseline is not None:
        note += (f" The default rows are {baseline}'s own runs (this sweep does not repeat them); each row's "
                 f"differences are against them.")
    return "\n\n".join([f"### Ablation: {experiment}", "\n".join(lines), note])


def baseline_groups(experiment: str, groups: Sequence[AblationGroup], loaded: Sequence[Run]) -> list[AblationGroup]:
    """The default rows of a sweep whose baseline lives in another experiment (BASELINE_EXPERIMENTS):
    that experiment's runs of each (method, policy, model, budget) the sweep has without a default
    row, trained in the sweep's env and by its algorithm. A seed found twice keeps the run under
    the baseline's own sweep directory (a copy elsewhere at the same budget is left out)."""
    baseline = BASELINE_EXPERIMENTS.get(experiment)
    if baseline is None:
        return []
    have_default = {(g.method, g.policy, g.model, g.budget) for g in groups if g.variant == REFERENCE_VARIANT}
    wanted = {(g.method, g.policy, g.model, g.budget) for g in groups} - have_default
    like = {(run.get("env.name"), run.algo) for g in groups for run in g.runs}
    candidates = [run for run in loaded if run.task == "train" and run.get("experiment_name") == baseline
                  and (run.get("env.name"), run.algo) in like]
    candidates.sort(key=lambda run: (not run.name.startswith(f"{baseline}/"), run.name))
    buckets: dict[tuple[str, str, str, Any], dict[int, Run]] = {}
    for run in candidates:
        key = (str(run.get("method.name")), run.policy, run.model, run.get("train.total_timesteps"))
        if key not in wanted:
            continue
        seeds = buckets.setdefault(key, {})
        if run.seed in seeds:
            print(f"analysis: {experiment}'s baseline has two {baseline} runs of seed {run.seed} ({seeds[run.seed].name}, "
                  f"{run.name}); keeping the first", file=sys.stderr)
            continue
        seeds[run.seed] = run
    return [AblationGroup(experiment, REFERENCE_VARIANT, *key[:3], runs=[seeds[s] for s in sorted(seeds)], budget=key[3])
            for key, seeds in sorted(buckets.items(),
                                     key=lambda kv: (method_rank(kv[0][0]), kv[0][1:3], budget_order(kv[0][3])))]


def build_ablation_tables(loaded: Sequence[Run], reward_threshold: float) -> list[tuple[str, str, list[dict[str, Any]]]]:
    """(experiment, markdown, rows) for every ablation sweep among ``loaded``."""
    tables = []
    for experiment, groups in ablation_groups(loaded).items():
        baselines = baseline_groups(experiment, groups, loaded)
        groups = [*baselines, *groups]
        references = {(g.method, g.policy, g.model, g.budget): g for g in groups if g.variant == REFERENCE_VARIANT}
        rows = [ablation_row(g, references.get((g.method, g.policy, g.model, g.budget)), reward_threshold)
                for g in groups]
        baseline = BASELINE_EXPERIMENTS[experiment] if baselines else None
        tables.append((experiment, ablation_markdown(experiment, rows, baseline), rows))
    return tables


__all__ = ["AblationGroup", "ablation_groups", "baseline_groups", "budget_order", "build_ablation_tables"]
