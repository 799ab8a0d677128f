"""``env``: the environment (terrain, reward, noise, randomisation, pushes, camera)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional

from gaitlab.config.checks import check_optional_range, require
from gaitlab.config.choices import ENV_NAMES, EXTRA_OBSERVATIONS, PENALTIES, START_POSES


@dataclass
class TerrainConfig:
    """Slope path geometry (thesis §3.1: ramps of 5-10 degrees, platforms of 2, 3 or 4 m); the
    plain env only uses ``lateral_friction``."""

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
    # Beyond the thesis: a terrain curriculum for training (gaitlab.envs.curriculum) with this many
    # ramp levels from flat to ramp_pitch_deg; 0: off (every episode on the thesis's path).
    curriculum_levels: int = 0

    def __post_init__(self) -> None:
        require(self.coloring in ("by_kind", "uniform"), "env.terrain.coloring",
                 f"choose by_kind or uniform, got {self.coloring!r}")
        if self.lateral_friction is not None:
            require(self.lateral_friction > 0, "env.terrain.lateral_friction", "must be > 0 or null")
        require(self.start_pad_m > 0, "env.terrain.start_pad_m", "must be positive")
        require(
            len(self.segment_lengths_m) > 0 and min(self.segment_lengths_m) > 0,
            "env.terrain.segment_lengths_m",
            "needs at least one positive length",
        )
        check_optional_range("env.terrain.ramp_pitch_deg", self.ramp_pitch_deg, low=0.0)  # low == high: one pitch
        require(self.ramp_pitch_deg[1] < 45.0, "env.terrain.ramp_pitch_deg", "must stay below 45 degrees")
        require(self.path_width_m > 0, "env.terrain.path_width_m", "must be positive")
        require(self.thickness_m > 0, "env.terrain.thickness_m", "must be positive")
        require(self.curriculum_levels == 0 or self.curriculum_levels >= 2, "env.terrain.curriculum_levels",
                f"0 (off) or at least 2 levels, got {self.curriculum_levels}")


# The reward's running terms (gaitlab.envs.rewards has one function per name) and their default
# weights: Eq 3.3's progress and angular terms, extensions at 0 (off). A term's function returns
# its unweighted value, a penalty's <= 0, so every weight is >= 0; 0 leaves the term out.
REWARD_TERM_WEIGHTS: dict[str, float] = {
    "progress": 10.0,  # forward velocity (m/s), 0 while falling, capped at v_max_mps
    "angular": 1.0,  # -(angular_axes . |roll, pitch, yaw rates|) (rad/s)
    "energy": 0.0,  # -(mechanical work this step) (J): sum |tau * omega| dt over the 8 motors (thesis §5.2)
    "action_rate": 0.0,  # -sum (a - a_previous)^2 over the policy's action entries, once per control step
    "velocity_tracking": 0.0,  # exp(-(v_x - tracking_velocity_mps)^2 / tracking_sigma), in (0, 1] (legged_gym)
    "heading": 0.0,  # -(|yaw| + lateral_weight |y|): facing and staying on the path's line
}
ANGULAR_AXES = [1.0, 0.0, 1.0]  # |roll rate| + |yaw rate|: the thesis code's (Eq 3.3 as written: [1, 1, 0])
# Spellings of the weights before env.reward.terms (old runs' configs, old command lines); each
# old key -> the keys it sets. angular_weights [r, p, y] is the angular term at weight 1, axes [r, p, y].
OLD_REWARD_KEYS: dict[str, str] = {
    "progress_weight": "env.reward.terms.progress",
    "angular_weights": "env.reward.terms.angular and env.reward.angular_axes",
    "energy_weight": "env.reward.terms.energy",
}


def reward_keys_of_old(old: dict[str, Any]) -> dict[str, Any]:
    """``terms`` (partial) and ``angular_axes`` meaning what the old keys set in ``old`` meant."""
    terms: dict[str, float] = {}
    new: dict[str, Any] = {}
    if old.get("progress_weight") is not None:
        terms["progress"] = float(old["progress_weight"])
    if old.get("angular_weights") is not None:
        terms["angular"] = 1.0
        new["angular_axes"] = [float(w) for w in old["angular_weights"]]
    if old.get("energy_weight") is not None:
        terms["energy"] = float(old["energy_weight"])
    return {"terms": terms, **new} if terms else new


@dataclass
class RewardConfig:
    """Eq 3.3 / Eq 4.1: running terms by weight (``terms``), their parameters, the fall penalty.

    ``progress_weight``, ``angular_weights`` and ``energy_weight`` are the old spellings: given
    (not null) they set their terms, unless those were set too (then a ConfigError); after
    validation they mirror the terms, so code and saved configs that read them stay right.
    """

    # term -> weight; the names are REWARD_TERM_WEIGHTS', and a term not named keeps its default
    terms: dict[str, float] = field(default_factory=lambda: dict(REWARD_TERM_WEIGHTS))
    angular_axes: list[float] = field(default_factory=lambda: list(ANGULAR_AXES))  # angular: [roll, pitch, yaw]
    falling_pitch_rate_radps: float = 2.0
    penalty: str = "time"
    penalty_scale: float = 1000.0
    v_max_mps: Optional[float] = None  # an extension (thesis §5.2): the velocity the progress term pays at most
    # Beyond the thesis (legged_gym, the EPFL CPG-RL code): the velocity_tracking term's target and
    # kernel width, and "only positive rewards" (each running step's total clipped at 0, so that
    # ending an episode early never pays).
    tracking_velocity_mps: float = 1.0
    tracking_sigma: float = 0.25
    only_positive: bool = False
    lateral_weight: float = 1.0  # the heading term's cost per metre off the line, beside its cost per radian
    # the old spellings (null: not given)
    progress_weight: Optional[float] = None
    angular_weights: Optional[list[float]] = None
    energy_weight: Optional[float] = None

    def __post_init__(self) -> None:
        self._check_terms()
        require(len(self.angular_axes) == 3 and min(self.angular_axes) >= 0, "env.reward.angular_axes",
                 "expected [roll, pitch, yaw] factors >= 0")
        self.angular_axes = [float(a) for a in self.angular_axes]
        self._adopt_old_keys()
        require(
            self.penalty in PENALTIES,
            "env.reward.penalty",
            f"unknown penalty {self.penalty!r}; choose one of {PENALTIES} (time = Eq 3.3, distance = Eq 4.1, none = 0)",
        )
        require(self.falling_pitch_rate_radps > 0, "env.reward.falling_pitch_rate_radps", "must be positive")
        require(self.penalty_scale >= 0, "env.reward.penalty_scale", "must be >= 0")
        if self.v_max_mps is not None:
            require(self.v_max_mps > 0, "env.reward.v_max_mps", "must be positive or null (no cap)")
        require(self.tracking_velocity_mps > 0, "env.reward.tracking_velocity_mps", "must be positive (m/s)")
        require(self.tracking_sigma > 0, "env.reward.tracking_sigma", "must be positive ((m/s)^2)")
        require(self.lateral_weight >= 0, "env.reward.lateral_weight", "must be >= 0 (per metre off the line)")

    def _check_terms(self) -> None:
        """Known names, weights >= 0; terms left out keep their default weights."""
        for name, weight in self.terms.items():
            require(name in REWARD_TERM_WEIGHTS, f"env.reward.terms.{name}",
                     f"unknown reward term; known terms: {', '.join(REWARD_TERM_WEIGHTS)}")
            require(math.isfinite(weight) and weight >= 0, f"env.reward.terms.{name}",
                     f"must be >= 0, got {weight} (a term's value carries its sign; 0 leaves it out)")
        self.terms = {name: float(w) for name, w in {**REWARD_TERM_WEIGHTS, **self.terms}.items()}

    def old_keys(self) -> dict[str, Any]:
        """The old spellings' values that mean what ``terms`` and ``angular_axes`` mean."""
        return {
            "progress_weight": self.terms["progress"],
            "angular_weights": [self.terms["angular"] * a for a in self.angular_axes],
            "energy_weight": self.terms["energy"],
        }

    def _adopt_old_keys(self) -> None:
        """Old spellings set their terms (when these hold their defaults); then they mirror them."""
        meant = self.old_keys()
        changed = {key: getattr(self, key) for key in OLD_REWARD_KEYS
                   if getattr(self, key) is not None and _plain(getattr(self, key)) != meant[key]}
        for key, value in changed.items():
            require(self._at_defaults(key), f"env.reward.{key}",
                     f"the old spelling of {OLD_REWARD_KEYS[key]} says {_plain(value)}, but that was set too "
                     f"(to mean {meant[key]}); set only {OLD_REWARD_KEYS[key]}")
        new = reward_keys_of_old(changed)
        self.terms = {**self.terms, **new.get("terms", {})}
        self.angular_axes = new.get("angular_axes", self.angular_axes)
        for key, value in self.old_keys().items():
            setattr(self, key, value)

    def _at_defaults(self, old_key: str) -> bool:
        """Whether the keys ``old_key`` sets hold their defaults (nothing but the schema set them)."""
        if old_key == "angular_weights":
            return self.terms["angular"] == REWARD_TERM_WEIGHTS["angular"] and self.angular_axes == ANGULAR_AXES
        term = old_key.removesuffix("_weight")
        return self.terms[term] == REWARD_TERM_WEIGHTS[term]


def schema_reward() -> RewardConfig:
    """The reward section's defaults with the old spellings null, as the schema holds them: a
    null old key is one nobody gave, so only a config or command line that sets one counts."""
    reward = RewardConfig()
    for key in OLD_REWARD_KEYS:
        setattr(reward, key, None)
    return reward


def _plain(value: Any) -> Any:
    """A list of floats for a list or tuple, else the value."""
    return [float(v) for v in value] if isinstance(value, (list, tuple)) else value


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
            require(getattr(self, key) >= 0, f"env.noise.{key}", "must be >= 0 (0 turns it off)")
        require(self.imu_bias_tau_s > 0, "env.noise.imu_bias_tau_s", "must be positive (seconds)")
        require(self.motor_target_clip_rad > 0, "env.noise.motor_target_clip_rad",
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
        check_optional_range("env.randomize.friction", self.friction, low=0.0)
        check_optional_range("env.randomize.base_mass_scale", self.base_mass_scale, low=0.0)
        check_optional_range("env.randomize.payload_kg", self.payload_kg, low=0.0)
        require(self.payload_offset_m >= 0, "env.randomize.payload_offset_m", "must be >= 0")
        check_optional_range("env.randomize.motor_strength_scale", self.motor_strength_scale, low=0.0)
        check_optional_range("env.randomize.position_gain", self.position_gain, low=0.0)
        check_optional_range("env.randomize.latency_steps", self.latency_steps, low=0)
        check_optional_range("env.randomize.ramp_pitch_deg", self.ramp_pitch_deg, low=0.0)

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
        require(self.impulse_ns >= 0, "env.push.impulse_ns", "must be >= 0 (0: no push)")
        require(self.duration_s > 0, "env.push.duration_s", "must be positive")
        check_optional_range("env.push.time_s", self.time_s, low=0.0)  # [t, t]: a fixed time

    @property
    def active(self) -> bool:
        return self.impulse_ns > 0


@dataclass
class CameraConfig:
    """Head camera (``env.camera``): mount, lens and the 128x128 image size of Table 3.1."""

    width_px: int = 128
    height_px: int = 128
    fov_deg: float = 90.0
    near_m: float = 0.1
    far_m: float = 30.0
    forward_offset_m: float = 0.2
    up_offset_m: float = 0.0

    def __post_init__(self) -> None:
        require(self.width_px > 0 and self.height_px > 0, "env.camera.width_px", "image sizes must be positive (thesis: 128)")
        require(0.0 < self.fov_deg < 180.0, "env.camera.fov_deg", "must be in (0, 180) degrees (thesis code: 90)")
        require(0.0 < self.near_m < self.far_m, "env.camera.near_m", "need 0 < near_m < far_m")


@dataclass
class EnvConfig:
    """One environment: plain floor or slope path, its episode limits, reward and observation (Tables 3.3, 3.4)."""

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
    # VecNormalize's +-10 sigma clip is all that bounds them.
    clip_observations: bool = False
    # Report the training time limit as a termination (the thesis code's gym-era `done`, so PPO
    # does not bootstrap past it) instead of a gymnasium truncation. Evaluation is unaffected.
    time_limit_terminal: bool = False
    # Where an episode starts: `pattern` (gaitlab's first version: joints at the CPG's first
    # targets, base at 0.48 m) or `stand` (the thesis code's: hips 0, knees -0.7, base 0.47 m).
    start_pose: str = "pattern"
    # The frame of the angular rates in the observation, the angular penalty and the falling
    # flag: `body` (the IMU's frame) or `world` (the thesis code's getBaseVelocity rates; forward
    # is world x here, so world roll/pitch/yaw rates are about x/y/z).
    angular_rate_frame: str = "body"
    # Beyond Tables 3.3 / 3.4: extra observations, in this order (gaitlab.envs.observations), e.g.
    # [yaw, lateral_offset]; empty: the thesis's observation.
    observe: list[str] = field(default_factory=list)
    vision: bool = False
    latent_dim: int = 16
    latent_every_steps: int = 50
    terrain: TerrainConfig = field(default_factory=TerrainConfig)
    reward: RewardConfig = field(default_factory=schema_reward)
    camera: CameraConfig = field(default_factory=CameraConfig)  # vision: the head camera of Table 3.1's images
    noise: NoiseConfig = field(default_factory=NoiseConfig)
    randomize: RandomizeConfig = field(default_factory=RandomizeConfig)
    push: PushConfig = field(default_factory=PushConfig)

    def __post_init__(self) -> None:
        require(self.name in ENV_NAMES, "env.name", f"unknown env {self.name!r}; choose one of {ENV_NAMES}")
        require(self.goal_m > 0, "env.goal_m", "must be positive (thesis: 10 m)")
        require(self.time_limit_s > 0, "env.time_limit_s", f"must be positive, got {self.time_limit_s}")
        require(self.eval_time_limit_s > 0, "env.eval_time_limit_s", f"must be positive, got {self.eval_time_limit_s}")
        require(0 < self.max_tilt_rad < math.pi, "env.max_tilt_rad", "must be in (0, pi)")
        require(self.max_backward_m > 0, "env.max_backward_m", "must be positive")
        if self.corridor_half_width_m is not None:
            require(self.corridor_half_width_m > 0, "env.corridor_half_width_m", "must be positive or null")
        require(self.latent_dim > 0, "env.latent_dim", "must be positive (thesis: 16)")
        require(self.start_pose in START_POSES, "env.start_pose",
                 f"unknown {self.start_pose!r}; choose one of {START_POSES}")
        require(self.latent_every_steps > 0, "env.latent_every_steps", "must be positive (thesis: 50)")
        for name in self.observe:
            require(name in EXTRA_OBSERVATIONS, "env.observe",
                    f"unknown observation {name!r}; choose from {EXTRA_OBSERVATIONS}")
        require(len(set(self.observe)) == len(self.observe), "env.observe", f"lists an entry twice: {self.observe}")
        require(self.angular_rate_frame in ("body", "world"), "env.angular_rate_frame",
                 f"unknown {self.angular_rate_frame!r}; choose body or world")
