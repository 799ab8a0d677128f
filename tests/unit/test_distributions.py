"""ppo.distribution, ppo.lr_schedule and ppo.target_kl: what SB3 builds from them."""

import gymnasium as gym
import numpy as np
import pytest
import torch
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from gaitlab.config import ConfigError, load_config
from gaitlab.learn.algorithms import build_ppo
from gaitlab.learn.policy import action_fn

LOW = np.array([1.5, 0.0, 0.0, 0.0, 0.5, -0.5, 0.0], np.float32)  # a Box like the CPG block's (Table 3.5)
HIGH = np.array([4.0, 0.5, 0.2, 0.7, 0.95, 0.5, 1.0], np.float32)


class BoundedBox(gym.Env):
    """Seven bounded actions, constant observations (no simulator)."""

    def __init__(self) -> None:
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (5,), np.float32)
        self.action_space = gym.spaces.Box(LOW, HIGH, dtype=np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return np.ones(5, np.float32), {}

    def step(self, action):
        return np.ones(5, np.float32), 0.0, False, False, {}


def _ppo(overrides):
    cfg = load_config([*overrides, "train.n_envs=1", "train.vec_env=dummy", "ppo.n_steps=64", "ppo.batch_size=32"])
    return build_ppo(cfg, VecNormalize(DummyVecEnv([BoundedBox])))


def test_the_thesis_distribution_is_sb3s_clipped_gaussian():
    model = _ppo([])
    assert not model.use_sde and not model.policy.squash_output and model.target_kl is None
    assert model.lr_schedule(1.0) == model.lr_schedule(0.0) == pytest.approx(3e-4)


def test_squashed_gsde_plays_its_deterministic_action_inside_the_box():
    model = _ppo(["ppo.distribution=squashed_gsde", "ppo.log_std_init=-3"])
    assert model.use_sde and model.policy.squash_output
    obs = np.ones((1, 5), np.float32)
    deterministic = action_fn(model, "deterministic")(obs)[0]
    torch.manual_seed(0)
    sampled = np.stack([action_fn(model, "stochastic")(obs)[0] for _ in range(400)])
    assert np.all(deterministic > LOW) and np.all(deterministic < HIGH)  # a point inside, not a clipped bound
    assert np.all(sampled >= LOW) and np.all(sampled <= HIGH) and sampled.std(axis=0).min() > 0
    # the deterministic action is the middle of what it plays: tanh of the Gaussian's mean is its median
    assert np.allclose(np.median(sampled, axis=0), deterministic, atol=0.15 * (HIGH - LOW))
    with pytest.raises(ConfigError, match="squashes"):
        action_fn(model, "expected")


def test_gsde_without_squashing_keeps_the_expected_policy():
    model = _ppo(["ppo.distribution=gsde", "ppo.sde_sample_freq=4"])
    assert model.use_sde and not model.policy.squash_output and model.sde_sample_freq == 4
    expected = action_fn(model, "expected")(np.ones((1, 5), np.float32))
    assert np.all(expected >= LOW) and np.all(expected <= HIGH)


def test_linear_schedule_decays_to_zero_and_target_kl_reaches_sb3():
    model = _ppo(["ppo.lr_schedule=linear", "ppo.learning_rate=0.001", "ppo.target_kl=0.02"])
    assert model.lr_schedule(1.0) == pytest.approx(1e-3) and model.lr_schedule(0.25) == pytest.approx(2.5e-4)
    assert model.target_kl == 0.02


@pytest.mark.parametrize("override, key", [("ppo.distribution=beta", "ppo.distribution"),
                                           ("ppo.lr_schedule=cosine", "ppo.lr_schedule"),
                                           ("ppo.target_kl=0", "ppo.target_kl")])
def test_bad_values_name_their_key(override, key):
    with pytest.raises(ConfigError, match=key):
        load_config([override])


def test_the_residual_start_needs_the_gaussian():
    with pytest.raises(ConfigError, match="ppo.residual_std_init"):
        load_config(["method=cpg_mod", "ppo.residual_std_init=0.3", "ppo.distribution=gsde"])
