"""The learning algorithms of ``algo=``: PPO (the thesis's), SAC and TD3 (extensions).

Builds a stable-baselines3 model from the config and names the class to load one with;
everything else in the pipeline (run directory, checkpoints, evaluation) is shared.
"""

from __future__ import annotations

import math
from typing import Union

import numpy as np
import torch
from stable_baselines3 import PPO, SAC, TD3
from stable_baselines3.common.noise import NormalActionNoise
from stable_baselines3.common.vec_env import VecNormalize

from gaitlab.config import Config
from gaitlab.envs.actions import zero_residual_action
from gaitlab.learn.distributions import learning_rate, ppo_distribution_kwargs
from gaitlab.methods import METHODS

Model = Union[PPO, SAC, TD3]
ALGORITHM_CLASSES = {"ppo": PPO, "sac": SAC, "td3": TD3}
ACTIVATION_FNS = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU, "elu": torch.nn.ELU, "leaky_relu": torch.nn.LeakyReLU}


def algorithm_class(name: str) -> type:
    """The SB3 class of ``algo.name``."""
    return ALGORITHM_CLASSES[name]


def discount(cfg: Config) -> float:
    """The discount the algorithm (and VecNormalize's return statistics) use."""
    return cfg.algo.gamma if cfg.algo.off_policy else cfg.ppo.gamma


def start_residuals_at_zero(model: PPO, entries: slice, zero_residual_action: np.ndarray, std: float) -> None:
    """A fresh cpg_mod policy whose residual entries have mean ``zero_residual_action`` (the
    action head's bias; its weights are SB3's small orthogonal init, so the mean starts there
    for every observation) and std ``std`` (``ppo.residual_std_init``); ``entries`` are the action's residual block."""
    with torch.no_grad():
        model.policy.action_net.bias[entries] = torch.as_tensor(zero_residual_action, dtype=torch.float32)
        model.policy.log_std[entries] = math.log(std)


def build_ppo(cfg: Config, venv: VecNormalize) -> PPO:
    """PPO with the table's hyperparameters (rollout n_steps split over the envs)."""
    ppo = cfg.ppo
    distribution, policy = ppo_distribution_kwargs(ppo)
    model = PPO(
        "MlpPolicy",
        venv,
        n_steps=ppo.n_steps // cfg.train.n_envs,
        batch_size=ppo.batch_size,
        learning_rate=learning_rate(ppo),
        target_kl=ppo.target_kl,
        **distribution,
        n_epochs=ppo.n_epochs,
        gamma=ppo.gamma,
        gae_lambda=ppo.gae_lambda,
        clip_range=ppo.clip_range,
        ent_coef=ppo.ent_coef,
        vf_coef=ppo.vf_coef,
        max_grad_norm=ppo.max_grad_norm,
        policy_kwargs={
            "activation_fn": ACTIVATION_FNS[ppo.activation_fn],
            "net_arch": {"pi": list(ppo.actor_arch), "vf": list(ppo.critic_arch)},
            "log_std_init": ppo.log_std_init,
            **policy,
        },
        seed=cfg.seed,
        device="cpu",
        verbose=0,
    )
    if ppo.residual_std_init is not None:
        start_residuals_at_zero(model, METHODS[cfg.method.name].residual_block,
                                zero_residual_action(cfg.method.residual_mapping), ppo.residual_std_init)
    return model


def gradient_steps(cfg: Config) -> int:
    """Updates per training phase: ``algo.gradient_steps``, or for -1 one per
    ``algo.transitions_per_gradient_step`` of the ``train_freq x n_envs`` transitions collected."""
    algo = cfg.algo
    if algo.gradient_steps != -1:
        return algo.gradient_steps
    return max(1, algo.train_freq * cfg.train.n_envs // algo.transitions_per_gradient_step)


def build_off_policy(cfg: Config, venv: VecNormalize) -> Union[SAC, TD3]:
    """SAC or TD3 with ``algo.*`` (conf/algo/sac.yaml, td3.yaml)."""
    algo = cfg.algo
    common = dict(
        learning_rate=algo.learning_rate, buffer_size=algo.buffer_size, batch_size=algo.batch_size,
        learning_starts=algo.learning_starts, tau=algo.tau, gamma=algo.gamma, train_freq=algo.train_freq,
        gradient_steps=gradient_steps(cfg), seed=cfg.seed, device="cpu", verbose=0,
    )
    if algo.name == "sac":
        return SAC("MlpPolicy", venv, ent_coef=algo.ent_coef, use_sde=algo.use_sde,
                   policy_kwargs={"net_arch": list(algo.net_arch), "log_std_init": algo.log_std_init}, **common)
    dims = venv.action_space.shape[0]
    half_range = (venv.action_space.high - venv.action_space.low) / 2.0
    noise = NormalActionNoise(np.zeros(dims), algo.action_noise_std * half_range.astype(np.float64))
    return TD3("MlpPolicy", venv, action_noise=noise, policy_delay=algo.policy_delay,
               target_policy_noise=algo.target_policy_noise, target_noise_clip=algo.target_noise_clip,
               policy_kwargs={"net_arch": list(algo.net_arch)}, **common)


def build_model(cfg: Config, venv: VecNormalize) -> Model:
    """A fresh model of ``algo.name`` on ``venv``."""
    return build_off_policy(cfg, venv) if cfg.algo.off_policy else build_ppo(cfg, venv)
