"""ppo.residual_std_init (beyond the thesis): a fresh cpg_mod policy's residuals start at zero."""

import math

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from gaitlab.config import ConfigError, load_config
from gaitlab.envs.actions import make_action_model
from gaitlab.learn.algorithms import build_ppo


class Blank(gym.Env):
    """Observations and actions of cpg_mod's sizes, nothing else (no simulator)."""

    def __init__(self) -> None:
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (20,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (15,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return np.zeros(20, np.float32), {}

    def step(self, action):
        return np.zeros(20, np.float32), 0.0, False, False, {}


def _fresh_ppo(overrides: list[str]):
    """The config of `overrides` and an untrained PPO built from it on Blank (one env, small rollout)."""
    cfg = load_config(overrides + ["train.n_envs=1", "train.vec_env=dummy", "ppo.n_steps=64", "ppo.batch_size=32"])
    return cfg, build_ppo(cfg, VecNormalize(DummyVecEnv([Blank])))


@pytest.mark.parametrize("mapping", ["code", "centred"])
def test_fresh_residuals_command_about_zero_with_the_configured_std(mapping):
    cfg, model = _fresh_ppo(["method=cpg_mod", f"method.residual_mapping={mapping}", "ppo.residual_std_init=0.3"])
    std = model.policy.log_std.detach().exp().numpy()
    np.testing.assert_allclose(std[7:], 0.3, rtol=1e-6)
    np.testing.assert_allclose(std[:7], math.exp(cfg.ppo.log_std_init), rtol=1e-6)  # the CPG entries as before
    obs = torch.as_tensor(np.random.default_rng(0).normal(size=(64, 20)), dtype=torch.float32)
    with torch.no_grad():
        mean = model.policy.get_distribution(obs).distribution.mean.numpy()
    actions = make_action_model(cfg.method, cfg.cpg, 0.002)
    residuals = np.array([actions.residuals(row) for row in mean])
    assert np.abs(residuals).max() < 0.01  # rad, against the ±0.1 the residuals span
    _, default = _fresh_ppo(["method=cpg_mod", f"method.residual_mapping={mapping}"])
    with torch.no_grad():
        default_mean = default.policy.get_distribution(obs).distribution.mean.numpy()
    start = np.array([actions.residuals(row) for row in default_mean])
    # SB3's start: mean 0, which under the code's mapping is the -0.1 rad bound on every motor
    expected = -0.1 if mapping == "code" else 0.0
    assert np.abs(start - expected).max() < 0.01


def test_residual_std_init_needs_ppo_and_cpg_mod():
    with pytest.raises(ConfigError, match="ppo.residual_std_init: only PPO with method=cpg_mod"):
        load_config(["method=cpg", "ppo.residual_std_init=0.3"])
    with pytest.raises(ConfigError, match="ppo.residual_std_init"):
        load_config(["method=cpg_mod", "ppo.residual_std_init=0"])


def test_residual_off_is_gaitlab_slope_reference_whose_residuals_command_nothing():
    row = load_config(["experiment=ablation_slope_screen", "ablation=residual_off", "method=cpg_mod"])
    reference = load_config(["experiment=ablation_slope_screen", "ablation=gaitlab_env_slope", "method=cpg_mod"])
    assert row.variant == "residual_off" and row.method.residual_rad == 0.0
    assert (row.env, row.sim, row.cpg, row.ppo) == (reference.env, reference.sim, reference.cpg, reference.ppo)
    off = make_action_model(row.method, row.cpg, 0.002)
    pure = make_action_model(load_config(["experiment=table_4_7", "method=cpg"]).method, row.cpg, 0.002)
    assert off.action_dim == 15 and pure.action_dim == 7
    start = np.array([2.0, 0.1, 0.15, 0.2, 0.7, 0.0, 0.5])  # f, A_h, A_st, A_sw, d, o_h, o_k
    off.reset(start)
    pure.reset(start)
    rng = np.random.default_rng(3)
    for _ in range(50):  # the same CPG entries, any residual entries: the same motor targets
        action = rng.uniform(0.0, 1.0, 15)
        np.testing.assert_array_equal(off.targets(action), pure.targets(action[:7]))


def _fresh_residual_draws(overrides: list[str]) -> np.ndarray:
    """Residuals [rad] a freshly built PPO's sampled actions command under the config's mapping."""
    cfg, model = _fresh_ppo(overrides)
    obs = torch.as_tensor(np.random.default_rng(1).normal(size=(64, 20)), dtype=torch.float32)
    torch.manual_seed(0)
    with torch.no_grad():
        distribution = model.policy.get_distribution(obs)
        actions = torch.cat([distribution.sample() for _ in range(200)]).numpy()
    action_model = make_action_model(cfg.method, cfg.cpg, 0.002)
    return np.array([action_model.residuals(row) for row in actions])


def test_residual_centred_slope_keeps_the_start_noise_and_drops_its_offset():
    base = ["experiment=ablation_slope_screen", "method=cpg_mod"]
    row = load_config(base + ["ablation=residual_centred_slope"])
    reference = load_config(base + ["ablation=gaitlab_env_slope"])
    assert row.variant == "residual_centred_slope" and row.method.residual_mapping == "centred"
    assert reference.method.residual_mapping == "code"
    assert (row.env, row.sim, row.cpg, row.ppo) == (reference.env, reference.sim, reference.cpg, reference.ppo)
    centred = _fresh_residual_draws(base + ["ablation=residual_centred_slope"])
    code = _fresh_residual_draws(base + ["ablation=gaitlab_env_slope"])
    # 0.1 clip(N(0, 1), -1, 1): mean 0, std 0.072 rad, 32 % on a bound
    assert abs(centred.mean()) < 0.002 and abs(centred.std() - 0.072) < 0.003
    assert abs(np.mean(np.isclose(np.abs(centred), 0.1)) - 0.317) < 0.02
    # 0.2 clip(N(0, 1), 0, 1) - 0.1: mean -0.037, std 0.080 rad, half the draws on -0.1
    assert abs(code.mean() + 0.037) < 0.002 and abs(code.std() - 0.080) < 0.003
    assert abs(np.mean(np.isclose(code, -0.1)) - 0.5) < 0.02
