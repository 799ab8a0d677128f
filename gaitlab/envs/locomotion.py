"""The gymnasium environment: Laikago on the plain floor or the slope path, 500 Hz control.

Composes the robot (``sim.robot``), the terrain (``sim.terrain``), an action model
(``envs.actions``) and the reward terms (``envs.rewards``). Observations follow Tables
3.3/3.4: roll, pitch, w_x, w_y, 8 motor angles; then for CPG methods the 7 filtered CPG
parameters and the master phase; then, with vision on, the latent vector (last entries).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, Callable, Optional

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from gaitlab import cpg
from gaitlab.config import Config, ConfigError
from gaitlab.envs import observations
from gaitlab.envs.actions import cpg_param_bounds, make_action_model
from gaitlab.envs.curriculum import TerrainCurriculum
from gaitlab.envs.noise import ActuationDelay, MotorTargetNoise, SensorNoise, draw_randomization
from gaitlab.envs.rewards import PENALTY, StepContext, active_terms, is_falling, step_reward
from gaitlab.sim import disturbances, terrain, world
from gaitlab.sim.robot import CODE_START_HEIGHT_M, CODE_START_POSE_RAD, MOTOR_NAMES, SPAWN_HEIGHT_M, Laikago, RobotState

# (client id, robot state) -> latent vector of size env.latent_dim
LatentSource = Callable[[int, RobotState], np.ndarray]

# Table 3.4 observation ranges.
ROBOT_OBS_LOW = np.array([-math.pi, -math.pi, -10.0, -10.0] + [-1.0] * 4 + [-1.7] * 4)
ROBOT_OBS_HIGH = np.array([math.pi, math.pi, 10.0, 10.0] + [1.0] * 4 + [0.3] * 4)
CPG_OBS_LOW = np.array([0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.3, 0.0])  # f, A_h, A_st, A_sw, d, o_h, o_k, phase
CPG_OBS_HIGH = np.array([10.0, 1.0, 0.5, 1.0, 0.95, 0.4, 0.7, 2 * math.pi])
LATENT_BOUND = 10.0


def cpg_init_bounds(cfg: Config) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the start-of-episode CPG parameters: ``cpg.init_ranges``, else the config's
    bounds (Table 3.5 with ``cpg.freq_range`` and ``cpg.duty_range``)."""
    if cfg.cpg.init_ranges is None:
        return cpg_param_bounds(cfg.cpg)
    ranges = np.array(cfg.cpg.init_ranges, dtype=np.float64)
    return ranges[:, 0].copy(), ranges[:, 1].copy()


class LocomotionEnv(gym.Env):
    """Laikago locomotion toward x = goal on ``plain`` or ``slope`` with a Table 4.1 method."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        cfg: Config,
        latent_source: Optional[LatentSource] = None,
        evaluation: bool = False,
        render_robot: bool = False,
    ) -> None:
        self.cfg = cfg
        env_cfg = cfg.env
        if env_cfg.vision and latent_source is None:
            raise ConfigError(
                "env.vision: the slope env with vision needs a VAE encoder (latent_source); "
                "set env.vision=false to train without the latent"
            )
        self.dt_s = 1.0 / cfg.sim.frequency_hz
        self.time_limit_s = env_cfg.eval_time_limit_s if evaluation else env_cfg.time_limit_s
        self.max_steps = int(round(self.time_limit_s / self.dt_s))
        self.action_repeat = cfg.control.action_repeat
        self.actions = make_action_model(cfg.method, cfg.cpg, self.dt_s)
        self.uses_cpg = self.actions.cpg is not None
        self.latent_source = latent_source if env_cfg.vision else None

        self.clip_observations = env_cfg.clip_observations
        self.time_limit_terminal = env_cfg.time_limit_terminal and not evaluation
        self._world_rates = env_cfg.angular_rate_frame == "world"  # decided once, read every step
        self._init_low, self._init_high = cpg_init_bounds(cfg)
        cpg_low, cpg_high = CPG_OBS_LOW.copy(), CPG_OBS_HIGH.copy()
        duty_index = cpg.PARAM_NAMES.index("d")  # a wider cpg.duty_range widens Table 3.4's d range
        cpg_low[duty_index] = min(cpg_low[duty_index], cfg.cpg.duty_range[0])
        cpg_high[duty_index] = max(cpg_high[duty_index], cfg.cpg.duty_range[1])
        if not self.clip_observations:  # the declared Box must hold every start gait
            cpg_low[:7] = np.minimum(cpg_low[:7], self._init_low)
            cpg_high[:7] = np.maximum(cpg_high[:7], self._init_high)
        self._extra_observations = list(env_cfg.observe)
        extra_low, extra_high = observations.bounds(self._extra_observations)
        low = [ROBOT_OBS_LOW] + ([cpg_low] if self.uses_cpg else []) + [extra_low]
        high = [ROBOT_OBS_HIGH] + ([cpg_high] if self.uses_cpg else []) + [extra_high]
        if self.latent_source is not None:
            bound = LATENT_BOUND if self.clip_observations else np.inf
            low.append(np.full(env_cfg.latent_dim, -bound))
            high.append(np.full(env_cfg.latent_dim, bound))
        self._obs_low = np.concatenate(low).astype(np.float32)
        self._obs_high = np.concatenate(high).astype(np.float32)
        self.observation_space = spaces.Box(self._obs_low, self._obs_high, dtype=np.float32)
        self.action_space = spaces.Box(
            self.actions.low.astype(np.float32), self.actions.high.astype(np.float32), dtype=np.float32
        )
        self._obs = np.zeros(self._obs_low.shape, dtype=np.float32)
        self._latent = np.zeros(env_cfg.latent_dim, dtype=np.float32)

        self.client = world.connect(cfg.sim)
        # training envs never draw their robot (the head camera hides it); task=video does
        self.robot = Laikago(self.client, cfg.sim, visuals=render_robot)
        self.segments: tuple[terrain.Segment, ...] = terrain.plain_floor()
        self._terrain_bodies: list[int] = []
        if env_cfg.name == "plain":
            self._terrain_bodies = terrain.build_plain(self.client, env_cfg.terrain)
        self._motor_targets = np.zeros(8)
        self._step = 0
        self._x_prev = 0.0
        self._reward_parts = (*active_terms(env_cfg.reward), PENALTY)  # the names info["reward_terms"] holds
        self._episode_terms = dict.fromkeys(self._reward_parts, 0.0)
        self._previous_action: Optional[np.ndarray] = None
        self._energy_j = 0.0
        self._track_energy = evaluation  # the cost of transport's count
        # Extensions (off by default; then nothing below draws a random number)
        self._noise = (SensorNoise(env_cfg.noise, self.dt_s * self.action_repeat) if env_cfg.noise.sensor_active
                       else None)
        self._motor_noise = MotorTargetNoise(env_cfg.noise) if env_cfg.noise.motor_active else None
        self._randomize = env_cfg.randomize if env_cfg.randomize.active else None
        levels = env_cfg.terrain.curriculum_levels
        self.curriculum = (TerrainCurriculum(levels, env_cfg.terrain.ramp_pitch_deg)
                           if levels and env_cfg.name == "slope" and not evaluation else None)
        self._last_episode: Optional[tuple[float, bool]] = None  # (final x, reached goal), for the curriculum
        self._payload = (disturbances.Payload(self.client, self.robot.body)
                         if env_cfg.randomize.payload_kg is not None else None)
        self._delay = ActuationDelay()
        self._push = disturbances.Push(env_cfg.push) if env_cfg.push.active else None
        self.episode_physics: dict[str, float] = {}

    # -- gymnasium API -----------------------------------------------------------------
    def reset(self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None):
        """Start an episode; ``options["cpg_params"]`` fixes the initial CPG parameters."""
        super().reset(seed=seed)
        options = options or {}
        env_cfg = self.cfg.env
        if env_cfg.name == "slope":
            terrain_cfg = env_cfg.terrain
            if self._randomize is not None and self._randomize.ramp_pitch_deg is not None:
                terrain_cfg = dataclasses.replace(terrain_cfg, ramp_pitch_deg=list(self._randomize.ramp_pitch_deg))
            if self.curriculum is not None:
                if self._last_episode is not None:
                    final_x_m, reached = self._last_episode
                    self.curriculum.update(final_x_m, env_cfg.goal_m, reached, self.np_random)
                terrain_cfg = dataclasses.replace(terrain_cfg, ramp_pitch_deg=self.curriculum.pitch_range_deg())
            terrain.remove_bodies(self.client, self._terrain_bodies)
            self.segments = terrain.slope_path(self.np_random, terrain_cfg)
            self._terrain_bodies = terrain.build_slope(self.client, self.segments, terrain_cfg)
        params = None
        if self.uses_cpg:
            if "cpg_params" in options:
                params = cpg.as_param_array(options["cpg_params"])
            elif env_cfg.random_cpg_init:
                params = self.np_random.uniform(self._init_low, self._init_high)
            else:
                params = cpg.as_param_array(self.cfg.cpg.rollout_params)
        self._motor_targets[:] = self.actions.reset(params)
        spawn_height_m = SPAWN_HEIGHT_M
        if env_cfg.start_pose == "stand":  # the thesis code's start; the first step commands the gait
            self._motor_targets[:] = CODE_START_POSE_RAD
            spawn_height_m = CODE_START_HEIGHT_M
        self.robot.reset((0.0, 0.0, spawn_height_m + terrain.height_at(self.segments, 0.0)), self._motor_targets)
        self._apply_episode_physics()
        self._step = 0
        self._episode_terms = dict.fromkeys(self._reward_parts, 0.0)
        self._previous_action = None
        self._energy_j = 0.0
        state = self.robot.read()
        self._x_prev = float(state.position_m[0])
        self._refresh_latent(state)
        info = self._info(state, fell=False, reached_goal=False, sim_error=False)
        if self.episode_physics:
            info["episode_physics"] = dict(self.episode_physics)
        return self._observe(state), info

    def step(self, action: np.ndarray):
        """Hold ``action`` for ``control.action_repeat`` physics steps (1: the thesis's 500 Hz);
        rewards and reward terms are summed over them."""
        action = np.array(action, dtype=np.float64)  # a copy: the next step's previous action
        env_cfg = self.cfg.env
        reward, parts = 0.0, dict.fromkeys(self._reward_parts, 0.0)
        previous_action = self._previous_action
        for _ in range(self.action_repeat):
            self._motor_targets[:] = self.actions.targets(action)
            if self._motor_noise is not None:
                self._motor_noise(self._motor_targets)
            self.robot.command(self._delay(self._motor_targets))
            if self._push is not None:
                self._push.apply(self.client, self.robot.body, self._step * self.dt_s)
            world.step(self.client)
            self._step += 1
            state = self.robot.read()
            x, y = float(state.position_m[0]), float(state.position_m[1])
            if self._track_energy:
                self._energy_j += float(np.abs(state.motor_torques_nm * state.motor_velocities_radps).sum()) * self.dt_s

            sim_error = not state.finite or state.speed_mps > env_cfg.max_base_speed_mps
            reached_goal = not sim_error and x >= env_cfg.goal_m
            fell = sim_error or (
                abs(state.rpy_rad[0]) > env_cfg.max_tilt_rad or abs(state.rpy_rad[1]) > env_cfg.max_tilt_rad
            )
            backward = x < -env_cfg.max_backward_m
            off_path = env_cfg.corridor_half_width_m is not None and abs(y) > env_cfg.corridor_half_width_m
            terminated = bool(reached_goal or fell or backward or off_path)
            truncated = bool(not terminated and self._step >= self.max_steps)
            if truncated and self.time_limit_terminal:
                terminated, truncated = True, False

            step_total, step_parts = step_reward(
                env_cfg.reward,
                self._step_context(state, x, action, previous_action),  # on a sim error: not read (done)
                done=terminated or truncated,
                reached_goal=reached_goal,
                t_s=self._step * self.dt_s,
                t_max_s=self.time_limit_s,
                x_m=x if not sim_error else self._x_prev,
                goal_m=env_cfg.goal_m,
            )
            reward += step_total
            for name, value in step_parts.items():
                parts[name] += value
            previous_action = action
            if sim_error:
                break
            self._x_prev = x
            if self.latent_source is not None and self._step % env_cfg.latent_every_steps == 0:
                self._refresh_latent(state)
            if terminated or truncated:
                break
        self._previous_action = action
        info = self._info(state, fell=fell, reached_goal=reached_goal, sim_error=sim_error)
        info["reward_terms"] = parts  # this step's reward by part: each active term (weighted), the penalty
        for name, value in parts.items():
            self._episode_terms[name] += value
        if terminated or truncated:  # what the episode paid for, per part (logged by training)
            info["episode_reward_terms"] = dict(self._episode_terms)
            self._last_episode = (info["x_m"], bool(reached_goal))
            if self.episode_physics:
                info["episode_physics"] = dict(self.episode_physics)
        info["off_path"] = off_path
        info["moved_back"] = backward
        if self.curriculum is not None:
            info["terrain_level"] = self.curriculum.level
        obs = self._observe(state) if not sim_error else self._obs.copy()
        return obs, float(reward), terminated, truncated, info

    def close(self) -> None:
        world.disconnect(self.client)
        super().close()

    # -- helpers ---------------------------------------------------------------------------
    def _apply_episode_physics(self) -> None:
        """Draw this episode's randomised physics, latency and push (only those configured)."""
        self.episode_physics = {}
        if self._randomize is not None:
            drawn = draw_randomization(self._randomize, self.np_random)
            if "friction" in drawn:
                disturbances.set_friction(self.client, self._terrain_bodies, drawn["friction"])
            payload_kg = drawn.get("payload_kg", 0.0)
            if "base_mass_scale" in drawn or self._payload is not None:
                self.robot.set_base_mass(self.robot.base_mass_kg * drawn.get("base_mass_scale", 1.0), payload_kg)
            if self._payload is not None:
                self._payload.place(payload_kg, (drawn["payload_x_m"], drawn["payload_y_m"]))
            if "motor_strength_scale" in drawn or "position_gain" in drawn:
                self.robot.set_actuation(self.robot.max_force_nm * drawn.get("motor_strength_scale", 1.0),
                                         drawn.get("position_gain"))
            self._delay.reset(int(drawn.get("latency_steps", 0)), self._motor_targets)
            self.episode_physics.update(drawn)
            if self._randomize.ramp_pitch_deg is not None and self.cfg.env.name == "slope":
                self.episode_physics.update(terrain.ramp_pitch_summary(self.segments))  # drawn with the path
        if self._push is not None:
            self.episode_physics.update(self._push.reset(self.np_random))
        if self._noise is not None:
            self._noise.reset(np.random.default_rng(self.np_random.integers(2**63)))
        if self._motor_noise is not None:
            self._motor_noise.reset(np.random.default_rng(self.np_random.integers(2**63)))

    def _refresh_latent(self, state: RobotState) -> None:
        if self.latent_source is not None:
            self._latent[:] = self.latent_source(self.client, state)

    def _step_context(self, state: RobotState, x_m: float, action: np.ndarray,
                      previous_action: Optional[np.ndarray]) -> StepContext:
        """What the reward's running terms read of this physics step."""
        rates = self._rates(state)
        return StepContext(
            dx_m=x_m - self._x_prev,
            dt_s=self.dt_s,
            body_rate_radps=rates,
            falling=is_falling(rates[1], self.cfg.env.reward.falling_pitch_rate_radps),
            motor_torques_nm=state.motor_torques_nm,
            motor_velocities_radps=state.motor_velocities_radps,
            action=action,
            previous_action=previous_action,
            yaw_rad=float(state.rpy_rad[2]),
            y_m=float(state.position_m[1]),
        )

    def _rates(self, state: RobotState) -> np.ndarray:
        """Roll, pitch, yaw rates in ``env.angular_rate_frame``."""
        return state.world_rate_radps if self._world_rates else state.body_rate_radps

    def _observe(self, state: RobotState) -> np.ndarray:
        obs = self._obs
        obs[0:2] = state.rpy_rad[0:2]
        obs[2:4] = self._rates(state)[0:2]
        obs[4:12] = state.motor_angles_rad
        end = 12
        if self.uses_cpg:
            obs[12:19] = self.actions.cpg.params
            obs[19] = self.actions.cpg.phase_rad
            end = 20
        if self._extra_observations:
            observations.read(self._extra_observations, state, obs[end:end + len(self._extra_observations)])
            end += len(self._extra_observations)
        if self.latent_source is not None:
            obs[end:] = self._latent
        if self._noise is not None:
            self._noise.corrupt(obs)
        if self.clip_observations:
            np.minimum(np.maximum(obs, self._obs_low, out=obs), self._obs_high, out=obs)  # Table 3.4 ranges
        return obs.copy()

    def _info(self, state: RobotState, *, fell: bool, reached_goal: bool, sim_error: bool) -> dict[str, Any]:
        x = float(state.position_m[0])
        return {
            "t_s": self._step * self.dt_s,
            "x_m": x,
            "y_m": float(state.position_m[1]),
            "z_m": float(state.position_m[2]),
            "terrain": terrain.kind_at(self.segments, x),
            "fell": bool(fell),
            "reached_goal": bool(reached_goal),
            "sim_error": bool(sim_error),
            "cpg_params": self.actions.cpg.params.copy() if self.uses_cpg else None,
            "cpg_phase_rad": self.actions.cpg.phase_rad if self.uses_cpg else None,
            "motor_targets": self._motor_targets.copy(),
            "motor_angles": state.motor_angles_rad.copy(),
            "energy_j": self._energy_j,  # counted in evaluation envs (the cost of transport), else 0
        }


__all__ = ["LocomotionEnv", "LatentSource", "MOTOR_NAMES"]
