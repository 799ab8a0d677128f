"""Training episodes of slope runs over training: how long, how far, how often they fell.

SB3's ep_rew_mean (train/progress.csv) says how much reward recent episodes earned, not what
they did. ``train/monitor.csv`` has one row per training episode: its return ``r``, length
``l`` (policy steps), the timestep it ended at, the base's final x ``x_m``, ``reached_goal`` and
``fell``. This table buckets a run's episodes by the timestep they ended at and reports, per
bucket, their count, mean length and return, mean and farthest final x, and the shares that
reached the goal and that fell; a copy extended from another run (``task=fork``) only its
episodes after the copy. Plain runs are left out: their learning shows in the
sample-efficiency table, and their episodes seldom end short of the time limit once they walk.
"""

from __future__ import annotations

from typing import Any, Sequence

from analysis.collect import Run
from analysis.formatting import fmt, fmt_int, markdown_table
from analysis.labels import method_label
from gaitlab import runs

BUCKET_STEPS = 500_000


def slope_training_runs(loaded: Sequence[Run]) -> list[Run]:
    """Each finished slope training run once (its main evaluation's entry), ordered by name."""
    kept = {run.root: run for run in loaded
            if run.task == "train" and run.evaluation is None and run.get("env.name") == "slope"
            and runs.RunPaths(run.root).monitor.exists()}
    return sorted(kept.values(), key=lambda run: run.name)


def episode_rows(loaded: Sequence[Run], bucket_steps: int = BUCKET_STEPS) -> list[dict[str, Any]]:
    """One row per slope run and bucket of ``bucket_steps`` timesteps that holds episodes."""
    if bucket_steps < 1:
        raise ValueError(f"bucket_steps must be a positive number of timesteps, not {bucket_steps}")
    rows = []
    for run in slope_training_runs(loaded):
        episodes = runs.load_monitor(run.root)
        copied_at = (run.meta.get("copied_from") or {}).get("timesteps")
        if copied_at is not None:  # a copy's earlier episodes are its source's rows
            episodes = episodes[episodes["timesteps"] > copied_at].copy()
        if episodes.empty:
            continue
        episodes["bucket"] = (episodes["timesteps"] // bucket_steps) * bucket_steps
        for start, bucket in episodes.groupby("bucket", sort=True):
            rows.append({
                "run": run.name, "method": run.get("method.name"), "algo": run.algo,
                "from_timesteps": int(start), "to_timesteps": int(start + bucket_steps),
                "episodes": len(bucket),
                "mean_length_steps": float(bucket["l"].mean()), "mean_return": float(bucket["r"].mean()),
                "mean_final_x_m": float(bucket["x_m"].mean()), "max_final_x_m": float(bucket["x_m"].max()),
                "reached_goal_share": float(bucket["reached_goal"].astype(bool).mean()),
                "fell_share": float(bucket["fell"].astype(bool).mean()),
                "commit": run.commit,
            })
    return rows


def episodes_markdown(rows: Sequence[dict[str, Any]], bucket_steps: int = BUCKET_STEPS) -> str:
    """Markdown of :func:`episode_rows`."""
    headers = ["Run", "Method", "Timesteps", "Episodes", "Mean length [steps]", "Mean return", "Mean final x [m]",
               "Farthest [m]", "Reached 10 m", "Fell"]
    body = [[r["run"], method_label(str(r["method"])),
             f"{r['from_timesteps'] / 1e6:g}-{r['to_timesteps'] / 1e6:g}M", fmt_int(r["episodes"]),
             fmt_int(r["mean_length_steps"]), fmt_int(r["mean_return"]), fmt(r["mean_final_x_m"]),
             fmt(r["max_final_x_m"]), f"{100 * r['reached_goal_share']:.0f} %", f"{100 * r['fell_share']:.0f} %"]
            for r in rows]
    note = (f"Every training episode of each finished slope run (train/monitor.csv), bucketed by the timestep it ended "
            f"at ({bucket_steps:,} timesteps per bucket): mean length and return, the base's mean and farthest final "
            f"x, and the shares that reached the goal and that fell (the rest hit the time limit or another end). A copy "
            f"extended from another run (meta.json's copied_from) lists only the episodes after the copy.")
    return "\n\n".join(["### Training episodes over training (slope runs)", markdown_table(headers, body), note])


__all__ = ["BUCKET_STEPS", "episode_rows", "episodes_markdown", "slope_training_runs"]
