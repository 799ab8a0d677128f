"""Readers of a run's training logs: SB3's ``train/progress.csv`` and the per-episode ``train/monitor.csv``."""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np
import pandas as pd

from analysis.collect import Run
from gaitlab import runs


def first_reward_crossing(run: Run, threshold: float) -> Optional[int]:
    """First ``time/total_timesteps`` whose ``rollout/ep_rew_mean`` >= threshold, or None."""
    if not runs.RunPaths(run.root).progress.exists():
        return None
    progress = runs.load_progress(run.root)
    if "rollout/ep_rew_mean" not in progress.columns:
        return None
    hit = progress.loc[progress["rollout/ep_rew_mean"] >= threshold, "time/total_timesteps"]
    return int(hit.iloc[0]) if len(hit) else None


def wall_clock_at(run: Run, timesteps: int) -> Optional[float]:
    """Seconds since training started (``train/monitor.csv``'s ``t``, carried over resumes) at the
    first training episode that ended at or after ``timesteps``, or None when none did."""
    if not runs.RunPaths(run.root).monitor.exists():
        return None
    monitor = runs.load_monitor(run.root)
    if monitor.empty:
        return None
    after = monitor.loc[monitor["timesteps"] >= timesteps, "t"]
    return float(after.min()) if len(after) else None


def first_success_episode(run: Run, threshold: float, window: int) -> Optional[pd.Series]:
    """The ``train/monitor.csv`` row of the first training episode at which the rolling rate of
    ``reached_goal`` over the last ``window`` episodes reaches ``threshold``, or None."""
    if not runs.RunPaths(run.root).monitor.exists():
        return None
    monitor = runs.load_monitor(run.root)
    if monitor.empty:
        return None
    monitor = monitor.sort_values("timesteps", kind="stable")
    rate = monitor["reached_goal"].astype(bool).astype(float).rolling(window, min_periods=window).mean()
    hit = monitor.loc[rate >= threshold]
    return hit.iloc[0] if len(hit) else None


def reward_curves_over_seeds(group_runs: Sequence[Run]) -> Optional[tuple[np.ndarray, np.ndarray]]:
    """(timesteps grid, ``rollout/ep_rew_mean`` per seed on it) over the span every seed has
    logged, or None without data: the line and band of the training-curve figures."""
    curves = []
    for run in group_runs:
        if not runs.RunPaths(run.root).progress.exists():
            continue
        progress = runs.load_progress(run.root)
        if "rollout/ep_rew_mean" not in progress.columns:
            continue
        curve = progress[["time/total_timesteps", "rollout/ep_rew_mean"]].dropna().to_numpy(dtype=float)
        if len(curve):
            curves.append(curve)
    if not curves:
        return None
    grid = np.unique(np.concatenate([c[:, 0] for c in curves]))
    grid = grid[grid <= min(c[-1, 0] for c in curves)]  # where every seed has data
    if len(grid) == 0:
        return None
    return grid, np.vstack([np.interp(grid, c[:, 0], c[:, 1]) for c in curves])
