"""Trained policies: loading a run's model and normaliser, and the action functions evaluation
plays (deterministic, stochastic, the clipped Gaussian's expected action) with their wrappers."""

from __future__ import annotations

import math
import pickle
from pathlib import Path
from typing import Callable

import numpy as np
import torch
from omegaconf import OmegaConf
from scipy.special import ndtr
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.type_aliases import TrainFrequencyUnit
from stable_baselines3.common.vec_env import VecNormalize

from gaitlab.config import Config, ConfigError, complete_saved_config, to_config
from gaitlab.learn.algorithms import Model, algorithm_class
from gaitlab.runs import RunPaths, checkpoint_choice, checkpoint_steps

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
        with vecnorm_path.open("rb") as handle:  # only from run dirs the user names: a pickle can run code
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
    if getattr(model.policy, "squash_output", False):
        raise ConfigError("eval.policy: expected is E[clip(a)] of a clipped Gaussian; this policy squashes its "
                          "actions into the Box (ppo.distribution=squashed_gsde), so its deterministic action is "
                          "one it plays: evaluate deterministic or stochastic")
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


# Policies each algorithm can be evaluated with: ``expected`` needs PPO's clipped Gaussian
# (SAC squashes its Gaussian with tanh), and TD3's actor has no noise of its own to sample.
ALGORITHM_POLICIES = {"ppo": ("deterministic", "stochastic", "expected"), "sac": ("deterministic", "stochastic"),
                      "td3": ("deterministic",)}
