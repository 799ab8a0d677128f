"""``ppo``, ``algo`` and ``train``: the learner's hyperparameters and how training runs."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

from gaitlab.config.checks import execution_only, require
from gaitlab.config.choices import ACTIVATIONS, ALGOS, LR_SCHEDULES, PPO_DISTRIBUTIONS, VEC_ENVS


@dataclass
class PPOConfig:
    """PPO hyperparameters of Tables 4.2 / 4.4 / 4.6 (the tables' ``gamma`` is ``cpg.gamma``).

    ``n_steps`` is the rollout size per update summed over all envs (Table 4.2's n_steps is the whole rollout); keys the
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
    # Beyond the thesis: the policy's action distribution (gaitlab.learn.distributions). gaussian:
    # SB3's diagonal Gaussian, clipped to the Box (the thesis's; its mean need not be an action it
    # plays); gsde: generalised state-dependent exploration (Raffin et al. 2022); squashed_gsde:
    # gSDE through tanh, so every sampled and the deterministic action lie inside the Box.
    distribution: str = "gaussian"
    sde_sample_freq: int = -1  # gSDE: steps between exploration-matrix draws (-1: once per rollout)
    lr_schedule: str = "constant"  # constant | linear (to 0 at the end of the budget)
    target_kl: Optional[float] = None  # stop an update's epochs early past this KL (SB3); null: never

    def __post_init__(self) -> None:
        require(self.n_steps > 0, "ppo.n_steps", f"must be positive, got {self.n_steps}")
        require(self.distribution in PPO_DISTRIBUTIONS, "ppo.distribution",
                f"unknown distribution {self.distribution!r}; choose one of {PPO_DISTRIBUTIONS}")
        require(self.residual_std_init is None or self.distribution == "gaussian", "ppo.residual_std_init",
                f"starts the Gaussian's per-entry std; with ppo.distribution={self.distribution} set it to null")
        require(self.lr_schedule in LR_SCHEDULES, "ppo.lr_schedule",
                f"unknown schedule {self.lr_schedule!r}; choose one of {LR_SCHEDULES}")
        require(self.target_kl is None or self.target_kl > 0, "ppo.target_kl", "must be positive or null (no early stop)")
        require(self.residual_std_init is None or self.residual_std_init > 0, "ppo.residual_std_init",
                 "must be positive or null (SB3's start)")
        require(self.batch_size > 1, "ppo.batch_size", f"must be > 1, got {self.batch_size}")
        require(
            self.batch_size <= self.n_steps,
            "ppo.batch_size",
            f"({self.batch_size}) is larger than the rollout ppo.n_steps ({self.n_steps}); lower it",
        )
        require(self.learning_rate > 0, "ppo.learning_rate", f"must be positive, got {self.learning_rate}")
        require(self.total_timesteps > 0, "ppo.total_timesteps", "must be positive")
        require(
            self.activation_fn in ACTIVATIONS,
            "ppo.activation_fn",
            f"unknown activation {self.activation_fn!r}; choose one of {ACTIVATIONS}",
        )
        for key in ("actor_arch", "critic_arch"):
            arch = getattr(self, key)
            require(len(arch) > 0 and min(arch) > 0, f"ppo.{key}", f"needs positive layer sizes, got {arch}")
        require(self.n_epochs > 0, "ppo.n_epochs", "must be positive")
        require(0 < self.gamma <= 1, "ppo.gamma", "the discount factor must be in (0, 1]")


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
        require(self.name in ALGOS, "algo.name", f"unknown algorithm {self.name!r}; choose one of {ALGOS} (algo=ppo|sac|td3)")
        require(bool(re.fullmatch(r"[A-Za-z0-9_.-]*", self.dir_suffix)), "algo.dir_suffix",
                 f"must be a plain name part (letters, digits, _ . -), got {self.dir_suffix!r}")
        require(self.learning_rate > 0, "algo.learning_rate", "must be positive")
        require(self.buffer_size > 0, "algo.buffer_size", "must be positive")
        require(0 < self.batch_size <= self.buffer_size, "algo.batch_size", "must be in (0, algo.buffer_size]")
        require(self.learning_starts >= 0, "algo.learning_starts", "must be >= 0")
        require(0 < self.tau <= 1, "algo.tau", "must be in (0, 1]")
        require(0 < self.gamma <= 1, "algo.gamma", "the discount factor must be in (0, 1]")
        require(self.train_freq > 0, "algo.train_freq", "must be positive (vector-env steps)")
        require(self.gradient_steps != 0 and self.gradient_steps >= -1, "algo.gradient_steps",
                 "must be positive, or -1 (one per algo.transitions_per_gradient_step transitions collected)")
        require(self.transitions_per_gradient_step > 0, "algo.transitions_per_gradient_step",
                 "must be positive (1: SB3's gradient_steps=-1, one update per transition)")
        require(len(self.net_arch) > 0 and min(self.net_arch) > 0, "algo.net_arch", "needs positive layer sizes")
        require(self.ent_coef == "auto" or self.ent_coef.replace(".", "", 1).isdigit() or self.ent_coef.startswith("auto_"),
                 "algo.ent_coef", f"must be auto, auto_<init> or a number, got {self.ent_coef!r}")
        require(self.action_noise_std >= 0, "algo.action_noise_std", "must be >= 0")
        require(self.policy_delay > 0, "algo.policy_delay", "must be positive")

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
    checkpoint_every: int = execution_only(200_000)
    normalize_obs: bool = True
    normalize_reward: bool = True
    progress_bar: bool = execution_only(True)
    torch_threads: int = 1
    update_threads: int = execution_only(2)
    worker_spin_ms: float = execution_only(5.0)
    # Keep best_model.zip + best_vecnormalize.pkl whenever SB3's mean reward of the last 100
    # training episodes, checked once per rollout, beats the best so far (the thesis code's).
    save_best: bool = execution_only(True)
    # Training clips: every video_every timesteps (null: off), at the next rollout boundary, a
    # deterministic rollout of the current policy, video_seconds long at most, rendered with the
    # video.* chase camera and overlay at this small size to train/clips/step_<timesteps>.gif
    # and to tensorboard (image rollout/clip). They do not change training.
    video_every: Optional[int] = execution_only(None)
    video_seconds: float = execution_only(5.0)
    video_fps: int = execution_only(15)
    video_width_px: int = execution_only(320)
    video_height_px: int = execution_only(180)

    def __post_init__(self) -> None:
        if self.total_timesteps is not None:
            require(
                self.total_timesteps > 0,
                "train.total_timesteps",
                f"must be positive, got {self.total_timesteps} (null uses ppo.total_timesteps)",
            )
        require(self.n_envs > 0, "train.n_envs", f"must be positive, got {self.n_envs}")
        require(self.vec_env in VEC_ENVS, "train.vec_env", f"unknown {self.vec_env!r}; choose one of {VEC_ENVS}")
        require(self.n_workers > 0, "train.n_workers", "must be positive")
        require(self.checkpoint_every > 0, "train.checkpoint_every", "must be positive (timesteps)")
        require(self.torch_threads > 0, "train.torch_threads", "must be positive")
        require(self.update_threads > 0, "train.update_threads", "must be positive")
        require(self.worker_spin_ms >= 0, "train.worker_spin_ms", "must be >= 0 (0: workers block at once)")
        if self.video_every is not None:
            require(self.video_every > 0, "train.video_every",
                     f"must be positive (timesteps between training clips) or null (no clips), got {self.video_every}")
        require(self.video_seconds > 0, "train.video_seconds", f"must be positive (clip length), got {self.video_seconds}")
        require(0 < self.video_fps <= 120, "train.video_fps", f"must be in (0, 120], got {self.video_fps}")
        for key, size in (("train.video_width_px", self.video_width_px), ("train.video_height_px", self.video_height_px)):
            require(size >= 64 and size % 2 == 0, key, f"must be even and at least 64 (as video.*), got {size}")
