"""Sections of the tasks beside training: rollout, bench, video, fork, search."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional

from gaitlab.config.checks import execution_only, require
from gaitlab.config.choices import ALGOS, EVAL_POLICIES, VIDEO_FORMATS


@dataclass
class RolloutConfig:
    """``task=rollout``: one open-loop episode with the CPG held at ``cpg.rollout_params``."""

    time_limit_s: Optional[float] = None

    def __post_init__(self) -> None:
        if self.time_limit_s is not None:
            require(self.time_limit_s > 0, "rollout.time_limit_s", "must be positive or null")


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
        require(self.steps > 0, "bench.steps", "must be positive")
        require(self.repeats > 0, "bench.repeats", "must be positive")
        require(self.train_timesteps >= 0, "bench.train_timesteps", "must be >= 0 (0 skips the training rows)")
        for algo in self.algos:
            require(algo in ALGOS, "bench.algos", f"unknown algorithm {algo!r}; choose from {ALGOS}")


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
    progress_bar: bool = execution_only(True)

    def __post_init__(self) -> None:
        require(self.trial >= 0, "video.trial", "must be >= 0 (the evaluation's trial index)")
        require(self.format in VIDEO_FORMATS, "video.format", f"unknown format {self.format!r}; choose mp4 or gif")
        require(0 < self.fps <= 120, "video.fps", "must be in (0, 120]")
        require(self.width_px >= 64 and self.height_px >= 64, "video.width_px", "frames must be at least 64x64")
        require(self.width_px % 2 == 0 and self.height_px % 2 == 0, "video.width_px",
                 "width and height must be even (H.264's 4:2:0 chroma)")
        require(self.policy in EVAL_POLICIES, "video.policy", f"unknown policy {self.policy!r}; choose from {EVAL_POLICIES}")
        if self.max_seconds is not None:
            require(self.max_seconds > 0, "video.max_seconds", "must be positive or null (the evaluation time limit)")
        require(self.distance_m > 0, "video.distance_m", "must be positive")
        require(0 < self.fov_deg < 180, "video.fov_deg", "must be in (0, 180)")


@dataclass
class ForkConfig:
    """``task=fork``: the finished run to copy into ``run_dir``, and why (kept in meta.json).
    ``adopt``: the copy takes this command's config instead (refused unless it trains exactly as
    the source did), without the source's evaluations, for ``task=evaluate`` to redo with its own."""

    source: Optional[str] = None
    why: str = ""
    adopt: bool = False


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
        require(len(self.seeds) > 0, "search.seeds", "needs at least one seed")
        require(len(set(self.seeds)) == len(self.seeds), "search.seeds", f"repeats a seed: {self.seeds}")
        require(self.physics_steps > 0, "search.physics_steps", "must be positive")
        require(self.episodes > 0, "search.episodes", "must be positive")
        require(0.0 <= self.quantile <= 1.0, "search.quantile", f"must be in [0, 1], got {self.quantile}")
