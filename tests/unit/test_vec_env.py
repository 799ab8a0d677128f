"""WorkerPoolVecEnv behaves exactly like SB3's DummyVecEnv, with envs spread over processes."""

import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv

from gaitlab.config import load_config
from gaitlab.envs.factory import env_factory
from gaitlab.learn.vec_env import WorkerPoolVecEnv, make_vec_env


@pytest.fixture(scope="module")
def cfg():
    return load_config(["method=cpg", "env.time_limit_s=0.2"])


@pytest.mark.parametrize("spin_ms", [0.0, 5.0])
def test_worker_pool_matches_dummy_vec_env_step_for_step(cfg, spin_ms):
    factories = [env_factory(cfg) for _ in range(5)]
    pool, dummy = WorkerPoolVecEnv(factories, n_workers=2, spin_ms=spin_ms), DummyVecEnv(factories)
    try:
        assert pool.num_envs == 5 and pool.observation_space == dummy.observation_space
        pool.seed(40)
        dummy.seed(40)
        np.testing.assert_array_equal(pool.reset(), dummy.reset())
        actions = np.random.default_rng(1).uniform(-1, 1, size=(150, 5, 7)).astype(np.float32)
        saw_done = False
        for action in actions:  # 0.2 s episodes: 100 steps, so auto-resets happen
            obs_p, rew_p, done_p, info_p = pool.step(action)
            obs_d, rew_d, done_d, info_d = dummy.step(action)
            np.testing.assert_array_equal(obs_p, obs_d)
            np.testing.assert_array_equal(rew_p, rew_d)
            np.testing.assert_array_equal(done_p, done_d)
            for a, b in zip(info_p, info_d):
                assert a["x_m"] == b["x_m"] and a.get("TimeLimit.truncated") == b.get("TimeLimit.truncated")
                if "terminal_observation" in b:
                    np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
            saw_done |= bool(done_d.any())
        assert saw_done
    finally:
        pool.close()
        dummy.close()


def test_worker_pool_forwards_attributes_and_methods_by_index(cfg):
    pool = WorkerPoolVecEnv([env_factory(cfg) for _ in range(3)], n_workers=2)
    try:
        assert pool.get_attr("max_steps") == [100, 100, 100]
        pool.set_attr("max_steps", 7, indices=[2])
        assert pool.get_attr("max_steps", indices=[0, 2]) == [100, 7]
        spaces = pool.env_method("get_wrapper_attr", "action_space", indices=[1])
        assert spaces[0].shape == (7,)
        assert pool.env_is_wrapped(DummyVecEnv) == [False, False, False]
    finally:
        pool.close()


def test_worker_pool_rejects_a_negative_spin_time(cfg):
    with pytest.raises(ValueError, match="spin_ms"):
        WorkerPoolVecEnv([env_factory(cfg)], n_workers=1, spin_ms=-1.0)


def test_make_vec_env_rejects_unknown_kinds(cfg):
    with pytest.raises(ValueError, match="train.vec_env"):
        make_vec_env([env_factory(cfg)], "threads", 1)


def test_worker_pool_sends_only_the_requested_info_keys(cfg):
    pool = WorkerPoolVecEnv([env_factory(cfg) for _ in range(2)], n_workers=2, info_keys=("x_m", "fell"))
    try:
        pool.reset()
        saw_terminal = False
        for _ in range(120):  # past the 100-step episodes: terminal infos keep SB3's keys
            _, _, dones, infos = pool.step(np.zeros((2, 7), dtype=np.float32))
            for done, info in zip(dones, infos):
                assert {"x_m", "fell", "TimeLimit.truncated"} <= info.keys() <= {
                    "x_m", "fell", "TimeLimit.truncated", "terminal_observation"}
                saw_terminal |= bool(done) and "terminal_observation" in info
        assert saw_terminal
    finally:
        pool.close()
