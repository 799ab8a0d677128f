"""Sensor and motor-target noise, per-episode physics draws and actuation latency (pure numpy).

Extensions beyond the thesis (its §5.2 future work). Every one is off by default, and then
the env draws no random numbers for them, so the thesis setup stays bit-for-bit unchanged.
The parts that touch the simulator (payload, pushes, friction) are in ``gaitlab.sim.disturbances``.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from gaitlab.config import NoiseConfig, RandomizeConfig


class SensorNoise:
    """Gaussian noise and a drifting IMU bias on the robot part of the observation.

    Observation layout (Table 3.3): roll, pitch, w_x, w_y, then 8 motor angles. The bias is
    an Ornstein-Uhlenbeck process per IMU channel, stationary std ``imu_bias_std_rad`` (rad on
    angles, rad/s on rates), correlation time ``imu_bias_tau_s``, started from its stationary law.
    """

    def __init__(self, cfg: NoiseConfig, control_dt_s: float) -> None:
        self.cfg = cfg
        self._keep = math.exp(-control_dt_s / cfg.imu_bias_tau_s)
        self._fresh = math.sqrt(1.0 - self._keep ** 2) * cfg.imu_bias_std_rad
        self._std = np.array([cfg.imu_angle_std_rad] * 2 + [cfg.imu_rate_std_radps] * 2 + [cfg.joint_angle_std_rad] * 8)
        self.bias = np.zeros(4)
        self.rng = np.random.default_rng(0)

    def reset(self, rng: np.random.Generator) -> None:
        """Start an episode with its own stream of noise."""
        self.rng = rng
        self.bias = rng.normal(0.0, self.cfg.imu_bias_std_rad, 4) if self.cfg.imu_bias_std_rad > 0 else np.zeros(4)

    def corrupt(self, obs: np.ndarray) -> None:
        """Add this control step's noise to ``obs[0:12]`` in place."""
        if self.cfg.imu_bias_std_rad > 0:
            self.bias = self._keep * self.bias + self._fresh * self.rng.standard_normal(4)
            obs[0:4] += self.bias
        obs[0:12] += self._std * self.rng.standard_normal(12)


class MotorTargetNoise:
    """Gaussian white noise on the 8 motor targets, cut at ±``motor_target_clip_rad``."""

    def __init__(self, cfg: NoiseConfig) -> None:
        self.std = cfg.motor_target_std_rad
        self.clip = cfg.motor_target_clip_rad
        self.rng = np.random.default_rng(0)

    def reset(self, rng: np.random.Generator) -> None:
        """Start an episode with its own stream of noise."""
        self.rng = rng

    def __call__(self, targets: np.ndarray) -> None:
        """Add this step's noise to ``targets`` in place."""
        targets += np.clip(self.std * self.rng.standard_normal(targets.shape), -self.clip, self.clip)


def draw_randomization(cfg: RandomizeConfig, rng: np.random.Generator) -> dict[str, float]:
    """The episode's physics, drawn uniformly from each configured range (a fixed order)."""
    drawn: dict[str, float] = {}
    for key in ("friction", "base_mass_scale", "payload_kg", "motor_strength_scale", "position_gain"):
        span = getattr(cfg, key)
        if span is not None:
            drawn[key] = float(rng.uniform(span[0], span[1]))
    if cfg.payload_kg is not None:
        drawn["payload_x_m"], drawn["payload_y_m"] = (float(v) for v in rng.uniform(-cfg.payload_offset_m,
                                                                                    cfg.payload_offset_m, 2))
    if cfg.latency_steps is not None:
        drawn["latency_steps"] = int(rng.integers(cfg.latency_steps[0], cfg.latency_steps[1] + 1))
    return drawn


class ActuationDelay:
    """Motor targets reach the motors ``steps`` control steps late (0: at once)."""

    def __init__(self) -> None:
        self.steps = 0
        self._queue: deque[np.ndarray] = deque()

    def reset(self, steps: int, initial_targets: np.ndarray) -> None:
        self.steps = int(steps)
        self._queue = deque(initial_targets.copy() for _ in range(self.steps))

    def __call__(self, targets: np.ndarray) -> np.ndarray:
        """The targets to send now, given the ones just commanded."""
        if self.steps == 0:
            return targets
        self._queue.append(targets.copy())
        return self._queue.popleft()
