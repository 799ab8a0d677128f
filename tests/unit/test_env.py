"""The six gymnasium environments: API checks, Table 4.1 dims, determinism, termination."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import gaitlab.envs  # noqa: F401  (registers gaitlab/Plain-v0, gaitlab/Slope-v0)
from gaitlab.config import ConfigError, load_config
from gaitlab.envs.locomotion import LocomotionEnv

COMBOS = [(env, method) for env in ("plain", "slope") for method in ("direct", "cpg", "cpg_mod")]
OBS_DIMS = {"direct": 12, "cpg": 20, "cpg_mod": 20}
ACT_DIMS = {"direct": 8, "cpg": 7, "cpg_mod": 15}


@pytest.fixture
def make_env():
    envs = []

    def _make(env_name, method, *overrides, **kwargs):
        # vision off unless a test turns it on (the vision env is tested in test_vision_env.py)
        env = LocomotionEnv(load_config([f"env={env_name}", f"method={method}", "env.vision=false", *overrides]), **kwargs)
        envs.append(env)
        return env

    yield _make
    for env in envs:
        env.close()


@pytest.mark.parametrize("env_name, method", COMBOS)
def test_gymnasium_and_sb3_checkers_accept_every_env(make_env, env_name, method):
    env = make_env(env_name, method)
    gym_check_env(env, skip_render_check=True)
    sb3_check_env(env, warn=False)


@pytest.mark.parametrize("env_name, method", COMBOS)
def test_spaces_follow_table_4_1_without_vision(make_env, env_name, method):
    env = make_env(env_name, method)
    assert env.observation_space.shape == (OBS_DIMS[method],)
    assert env.action_space.shape == (ACT_DIMS[method],)
    assert np.allclose(env.action_space.low, env.unwrapped.actions.low)
    assert np.allclose(env.action_space.high, env.unwrapped.actions.high)
    if method == "direct":  # affine: [-1, 1] rescaled onto Table 3.4's motor ranges
        assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)
    else:  # clip: Table 3.5's bounds, f as a fraction of cpg.freq_range
        assert np.allclose(env.action_space.low[:7], [0, 0, 0, 0, 0.5, 0, 0.3])
        assert np.allclose(env.action_space.high[:7], [1, 1, 0.5, 1, 0.95, 0.4, 0.7])


def test_duty_range_reaches_the_action_box_and_the_clipped_observation(make_env):
    env = make_env("slope", "cpg", "cpg.duty_range=[0.05,0.95]", "env.clip_observations=true")
    assert env.action_space.low[4] == pytest.approx(0.05)
    assert env.observation_space.low[12 + 4] == pytest.approx(0.05)  # d's Table 3.4 range widened
    env.reset(seed=0)
    for _ in range(300):  # the policy holds d at its new low bound: the filtered d follows it
        obs, *_ = env.step(np.array([0.3, 0.1, 0.05, 0.3, 0.05, 0.0, 0.6], dtype=np.float32))
    assert obs[12 + 4] < 0.1 and env.observation_space.contains(obs)


def test_registered_ids_build_envs_by_method():
    env = gym.make("gaitlab/Slope-v0", method="cpg_mod")
    try:
        # slope has vision on by default: 20 + the 16-d latent (Table 4.1)
        assert env.observation_space.shape == (36,) and env.action_space.shape == (15,)
        assert env.unwrapped.cfg.env.terrain.lateral_friction == 0.5
    finally:
        env.close()


def test_vision_without_an_encoder_is_a_clear_error():
    with pytest.raises(ConfigError, match="env.vision"):
        LocomotionEnv(load_config(["env=slope", "env.vision=true"]))


def test_vision_latent_is_the_last_observation_entries(make_env):
    calls = []

    def latent_source(client, state):
        calls.append(float(state.position_m[0]))
        return np.full(16, 0.5 + len(calls))

    env = make_env("slope", "cpg_mod", "env.vision=true", latent_source=latent_source)
    assert env.observation_space.shape == (36,)
    obs, _ = env.reset(seed=1)
    assert np.allclose(obs[20:], 1.5)
    action = np.zeros(15, dtype=np.float32)
    for step in range(1, 101):
        obs, *_ = env.step(action)
        expected = 1.5 if step < 50 else (2.5 if step < 100 else 3.5)
        assert np.allclose(obs[20:], expected), step  # refreshed every 50 steps
    assert len(calls) == 3


@pytest.mark.parametrize("env_name, method", [("plain", "cpg_mod"), ("slope", "cpg"), ("slope", "direct")])
def test_same_seed_gives_identical_observations_for_500_steps(make_env, env_name, method):
    actions = np.random.default_rng(7).uniform(-1, 1, size=(500, ACT_DIMS[method])).astype(np.float32)

    def rollout(env):
        obs, _ = env.reset(seed=123)
        trace = [obs]
        for action in actions:
            obs, reward, terminated, truncated, _ = env.step(action)
            trace.append(np.append(obs, reward))
            if terminated or truncated:
                obs, _ = env.reset(seed=124)
        return trace

    first = rollout(make_env(env_name, method))
    second = rollout(make_env(env_name, method))
    assert all(np.array_equal(a, b) for a, b in zip(first, second))


def test_reset_draws_the_thesis_code_start_gait(make_env):
    env = make_env("plain", "cpg")
    seen = np.array([env.reset(seed=seed)[1]["cpg_params"] for seed in range(200)])
    low, high = seen.min(axis=0), seen.max(axis=0)
    # f ~ U(1.5, 5), A_h ~ U(0.1, 0.5), A_st ~ U(0.01, 0.2), A_sw ~ U(0.3, 0.7), d ~ U(0.3, 0.7)
    assert np.all(low[:5] >= [1.5, 0.1, 0.01, 0.3, 0.3]) and np.all(high[:5] <= [5.0, 0.5, 0.2, 0.7, 0.7])
    assert np.all(low[:5] < [1.7, 0.13, 0.03, 0.33, 0.33]) and np.all(high[:5] > [4.8, 0.47, 0.18, 0.67, 0.67])
    assert np.all(seen[:, 5] == 0.0) and np.all(seen[:, 6] == 0.7)  # o_h = 0, o_k = 0.7 fixed
    obs, info = env.reset(seed=0)
    assert np.allclose(obs[12:19], info["cpg_params"], atol=1e-6) and env.observation_space.contains(obs)


def test_reset_draws_over_table_3_5_without_init_ranges(make_env):
    from gaitlab.envs.locomotion import LocomotionEnv

    env = LocomotionEnv(load_config(["method=cpg", "cpg.init_ranges=null"]))
    try:
        seen = np.array([env.reset(seed=seed)[1]["cpg_params"] for seed in range(100)])
    finally:
        env.close()
    assert np.all(seen.min(axis=0) >= [1.5, 0, 0, 0, 0.5, 0, 0.3])
    assert np.all(seen.max(axis=0) <= [4.0, 1.0, 0.5, 1.0, 0.95, 0.4, 0.7])
    assert np.ptp(seen[:, 6]) > 0.3  # o_k varies too


def test_info_carries_pose_terrain_and_cpg_state(make_env):
    env = make_env("slope", "cpg_mod")
    env.reset(seed=3)
    _, _, _, _, info = env.step(np.zeros(15, dtype=np.float32))
    for key in ("x_m", "y_m", "terrain", "fell", "reached_goal", "cpg_params", "motor_targets", "reward_terms"):
        assert key in info
    assert info["terrain"] == "flat"  # the start pad
    assert info["motor_targets"].shape == (8,) and info["cpg_params"].shape == (7,)


def test_tilting_past_half_a_radian_terminates_with_the_time_penalty(make_env):
    import pybullet as p

    env = make_env("plain", "cpg")
    env.reset(seed=0)
    for _ in range(250):  # 0.5 s
        env.step(np.zeros(7, dtype=np.float32))
    quat = p.getQuaternionFromEuler([0.8, 0.0, 0.0])
    p.resetBasePositionAndOrientation(env.robot.body, [0.0, 0.0, 0.5], quat, physicsClientId=env.client)
    _, reward, terminated, truncated, info = env.step(np.zeros(7, dtype=np.float32))
    assert terminated and not truncated and info["fell"]
    assert reward == pytest.approx(-1000.0 + 1000.0 * 251 / 5000)


def test_leaving_the_slope_path_sideways_terminates(make_env):
    import pybullet as p

    env = make_env("slope", "cpg")
    env.reset(seed=0)
    p.resetBasePositionAndOrientation(env.robot.body, [0.5, 1.2, 0.48], [0, 0, 0, 1], physicsClientId=env.client)
    _, _, terminated, _, info = env.step(np.zeros(7, dtype=np.float32))
    assert terminated and info["off_path"]


def test_exploding_simulation_is_flagged_not_hidden(make_env):
    import pybullet as p

    env = make_env("plain", "direct")
    env.reset(seed=0)
    p.resetBaseVelocity(env.robot.body, [50.0, 0.0, 0.0], [0, 0, 0], physicsClientId=env.client)
    obs, reward, terminated, _, info = env.step(np.zeros(8, dtype=np.float32))
    assert terminated and info["sim_error"] and info["fell"]
    assert np.all(np.isfinite(obs)) and reward < -900


def test_time_limit_truncates_at_the_configured_steps(make_env):
    env = make_env("plain", "cpg", "env.time_limit_s=0.1", "env.max_tilt_rad=3.0", "env.max_backward_m=100")
    env.reset(seed=0)
    steps = 0
    truncated = terminated = False
    while not (truncated or terminated):
        *_, terminated, truncated, _ = env.step(np.zeros(7, dtype=np.float32))
        steps += 1
    assert truncated and not terminated and steps == 50


def test_time_limit_terminal_ends_training_episodes_as_terminations_only(make_env):
    """env.time_limit_terminal: the code's gym `done` at 10 s (no bootstrap); evaluation keeps 40 s."""
    overrides = ("env.time_limit_s=0.1", "env.max_tilt_rad=3.0", "env.max_backward_m=100",
                 "env.time_limit_terminal=true")
    env = make_env("plain", "cpg", *overrides)
    env.reset(seed=0)
    rewards, terminated, truncated = [], False, False
    while not (truncated or terminated):
        _, reward, terminated, truncated, info = env.step(np.zeros(7, dtype=np.float32))
        rewards.append(reward)
    assert terminated and not truncated and len(rewards) == 50
    assert not info["fell"] and not info["reached_goal"]
    assert rewards[-1] == pytest.approx(0.0)  # Eq 3.3 at t = t_max: -1000 + 1000 * t/t_max
    assert not make_env("plain", "cpg", *overrides, evaluation=True).time_limit_terminal


def test_start_pose_stand_is_the_thesis_codes_start(make_env):
    """env.start_pose=stand: hips 0, knees -0.7 (URDF), base at 0.47 m; the default starts at the gait."""
    obs, info = make_env("plain", "cpg", "env.start_pose=stand").reset(seed=3)
    assert np.allclose(obs[4:12], [0.0] * 4 + [-0.7] * 4, atol=1e-6) and info["z_m"] == pytest.approx(0.47)
    env = make_env("plain", "cpg")
    obs, info = env.reset(seed=3)
    assert np.allclose(obs[4:12], env.unwrapped._motor_targets, atol=1e-6) and info["z_m"] == pytest.approx(0.48)
    assert not np.allclose(obs[4:8], 0.0)  # the start gait's hip targets
    with pytest.raises(ConfigError, match="env.start_pose"):
        load_config(["env.start_pose=crouch"])


def test_abduction_is_held_at_zero_unless_left_to_pybullets_default_motor(make_env):
    """sim.hold_abduction=false (the thesis code) never commands the abduction joints: displaced,
    they stay where they are (the default motor's zero velocity); held, they return to 0."""
    import pybullet as p

    from gaitlab.sim.robot import ABDUCTION_JOINTS

    angles = {}
    for hold in (True, False):
        env = make_env("plain", "cpg", f"sim.hold_abduction={str(hold).lower()}")
        env.reset(seed=3)
        robot = env.unwrapped.robot
        for joint in ABDUCTION_JOINTS:
            p.resetJointState(robot.body, joint, 0.15, 0.0, physicsClientId=robot.client)
        for _ in range(100):
            env.step(env.action_space.low)
        angles[hold] = [p.getJointState(robot.body, j, physicsClientId=robot.client)[0] for j in ABDUCTION_JOINTS]
    assert np.allclose(angles[True], 0.0, atol=0.01)
    assert np.allclose(angles[False], 0.15, atol=0.01)


@pytest.mark.parametrize("frame, expected", [("body", [0.0, -1.0, 0.0]), ("world", [1.0, 0.0, 0.0])])
def test_angular_rates_are_read_in_the_configured_frame(make_env, frame, expected):
    """Yawed 90 degrees and spinning about world x: in the body frame that is a (negative) pitch
    rate, in the world frame (the thesis code's) a roll rate; the observation and the angular
    penalty see the same rates."""
    import pybullet as p

    env = make_env("plain", "cpg", f"env.angular_rate_frame={frame}")
    env.reset(seed=3)
    robot = env.unwrapped.robot
    p.resetBasePositionAndOrientation(robot.body, (0, 0, 1.0), p.getQuaternionFromEuler((0, 0, np.pi / 2)),
                                      physicsClientId=robot.client)
    p.resetBaseVelocity(robot.body, (0, 0, 0), (1.0, 0, 0), physicsClientId=robot.client)
    state = robot.read()
    rates = env.unwrapped._rates(state)
    assert np.allclose(rates, expected, atol=1e-9)
    assert np.allclose(env.unwrapped._observe(state)[2:4], expected[:2], atol=1e-6)
    with pytest.raises(ConfigError, match="env.angular_rate_frame"):
        load_config(["env.angular_rate_frame=imu"])


def test_evaluation_mode_allows_forty_seconds(make_env):
    assert make_env("plain", "cpg", evaluation=True).max_steps == 20000
    assert make_env("plain", "cpg").max_steps == 5000


def test_last_step_reports_the_episode_sum_of_each_reward_term():
    from gaitlab.envs.locomotion import LocomotionEnv

    env = LocomotionEnv(load_config(["method=cpg", "env.time_limit_s=0.2"]))
    try:
        env.reset(seed=4)
        sums, total, done, info = np.zeros(3), 0.0, False, {}
        action = env.actions.hold_action(np.array([3.0, 0.2, 0.05, 0.3, 0.7, 0.0, 0.7]))
        while not done:
            _, reward, terminated, truncated, info = env.step(action)
            done = terminated or truncated
            assert ("episode_reward_terms" in info) == done
            sums += [info["reward_terms"][k] for k in ("progress", "angular", "penalty")]
            total += reward
        episode = info["episode_reward_terms"]
        np.testing.assert_allclose([episode["progress"], episode["angular"], episode["penalty"]], sums)
        assert sum(episode.values()) == pytest.approx(total)
        assert episode["penalty"] == pytest.approx(0.0)  # time limit reached: -1000 + 1000 * t / t_max
    finally:
        env.close()


@pytest.mark.parametrize("overrides, parts", [((), ("progress", "angular", "penalty")),
                                              (("env.reward.terms.energy=0.5",), ("progress", "angular", "energy", "penalty"))])
def test_info_holds_each_active_term_and_the_penalty_and_the_episode_their_sums(overrides, parts):
    env = LocomotionEnv(load_config(["method=cpg", "env.time_limit_s=0.1", *overrides]))
    try:
        env.reset(seed=1)
        sums, done, info = dict.fromkeys(parts, 0.0), False, {}
        while not done:
            _, reward, terminated, truncated, info = env.step(np.zeros(7, dtype=np.float32))
            done = terminated or truncated
            assert tuple(info["reward_terms"]) == parts and sum(info["reward_terms"].values()) == pytest.approx(reward)
            for name, value in info["reward_terms"].items():
                sums[name] += value
        assert info["episode_reward_terms"] == pytest.approx(sums)
        assert sums.get("energy", -1.0) < 0  # paid every running step when weighted
    finally:
        env.close()
