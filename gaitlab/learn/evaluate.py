"""``task=evaluate``: the thesis's 50-trial evaluation of a trained policy (DESIGN §3, §4.14).

Trials use fixed seeds ``eval.seed_base + trial`` (disjoint from training seeds, common to
every run so methods meet the same paths) and the evaluation time limit (40 s). Writes
``eval/trials.csv`` and ``eval/trace.csv`` (one trial that reached the goal if any did,
else the longest) and returns the thesis-style summary.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import torch
from omegaconf import OmegaConf
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize
from tqdm import tqdm

from gaitlab import cpg
from gaitlab.config import Config, ConfigError, to_config
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.runs import TRIAL_COLUMNS, RunPaths, summarize_trials
from gaitlab.sim.robot import MOTOR_NAMES

GRAVITY_MPS2 = 9.81
TRACE_COLUMNS = (
    ["t_s", "x_m", "terrain"]
    + list(cpg.PARAM_NAMES)
    + ["phase_rad"]
    + [f"target_{name}" for name in MOTOR_NAMES]
    + [f"angle_{name}" for name in MOTOR_NAMES]
)


def load_run_config(root: Path) -> Config:
    """The resolved config saved with a run (``config.yaml``), validated."""
    path = RunPaths(root).config
    if not path.exists():
        raise ConfigError(f"run_dir: {root} is not a gaitlab run (no config.yaml); train one with task=train")
    return to_config(OmegaConf.merge(OmegaConf.structured(Config), OmegaConf.load(path)))


def load_policy(root: Path) -> tuple[PPO, VecNormalize]:
    """The final policy and its observation normaliser of a trained run."""
    paths = RunPaths(root)
    for path in (paths.model, paths.vecnormalize):
        if not path.exists():
            raise ConfigError(
                f"run_dir: {root} has no {path.name}; it has not finished training "
                f"(rerun its training command to resume it)"
            )
    try:
        model = PPO.load(str(paths.model), device="cpu")
        with paths.vecnormalize.open("rb") as handle:  # only from run dirs the user names (DESIGN §4.15)
            normalizer = pickle.load(handle)
    except Exception as error:
        raise ConfigError(f"run_dir: cannot load the policy in {root} ({type(error).__name__}: {error})") from error
    if not isinstance(normalizer, VecNormalize):
        raise ConfigError(f"run_dir: {paths.vecnormalize} is not a VecNormalize pickle")
    normalizer.training = False
    normalizer.norm_reward = False
    return model, normalizer


def run_trial(env: LocomotionEnv, model: PPO, normalizer: VecNormalize, seed: int, deterministic: bool):
    """One evaluation episode; returns (trial row, trace rows)."""
    torch.manual_seed(seed)
    obs, info = env.reset(seed=seed)
    mass_kg = env.robot.total_mass_kg
    dt = env.dt_s
    total_reward = energy_j = 0.0
    trace: list[list[Any]] = []
    terminated = truncated = False
    goal_time = math.nan
    while not (terminated or truncated):
        action, _ = model.predict(normalizer.normalize_obs(obs), deterministic=deterministic)
        obs, reward, terminated, truncated, info = env.step(action)
        total_reward += reward
        state = env.robot.state
        energy_j += float(np.abs(state.motor_torques_nm * state.motor_velocities_radps).sum()) * dt
        params = info["cpg_params"] if info["cpg_params"] is not None else np.full(7, np.nan)
        phase = info["cpg_phase_rad"] if info["cpg_phase_rad"] is not None else np.nan
        trace.append(
            [round(info["t_s"], 4), info["x_m"], info["terrain"], *params, phase, *info["motor_targets"], *info["motor_angles"]]
        )
        if info["reached_goal"]:
            goal_time = info["t_s"]
    distance = info["x_m"]
    row = {
        "trial": None,
        "seed": seed,
        "final_x_m": round(info["x_m"], 4),
        "final_y_m": round(info["y_m"], 4),
        "reached_goal": bool(info["reached_goal"]),
        "goal_time_s": goal_time,
        "fell": bool(info["fell"]),
        "duration_s": round(info["t_s"], 4),
        "return": round(total_reward, 3),
        "cost_of_transport": round(energy_j / (mass_kg * GRAVITY_MPS2 * distance), 4) if distance > 0.1 else math.nan,
    }
    return row, trace


def evaluate(cfg: Config, root: Path) -> dict[str, float]:
    """Evaluate the run in ``root`` with ``cfg.eval``; writes eval/ files; returns the summary."""
    paths = RunPaths(root)
    model, normalizer = load_policy(root)
    env_cfg = cfg.env
    if cfg.eval.time_limit_s is not None:
        env_cfg = dataclasses.replace(env_cfg, eval_time_limit_s=cfg.eval.time_limit_s)
    run_cfg = dataclasses.replace(cfg, env=env_cfg)
    from gaitlab.learn.train import latent_source_for

    env = LocomotionEnv(run_cfg, latent_source=latent_source_for(run_cfg), evaluation=True)
    if env.observation_space.shape != model.observation_space.shape:
        raise ConfigError(
            f"run_dir: the policy expects observations of shape {model.observation_space.shape}, "
            f"the env gives {env.observation_space.shape}; evaluate with the run's own config"
        )
    rows, best_trace, best_key = [], [], (-1, -1.0)
    try:
        for trial in tqdm(range(cfg.eval.episodes), desc="evaluating", unit="trial"):
            row, trace = run_trial(env, model, normalizer, cfg.eval.seed_base + trial, cfg.eval.deterministic)
            row["trial"] = trial
            rows.append(row)
            key = (int(row["reached_goal"]), row["duration_s"] if not row["reached_goal"] else -row["duration_s"])
            if key > best_key:  # first successful (fastest) trial, else the longest
                best_key, best_trace = key, trace
    finally:
        env.close()
    paths.trials.parent.mkdir(parents=True, exist_ok=True)
    trials = pd.DataFrame(rows, columns=list(TRIAL_COLUMNS))
    trials.to_csv(paths.trials, index=False)
    pd.DataFrame(best_trace, columns=TRACE_COLUMNS).to_csv(paths.trace, index=False, float_format="%.6g")
    summary = summarize_trials(trials)
    summary["deterministic"] = cfg.eval.deterministic
    return summary


def format_summary(summary: dict[str, float]) -> str:
    """The thesis-style row (Tables 4.3/4.5/4.7)."""
    goal = "N/A" if math.isnan(summary["mean_goal_time_s"]) else f"{summary['mean_goal_time_s']:.2f}"
    policy = "deterministic" if summary.get("deterministic", True) else "stochastic"
    return (
        f"mean final pose [m] {summary['mean_final_x_m']:.2f} | mean goal time [s] {goal} | "
        f"success rate {100 * summary['success_rate']:.0f}% ({summary['trials']} trials, {policy} policy)"
    )
