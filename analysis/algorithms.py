"""Algorithm comparison (issue 14): PPO, SAC and TD3 side by side for each thesis table and method
that has runs of two or more of them.

One row per evaluation group of Tables 4.3 / 4.5 / 4.7 (a table, method, algorithm, config and
evaluation policy): the evaluation numbers of that table's row (success, final pose, goal time)
beside the cost of training: timesteps and wall-clock seconds to a training-reward threshold and to
the first training success, and training steps per second.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

from analysis import collect
from analysis.collect import Group, Run
from analysis.formatting import fmt, fmt_ci, fmt_int, fmt_success, markdown_table

# fields of make_tables.rl_row carried over unchanged
EVALUATION_FIELDS = (
    "method", "algo", "label", "split", "policy", "model", "seeds", "n_seeds", "trials",
    "mean_final_x_m", "mean_final_x_m_ci_low", "mean_final_x_m_ci_high",
    "mean_goal_time_s", "mean_goal_time_s_ci_low", "mean_goal_time_s_ci_high", "seeds_with_success",
    "successes", "success_rate", "success_rate_ci_low", "success_rate_ci_high",
)


def compared(evaluated: Sequence[tuple[Group, dict[str, Any]]]) -> list[tuple[Group, dict[str, Any]]]:
    """The (group, row) pairs of every table and method that has runs of two or more algorithms."""
    algos: dict[tuple[str, str], set[str]] = {}
    for group, _ in evaluated:
        algos.setdefault((group.table, group.key), set()).add(group.algo)
    return [(group, row) for group, row in evaluated if len(algos[(group.table, group.key)]) > 1]


def steps_per_second(run: Run) -> Optional[float]:
    """Training timesteps per wall-clock second over the whole run (meta.json's timesteps_done /
    train_seconds), or None when meta.json lacks either."""
    seconds = run.meta.get("train_seconds")
    if run.timesteps is None or not seconds:
        return None
    return run.timesteps / float(seconds)


def first_success(run: Run, threshold: float, window: int) -> tuple[Optional[int], Optional[float]]:
    """(timesteps, wall-clock seconds) at the first training success (see
    :func:`collect.first_success_episode`), or (None, None) when training never got there."""
    episode = collect.first_success_episode(run, threshold, window)
    if episode is None:
        return None, None
    return int(episode["timesteps"]), float(episode["t"])


def first_reward(run: Run, threshold: float) -> tuple[Optional[int], Optional[float]]:
    """(timesteps, wall-clock seconds) at which ``rollout/ep_rew_mean`` first reaches ``threshold``
    (:func:`collect.first_reward_crossing`; the clock of the first training episode ending there),
    or (None, None) when training never got there."""
    steps = collect.first_reward_crossing(run, threshold)
    if steps is None:
        return None, None
    return steps, collect.wall_clock_at(run, steps)


def _crossing_fields(name: str, crossings: Sequence[tuple[Optional[int], Optional[float]]]) -> dict[str, Any]:
    """Seeds that reached a threshold, mean timesteps and wall-clock over them, and each seed's timesteps."""
    reached = [(steps, seconds) for steps, seconds in crossings if steps is not None]
    return {
        f"{name}_seeds_reached": len(reached),
        f"{name}_timesteps": collect.finite_mean([float(steps) for steps, _ in reached]),
        f"{name}_wall_clock_s": collect.finite_mean([seconds for _, seconds in reached if seconds is not None]),
        f"{name}_per_seed": ";".join("never" if steps is None else str(steps) for steps, _ in crossings),
    }


def algorithm_row(group: Group, evaluation: dict[str, Any], reward: float, threshold: float,
                  window: int) -> dict[str, Any]:
    """One row: the table row's evaluation numbers, then training cost over the group's seeds."""
    speeds = [speed for speed in map(steps_per_second, group.runs) if speed is not None]
    spec = collect.TABLES[group.table]
    return {
        "table": group.table,
        "env": spec.env,
        **{key: evaluation[key] for key in EVALUATION_FIELDS},
        "reward_threshold": reward,
        **_crossing_fields("reward", [first_reward(run, reward) for run in group.runs]),
        "success_threshold": threshold,
        "success_window": window,
        **_crossing_fields("success", [first_success(run, threshold, window) for run in group.runs]),
        "steps_per_s": collect.finite_mean(speeds),
        "seeds_with_speed": len(speeds),
        "runs": evaluation["runs"],
        "commits": evaluation["commits"],
    }


def algorithm_rows(evaluated: Sequence[tuple[Group, dict[str, Any]]], reward: float, threshold: float,
                   window: int) -> list[dict[str, Any]]:
    """Rows of the comparison table, in the tables' order; [] when no table and method has runs
    of two or more algorithms."""
    return [algorithm_row(group, row, reward, threshold, window) for group, row in compared(evaluated)]


def algorithms_markdown(rows: Sequence[dict[str, Any]]) -> str:
    """Markdown of the comparison table."""
    reward = rows[0]["reward_threshold"] if rows else math.nan
    headers = ["Table", "Env", "Method", "Algorithm", "Eval policy", "Seeds", "Trials", "Success rate [95% Wilson]",
               "Mean final pose [m] [95% CI]", "Mean goal time [s] [95% CI]", f"ep_rew_mean >= {reward:g}: seeds",
               "timesteps", "wall-clock [s]", "First training success: seeds", "timesteps", "wall-clock [s]",
               "Training steps/s"]
    body = []
    for r in rows:
        crossings = []
        for name in ("reward", "success"):
            reached = r[f"{name}_seeds_reached"]
            crossings += [f"{reached}/{r['n_seeds']}",
                          fmt_int(r[f"{name}_timesteps"]) if reached else "never",
                          fmt_int(r[f"{name}_wall_clock_s"]) if reached else "N/A"]
        body.append([
            r["table"], r["env"], r["label"], collect.ALGO_LABELS.get(r["algo"], r["algo"]),
            f"{r['policy']}, {r['model']} model", r["seeds"], str(r["trials"]), fmt_success(r),
            fmt_ci(r["mean_final_x_m"], r["mean_final_x_m_ci_low"], r["mean_final_x_m_ci_high"], r["n_seeds"]),
            fmt_ci(r["mean_goal_time_s"], r["mean_goal_time_s_ci_low"], r["mean_goal_time_s_ci_high"],
                   r["seeds_with_success"], of=r["n_seeds"]),
            *crossings,
            fmt(r["steps_per_s"], 0),
        ])
    threshold, window = (rows[0]["success_threshold"], rows[0]["success_window"]) if rows else (math.nan, 0)
    note = (
        "One row per table, method, algorithm and evaluation policy, for the tables and methods with runs of two or "
        "more algorithms; seeds pooled. Success rate, final pose and goal time are the table's own (success: trials "
        "pooled over seeds, 95 % Wilson; pose and goal time: mean over seeds of each seed's mean over its trials, 95 % "
        "percentile bootstrap over seeds, goal time over successful trials only). Reward threshold: the first "
        "train/progress.csv row whose rollout/ep_rew_mean (the mean over the last 100 training episodes) reaches it, "
        "as in the sample-efficiency table. First training success: the first "
        f"training episode at which the rolling rate of train/monitor.csv's reached_goal over the last {window} "
        f"episodes reaches {threshold:g} (as in the sample-efficiency table). Timesteps is the crossing's timesteps and "
        "wall-clock the t of the training episode ending there (seconds since training started, carried over "
        "resumes), each the mean over the seeds that got there. Training steps/s: meta.json's timesteps_done / train_seconds (wall-clock training time, "
        "evaluation excluded), mean over seeds. Wall-clock figures depend on the machine and on what else ran on it."
    )
    return "\n\n".join(["### Algorithms: PPO, SAC and TD3 compared", markdown_table(headers, body), note])


__all__ = ["algorithm_rows", "algorithms_markdown"]
