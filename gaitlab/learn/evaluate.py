"""``task=evaluate``: the thesis's 50-trial evaluation of a trained policy (DESIGN §3, §4.14).

Trials use fixed seeds ``eval.seed_base + trial`` (disjoint from training seeds, common to
every run so methods meet the same paths) and the evaluation time limit (40 s); they run in
``eval.n_workers`` processes. The main evaluation (``eval.deterministic``) writes
``eval/trials.csv`` and ``eval/trace.csv`` (one trial that reached the goal if any did, else
the longest); each of ``eval.extra_policies`` writes the same files to ``eval_<policy>/``.
``eval.model`` picks the best (by training reward, as the thesis code did) or the final policy.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import pickle
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np
import pandas as pd
import torch
from omegaconf import OmegaConf
from scipy.special import ndtr
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.type_aliases import TrainFrequencyUnit
from stable_baselines3.common.vec_env import VecNormalize
from tqdm import tqdm

from gaitlab import cpg
from gaitlab.config import Config, ConfigError, complete_saved_config, to_config
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.learn.algorithms import Model, algorithm_class
from gaitlab.methods import METHODS
from gaitlab.runs import TRIAL_COLUMNS, RunPaths, checkpoint_choice, checkpoint_steps, read_meta, summarize_trials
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
ActionFn = Callable[[np.ndarray], np.ndarray]


def load_run_config(root: Path) -> Config:
    """The resolved config saved with a run (``config.yaml``), validated."""
    path = RunPaths(root).config
    if not path.exists():
        raise ConfigError(f"run_dir: {root} is not a gaitlab run (no config.yaml); train one with task=train")
    saved = OmegaConf.to_container(OmegaConf.load(path), resolve=False)
    return to_config(OmegaConf.merge(OmegaConf.structured(Config), complete_saved_config(saved)))


def resolve_model_choice(root: Path, which: str) -> str:
    """``which`` (best | final), or ``final`` when a run kept no best model (trained with
    ``train.save_best=false`` or before gaitlab kept one)."""
    paths = RunPaths(root)
    if which == "best" and not (paths.best_model.exists() and paths.best_vecnormalize.exists()):
        return "final"
    steps = checkpoint_choice(which)
    if steps is not None and not all(path.exists() for path in paths.checkpoint(steps)):
        kept = checkpoint_steps(root)
        raise ConfigError(
            f"eval.model={which}: {root} has no checkpoint at {which} timesteps (model and vecnormalize); "
            f"its checkpoints/ holds {', '.join(map(str, kept)) or 'none'} (git show restores a committed one)"
        )
    return which


def load_policy(root: Path, which: str = "final", normalizer: str = "own") -> tuple[Model, VecNormalize]:
    """The ``best``, ``final`` or checkpoint policy of a trained run and its observation
    normaliser: the one saved with it (``own``) or the run's last (``final``)."""
    paths = RunPaths(root)
    algorithm = algorithm_class(load_run_config(root).algo.name)
    model_path, vecnorm_path = paths.policy_files(which)
    if normalizer == "final":
        vecnorm_path = paths.vecnormalize
    for path in (model_path, vecnorm_path):
        if not path.exists():
            raise ConfigError(
                f"run_dir: {root} has no {path.name}; it has not finished training "
                f"(rerun its training command to resume it)"
            )
    try:
        model = algorithm.load(str(model_path), device="cpu")
        with vecnorm_path.open("rb") as handle:  # only from run dirs the user names (DESIGN §4.15)
            normalizer = pickle.load(handle)
    except Exception as error:
        raise ConfigError(f"run_dir: cannot load the policy in {root} ({type(error).__name__}: {error})") from error
    if not isinstance(normalizer, VecNormalize):
        raise ConfigError(f"run_dir: {vecnorm_path} is not a VecNormalize pickle")
    normalizer.training = False
    normalizer.norm_reward = False
    return model, normalizer


def expected_clipped(mean: np.ndarray, std: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """E[clip(X, low, high)] for X ~ N(mean, std^2), per dimension (closed form)."""
    a, b = (low - mean) / std, (high - mean) / std
    pdf_a, pdf_b = np.exp(-0.5 * a * a) / math.sqrt(2 * math.pi), np.exp(-0.5 * b * b) / math.sqrt(2 * math.pi)
    cdf_a, cdf_b = ndtr(a), ndtr(b)
    return low * cdf_a + high * (1.0 - cdf_b) + mean * (cdf_b - cdf_a) + std * (pdf_a - pdf_b)


def action_fn(model: Model, policy: str) -> ActionFn:
    """Normalised observation -> action under ``policy`` (deterministic | stochastic | expected).
    A stochastic gSDE policy comes back as a :class:`GsdeSampledPolicy`; start each trial with
    :func:`start_trial`."""
    if policy == "stochastic" and getattr(model, "use_sde", False):
        return GsdeSampledPolicy(model, gsde_resample_steps(model))
    if policy in ("deterministic", "stochastic"):
        deterministic = policy == "deterministic"
        return lambda obs: model.predict(obs, deterministic=deterministic)[0]
    low, high = model.action_space.low.astype(np.float64), model.action_space.high.astype(np.float64)

    def expected(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            obs_tensor, _ = model.policy.obs_to_tensor(obs)
            dist = model.policy.get_distribution(obs_tensor).distribution
            mean, std = dist.mean.numpy()[0].astype(np.float64), dist.stddev.numpy()[0].astype(np.float64)
        return expected_clipped(mean, std, low, high)

    return expected


class GsdeSampledPolicy:
    """Sampled actions of a gSDE policy (SAC's preset), its exploration matrix drawn afresh every
    ``every_steps`` steps of a trial, the first at its first step. Between two draws the sampled
    action is a deterministic function of the state, and ``predict`` never draws one: without
    the redraw every stochastic trial would roll out one frozen noise, not training's."""

    def __init__(self, model: Model, every_steps: int) -> None:
        if every_steps < 1:
            raise ValueError(f"every_steps must be >= 1, got {every_steps}")
        self.model, self.every_steps, self.steps = model, every_steps, 0

    def start_trial(self) -> None:
        self.steps = 0

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        if self.steps % self.every_steps == 0:
            self.model.policy.reset_noise()  # torch's RNG, seeded per trial by start_trial
        self.steps += 1
        return self.model.predict(obs, deterministic=False)[0]


def gsde_resample_steps(model: Model) -> int:
    """Env steps between two draws of the gSDE exploration matrix in training: stable-baselines3
    draws one at the start of every rollout (PPO: ``n_steps`` per env; SAC/TD3: ``train_freq``
    steps) and every ``sde_sample_freq`` steps within it when that is positive. Rollouts counted
    in episodes draw once per trial (``NEVER``)."""
    if isinstance(model, OnPolicyAlgorithm):
        rollout = model.n_steps
    else:
        frequency = model.train_freq
        rollout = frequency.frequency if frequency.unit == TrainFrequencyUnit.STEP else NEVER
    return min(rollout, model.sde_sample_freq) if model.sde_sample_freq > 0 else rollout


def start_trial(act: ActionFn, seed: int) -> None:
    """Make the trial of ``seed`` repeatable: seed torch's RNG (a sampled policy's noise) and
    restart ``act``'s noise schedule if it keeps one."""
    torch.manual_seed(seed)
    restart_schedule(act)


def restart_schedule(act: ActionFn) -> None:
    """Call ``act.start_trial()`` when ``act`` keeps a per-trial noise schedule."""
    restart = getattr(act, "start_trial", None)
    if restart is not None:
        restart()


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


NEVER = 2**62  # env.latent_every_steps for eval.latent=reset_only: no refresh after reset


class WithoutLatent:
    """``act`` on observations whose last ``latent_dim`` entries (the normalised latent) are 0:
    VecNormalize's running mean of the latents the policy trained on (``eval.latent=mean``)."""

    def __init__(self, act: ActionFn, latent_dim: int) -> None:
        self.act, self.latent_dim = act, latent_dim

    def start_trial(self) -> None:
        restart_schedule(self.act)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.array(obs, copy=True)
        obs[..., -self.latent_dim:] = 0.0
        return self.act(obs)


class WithoutResiduals:
    """``act`` with its residual entries replaced by the ones that command none
    (``eval.residuals=zero``): PPO+CPG+mod's CPG parameters alone drive the legs."""

    def __init__(self, act: ActionFn, entries: slice, zero_residual_action: np.ndarray) -> None:
        self.act, self.entries, self.zero = act, entries, zero_residual_action

    def start_trial(self) -> None:
        restart_schedule(self.act)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        action = np.array(self.act(obs), dtype=np.float64, copy=True)
        action[..., self.entries] = self.zero
        return action


class TrialRunner:
    """One evaluation env and policy; runs trials by index (in this or a worker process)."""

    def __init__(self, cfg: Config, root: Path, model_choice: str, policy: str) -> None:
        torch.set_num_threads(1)
        from gaitlab.learn.train import latent_source_for

        model, self.normalizer = load_policy(root, model_choice, cfg.eval.normalizer)
        self.env = LocomotionEnv(cfg, latent_source=latent_source_for(cfg), evaluation=True)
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
    """Evaluate one policy of the run in ``root``; writes trials.csv and trace.csv to ``out_dir``."""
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
    return trials_summary(trials, root, policy, model_choice, cfg.eval.normalizer)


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


# Policies each algorithm can be evaluated with: ``expected`` needs PPO's clipped Gaussian
# (SAC squashes its Gaussian with tanh), and TD3's actor has no noise of its own to sample.
ALGORITHM_POLICIES = {"ppo": ("deterministic", "stochastic", "expected"), "sac": ("deterministic", "stochastic"),
                      "td3": ("deterministic",)}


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
