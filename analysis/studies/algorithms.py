"""Algorithm comparison: PPO (the thesis's algorithm), SAC and TD3 side by side for each thesis table and method
that has runs of two or more of them.

One row per evaluation group of Tables 4.3 / 4.5 / 4.7 (a table, method, algorithm, config and
evaluation policy): the evaluation numbers of that table's row (success, final pose, goal time)
beside the cost of training: timesteps and wall-clock seconds to a training-reward threshold and to
the first training success, and training steps per second.
"""

from __future__ import annotations

import math
from typing import Any, Optional, Sequence

from analysis.collect import Run
from analysis.grouping import Group
from analysis.labels import algo_label
from analysis.thesis import TABLES
from analysis.formatting import fmt, fmt_ci, fmt_int, fmt_success, markdown_table
from analysis.summary_stats import finite_mean
from analysis.training_logs import first_reward_crossing, first_success_episode, wall_clock_at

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
    :func:`training_logs.first_success_episode`), or (None, None) when training never got there."""
    episode = first_success_episode(run, threshold, window)
    if episode is None:
        return None, None
    return int(episode["timesteps"]), float(episode["t"])


def first_reward(run: Run, threshold: float) -> tuple[Optional[int], Optional[float]]:
    """(timesteps, wall-clock seconds) at which ``rollout/ep_rew_mean`` first reaches ``threshold``
    (:func:`training_logs.first_reward_crossing`; the clock of the first training episode ending there),
    or (None, None) when training never got there."""
    steps = first_reward_crossing(run, threshold)
    if steps is None:
        return None, None
    return steps, wall_clock_at(run, steps)


def _crossing_fields(name: str, crossings: Sequence[tuple[Optional[int], Optional[float]]]) -> dict[str, Any]:
    """Seeds that reached a threshold, mean timesteps and wall-clock over them, and each seed's timesteps."""
    reached = [(steps, seconds) for steps, seconds in crossings if steps is not None]
    return {
        f"{name}_seeds_reached": len(reached),
        f"{name}_timesteps": finite_mean([float(steps) for steps, _ in reached]),
        f"{name}_wall_clock_s": finite_mean([seconds for _, seconds in reached if seconds is not None]),
        f"{name}_per_seed": ";".join("never" if steps is None else str(steps) for steps, _ in crossings),
    }


def algorithm_row(group: Group, evaluation: dict[str, Any], reward: float, threshold: float,
                  window: int) -> dict[str, Any]:
    """One row: the table row's evaluation numbers, then training cost over the group's seeds."""
    speeds = [speed for speed in map(steps_per_second, group.runs) if speed is not None]
    spec = TABLES[group.table]
    return {
        "table": group.table,
        "env": spec.env,
        "config": group.tag or group.split,
        **{key: evaluation[key] for key in EVALUATION_FIELDS},
        "train_timesteps": finite_mean([float(run.timesteps) for run in group.runs
                                                if run.timesteps is not None]),
        "train_seconds": finite_mean([float(run.meta["train_seconds"]) for run in group.runs
                                              if run.meta.get("train_seconds")]),
        "reward_threshold": reward,
        **_crossing_fields("reward", [first_reward(run, reward) for run in group.runs]),
        "success_threshold": threshold,
        "success_window": window,
        **_crossing_fields("success", [first_success(run, threshold, window) for run in group.runs]),
        "steps_per_s": finite_mean(speeds),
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
            r["table"], r["env"], r["label"], algo_label(r["algo"]),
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


# ------------------------------------------------------------------------------------------
# The comparison's question: which algorithm reaches PPO's success rate in the fewest steps and seconds


def _best(rows: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """The row with the highest success rate (ties: the farther mean final pose)."""
    return max(rows, key=lambda r: (r["success_rate"], r["mean_final_x_m"]))


def ppo_reference(rows: Sequence[dict[str, Any]], table: str) -> Optional[dict[str, Any]]:
    """PPO's best row for one table and method: among the runs of the thesis table's own experiment
    (config ``table``) when there are any, else among all PPO rows; None without PPO rows."""
    ppo = [r for r in rows if r["algo"] == "ppo"]
    own = [r for r in ppo if r["config"] in ("", table)]
    return _best(own or ppo) if ppo else None


def verdict_rows(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per table and method: PPO's best row, and per other algorithm its best row and whether it
    reaches PPO's success rate. Each run is evaluated once, after training, so "steps" and
    "seconds" to reach a rate are at most the evaluated run's training budget and wall-clock."""
    out = []
    for table, method in dict.fromkeys((r["table"], r["method"]) for r in rows):
        members = [r for r in rows if (r["table"], r["method"]) == (table, method)]
        reference = ppo_reference(members, table)
        if reference is None:
            continue
        for algo in dict.fromkeys(r["algo"] for r in members if r["algo"] != "ppo"):
            best = _best([r for r in members if r["algo"] == algo])
            out.append({
                "table": table, "env": best["env"], "method": method, "algo": algo,
                "ppo_label": reference["label"], "ppo_policy": reference["policy"],
                "ppo_success_rate": reference["success_rate"], "ppo_trials": reference["trials"],
                "ppo_mean_final_x_m": reference["mean_final_x_m"],
                "ppo_train_timesteps": reference["train_timesteps"], "ppo_train_seconds": reference["train_seconds"],
                "policy": best["policy"], "seeds": best["seeds"], "success_rate": best["success_rate"],
                "successes": best["successes"], "trials": best["trials"], "mean_final_x_m": best["mean_final_x_m"],
                "train_timesteps": best["train_timesteps"], "train_seconds": best["train_seconds"],
                "reaches_ppo_rate": bool(best["success_rate"] >= reference["success_rate"]),
            })
    return out


def _pct(rate: float) -> str:
    return f"{100 * rate:.0f} %"


def verdict_sentence(table: str, method: str, verdicts: Sequence[dict[str, Any]]) -> str:
    """The answer for one table and method, stated with the numbers."""
    first = verdicts[0]
    ppo = (f"{first['ppo_label']}, {first['ppo_policy']}: {_pct(first['ppo_success_rate'])} of "
           f"{first['ppo_trials']} trials, {fmt(first['ppo_mean_final_x_m'])} m, after {fmt_int(first['ppo_train_timesteps'])} "
           f"steps / {fmt_int(first['ppo_train_seconds'])} s")
    others = "; ".join(
        f"{algo_label(v['algo'])} {_pct(v['success_rate'])} of {v['trials']} ({v['policy']}), "
        f"{fmt(v['mean_final_x_m'])} m, after {fmt_int(v['train_timesteps'])} steps / {fmt_int(v['train_seconds'])} s"
        for v in verdicts)
    head = f"**{table}, {method}** ({first['env']}): {ppo}; {others}."
    if first["ppo_success_rate"] == 0:
        far = max(verdicts, key=lambda v: v["mean_final_x_m"])
        lead = "farther than" if far["mean_final_x_m"] > first["ppo_mean_final_x_m"] else "short of"
        return (f"{head} PPO's success rate is 0 %, which every algorithm matches before training, so none is "
                f"faster to it. By mean final pose the farthest other algorithm, "
                f"{algo_label(far['algo'])}, ends {lead} PPO with "
                f"{fmt(far['train_timesteps'] / first['ppo_train_timesteps'])}x its steps and "
                f"{fmt(far['train_seconds'] / first['ppo_train_seconds'])}x its wall-clock.")
    reached = [v for v in verdicts if v["reaches_ppo_rate"]]
    if not reached:
        return f"{head} No other algorithm reaches PPO's success rate within its budget."
    steps = min(reached, key=lambda v: v["train_timesteps"])
    clock = min(reached, key=lambda v: v["train_seconds"])
    return (f"{head} Reaching PPO's rate in the fewest steps: {algo_label(steps['algo'])} "
            f"(at most {fmt_int(steps['train_timesteps'])}); in the least wall-clock: "
            f"{algo_label(clock['algo'])} (at most {fmt_int(clock['train_seconds'])} s).")


def verdicts_markdown(verdicts: Sequence[dict[str, Any]]) -> str:
    """One sentence per table and method."""
    keys = dict.fromkeys((v["table"], v["method"]) for v in verdicts)
    lines = [f"- {verdict_sentence(table, method, [v for v in verdicts if (v['table'], v['method']) == (table, method)])}"
             for table, method in keys]
    note = ("Each algorithm's best row above (highest success rate, then farthest mean final pose) against PPO's best "
            "row of the thesis table's own experiment. Runs are evaluated once, after training, so the steps and "
            "seconds given are the evaluated runs' training budget and wall-clock (mean over seeds): an upper bound "
            "on the cost of reaching the rate.")
    return "\n\n".join(["### Which algorithm reaches PPO's success rate first", "\n".join(lines), note])


__all__ = ["algorithm_rows", "algorithms_markdown", "verdict_rows", "verdicts_markdown"]
