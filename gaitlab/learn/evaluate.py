"""``task=evaluate``: the thesis's 50-trial evaluation of a trained policy.

Trials use fixed seeds ``eval.seed_base + trial`` (disjoint from training seeds, common to
every run so methods meet the same paths) and the evaluation time limit (40 s); they run in
``eval.n_workers`` processes. The main evaluation (``eval.deterministic``) writes
``eval/trials.csv`` and ``eval/trace.csv`` (one trial that reached the goal if any did, else
the longest), and for a CPG method that trial's gait as ``eval/gait_summary.csv``
(:mod:`gaitlab.gaits`); each of ``eval.extra_policies`` writes the same files to ``eval_<policy>/``.
``eval.model`` picks the best (by training reward, as the thesis code did) or the final policy.
"""

from __future__ import annotations

import dataclasses
import logging
import math
from pathlib import Path
from typing import Any, Optional

import numpy as np
import pandas as pd
import torch
from stable_baselines3.common.vec_env import VecNormalize
from tqdm import tqdm

from gaitlab import cpg, gaits
from gaitlab.config import Config, ConfigError
from gaitlab.envs.factory import make_env
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.learn.policy import (
    ALGORITHM_POLICIES, NEVER, ActionFn, WithoutLatent, WithoutResiduals, action_fn, load_policy,
    resolve_model_choice, start_trial,
)
from gaitlab.methods import METHODS
from gaitlab.runs import TRIAL_COLUMNS, RunPaths, checkpoint_choice, read_meta, summarize_trials
from gaitlab.sim.robot import MOTOR_NAMES
from gaitlab.workers import map_in_workers

log = logging.getLogger(__name__)
GRAVITY_MPS2 = 9.81
TRACE_COLUMNS = (
    ["t_s", "x_m", "terrain"]
    + list(cpg.PARAM_NAMES)
    + ["phase_rad"]
    + [f"target_{name}" for name in MOTOR_NAMES]
    + [f"angle_{name}" for name in MOTOR_NAMES]
)
def run_trial(env: LocomotionEnv, act: ActionFn, normalizer: VecNormalize, seed: int):
    """One evaluation episode; returns (trial row, trace as (numeric array, terrain list))."""
    start_trial(act, seed)
    obs, info = env.reset(seed=seed)
    mass_kg = env.robot.total_mass_kg  # after reset: includes a randomised payload
    physics = dict(info.get("episode_physics") or {})
    total_reward = 0.0
    numeric: list[list[float]] = []
    terrain: list[str] = []
    nan7 = [math.nan] * 7
    terminated = truncated = False
    goal_time = math.nan
    while not (terminated or truncated):
        action = act(normalizer.normalize_obs(obs))
        obs, reward, terminated, truncated, info = env.step(action)
        total_reward += reward
        params = info["cpg_params"].tolist() if info["cpg_params"] is not None else nan7
        phase = info["cpg_phase_rad"] if info["cpg_phase_rad"] is not None else math.nan
        numeric.append([round(info["t_s"], 4), info["x_m"], *params, phase,
                        *info["motor_targets"].tolist(), *info["motor_angles"].tolist()])
        terrain.append(info["terrain"])
        if info["reached_goal"]:
            goal_time = info["t_s"]
    distance = info["x_m"]
    energy_j = float(info["energy_j"])  # sum over physics steps of |tau * omega| dt (the env's own count)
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
        "energy_j": round(energy_j, 3),
    }
    if physics:  # randomised physics or a push: what this trial drew, as extra columns
        row.update({f"drawn_{key}": value for key, value in physics.items()})
    return row, (np.array(numeric, dtype=np.float64), terrain)


def _trace_frame(trace: tuple[np.ndarray, list[str]]) -> pd.DataFrame:
    numeric, terrain = trace
    names = [c for c in TRACE_COLUMNS if c != "terrain"]
    frame = pd.DataFrame(numeric.reshape(-1, len(names)), columns=names)
    frame.insert(2, "terrain", terrain)
    return frame[TRACE_COLUMNS]


class TrialRunner:
    """One evaluation env and policy; runs trials by index (in this or a worker process)."""

    def __init__(self, cfg: Config, root: Path, model_choice: str, policy: str) -> None:
        torch.set_num_threads(1)
        model, self.normalizer = load_policy(root, model_choice, cfg.eval.normalizer)
        self.env = make_env(cfg, evaluation=True)
        if self.env.observation_space.shape != model.observation_space.shape:
            self.env.close()
            raise ConfigError(
                f"run_dir: the policy expects observations of shape {model.observation_space.shape}, "
                f"the env gives {self.env.observation_space.shape}; evaluate with the run's own config"
            )
        self.act = action_fn(model, policy)
        if cfg.eval.latent == "mean":
            self.act = WithoutLatent(self.act, cfg.env.latent_dim)
        if cfg.eval.residuals == "zero":
            self.act = WithoutResiduals(self.act, METHODS[cfg.method.name].residual_block,
                                        self.env.actions.zero_residual_action())
        self.seed_base = cfg.eval.seed_base

    def __call__(self, trial: int):
        row, trace = run_trial(self.env, self.act, self.normalizer, self.seed_base + trial)
        row["trial"] = trial
        return row, trace

    def close(self) -> None:
        self.env.close()


_RUNNER: Optional[TrialRunner] = None  # the trial runner of this worker process


def _start_runner(cfg: Config, root: Path, model_choice: str, policy: str) -> None:
    global _RUNNER
    _RUNNER = TrialRunner(cfg, root, model_choice, policy)


def _worker_trial(trial: int):
    assert _RUNNER is not None
    return _RUNNER(trial)


def run_trials(cfg: Config, root: Path, model_choice: str, policy: str) -> list[tuple[dict, Any]]:
    """(row, trace) of every trial, in trial order; ``eval.n_workers`` processes share them."""
    episodes, workers = cfg.eval.episodes, min(cfg.eval.n_workers, cfg.eval.episodes)
    progress = tqdm(total=episodes, desc=f"evaluating ({policy})", unit="trial")
    results = []
    try:
        if workers == 1:
            runner = TrialRunner(cfg, root, model_choice, policy)
            try:
                for trial in range(episodes):
                    results.append(runner(trial))
                    progress.update()
            finally:
                runner.close()
        else:
            for result in map_in_workers(_worker_trial, range(episodes), workers, _start_runner,
                                         (cfg, root, model_choice, policy), what=f"evaluation ({policy})",
                                         fix="eval.n_workers=1 runs the trials in this process"):
                results.append(result)
                progress.update()
    finally:
        progress.close()
    return sorted(results, key=lambda result: result[0]["trial"])


def evaluate_policy(cfg: Config, root: Path, policy: str, out_dir: Path) -> dict[str, Any]:
    """Evaluate one policy of the run in ``root``; writes trials.csv, trace.csv and (a CPG method)
    gait_summary.csv to ``out_dir``."""
    model_choice = resolve_model_choice(root, cfg.eval.model)
    results = run_trials(cfg, root, model_choice, policy)
    rows = [row for row, _ in results]
    keys = [(int(r["reached_goal"]), -r["duration_s"] if r["reached_goal"] else r["duration_s"]) for r in rows]
    best = max(range(len(rows)), key=lambda i: (keys[i], -i))  # first fastest success, else first longest
    out_dir.mkdir(parents=True, exist_ok=True)
    extra = [key for key in rows[0] if key not in TRIAL_COLUMNS]
    trials = pd.DataFrame(rows, columns=[*TRIAL_COLUMNS, *extra])
    trials.to_csv(out_dir / "trials.csv", index=False)
    _trace_frame(results[best][1]).to_csv(out_dir / "trace.csv", index=False, float_format="%.6g")
    write_gait_summary(cfg, out_dir)
    return trials_summary(trials, root, policy, model_choice, cfg.eval.normalizer)


def write_gait_summary(cfg: Config, out_dir: Path) -> Optional[Path]:
    """``<out_dir>/gait_summary.csv`` of a CPG method's evaluation, from its trace.csv as written
    (rounded), so that it holds what analysis computes from that trace; None for other methods."""
    if not METHODS[cfg.method.name].uses_cpg:
        return None
    low, high = cpg.param_bounds(cfg.cpg.freq_range, cfg.cpg.duty_range)
    trace = pd.read_csv(out_dir / "trace.csv")
    return gaits.write_summary(gaits.summary_row(trace, low, high, cfg.env.goal_m), out_dir)


def model_timesteps(meta: dict[str, Any], model_choice: str) -> Optional[int]:
    """The timesteps the ``best``, ``final`` or checkpoint policy had been trained for."""
    if model_choice == "best":
        return (meta.get("best_model") or {}).get("timesteps")
    steps = checkpoint_choice(model_choice)
    return steps if steps is not None else meta.get("timesteps_done")


def trials_summary(trials: pd.DataFrame, root: Path, policy: str, model_choice: str,
                   normalizer: str = "own") -> dict[str, Any]:
    """The summary meta.json keeps of one policy's evaluation, from its trials."""
    summary: dict[str, Any] = summarize_trials(trials)
    summary.update(
        policy=policy,
        deterministic=policy == "deterministic",
        model=model_choice,
        model_timesteps=model_timesteps(read_meta(root), model_choice),
        mean_abs_final_y_m=float(trials["final_y_m"].abs().mean()),
    )
    if normalizer != "own":  # the statistics the policy was evaluated with, when not its own
        summary["normalizer"] = normalizer
    return summary


def evaluation_env(cfg: Config):
    """The env config trials run in: the run's, with ``eval.time_limit_s``, without its corridor
    if ``eval.ignore_corridor``, with the latent computed at reset only if ``eval.latent=reset_only``,
    and with the robustness settings ``eval.noise`` / ``eval.randomize`` / ``eval.push`` in place
    of the training ones."""
    env_cfg = cfg.env
    if cfg.eval.latent != "live" and not env_cfg.vision:
        raise ConfigError(f"eval.latent={cfg.eval.latent}: the run has no vision (env.vision=false), so no latent "
                          f"to hold or blank; use eval.latent=live")
    if cfg.eval.residuals != "policy" and not METHODS[cfg.method.name].has_residuals:
        raise ConfigError(f"eval.residuals={cfg.eval.residuals}: method {cfg.method.name} has no residuals "
                          f"(only cpg_mod does); use eval.residuals=policy")
    if cfg.eval.latent == "reset_only":
        env_cfg = dataclasses.replace(env_cfg, latent_every_steps=NEVER)
    if cfg.eval.time_limit_s is not None:
        env_cfg = dataclasses.replace(env_cfg, eval_time_limit_s=cfg.eval.time_limit_s)
    if cfg.eval.ignore_corridor:
        env_cfg = dataclasses.replace(env_cfg, corridor_half_width_m=None)
    for key in ("noise", "randomize", "push"):
        override = getattr(cfg.eval, key)
        if override.active or not cfg.eval.inherit_perturbations:
            env_cfg = dataclasses.replace(env_cfg, **{key: override})
    return env_cfg


def perturbation_settings(cfg: Config) -> dict[str, Any]:
    """The noise, randomisation and push the trials run under (after ``evaluation_env``), the
    corridor that ends them (null: none) and what the policy's latent is (``eval.latent``)."""
    env_cfg = evaluation_env(cfg)
    settings: dict[str, Any] = {key: dataclasses.asdict(getattr(env_cfg, key)) for key in ("noise", "randomize", "push")}
    settings["corridor_half_width_m"] = env_cfg.corridor_half_width_m
    settings["latent"] = cfg.eval.latent
    settings["residuals"] = cfg.eval.residuals
    return settings


def evaluation_policies(cfg: Config) -> list[str]:
    """The main policy (``eval.deterministic``) first, then the extra ones, without repeats
    and without those the algorithm has no meaning for (said once)."""
    main = "deterministic" if cfg.eval.deterministic else "stochastic"
    wanted = [main] + [p for p in dict.fromkeys(cfg.eval.extra_policies) if p != main]
    allowed = ALGORITHM_POLICIES[cfg.algo.name]
    if main not in allowed:
        raise ConfigError(f"eval.deterministic: {cfg.algo.name} has no stochastic policy; use eval.deterministic=true")
    dropped = [p for p in wanted if p not in allowed]
    if dropped:
        log.warning(f"{cfg.algo.name}: no {', '.join(dropped)} evaluation (only {', '.join(allowed)})")
    return [p for p in wanted if p in allowed]


def evaluate(cfg: Config, root: Path, skip: tuple[str, ...] = (), out_root: Optional[Path] = None) -> dict[str, dict[str, Any]]:
    """Every policy of ``evaluation_policies`` but those in ``skip``; returns their summaries,
    the main one first. Files go to ``out_root`` (default: the run directory ``root``)."""
    run_cfg = dataclasses.replace(cfg, env=evaluation_env(cfg))
    paths = RunPaths(out_root or root)
    summaries = {}
    for index, policy in enumerate(evaluation_policies(cfg)):
        if policy in skip:
            continue
        out_dir = paths.eval_dir(None if index == 0 else policy)
        summaries[policy] = evaluate_policy(run_cfg, root, policy, out_dir)
    return summaries


def format_summary(summary: dict[str, Any]) -> str:
    """The thesis-style row (Tables 4.3/4.5/4.7)."""
    goal = "N/A" if math.isnan(summary["mean_goal_time_s"]) else f"{summary['mean_goal_time_s']:.2f}"
    policy = summary.get("policy") or ("deterministic" if summary.get("deterministic", True) else "stochastic")
    model = summary.get("model", "final")
    statistics = f", {summary['normalizer']} statistics" if summary.get("normalizer") else ""
    return (
        f"mean final pose [m] {summary['mean_final_x_m']:.2f} | mean goal time [s] {goal} | "
        f"success rate {100 * summary['success_rate']:.0f}% ({summary['trials']} trials, {policy} policy, "
        f"{model} model{statistics})"
    )
