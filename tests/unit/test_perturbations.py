"""Issue 13's extensions on hand-built cases: sensor noise, randomised physics, latency,
pushes, the energy count behind the cost of transport. Defaults leave the env unchanged
(tests/unit/test_env_golden.py)."""

import dataclasses
import math

import numpy as np
import pybullet as p
import pytest

from gaitlab.config import NoiseConfig, load_config
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.envs.noise import ActuationDelay, MotorTargetNoise, SensorNoise
from gaitlab.learn.evaluate import GRAVITY_MPS2, evaluation_env, perturbation_settings, run_trial

GAIT = np.array([3.0, 0.2, 0.05, 0.3, 0.7, 0.0, 0.7])


def rollout(overrides, steps=150, seed=3):
    env = LocomotionEnv(load_config(["method=cpg", *overrides]))
    try:
        obs, info = env.reset(seed=seed, options={"cpg_params": GAIT})
        action = env.actions.hold_action(GAIT)
        observations, rewards, true_rpy = [obs], [], []
        for _ in range(steps):
            obs, reward, terminated, truncated, info = env.step(action)
            observations.append(obs)
            rewards.append(reward)
            true_rpy.append(env.robot.state.rpy_rad[:2].copy())
            if terminated or truncated:
                break
        return np.array(observations), np.array(rewards), np.array(true_rpy), info
    finally:
        env.close()


def test_sensor_noise_changes_what_the_policy_sees_and_nothing_else():
    clean_obs, clean_rewards, clean_rpy, _ = rollout([])
    noisy_obs, noisy_rewards, noisy_rpy, _ = rollout(["env.noise.imu_angle_std_rad=0.05",
                                                      "env.noise.joint_angle_std_rad=0.02"])
    np.testing.assert_array_equal(noisy_rewards, clean_rewards)  # the physics is untouched
    np.testing.assert_array_equal(noisy_rpy, clean_rpy)
    diff = noisy_obs - clean_obs
    assert np.std(diff[:, 0:2]) == pytest.approx(0.05, rel=0.15)
    assert np.std(diff[:, 4:12]) == pytest.approx(0.02, rel=0.1)
    np.testing.assert_array_equal(diff[:, 2:4], 0.0)  # rates: no noise configured
    np.testing.assert_array_equal(diff[:, 12:], 0.0)  # the CPG's own state is exact


def clipped_normal_std(std: float, clip: float) -> float:
    """Std of N(0, std^2) cut to [-clip, clip] (the tails sit on the bounds)."""
    z = clip / std
    phi = math.exp(-z * z / 2) / math.sqrt(2 * math.pi)
    inside = math.erf(z / math.sqrt(2))  # P(|N| < z)
    return std * math.sqrt(inside - 2 * z * phi + (1 - inside) * z * z)


def test_motor_target_noise_is_a_clipped_gaussian_on_the_targets_and_leaves_the_cpg_alone():
    def targets(overrides):
        env = LocomotionEnv(load_config(["method=cpg", *overrides]))
        try:
            env.reset(seed=3, options={"cpg_params": GAIT})
            action = env.actions.hold_action(GAIT)
            commanded, params, rewards = [], [], []
            for _ in range(400):
                _, reward, terminated, truncated, info = env.step(action)
                commanded.append(info["motor_targets"])
                params.append(info["cpg_params"])
                rewards.append(reward)
                if terminated or truncated:
                    break
            return np.array(commanded), np.array(params), np.array(rewards)
        finally:
            env.close()

    clean, clean_params, clean_rewards = targets([])
    noisy, noisy_params, noisy_rewards = targets(["env.noise.motor_target_std_rad=0.08"])
    assert len(noisy) == len(clean) == 400
    diff = noisy - clean  # the CPG runs open loop: the whole difference is the noise
    np.testing.assert_array_equal(noisy_params, clean_params)
    assert np.abs(diff).max() == pytest.approx(0.1)  # cut at the residual bound (the default clip)
    assert np.std(diff) == pytest.approx(clipped_normal_std(0.08, 0.1), rel=0.05)
    assert abs(np.mean(diff)) < 0.005 and np.mean(np.abs(diff) >= 0.1 - 1e-12) == pytest.approx(0.211, abs=0.02)
    assert not np.array_equal(noisy_rewards, clean_rewards)  # the robot felt it
    # a given episode seed repeats its noise
    again, _, _ = targets(["env.noise.motor_target_std_rad=0.08"])
    np.testing.assert_array_equal(again, noisy)


def test_motor_target_noise_adds_in_place_within_its_clip():
    noise = MotorTargetNoise(NoiseConfig(motor_target_std_rad=1.0, motor_target_clip_rad=0.05))
    noise.reset(np.random.default_rng(0))
    targets = np.full(8, 0.5)
    noise(targets)
    assert np.all(np.abs(targets - 0.5) <= 0.05 + 1e-12) and np.count_nonzero(np.isclose(np.abs(targets - 0.5), 0.05)) >= 5
    with pytest.raises(ValueError, match="env.noise.motor_target_clip_rad"):
        NoiseConfig(motor_target_std_rad=0.05, motor_target_clip_rad=0.0)


def test_imu_bias_drifts_with_the_configured_std_and_correlation_time():
    dt, tau = 0.002, 0.5
    noise = SensorNoise(NoiseConfig(imu_bias_std_rad=0.03, imu_bias_tau_s=tau), dt)
    noise.reset(np.random.default_rng(1))
    biases = []
    for _ in range(200_000):
        obs = np.zeros(12)
        noise.corrupt(obs)
        biases.append(obs[0])
    biases = np.array(biases)
    assert biases.std() == pytest.approx(0.03, rel=0.1)
    lag = int(tau / dt)
    correlation = np.corrcoef(biases[:-lag], biases[lag:])[0, 1]
    assert correlation == pytest.approx(math.exp(-1), abs=0.08)


def _base_path(overrides, steps=300, seed=5):
    """Base position and roll/pitch/yaw under seeded random actions until a fall or ``steps``."""
    env = LocomotionEnv(load_config(["method=cpg_mod", *overrides]))
    try:
        env.reset(seed=seed)
        rng, path = np.random.default_rng(0), []
        for _ in range(steps):
            _, _, terminated, _, _ = env.step(np.clip(rng.normal(0.0, 0.5, env.action_space.shape), -1, 1))
            position, orientation = p.getBasePositionAndOrientation(env.robot.body, physicsClientId=env.client)
            path.append([*position, *p.getEulerFromQuaternion(orientation)])
            if terminated:
                break
        return np.array(path)
    finally:
        env.close()


def test_an_empty_payload_box_leaves_the_trunk_free_to_turn():
    # The box has no collision shape; without its own inertia Bullet held it (and, through the fixed
    # constraint, the trunk) at zero roll, pitch and yaw. A 0.1 g box must not change the motion.
    free = _base_path([])
    boxed = _base_path(["env.randomize.payload_kg=[0,0]"])
    turned = np.abs(free[:100, 3:]).max()
    assert turned > 0.005  # random actions do turn the trunk within 0.2 s
    assert np.abs(boxed[:100, 3:] - free[:100, 3:]).max() < 0.2 * turned  # held still, the difference would be all of it
    loaded = _base_path(["env.randomize.payload_kg=[3,3]"])
    assert np.abs(loaded[:100, 3:]).max() > 0.005  # a loaded trunk turns too


def test_randomised_physics_is_drawn_in_range_applied_recorded_and_seeded():
    overrides = ["env.randomize.friction=[0.4,1.0]", "env.randomize.base_mass_scale=[0.8,1.2]",
                 "env.randomize.motor_strength_scale=[0.7,0.9]", "env.randomize.payload_kg=[1.0,3.0]"]
    cfg = load_config(["method=cpg", *overrides])
    env = LocomotionEnv(cfg)
    try:
        _, info = env.reset(seed=5)
        drawn = info["episode_physics"]
        assert 0.4 <= drawn["friction"] <= 1.0 and 0.8 <= drawn["base_mass_scale"] <= 1.2
        assert 0.7 <= drawn["motor_strength_scale"] <= 0.9 and 1.0 <= drawn["payload_kg"] <= 3.0
        ground = env._terrain_bodies[0]
        assert p.getDynamicsInfo(ground, -1, physicsClientId=env.client)[1] == pytest.approx(drawn["friction"])
        base_mass = p.getDynamicsInfo(env.robot.body, -1, physicsClientId=env.client)[0]
        assert base_mass == pytest.approx(env.robot.base_mass_kg * drawn["base_mass_scale"])
        assert env.robot.total_mass_kg == pytest.approx(
            env.robot.urdf_mass_kg - env.robot.base_mass_kg + base_mass + drawn["payload_kg"])
        assert env.robot._forces[0] == pytest.approx(30.0 * drawn["motor_strength_scale"])
        again = env.reset(seed=5)[1]["episode_physics"]
        other = env.reset(seed=6)[1]["episode_physics"]
        assert again == drawn and other != drawn
    finally:
        env.close()


def test_randomised_gain_latency_and_ramp_pitch_are_drawn_in_range_applied_and_recorded():
    cfg = load_config(["method=cpg", "env.randomize.position_gain=[0.1,0.3]", "env.randomize.latency_steps=[1,4]"])
    env = LocomotionEnv(cfg)
    try:
        for seed in range(4):
            drawn = env.reset(seed=seed)[1]["episode_physics"]
            assert 0.1 <= drawn["position_gain"] <= 0.3
            gains = env.robot._position_gains  # every controlled joint (hips, knees, abductions)
            assert len(gains) == 12 and gains == [pytest.approx(drawn["position_gain"])] * 12
            assert drawn["latency_steps"] in (1, 2, 3, 4) and env._delay.steps == drawn["latency_steps"]
    finally:
        env.close()
    slope = LocomotionEnv(load_config(["env=slope", "env.vision=false", "method=cpg",
                                       "env.randomize.ramp_pitch_deg=[12,14]"]))
    try:
        drawn = slope.reset(seed=0)[1]["episode_physics"]
        pitches = [abs(seg.pitch_deg) for seg in slope.segments if seg.kind == "ramp"]
        assert pitches and all(12.0 - 1e-6 <= pitch <= 14.0 + 1e-6 for pitch in pitches)  # not the thesis's 5-10°
        # the episode's ramps are recorded with the other drawn values (trials.csv's drawn_* columns)
        assert drawn["ramp_pitch_deg_min"] == pytest.approx(min(pitches))
        assert drawn["ramp_pitch_deg_max"] == pytest.approx(max(pitches))
        assert drawn["ramp_pitch_deg_mean"] == pytest.approx(sum(pitches) / len(pitches))
    finally:
        slope.close()


def test_actuation_delay_sends_the_targets_of_k_steps_ago():
    delay = ActuationDelay()
    delay.reset(2, np.zeros(8))
    sent = [delay(np.full(8, float(k)))[0] for k in range(1, 6)]
    assert sent == [0.0, 0.0, 1.0, 2.0, 3.0]
    delay.reset(0, np.zeros(8))
    assert delay(np.full(8, 7.0))[0] == 7.0


@pytest.mark.parametrize("direction_deg, sign", [(90.0, 1.0), (270.0, -1.0)])
def test_push_moves_the_base_sideways_by_about_impulse_over_mass(direction_deg, sign):
    cfg = load_config(["method=direct", "env.push.impulse_ns=10.0", "env.push.duration_s=0.05",
                       "env.push.time_s=[0.3,0.3]", f"env.push.direction_deg={direction_deg}"])
    env = LocomotionEnv(cfg)
    try:
        _, info = env.reset(seed=0)
        assert info["episode_physics"]["push_time_s"] == pytest.approx(0.3)
        hold = env.actions.hold_action(None)
        peak = 0.0
        for _ in range(250):  # 0.5 s
            env.step(hold)
            peak = max(peak, sign * env.robot.state.velocity_mps[1])
        # 10 N s on ~25.6 kg: at most 0.39 m/s sideways (friction takes some)
        assert 0.15 < peak < 10.0 / env.robot.total_mass_kg + 0.05
        assert sign * env.robot.state.position_m[1] > 0.01
    finally:
        env.close()


class _Identity:
    @staticmethod
    def normalize_obs(obs):
        return obs


def test_energy_is_the_sum_of_motor_work_and_cost_of_transport_divides_by_m_g_d():
    cfg = load_config(["method=cpg", "cpg.init_ranges=[[3.5,3.5],[0.2,0.2],[0.05,0.05],[0.3,0.3],[0.7,0.7],[0,0],[0.7,0.7]]",
                       "cpg.phase_offsets_rad=[0.0,1.5707963267948966,3.141592653589793,4.71238898038469]",
                       "env.eval_time_limit_s=3.0"])
    env = LocomotionEnv(cfg, evaluation=True)
    try:
        hold = env.actions.hold_action(np.array([3.5, 0.2, 0.05, 0.3, 0.7, 0.0, 0.7]))
        env.reset(seed=2)
        work = 0.0
        for _ in range(100):
            _, _, _, _, info = env.step(hold)
            joints = p.getJointStates(env.robot.body, [1, 2, 5, 6, 9, 10, 13, 14], physicsClientId=env.client)
            work += sum(abs(j[1] * j[3]) for j in joints) * env.dt_s  # |omega * tau| dt, read by hand
        assert info["energy_j"] == pytest.approx(work, rel=1e-9) and work > 1.0
        row, _ = run_trial(env, lambda obs: hold, _Identity(), seed=2)
        expected = row["cost_of_transport"]
        assert row["final_x_m"] > 0.5
        # the row's value is E / (m g d) with E the env's count for the whole trial
        env.reset(seed=2)
        done = False
        while not done:
            _, _, terminated, truncated, info = env.step(hold)
            done = terminated or truncated
        assert expected == pytest.approx(info["energy_j"] / (env.robot.total_mass_kg * GRAVITY_MPS2 * info["x_m"]), abs=1e-4)
    finally:
        env.close()


def test_energy_weight_and_velocity_cap_change_the_reward_only_when_set():
    _, plain_rewards, _, _ = rollout([], steps=100)
    _, energy_rewards, _, info = rollout(["env.reward.energy_weight=0.5"], steps=100)
    assert np.all(energy_rewards <= plain_rewards + 1e-12) and np.any(energy_rewards < plain_rewards)
    _, capped, _, _ = rollout(["env.reward.v_max_mps=0.05"], steps=100)
    assert np.all(capped <= plain_rewards + 1e-12)


def test_ignore_corridor_keeps_a_trial_that_leaves_the_runs_corridor():
    cfg = load_config(["method=cpg_mod", "env.corridor_half_width_m=0.5"])  # the code cpg_mod env's corridor
    ended = []
    for ignore in (False, True):
        run_cfg = dataclasses.replace(cfg, eval=dataclasses.replace(cfg.eval, ignore_corridor=ignore))
        env = LocomotionEnv(dataclasses.replace(run_cfg, env=evaluation_env(run_cfg)), evaluation=True)
        try:
            env.reset(seed=0)
            # the base 0.6 m to the side, upright and at rest: only a corridor can end this step
            p.resetBasePositionAndOrientation(env.robot.body, [0.0, 0.6, 0.47], [0, 0, 0, 1],
                                              physicsClientId=env.client)
            _, _, terminated, _, info = env.step(env.actions.hold_action(env.actions.cpg.params))
            ended.append(terminated)
            assert not info["fell"] and not info["reached_goal"]
        finally:
            env.close()
        assert perturbation_settings(run_cfg)["corridor_half_width_m"] == (None if ignore else 0.5)
    assert ended == [True, False]
