"""``eval``: the 50-trial evaluation."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Optional

from gaitlab.config.checks import execution_only, require
from gaitlab.config.choices import EVAL_LATENTS, EVAL_MODELS, EVAL_NORMALIZERS, EVAL_POLICIES, EVAL_RESIDUALS
from gaitlab.config.env import NoiseConfig, PushConfig, RandomizeConfig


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
    n_workers: int = execution_only(2)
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
        require(self.episodes > 0, "eval.episodes", f"must be positive, got {self.episodes}")
        require(self.residuals in EVAL_RESIDUALS, "eval.residuals",
                 f"unknown residuals {self.residuals!r}; choose from {EVAL_RESIDUALS}")
        require(self.seed_base >= 0, "eval.seed_base", "must be >= 0")
        for policy in self.extra_policies:
            require(policy in EVAL_POLICIES, "eval.extra_policies", f"unknown policy {policy!r}; choose from {EVAL_POLICIES}")
        require(self.model in EVAL_MODELS or self.model.isdigit(), "eval.model",
                 f"unknown model {self.model!r}; choose best, final or a checkpoint's timesteps (e.g. 1867776)")
        require(self.normalizer in EVAL_NORMALIZERS, "eval.normalizer",
                 f"unknown normalizer {self.normalizer!r}; choose from {EVAL_NORMALIZERS}")
        require(self.n_workers > 0, "eval.n_workers", "must be positive (trials run in that many processes)")
        require(self.latent in EVAL_LATENTS, "eval.latent", f"unknown latent {self.latent!r}; choose from {EVAL_LATENTS}")
        if self.tag is not None:
            require(bool(re.fullmatch(r"[A-Za-z0-9_.-]+", self.tag)), "eval.tag",
                     f"must be a plain name (letters, digits, _ . -), got {self.tag!r}")
        if self.time_limit_s is not None:
            require(self.time_limit_s > 0, "eval.time_limit_s", "must be positive or null (env.eval_time_limit_s)")
