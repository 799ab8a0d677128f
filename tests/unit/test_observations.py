"""env.observe: extra observations after Table 3.3's, before the latent."""

import math

import numpy as np
import pybullet as p
import pytest

from gaitlab.config import ConfigError, load_config
from gaitlab.envs import make


def test_yaw_and_lateral_offset_follow_the_robots_state():
    env = make("plain", "cpg", ["env.observe=[yaw,lateral_offset]"])
    plain = make("plain", "cpg")
    try:
        assert env.observation_space.shape[0] == plain.observation_space.shape[0] + 2
        assert env.observation_space.low[20] == pytest.approx(-math.pi)
        assert env.observation_space.high[21] == pytest.approx(10.0)
        obs, _ = env.reset(seed=3)
        base, _ = plain.reset(seed=3)
        assert np.array_equal(obs[:20], base)  # the thesis's entries are as they were
        for _ in range(400):
            obs, *_ = env.step((env.action_space.low + env.action_space.high) / 2)
        xyz, quaternion = p.getBasePositionAndOrientation(env.robot.body, physicsClientId=env.client)
        yaw = p.getEulerFromQuaternion(quaternion)[2]
        assert obs[20] == pytest.approx(yaw, abs=1e-5) and obs[21] == pytest.approx(xyz[1], abs=1e-5)
        assert abs(obs[21]) > 0 or abs(obs[20]) > 0  # the robot has moved off the line a little
    finally:
        env.close()
        plain.close()


def test_unknown_or_repeated_observations_fail_by_key():
    with pytest.raises(ConfigError, match="env.observe"):
        load_config(["env.observe=[heading]"])
    with pytest.raises(ConfigError, match="twice"):
        load_config(["env.observe=[yaw,yaw]"])
