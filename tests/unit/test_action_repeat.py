"""control.action_repeat=k: one policy step holds the action for k physics steps."""

import numpy as np
import pytest

from gaitlab.config import ConfigError, load_config
from gaitlab.envs.locomotion import LocomotionEnv


def test_one_step_with_repeat_five_equals_five_single_steps():
    single = LocomotionEnv(load_config(["method=cpg_mod"]))
    repeated = LocomotionEnv(load_config(["method=cpg_mod", "control.action_repeat=5"]))
    try:
        single.reset(seed=2)
        repeated.reset(seed=2)
        actions = np.random.default_rng(0).uniform(-1, 1, size=(20, 15)).astype(np.float32)
        for action in actions:
            total = 0.0
            for _ in range(5):
                obs_single, reward, *_ = single.step(action)
                total += reward
            obs_repeated, reward_repeated, _, _, info = repeated.step(action)
            np.testing.assert_array_equal(obs_single, obs_repeated)
            assert reward_repeated == pytest.approx(total, rel=1e-12, abs=1e-9)
            assert info["t_s"] == pytest.approx(single._step * single.dt_s)
        assert sum(info["reward_terms"].values()) == pytest.approx(reward_repeated)
    finally:
        single.close()
        repeated.close()


def test_episode_still_ends_at_the_physics_time_limit():
    env = LocomotionEnv(load_config(["env.time_limit_s=0.1", "env.max_tilt_rad=3.0", "env.max_backward_m=100",
                                     "control.action_repeat=7"]))
    try:
        env.reset(seed=0)
        steps, done = 0, False
        while not done:
            *_, terminated, truncated, info = env.step(np.zeros(7, dtype=np.float32))
            done = terminated or truncated
            steps += 1
        assert truncated and steps == 8 and info["t_s"] == pytest.approx(0.1)  # 7*7 = 49, then 1
    finally:
        env.close()


def test_action_repeat_must_be_positive():
    with pytest.raises(ConfigError, match="control.action_repeat"):
        load_config(["control.action_repeat=0"])
