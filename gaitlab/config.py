"""Structured config schemas (validated by Hydra/OmegaConf) and config loading.

The YAML files under ``conf/`` are the single source of values; these dataclasses give
them types, reject unknown keys and check cross-field constraints in ``__post_init__``
(run by :func:`to_config`, i.e. ``OmegaConf.to_object``).
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf

from gaitlab.methods import METHOD_NAMES, METHODS

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"
ENV_NAMES = ("plain", "slope")
TASKS = ("train", "evaluate", "rollout", "bench", "collect", "vae", "video", "probe", "fork", "search")
PENALTIES = ("time", "distance")
ACTIVATIONS = ("tanh", "relu", "elu", "leaky_relu")
VEC_ENVS = ("dummy", "subproc")
ALGOS = ("ppo", "sac", "td3")
ACTION_MAPPINGS = ("clip", "affine")
RESIDUAL_MAPPINGS = ("code", "centred")
START_POSES = ("pattern", "stand")
EVAL_POLICIES = ("deterministic", "stochastic", "expected")
EVAL_MODELS = ("best", "final")  # or a checkpoint: its timesteps, e.g. "1867776"
EVAL_NORMALIZERS = ("own", "final")
EVAL_LATENTS = ("live", "reset_only", "mean")
EVAL_RESIDUALS = ("policy", "zero")
# Keys that change how a training run is executed (speed, logging), not what it learns from:
# a run may resume under other values, and analysis pools runs that differ in them. One of
# them moves the numbers all the same: train.update_threads reorders the update's float sums,
# so a run repeats bit for bit only with the same value (README, performance notes).
EXECUTION_ONLY_KEYS = (
    "train.progress_bar", "train.checkpoint_every", "train.worker_spin_ms", "train.update_threads", "train.save_best",
    "train.video_every", "train.video_seconds", "train.video_fps", "train.video_width_px", "train.video_height_px",
)


class ConfigError(ValueError):
    """A config value is wrong; the message names the key and how to fix it."""


def _require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(f"{key}: {message}")


def _check_range(key: str, pair: Sequence[float], low: float = -math.inf) -> None:
    _require(len(pair) == 2, key, f"expected [low, high], got {list(pair)}")
    _require(pair[0] < pair[1], key, f"low must be below high, got {list(pair)}")
    _require(pair[0] >= low, key, f"values must be >= {low}, got {list(pair)}")


@dataclass
class SimConfig:
    """PyBullet world settings (DESIGN §4.10, §5)."""

    frequency_hz: int = 500
    solver_iterations: int = 50
    self_collision: bool = True
    motor_max_force_nm: float = 30.0
    gravity_mps2: float = 9.81
    lores_meshes: bool = False
    # Abduction (coronal) joints: held at 0 by POSITION_CONTROL at motor_max_force_nm (DESIGN
    # §4.8), or, false, never commanded, as in the thesis code: PyBullet's default joint motor
    # (zero target velocity) is then all that holds them.
    hold_abduction: bool = True

    def __post_init__(self) -> None:
        _require(self.frequency_hz > 0, "sim.frequency_hz", "must be positive (thesis: 500)")
        _require(self.solver_iterations > 0, "sim.solver_iterations", "must be positive")
        _require(self.motor_max_force_nm > 0, "sim.motor_max_force_nm", "must be positive")


@dataclass
class ControlConfig:
    """Policy rate: ``action_repeat`` physics steps per action (1 = the thesis's 500 Hz policy).

    An extension beyond the thesis: the CPG and the physics stay at ``sim.frequency_hz``.
    """

    action_repeat: int = 1

    def __post_init__(self) -> None:
        _require(self.action_repeat >= 1, "control.action_repeat", f"must be >= 1, got {self.action_repeat}")


@dataclass
class TerrainConfig:
    """Slope path geometry (DESIGN §4.11); the plain env only uses ``lateral_friction``."""

    lateral_friction: Optional[float] = None
    start_pad_m: float = 2.0
    segment_lengths_m: list[float] = field(default_factory=lambda: [2.0, 3.0, 4.0])
    ramp_pitch_deg: list[float] = field(default_factory=lambda: [5.0, 10.0])
    path_width_m: float = 2.0
    path_length_m: float = 16.0
    thickness_m: float = 0.1
    # by_kind: ramps blue-grey, platforms light grey; uniform: one grey for every piece, as
    # the thesis code's path (its VAE never saw a colour cue). Retrain the VAE on images of
    # the same coloring (task=collect, task=vae) before training with vision on it.
    coloring: str = "by_kind"

    def __post_init__(self) -> None:
        _require(self.coloring in ("by_kind", "uniform"), "env.terrain.coloring",
                 f"choose by_kind or uniform, got {self.coloring!r}")
        if self.lateral_friction is not None:
            _require(self.lateral_friction > 0, "env.terrain.lateral_friction", "must be > 0 or null")
        _require(self.start_pad_m > 0, "env.terrain.start_pad_m", "must be positive")
        _require(
            len(self.segment_lengths_m) > 0 and min(self.segment_lengths_m) > 0,
            "env.terrain.segment_lengths_m",
            "needs at least one positive length",
        )
        _check_range("env.terrain.ramp_pitch_deg", self.ramp_pitch_deg, low=0.0)
        _require(self.ramp_pitch_deg[1] < 45.0, "env.terrain.ramp_pitch_deg", "must stay below 45 degrees")
        _require(self.path_width_m > 0, "env.terrain.path_width_m", "must be positive")
        _require(self.thickness_m > 0, "env.terrain.thickness_m", "must be positive")


@dataclass
class RewardConfig:
    """Eq 3.3 / Eq 4.1 terms (DESIGN §4.2, §4.3, §4.5)."""

    progress_weight: float = 10.0
    angular_weights: list[float] = field(default_factory=lambda: [1.0, 0.0, 1.0])  # the code's roll + yaw
    falling_pitch_rate_radps: float = 2.0
    penalty: str = "time"
    penalty_scale: float = 1000.0
    # Extensions (thesis §5.2), off by default: a cost per joule of mechanical work
    # (sum |tau * omega| dt over the 8 motors) and a cap on the velocity the progress term pays.
    energy_weight: float = 0.0
    v_max_mps: Optional[float] = None

    def __post_init__(self) -> None:
        _require(len(self.angular_weights) == 3, "env.reward.angular_weights", "expected [roll, pitch, yaw] weights")
        _require(
            self.penalty in PENALTIES,
            "env.reward.penalty",
            f"unknown penalty {self.penalty!r}; choose one of {PENALTIES} (time = Eq 3.3, distance = Eq 4.1)",
        )
        _require(self.falling_pitch_rate_radps > 0, "env.reward.falling_pitch_rate_radps", "must be positive")
        _require(self.penalty_scale >= 0, "env.reward.penalty_scale", "must be >= 0")
        _require(self.energy_weight >= 0, "env.reward.energy_weight", "must be >= 0 (0: no energy term)")
        if self.v_max_mps is not None:
            _require(self.v_max_mps > 0, "env.reward.v_max_mps", "must be positive or null (no cap)")


def _check_optional_range(key: str, pair: Optional[Sequence[float]], low: float = -math.inf) -> None:
    if pair is not None:
        _require(len(pair) == 2 and pair[0] <= pair[1], key, f"expected [low, high] with low <= high, got {list(pair)}")
        _require(pair[0] >= low, key, f"values must be >= {low}, got {list(pair)}")


@dataclass
class NoiseConfig:
    """Sensor and actuation noise (an extension, thesis §5.2; all 0 = off, the thesis).

    Gaussian white noise on the IMU readings (roll, pitch; rates) and the joint angles, plus
    a slowly drifting IMU bias (an Ornstein-Uhlenbeck process with stationary std
    ``imu_bias_std_rad`` on angles and rates alike and correlation time ``imu_bias_tau_s``).
    Only what the policy sees is noisy: rewards and terminations use the true state.
    ``motor_target_std_rad``: Gaussian white noise on each motor's position target at every
    physics step, cut at ``motor_target_clip_rad`` (default the ±0.1 rad of PPO+CPG+mod's
    residuals: what a residual policy's exploration adds to a CPG gait).
    """

    imu_angle_std_rad: float = 0.0
    imu_rate_std_radps: float = 0.0
    joint_angle_std_rad: float = 0.0
    imu_bias_std_rad: float = 0.0
    imu_bias_tau_s: float = 5.0
    motor_target_std_rad: float = 0.0
    motor_target_clip_rad: float = 0.1

    def __post_init__(self) -> None:
        for key in ("imu_angle_std_rad", "imu_rate_std_radps", "joint_angle_std_rad", "imu_bias_std_rad",
                    "motor_target_std_rad"):
            _require(getattr(self, key) >= 0, f"env.noise.{key}", "must be >= 0 (0 turns it off)")
        _require(self.imu_bias_tau_s > 0, "env.noise.imu_bias_tau_s", "must be positive (seconds)")
        _require(self.motor_target_clip_rad > 0, "env.noise.motor_target_clip_rad",
                 "must be positive (rad; 0.1 is PPO+CPG+mod's residual bound)")

    @property
    def active(self) -> bool:
        return self.sensor_active or self.motor_active

    @property
    def motor_active(self) -> bool:
        """Whether motor targets are noisy."""
        return self.motor_target_std_rad > 0

    @property
    def sensor_active(self) -> bool:
        """Whether the observation is noisy."""
        return any(getattr(self, k) > 0 for k in ("imu_angle_std_rad", "imu_rate_std_radps", "joint_angle_std_rad",
                                                    "imu_bias_std_rad"))


@dataclass
class RandomizeConfig:
    """Per-episode domain randomisation (an extension; every range null = off, the thesis).

    Each non-null ``[low, high]`` is drawn uniformly at reset from the episode's RNG:
    ground (and path) lateral friction; a multiplier of the base link's mass; a payload box
    of that mass fixed on the trunk at an offset uniform in +-``payload_offset_m`` (x, y);
    a multiplier of the motors' max force (``sim.motor_max_force_nm``); POSITION_CONTROL's
    position gain; an actuation latency in whole control steps; the slope's ramp pitch.
    """

    friction: Optional[list[float]] = None
    base_mass_scale: Optional[list[float]] = None
    payload_kg: Optional[list[float]] = None
    payload_offset_m: float = 0.1
    motor_strength_scale: Optional[list[float]] = None
    position_gain: Optional[list[float]] = None
    latency_steps: Optional[list[int]] = None
    ramp_pitch_deg: Optional[list[float]] = None

    def __post_init__(self) -> None:
        _check_optional_range("env.randomize.friction", self.friction, low=0.0)
        _check_optional_range("env.randomize.base_mass_scale", self.base_mass_scale, low=0.0)
        _check_optional_range("env.randomize.payload_kg", self.payload_kg, low=0.0)
        _require(self.payload_offset_m >= 0, "env.randomize.payload_offset_m", "must be >= 0")
        _check_optional_range("env.randomize.motor_strength_scale", self.motor_strength_scale, low=0.0)
        _check_optional_range("env.randomize.position_gain", self.position_gain, low=0.0)
        _check_optional_range("env.randomize.latency_steps", self.latency_steps, low=0)
        _check_optional_range("env.randomize.ramp_pitch_deg", self.ramp_pitch_deg, low=0.0)

    @property
    def active(self) -> bool:
        return any(getattr(self, k) is not None for k in ("friction", "base_mass_scale", "payload_kg",
                                                        "motor_strength_scale", "position_gain", "latency_steps",
                                                        "ramp_pitch_deg"))


@dataclass
class PushConfig:
    """A push during the episode (robustness evaluation; off when ``impulse_ns`` is 0).

    An impulse of ``impulse_ns`` N·s on the base, spread over ``duration_s``, at a time
    uniform in ``time_s``, horizontal at ``direction_deg`` from +x (null: uniform in 360°).
    """

    impulse_ns: float = 0.0
    duration_s: float = 0.1
    time_s: list[float] = field(default_factory=lambda: [2.0, 6.0])
    direction_deg: Optional[float] = 90.0

    def __post_init__(self) -> None:
        _require(self.impulse_ns >= 0, "env.push.impulse_ns", "must be >= 0 (0: no push)")
        _require(self.duration_s > 0, "env.push.duration_s", "must be positive")
        _check_optional_range("env.push.time_s", self.time_s, low=0.0)  # [t, t]: a fixed time

    @property
    def active(self) -> bool:
        return self.impulse_ns > 0


@dataclass
class EnvConfig:
    """One environment: plain floor or slope path (DESIGN §4.4, §4.6, §4.12)."""

    name: str = "plain"
    goal_m: float = 10.0
    time_limit_s: float = 10.0
    eval_time_limit_s: float = 40.0
    max_tilt_rad: float = 0.5
    max_backward_m: float = 0.5
    corridor_half_width_m: Optional[float] = None
    max_base_speed_mps: float = 20.0
    random_cpg_init: bool = True
    # Clip raw observations to Table 3.4 (gaitlab's first version). The thesis code does not:
    # VecNormalize's +-10 sigma clip is all that bounds them (DESIGN §4.12).
    clip_observations: bool = False
    # Report the training time limit as a termination (the thesis code's gym-era `done`, so PPO
    # does not bootstrap past it) instead of a gymnasium truncation. Evaluation is unaffected.
    time_limit_terminal: bool = False
    # Where an episode starts: `pattern` (gaitlab's first version: joints at the CPG's first
    # targets, base at 0.48 m) or `stand` (the thesis code's: hips 0, knees -0.7, base 0.47 m).
    start_pose: str = "pattern"
    # The frame of the angular rates in the observation, the angular penalty and the falling
    # flag: `body` (DESIGN §4.1) or `world` (the thesis code's getBaseVelocity rates; forward
    # is world x here, so world roll/pitch/yaw rates are about x/y/z).
    angular_rate_frame: str = "body"
    vision: bool = False
    latent_dim: int = 16
    latent_every_steps: int = 50
    terrain: TerrainConfig = field(default_factory=TerrainConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    camera: CameraConfig = field(default_factory=lambda: CameraConfig())  # vision (issue 4)
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    randomize: RandomizeConfig = field(default_factory=RandomizeConfig)
    push: PushConfig = field(default_factory=PushConfig)

    def __post_init__(self) -> None:
        _require(self.name in ENV_NAMES, "env.name", f"unknown env {self.name!r}; choose one of {ENV_NAMES}")
        _require(self.goal_m > 0, "env.goal_m", "must be positive (thesis: 10 m)")
        _require(self.time_limit_s > 0, "env.time_limit_s", f"must be positive, got {self.time_limit_s}")
        _require(self.eval_time_limit_s > 0, "env.eval_time_limit_s", f"must be positive, got {self.eval_time_limit_s}")
        _require(0 < self.max_tilt_rad < math.pi, "env.max_tilt_rad", "must be in (0, pi)")
        _require(self.max_backward_m > 0, "env.max_backward_m", "must be positive")
        if self.corridor_half_width_m is not None:
            _require(self.corridor_half_width_m > 0, "env.corridor_half_width_m", "must be positive or null")
        _require(self.latent_dim > 0, "env.latent_dim", "must be positive (thesis: 16)")
        _require(self.start_pose in START_POSES, "env.start_pose",
                 f"unknown {self.start_pose!r}; choose one of {START_POSES}")
        _require(self.latent_every_steps > 0, "env.latent_every_steps", "must be positive (thesis: 50)")
        _require(self.angular_rate_frame in ("body", "world"), "env.angular_rate_frame",
                 f"unknown {self.angular_rate_frame!r}; choose body or world")


@dataclass
class MethodConfig:
    """Action model of Table 4.1 (DESIGN §4.9)."""

    name: str = "cpg"
    residual_rad: float = 0.1
    # DESIGN §4.9: clip = the thesis code's (action = parameter, Box with Table 3.5 bounds);
    # affine = [-1, 1] rescaled onto the ranges (gaitlab's first version).
    action_mapping: str = "clip"
    # cpg_mod residuals: code = a in [0, 1] -> r(2a - 1); centred = a in [-1, 1] -> r a.
    residual_mapping: str = "code"
    hip_range_rad: list[float] = field(default_factory=lambda: [-1.0, 1.0])
    knee_range_rad: list[float] = field(default_factory=lambda: [-1.7, 0.3])

    def __post_init__(self) -> None:
        _require(
            self.name in METHOD_NAMES,
            "method.name",
            f"unknown method {self.name!r}; choose one of {METHOD_NAMES} (conf/method/, e.g. method=cpg_mod)",
        )
        _require(self.residual_rad >= 0, "method.residual_rad", "must be >= 0 (thesis: 0.1)")
        _require(
            self.action_mapping in ACTION_MAPPINGS,
            "method.action_mapping",
            f"unknown mapping {self.action_mapping!r}; choose one of {ACTION_MAPPINGS} (DESIGN §4.9)",
        )
        _require(
            self.residual_mapping in RESIDUAL_MAPPINGS,
            "method.residual_mapping",
            f"unknown mapping {self.residual_mapping!r}; choose one of {RESIDUAL_MAPPINGS}",
        )
        _check_range("method.hip_range_rad", self.hip_range_rad)
        _check_range("method.knee_range_rad", self.knee_range_rad)


# gaitlab.cpg.CODE_PHASE_OFFSETS_RAD (config.py imports nothing of gaitlab's, so it is repeated).
CODE_PHASE_OFFSETS_RAD = (0.0, 3 * math.pi / 2, math.pi, math.pi / 2)
# The thesis code's start gait (DESIGN §4.9): f, A_h, A_st, A_sw, d uniform; o_h = 0, o_k = 0.7.
CODE_INIT_RANGES = ((1.5, 5.0), (0.1, 0.5), (0.01, 0.2), (0.3, 0.7), (0.3, 0.7), (0.0, 0.0), (0.7, 0.7))


@dataclass
class CPGParamsConfig:
    """A full set of the seven CPG parameters (Eqs 3.4-3.10), thesis convention.

    The defaults are the open-loop gait of ``task=rollout``: chosen from a grid of 72 gaits
    over f, A_h, A_sw, d with the thesis code's phase order as one that walks 10 m in 9.0 s on
    the plain floor, upright and straight (0.12 m drift). With gaitlab's first (leading) phase
    order f = 3.5, d = 0.6 walked 10 m in 9.9 s; under the code's order that gait falls at 1.7 s.
    """

    f: float = 4.0
    A_h: float = 0.2
    A_st: float = 0.05
    A_sw: float = 0.3
    d: float = 0.75
    o_h: float = 0.0
    o_k: float = 0.7


@dataclass
class CPGConfig:
    """CPG settings: Eq 3.2 gain, frequency range, phase offsets, pattern-to-motor signs."""

    gamma: float = 10.0
    freq_range: list[float] = field(default_factory=lambda: [1.5, 4.0])
    # The duty factor's action range: Table 3.5's [0.5, 0.95]; the thesis code's slope PPO+CPG
    # env (environments/cpg_slope.py) used [0.05, 0.95], and its slope gaits walked at d ~ 0.3.
    duty_range: list[float] = field(default_factory=lambda: [0.5, 0.95])
    # FL, BR, FR, BL. Default: the thesis code's order (each leg lags the previous by 90 deg,
    # DESIGN §4.7); [0, pi/2, pi, 3pi/2] is gaitlab's first (leading) order.
    phase_offsets_rad: list[float] = field(default_factory=lambda: list(CODE_PHASE_OFFSETS_RAD))
    # Start gait at reset: [low, high] per parameter (f, A_h, A_st, A_sw, d, o_h, o_k), drawn
    # uniformly; the default is the thesis code's. null draws uniformly over Table 3.5.
    # typed Any inside: OmegaConf's nested float lists reject ints such as [0, 0]
    init_ranges: Optional[list[Any]] = field(default_factory=lambda: [list(r) for r in CODE_INIT_RANGES])
    knee_phase_shift_rad: float = 0.0
    hip_direction: float = -1.0
    knee_direction: float = -1.0
    rollout_params: CPGParamsConfig = field(default_factory=CPGParamsConfig)

    def __post_init__(self) -> None:
        _require(self.gamma > 0, "cpg.gamma", f"must be positive (thesis: 10.0), got {self.gamma}")
        _check_range("cpg.freq_range", self.freq_range, low=0.0)
        _check_range("cpg.duty_range", self.duty_range, low=0.0)
        _require(0.0 < self.duty_range[0] and self.duty_range[1] < 1.0, "cpg.duty_range",
                 f"duty factors must lie in (0, 1) (Table 3.5: [0.5, 0.95]), got {self.duty_range}")
        _require(len(self.phase_offsets_rad) == 4, "cpg.phase_offsets_rad", "expected 4 offsets (FL, BR, FR, BL)")
        if self.init_ranges is not None:
            _require(len(self.init_ranges) == 7, "cpg.init_ranges", "expected 7 [low, high] pairs (f, A_h, A_st, A_sw, d, o_h, o_k)")
            for name, pair in zip(("f", "A_h", "A_st", "A_sw", "d", "o_h", "o_k"), self.init_ranges):
                numeric = isinstance(pair, (list, tuple)) and len(pair) == 2 and all(
                    isinstance(v, (int, float)) and not isinstance(v, bool) for v in pair)
                _require(numeric and pair[0] <= pair[1], "cpg.init_ranges",
                         f"{name}: need [low, high] numbers with low <= high, got {pair}")
            self.init_ranges = [[float(lo), float(hi)] for lo, hi in self.init_ranges]
            _require(self.init_ranges[0][0] >= 0, "cpg.init_ranges", "f: frequencies must be >= 0 Hz")
            _require(0 < self.init_ranges[4][0] and self.init_ranges[4][1] < 1, "cpg.init_ranges", "d: duty factors must lie in (0, 1)")
        _require(self.hip_direction in (-1.0, 1.0), "cpg.hip_direction", "must be -1 or 1")
        _require(self.knee_direction in (-1.0, 1.0), "cpg.knee_direction", "must be -1 or 1")


@dataclass
class RolloutConfig:
    """``task=rollout``: one open-loop episode with the CPG held at ``cpg.rollout_params``."""

    time_limit_s: Optional[float] = None

    def __post_init__(self) -> None:
        if self.time_limit_s is not None:
            _require(self.time_limit_s > 0, "rollout.time_limit_s", "must be positive or null")


@dataclass
class BenchConfig:
    """``task=bench``: env steps per measurement; PPO training rows as 'n_envs/vec_env/n_workers'."""

    steps: int = 3000
    repeats: int = 3
    train_timesteps: int = 32768
    train_settings: list[str] = field(default_factory=lambda: ["1/dummy/1", "8/dummy/1", "8/subproc/2", "16/subproc/2", "32/subproc/2"])
    # off-policy learners measured at the default env setting (learning_starts counts in the budget)
    algos: list[str] = field(default_factory=lambda: ["ppo", "sac", "td3"])

    def __post_init__(self) -> None:
        _require(self.steps > 0, "bench.steps", "must be positive")
        _require(self.repeats > 0, "bench.repeats", "must be positive")
        _require(self.train_timesteps >= 0, "bench.train_timesteps", "must be >= 0 (0 skips the training rows)")
        for algo in self.algos:
            _require(algo in ALGOS, "bench.algos", f"unknown algorithm {algo!r}; choose from {ALGOS}")


@dataclass
class PPOConfig:
    """PPO hyperparameters of Tables 4.2 / 4.4 / 4.6 (the tables' ``gamma`` is ``cpg.gamma``).

    ``n_steps`` is the rollout size per update summed over all envs (DESIGN §4.13); keys the
    tables do not give keep stable-baselines3's defaults.
    """

    name: str = "plain"
    n_steps: int = 16384
    batch_size: int = 2048
    learning_rate: float = 0.0003
    total_timesteps: int = 10_000_000
    activation_fn: str = "tanh"
    actor_arch: list[int] = field(default_factory=lambda: [200, 200])
    critic_arch: list[int] = field(default_factory=lambda: [200, 200])
    n_epochs: int = 10
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_range: float = 0.2
    ent_coef: float = 0.0
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    log_std_init: float = 0.0
    # Beyond the thesis (cpg_mod only): the 8 residual entries of a fresh policy start at the action
    # that commands no residual (the action head's bias), with this std instead of
    # exp(log_std_init). null: as SB3 and the thesis's code start them (mean 0, std 1; under the
    # code's residual mapping that is -0.1 rad on every motor at the mean).
    residual_std_init: Optional[float] = None

    def __post_init__(self) -> None:
        _require(self.n_steps > 0, "ppo.n_steps", f"must be positive, got {self.n_steps}")
        _require(self.residual_std_init is None or self.residual_std_init > 0, "ppo.residual_std_init",
                 "must be positive or null (SB3's start)")
        _require(self.batch_size > 1, "ppo.batch_size", f"must be > 1, got {self.batch_size}")
        _require(
            self.batch_size <= self.n_steps,
            "ppo.batch_size",
            f"({self.batch_size}) is larger than the rollout ppo.n_steps ({self.n_steps}); lower it",
        )
        _require(self.learning_rate > 0, "ppo.learning_rate", f"must be positive, got {self.learning_rate}")
        _require(self.total_timesteps > 0, "ppo.total_timesteps", "must be positive")
        _require(
            self.activation_fn in ACTIVATIONS,
            "ppo.activation_fn",
            f"unknown activation {self.activation_fn!r}; choose one of {ACTIVATIONS}",
        )
        for key in ("actor_arch", "critic_arch"):
            arch = getattr(self, key)
            _require(len(arch) > 0 and min(arch) > 0, f"ppo.{key}", f"needs positive layer sizes, got {arch}")
        _require(self.n_epochs > 0, "ppo.n_epochs", "must be positive")
        _require(0 < self.gamma <= 1, "ppo.gamma", "the discount factor must be in (0, 1]")


@dataclass
class AlgoConfig:
    """The learning algorithm (``algo=ppo|sac|td3``, conf/algo/). PPO takes its
    hyperparameters from the ``ppo`` group (Tables 4.2/4.4/4.6); SAC and TD3 (an extension,
    thesis §4.2) from the off-policy keys below, whose sources conf/algo/*.yaml give.

    ``train_freq`` counts vector-env steps (each is ``train.n_envs`` transitions) and
    ``gradient_steps`` updates per training phase (-1: one per ``transitions_per_gradient_step``
    transitions collected, so the update-to-data ratio holds at any env count);
    ``gamma`` is the discount. ``dir_suffix`` follows the method in run directory names
    (``plain-cpg_mod-sac/seed=0``), so a sweep over algorithms keeps each run apart; PPO's
    is empty, the thesis's layout.
    """

    name: str = "ppo"
    dir_suffix: str = ""
    learning_rate: float = 7.3e-4
    buffer_size: int = 300_000
    batch_size: int = 256
    learning_starts: int = 10_000
    tau: float = 0.02
    gamma: float = 0.99
    train_freq: int = 8
    gradient_steps: int = 64
    transitions_per_gradient_step: int = 1
    net_arch: list[int] = field(default_factory=lambda: [400, 300])
    ent_coef: str = "auto"
    use_sde: bool = True
    log_std_init: float = -3.0
    action_noise_std: float = 0.1
    policy_delay: int = 2
    target_policy_noise: float = 0.2
    target_noise_clip: float = 0.5

    def __post_init__(self) -> None:
        _require(self.name in ALGOS, "algo.name", f"unknown algorithm {self.name!r}; choose one of {ALGOS} (algo=ppo|sac|td3)")
        _require(bool(re.fullmatch(r"[A-Za-z0-9_.-]*", self.dir_suffix)), "algo.dir_suffix",
                 f"must be a plain name part (letters, digits, _ . -), got {self.dir_suffix!r}")
        _require(self.learning_rate > 0, "algo.learning_rate", "must be positive")
        _require(self.buffer_size > 0, "algo.buffer_size", "must be positive")
        _require(0 < self.batch_size <= self.buffer_size, "algo.batch_size", "must be in (0, algo.buffer_size]")
        _require(self.learning_starts >= 0, "algo.learning_starts", "must be >= 0")
        _require(0 < self.tau <= 1, "algo.tau", "must be in (0, 1]")
        _require(0 < self.gamma <= 1, "algo.gamma", "the discount factor must be in (0, 1]")
        _require(self.train_freq > 0, "algo.train_freq", "must be positive (vector-env steps)")
        _require(self.gradient_steps != 0 and self.gradient_steps >= -1, "algo.gradient_steps",
                 "must be positive, or -1 (one per algo.transitions_per_gradient_step transitions collected)")
        _require(self.transitions_per_gradient_step > 0, "algo.transitions_per_gradient_step",
                 "must be positive (1: SB3's gradient_steps=-1, one update per transition)")
        _require(len(self.net_arch) > 0 and min(self.net_arch) > 0, "algo.net_arch", "needs positive layer sizes")
        _require(self.ent_coef == "auto" or self.ent_coef.replace(".", "", 1).isdigit() or self.ent_coef.startswith("auto_"),
                 "algo.ent_coef", f"must be auto, auto_<init> or a number, got {self.ent_coef!r}")
        _require(self.action_noise_std >= 0, "algo.action_noise_std", "must be >= 0")
        _require(self.policy_delay > 0, "algo.policy_delay", "must be positive")

    @property
    def off_policy(self) -> bool:
        return self.name != "ppo"


@dataclass
class TrainConfig:
    """How a run is executed: budget, vectorisation, checkpoints."""

    total_timesteps: Optional[int] = None
    n_envs: int = 8
    vec_env: str = "subproc"
    n_workers: int = 2
    checkpoint_every: int = 200_000
    normalize_obs: bool = True
    normalize_reward: bool = True
    progress_bar: bool = True
    torch_threads: int = 1
    update_threads: int = 2
    worker_spin_ms: float = 5.0
    # Keep best_model.zip + best_vecnormalize.pkl whenever SB3's mean reward of the last 100
    # training episodes, checked once per rollout, beats the best so far (the thesis code's).
    save_best: bool = True
    # Training clips: every video_every timesteps (null: off), at the next rollout boundary, a
    # deterministic rollout of the current policy, video_seconds long at most, rendered with the
    # video.* chase camera and overlay at this small size to train/clips/step_<timesteps>.gif
    # and to tensorboard (image rollout/clip). They do not change training.
    video_every: Optional[int] = None
    video_seconds: float = 5.0
    video_fps: int = 15
    video_width_px: int = 320
    video_height_px: int = 180

    def __post_init__(self) -> None:
        if self.total_timesteps is not None:
            _require(
                self.total_timesteps > 0,
                "train.total_timesteps",
                f"must be positive, got {self.total_timesteps} (null uses ppo.total_timesteps)",
            )
        _require(self.n_envs > 0, "train.n_envs", f"must be positive, got {self.n_envs}")
        _require(self.vec_env in VEC_ENVS, "train.vec_env", f"unknown {self.vec_env!r}; choose one of {VEC_ENVS}")
        _require(self.n_workers > 0, "train.n_workers", "must be positive")
        _require(self.checkpoint_every > 0, "train.checkpoint_every", "must be positive (timesteps)")
        _require(self.torch_threads > 0, "train.torch_threads", "must be positive")
        _require(self.update_threads > 0, "train.update_threads", "must be positive")
        _require(self.worker_spin_ms >= 0, "train.worker_spin_ms", "must be >= 0 (0: workers block at once)")
        if self.video_every is not None:
            _require(self.video_every > 0, "train.video_every",
                     f"must be positive (timesteps between training clips) or null (no clips), got {self.video_every}")
        _require(self.video_seconds > 0, "train.video_seconds", f"must be positive (clip length), got {self.video_seconds}")
        _require(0 < self.video_fps <= 120, "train.video_fps", f"must be in (0, 120], got {self.video_fps}")
        for key, size in (("train.video_width_px", self.video_width_px), ("train.video_height_px", self.video_height_px)):
            _require(size >= 64 and size % 2 == 0, key, f"must be even and at least 64 (as video.*), got {size}")


@dataclass
class EvalConfig:
    """The post-training evaluation (thesis: 50 trials); seeds disjoint from training."""

    episodes: int = 50
    deterministic: bool = True
    # More evaluations after the main one (eval/), each in eval_<policy>/: deterministic,
    # stochastic, or expected (the mean of the clipped Gaussian action, E[clip(mu + sigma eps)]).
    extra_policies: list[str] = field(default_factory=lambda: ["stochastic", "expected"])
    # Which policy to evaluate: best (the thesis code's best training reward), final, or the
    # checkpoint taken at that many timesteps (checkpoints/model_<N>_steps.zip), e.g. 1867776.
    model: str = "best"
    # The VecNormalize statistics the policy is evaluated with: own (those saved with it) or
    # final (the run's last, vecnormalize.pkl): the thesis code's runs before its commit d6d5d8d
    # kept the best policy but saved the statistics only at the end of training (RESULTS.md §3).
    normalizer: str = "own"
    seed_base: int = 1_000_000
    time_limit_s: Optional[float] = None
    # Run the trials without the run's env.corridor_half_width_m: a trial then ends only by a
    # fall, the goal or the time limit, as the thesis's tables count success (reaching 10 m).
    # The code's cpg_mod env ends episodes 0.5 m sideways (ablation corridor_code/code_env_mod).
    ignore_corridor: bool = False
    n_workers: int = 2
    # Robustness evaluation: an active eval.noise / eval.randomize / eval.push replaces the run's
    # env.* for the trials (e.g. eval.noise.imu_angle_std_rad=0.05); an inactive one keeps the
    # run's, unless inherit_perturbations=false (then the trials run exactly as eval.* says).
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    randomize: RandomizeConfig = field(default_factory=RandomizeConfig)
    push: PushConfig = field(default_factory=PushConfig)
    inherit_perturbations: bool = True
    # task=evaluate: keep this evaluation as <run_dir>/robustness/<tag>/ (eval*/, evaluation.json
    # with the perturbations used), where analysis/make_tables.py's robustness table reads it
    tag: Optional[str] = None
    # task=evaluate: write eval*/ and evaluation.json here instead of into the run directory
    # (the shipped policies of conf/policy/ do, so committed runs stay untouched)
    out_dir: Optional[str] = None
    # What a vision policy's latent is during the trials (beyond the thesis: does the policy use
    # what it sees?): live (refreshed every env.latent_every_steps, as trained), reset_only (the
    # first image's latent held for the whole trial) or mean (VecNormalize's running mean of the
    # training latents, i.e. the normalised latent set to 0: no image information at all)
    latent: str = "live"
    # PPO+CPG+mod's residuals during the trials: policy (as trained) or zero (the CPG part of the
    # policy's action alone; asks whether the residuals help or break the gait)
    residuals: str = "policy"

    def __post_init__(self) -> None:
        _require(self.episodes > 0, "eval.episodes", f"must be positive, got {self.episodes}")
        _require(self.residuals in EVAL_RESIDUALS, "eval.residuals",
                 f"unknown residuals {self.residuals!r}; choose from {EVAL_RESIDUALS}")
        _require(self.seed_base >= 0, "eval.seed_base", "must be >= 0")
        for policy in self.extra_policies:
            _require(policy in EVAL_POLICIES, "eval.extra_policies", f"unknown policy {policy!r}; choose from {EVAL_POLICIES}")
        _require(self.model in EVAL_MODELS or self.model.isdigit(), "eval.model",
                 f"unknown model {self.model!r}; choose best, final or a checkpoint's timesteps (e.g. 1867776)")
        _require(self.normalizer in EVAL_NORMALIZERS, "eval.normalizer",
                 f"unknown normalizer {self.normalizer!r}; choose from {EVAL_NORMALIZERS}")
        _require(self.n_workers > 0, "eval.n_workers", "must be positive (trials run in that many processes)")
        _require(self.latent in EVAL_LATENTS, "eval.latent", f"unknown latent {self.latent!r}; choose from {EVAL_LATENTS}")
        if self.tag is not None:
            _require(bool(re.fullmatch(r"[A-Za-z0-9_.-]+", self.tag)), "eval.tag",
                     f"must be a plain name (letters, digits, _ . -), got {self.tag!r}")
        if self.time_limit_s is not None:
            _require(self.time_limit_s > 0, "eval.time_limit_s", "must be positive or null (env.eval_time_limit_s)")


VIDEO_FORMATS = ("mp4", "gif")


@dataclass
class VideoConfig:
    """``task=video``: one evaluation trial of a finished run, rendered headless to MP4 or GIF.

    The trial is the evaluation's own (seed ``eval.seed_base + trial``, same policy and
    model), so the video shows row ``trial`` of that policy's trials.csv. The chase camera
    looks at the base from behind and to its right (``yaw_deg`` off the +x goal direction,
    ``pitch_deg`` above the horizon); ``null`` ``out`` writes ``<run_dir>/video/``.
    """

    trial: int = 0
    format: str = "mp4"
    fps: int = 30
    width_px: int = 640
    height_px: int = 360
    policy: str = "deterministic"
    out: Optional[str] = None
    max_seconds: Optional[float] = None
    distance_m: float = 1.8
    yaw_deg: float = 40.0
    pitch_deg: float = 20.0
    fov_deg: float = 60.0
    overlay: bool = True
    progress_bar: bool = True

    def __post_init__(self) -> None:
        _require(self.trial >= 0, "video.trial", "must be >= 0 (the evaluation's trial index)")
        _require(self.format in VIDEO_FORMATS, "video.format", f"unknown format {self.format!r}; choose mp4 or gif")
        _require(0 < self.fps <= 120, "video.fps", "must be in (0, 120]")
        _require(self.width_px >= 64 and self.height_px >= 64, "video.width_px", "frames must be at least 64x64")
        _require(self.width_px % 2 == 0 and self.height_px % 2 == 0, "video.width_px",
                 "width and height must be even (H.264's 4:2:0 chroma)")
        _require(self.policy in EVAL_POLICIES, "video.policy", f"unknown policy {self.policy!r}; choose from {EVAL_POLICIES}")
        if self.max_seconds is not None:
            _require(self.max_seconds > 0, "video.max_seconds", "must be positive or null (the evaluation time limit)")
        _require(self.distance_m > 0, "video.distance_m", "must be positive")
        _require(0 < self.fov_deg < 180, "video.fov_deg", "must be in (0, 180)")


@dataclass
class CameraConfig:
    """Head camera of DESIGN §4.12 (``env.camera``): mount, lens, image size."""

    width_px: int = 128
    height_px: int = 128
    fov_deg: float = 90.0
    near_m: float = 0.1
    far_m: float = 30.0
    forward_offset_m: float = 0.2
    up_offset_m: float = 0.0

    def __post_init__(self) -> None:
        _require(self.width_px > 0 and self.height_px > 0, "env.camera.width_px", "image sizes must be positive (thesis: 128)")
        _require(0.0 < self.fov_deg < 180.0, "env.camera.fov_deg", "must be in (0, 180) degrees (thesis code: 90)")
        _require(0.0 < self.near_m < self.far_m, "env.camera.near_m", "need 0 < near_m < far_m")


@dataclass
class ForkConfig:
    """``task=fork``: the finished run to copy into ``run_dir``, and why (kept in meta.json).
    ``adopt``: the copy takes this command's config instead (refused unless it trains exactly as
    the source did), without the source's evaluations, for ``task=evaluate`` to redo with its own."""

    source: Optional[str] = None
    why: str = ""
    adopt: bool = False


@dataclass
class CollectConfig:
    """``task=collect``: VAE images from camera poses sampled along seeded slope paths."""

    mode: str = "auto"
    images: int = 512
    images_per_path: int = 16
    out_dir: str = "data/vae_images"
    x_range_m: list[float] = field(default_factory=lambda: [-0.5, 10.5])
    lateral_m: float = 0.9
    base_height_m: list[float] = field(default_factory=lambda: [0.40, 0.50])
    yaw_deg: float = 25.0
    pitch_jitter_deg: float = 4.0
    roll_jitter_deg: float = 4.0
    lookahead_m: float = 1.0
    progress_bar: bool = True

    def __post_init__(self) -> None:
        _require(self.mode in ("auto", "gui"), "collect.mode", f"unknown mode {self.mode!r}; choose auto or gui")
        _require(self.images > 0, "collect.images", "must be positive (thesis: 512)")
        _require(self.images_per_path > 0, "collect.images_per_path", "must be positive")
        _check_range("collect.x_range_m", self.x_range_m)
        _require(self.lateral_m >= 0, "collect.lateral_m", "must be >= 0")
        _check_range("collect.base_height_m", self.base_height_m, low=0.0)
        for key in ("yaw_deg", "pitch_jitter_deg", "roll_jitter_deg"):
            _require(0 <= getattr(self, key) < 90, f"collect.{key}", "must be in [0, 90) degrees")


VAE_ACTIVATIONS = ("tanh", "sigmoid")


@dataclass
class VAEConfig:
    """The Table 3.1 VAE: training (``task=vae``, Table 3.2) and the env's frozen encoder."""

    name: str = "default"
    checkpoint: str = "models/vae/encoder.pt"
    data_dir: str = "data/vae_images"
    out_dir: str = "outputs/vae"
    export_dir: Optional[str] = None
    latent_dim: int = 16
    output_activation: str = "tanh"
    leaky_relu_slope: float = 0.01
    train_images: int = 448
    val_images: int = 64
    hflip_p: float = 0.5
    vflip_p: float = 0.5
    lr: float = 0.005
    batch_size: int = 16
    kld_weight: float = 0.00025
    epochs: int = 300
    grid_images: int = 8
    seed_offset: int = 0
    torch_threads: int = 1
    progress_bar: bool = True

    def __post_init__(self) -> None:
        _require(self.latent_dim > 0, "vae.latent_dim", "must be positive (thesis: 16)")
        _require(
            self.output_activation in VAE_ACTIVATIONS,
            "vae.output_activation",
            f"unknown activation {self.output_activation!r}; choose one of {VAE_ACTIVATIONS}",
        )
        _require(self.leaky_relu_slope >= 0, "vae.leaky_relu_slope", "must be >= 0")
        _require(self.train_images > 0, "vae.train_images", "must be positive (thesis: 448)")
        _require(self.val_images > 0, "vae.val_images", "must be positive (thesis: 64)")
        for key in ("hflip_p", "vflip_p"):
            _require(0.0 <= getattr(self, key) <= 1.0, f"vae.{key}", "is a probability in [0, 1]")
        _require(self.lr > 0, "vae.lr", f"must be positive (thesis: 0.005), got {self.lr}")
        _require(self.batch_size > 0, "vae.batch_size", "must be positive (thesis: 16)")
        _require(self.kld_weight >= 0, "vae.kld_weight", "must be >= 0 (thesis: 0.00025)")
        _require(self.epochs > 0, "vae.epochs", "must be positive (thesis: 300)")
        _require(self.grid_images > 0, "vae.grid_images", "must be positive")
        _require(self.seed_offset >= 0, "vae.seed_offset", "must be >= 0")
        _require(self.torch_threads > 0, "vae.torch_threads", "must be positive (1 on this machine)")


@dataclass
class SearchConfig:
    """``task=search``: one hyperparameter-search trial scored over several seeds (conf/hparams_search/).

    Each seed of ``seeds`` trains ``physics_steps`` physics steps (500 Hz; the policy makes
    ``physics_steps / control.action_repeat`` decisions) and is evaluated on ``episodes`` trials
    with the deterministic policy; the trial's score is the ``quantile`` over seeds of their mean
    final x. ``study_name`` and ``storage`` name the Optuna study the trial belongs to, for pruning
    after each seed (null: no pruning).
    """

    seeds: list[int] = field(default_factory=lambda: [1000, 1001, 1002])
    physics_steps: int = 500_000
    episodes: int = 10
    quantile: float = 0.25
    study_name: Optional[str] = None
    storage: Optional[str] = None

    def __post_init__(self) -> None:
        _require(len(self.seeds) > 0, "search.seeds", "needs at least one seed")
        _require(len(set(self.seeds)) == len(self.seeds), "search.seeds", f"repeats a seed: {self.seeds}")
        _require(self.physics_steps > 0, "search.physics_steps", "must be positive")
        _require(self.episodes > 0, "search.episodes", "must be positive")
        _require(0.0 <= self.quantile <= 1.0, "search.quantile", f"must be in [0, 1], got {self.quantile}")


@dataclass
class Config:
    """The whole gaitlab config tree."""

    task: str = "train"
    seed: int = 0
    env: EnvConfig = field(default_factory=EnvConfig)
    method: MethodConfig = field(default_factory=MethodConfig)
    cpg: CPGConfig = field(default_factory=CPGConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    control: ControlConfig = field(default_factory=ControlConfig)
    ppo: PPOConfig = field(default_factory=PPOConfig)
    algo: AlgoConfig = field(default_factory=AlgoConfig)
    train: TrainConfig = field(default_factory=TrainConfig)
    eval: EvalConfig = field(default_factory=EvalConfig)
    rollout: RolloutConfig = field(default_factory=RolloutConfig)
    bench: BenchConfig = field(default_factory=BenchConfig)
    fork: ForkConfig = field(default_factory=ForkConfig)
    video: VideoConfig = field(default_factory=VideoConfig)
    experiment_name: str = "default"
    variant: str = "default"  # an ablation row's name (conf/ablation/); bookkeeping only
    run_dir: Optional[str] = None
    overwrite: bool = False
    # vision (issue 4)
    collect: CollectConfig = field(default_factory=CollectConfig)
    vae: VAEConfig = field(default_factory=VAEConfig)
    search: SearchConfig = field(default_factory=SearchConfig)

    def __post_init__(self) -> None:
        _require(self.task in TASKS, "task", f"unknown task {self.task!r}; choose one of {TASKS}")
        _require(self.seed >= 0, "seed", "must be a non-negative integer")
        rollout = self.ppo.n_steps
        _require(
            self.algo.off_policy or rollout % self.train.n_envs == 0,
            "train.n_envs",
            f"must divide the rollout ppo.n_steps={rollout} (each env collects n_steps/n_envs)",
        )
        _require(
            self.train.vec_env != "subproc" or self.train.n_envs % self.train.n_workers == 0,
            "train.n_workers",
            f"must divide train.n_envs={self.train.n_envs} (each worker process runs n_envs/n_workers envs)",
        )
        _require(
            self.ppo.residual_std_init is None or (METHODS[self.method.name].has_residuals and not self.algo.off_policy),
            "ppo.residual_std_init",
            f"only PPO with method=cpg_mod has residuals to start (method={self.method.name}, algo={self.algo.name}); "
            "set it to null",
        )
        _require(
            self.cpg.gamma <= self.sim.frequency_hz,
            "cpg.gamma",
            f"must be <= sim.frequency_hz ({self.sim.frequency_hz}): gamma*dt > 1 overshoots (Eq 3.2)",
        )


# Keys added after runs had been saved, whose default now differs from how those runs behaved:
# a saved config.yaml without one of them gets the value it ran with (issue 10's switches).
LEGACY_VALUES: dict[str, Any] = {
    "method.action_mapping": "affine",
    "method.residual_mapping": "centred",
    "cpg.init_ranges": None,
    "env.clip_observations": True,
}


def complete_saved_config(saved: dict[str, Any]) -> dict[str, Any]:
    """A run's saved config with every key the current schema has: :data:`LEGACY_VALUES` for
    keys that predate it, the schema defaults (which keep the old behaviour) for the rest."""
    saved = OmegaConf.to_container(OmegaConf.create(saved), resolve=False) if not isinstance(saved, dict) else saved
    patched = {**saved}
    for dotted, value in LEGACY_VALUES.items():
        node = patched
        parts = dotted.split(".")
        for part in parts[:-1]:
            child = node.get(part)
            if not isinstance(child, dict):
                break
            node[part] = child = dict(child)
            node = child
        else:
            node.setdefault(parts[-1], value)
    merged = OmegaConf.merge(OmegaConf.structured(Config), OmegaConf.create(patched))
    return OmegaConf.to_container(merged, resolve=True)  # type: ignore[return-value]


def digest(text: str) -> str:
    """A short stable name for ``text`` (``${digest:...}`` in conf/: a search trial's folder)."""
    return hashlib.sha1(str(text).encode()).hexdigest()[:10]


OmegaConf.register_new_resolver("digest", digest, replace=True)  # at import: joblib workers resolve it too


def register_configs() -> None:
    """Register the schema so that ``conf/config.yaml`` can extend it."""
    ConfigStore.instance().store(name="gaitlab_schema", node=Config)


def to_config(cfg: DictConfig | Config) -> Config:
    """Turn a composed DictConfig into a validated :class:`Config` (runs ``__post_init__``)."""
    if isinstance(cfg, Config):
        return cfg
    obj = OmegaConf.to_object(cfg)
    assert isinstance(obj, Config)
    return obj


def load_config(overrides: Sequence[str] = ()) -> Config:
    """Compose ``conf/`` with Hydra-style overrides (e.g. ``["env=slope", "method=cpg_mod"]``)."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    register_configs()
    if GlobalHydra.instance().is_initialized():
        return to_config(compose(config_name="config", overrides=list(overrides)))
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return to_config(compose(config_name="config", overrides=list(overrides)))


def to_yaml(cfg: Config | Any) -> str:
    """Resolved YAML text of a config."""
    return OmegaConf.to_yaml(OmegaConf.structured(cfg) if not isinstance(cfg, DictConfig) else cfg, resolve=True)
