"""Structured config schemas (validated by Hydra/OmegaConf) and config loading.

The YAML files under ``conf/`` are the single source of values; these dataclasses give
them types, reject unknown keys and check cross-field constraints in ``__post_init__``
(run by :func:`to_config`, i.e. ``OmegaConf.to_object``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional, Sequence

from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf

CONF_DIR = Path(__file__).resolve().parent.parent / "conf"
ENV_NAMES = ("plain", "slope")
METHOD_NAMES = ("direct", "cpg", "cpg_mod")
TASKS = ("train", "evaluate", "rollout", "bench", "collect", "vae", "video")
PENALTIES = ("time", "distance")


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

    def __post_init__(self) -> None:
        _require(self.frequency_hz > 0, "sim.frequency_hz", "must be positive (thesis: 500)")
        _require(self.solver_iterations > 0, "sim.solver_iterations", "must be positive")
        _require(self.motor_max_force_nm > 0, "sim.motor_max_force_nm", "must be positive")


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

    def __post_init__(self) -> None:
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
    angular_weights: list[float] = field(default_factory=lambda: [1.0, 1.0, 0.0])
    falling_pitch_rate_radps: float = 2.0
    penalty: str = "time"
    penalty_scale: float = 1000.0

    def __post_init__(self) -> None:
        _require(len(self.angular_weights) == 3, "env.reward.angular_weights", "expected [roll, pitch, yaw] weights")
        _require(
            self.penalty in PENALTIES,
            "env.reward.penalty",
            f"unknown penalty {self.penalty!r}; choose one of {PENALTIES} (time = Eq 3.3, distance = Eq 4.1)",
        )
        _require(self.falling_pitch_rate_radps > 0, "env.reward.falling_pitch_rate_radps", "must be positive")
        _require(self.penalty_scale >= 0, "env.reward.penalty_scale", "must be >= 0")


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
    vision: bool = False
    latent_dim: int = 16
    latent_every_steps: int = 50
    terrain: TerrainConfig = field(default_factory=TerrainConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)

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
        _require(self.latent_every_steps > 0, "env.latent_every_steps", "must be positive (thesis: 50)")


@dataclass
class MethodConfig:
    """Action model of Table 4.1 (DESIGN §4.9)."""

    name: str = "cpg"
    residual_rad: float = 0.1
    hip_range_rad: list[float] = field(default_factory=lambda: [-1.0, 1.0])
    knee_range_rad: list[float] = field(default_factory=lambda: [-1.7, 0.3])

    def __post_init__(self) -> None:
        _require(
            self.name in METHOD_NAMES,
            "method.name",
            f"unknown method {self.name!r}; choose one of {METHOD_NAMES} (method=direct|cpg|cpg_mod)",
        )
        _require(self.residual_rad >= 0, "method.residual_rad", "must be >= 0 (thesis: 0.1)")
        _check_range("method.hip_range_rad", self.hip_range_rad)
        _check_range("method.knee_range_rad", self.knee_range_rad)


@dataclass
class CPGParamsConfig:
    """A full set of the seven CPG parameters (Eqs 3.4-3.10), thesis convention.

    The defaults are the open-loop gait of ``task=rollout``: chosen from a grid over
    f, A_h, A_sw, d, o_k as one that walks ~10 m in 10 s on the plain floor, upright and
    straight (see the README).
    """

    f: float = 3.5
    A_h: float = 0.2
    A_st: float = 0.05
    A_sw: float = 0.3
    d: float = 0.6
    o_h: float = 0.0
    o_k: float = 0.7


@dataclass
class CPGConfig:
    """CPG settings: Eq 3.2 gain, frequency range, phase offsets, pattern-to-motor signs."""

    gamma: float = 10.0
    freq_range: list[float] = field(default_factory=lambda: [1.5, 4.0])
    phase_offsets_rad: list[float] = field(
        default_factory=lambda: [0.0, math.pi / 2, math.pi, 3 * math.pi / 2]
    )
    knee_phase_shift_rad: float = 0.0
    hip_direction: float = -1.0
    knee_direction: float = -1.0
    rollout_params: CPGParamsConfig = field(default_factory=CPGParamsConfig)

    def __post_init__(self) -> None:
        _require(self.gamma > 0, "cpg.gamma", f"must be positive (thesis: 10.0), got {self.gamma}")
        _check_range("cpg.freq_range", self.freq_range, low=0.0)
        _require(len(self.phase_offsets_rad) == 4, "cpg.phase_offsets_rad", "expected 4 offsets (FL, BR, FR, BL)")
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
    """``task=bench``: steps timed per measurement."""

    steps: int = 3000
    repeats: int = 3

    def __post_init__(self) -> None:
        _require(self.steps > 0, "bench.steps", "must be positive")
        _require(self.repeats > 0, "bench.repeats", "must be positive")


@dataclass
class Config:
    """The whole gaitlab config tree."""

    task: str = "rollout"
    seed: int = 0
    env: EnvConfig = field(default_factory=EnvConfig)
    method: MethodConfig = field(default_factory=MethodConfig)
    cpg: CPGConfig = field(default_factory=CPGConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    rollout: RolloutConfig = field(default_factory=RolloutConfig)
    bench: BenchConfig = field(default_factory=BenchConfig)

    def __post_init__(self) -> None:
        _require(self.task in TASKS, "task", f"unknown task {self.task!r}; choose one of {TASKS}")
        _require(self.seed >= 0, "seed", "must be a non-negative integer")
        _require(
            self.cpg.gamma <= self.sim.frequency_hz,
            "cpg.gamma",
            f"must be <= sim.frequency_hz ({self.sim.frequency_hz}): gamma*dt > 1 overshoots (Eq 3.2)",
        )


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
