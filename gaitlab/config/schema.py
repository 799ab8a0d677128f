"""The whole config tree, its registration with Hydra and its conversion from a DictConfig."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Optional

from hydra.core.config_store import ConfigStore
from omegaconf import DictConfig, OmegaConf

from gaitlab.config.checks import EXECUTION_ONLY, require
from gaitlab.config.choices import TASKS
from gaitlab.config.env import EnvConfig
from gaitlab.config.evaluation import EvalConfig
from gaitlab.config.learning import AlgoConfig, PPOConfig, TrainConfig
from gaitlab.config.method import CPGConfig, MethodConfig
from gaitlab.config.sim import ControlConfig, SimConfig
from gaitlab.config.tasks import BenchConfig, ForkConfig, RolloutConfig, SearchConfig, VideoConfig
from gaitlab.config.vision import CollectConfig, VAEConfig
from gaitlab.methods import METHODS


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
    # vision
    collect: CollectConfig = field(default_factory=CollectConfig)
    vae: VAEConfig = field(default_factory=VAEConfig)
    search: SearchConfig = field(default_factory=SearchConfig)

    def __post_init__(self) -> None:
        require(self.task in TASKS, "task", f"unknown task {self.task!r}; choose one of {TASKS}")
        require(self.seed >= 0, "seed", "must be a non-negative integer")
        rollout = self.ppo.n_steps
        require(
            self.algo.off_policy or rollout % self.train.n_envs == 0,
            "train.n_envs",
            f"must divide the rollout ppo.n_steps={rollout} (each env collects n_steps/n_envs)",
        )
        require(
            self.train.vec_env != "subproc" or self.train.n_envs % self.train.n_workers == 0,
            "train.n_workers",
            f"must divide train.n_envs={self.train.n_envs} (each worker process runs n_envs/n_workers envs)",
        )
        require(
            self.ppo.residual_std_init is None or (METHODS[self.method.name].has_residuals and not self.algo.off_policy),
            "ppo.residual_std_init",
            f"only PPO with method=cpg_mod has residuals to start (method={self.method.name}, algo={self.algo.name}); "
            "set it to null",
        )
        require(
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


def to_yaml(cfg: Config | Any) -> str:
    """Resolved YAML text of a config."""
    return OmegaConf.to_yaml(OmegaConf.structured(cfg) if not isinstance(cfg, DictConfig) else cfg, resolve=True)


def flatten(node: Any, prefix: str = "") -> dict[str, Any]:
    """A nested config (dict, or a dataclass such as :class:`Config`) as ``{"a.b.c": value}``;
    lists become tuples so that values compare and hash."""
    if dataclasses.is_dataclass(node):
        node = OmegaConf.to_container(OmegaConf.structured(node), resolve=True)
    flat: dict[str, Any] = {}
    if isinstance(node, dict):
        for key, value in node.items():
            flat.update(flatten(value, f"{prefix}{key}."))
    else:
        flat[prefix[:-1]] = tuple(node) if isinstance(node, list) else node
    return flat


def marked_keys(mark: str, schema: type = Config, prefix: str = "") -> tuple[str, ...]:
    """Dotted keys of the fields of ``schema`` (and its sections) whose metadata holds ``mark``."""
    keys: list[str] = []
    for item in dataclasses.fields(schema):
        section = item.default_factory if item.default_factory is not dataclasses.MISSING else None
        if isinstance(section, type) and dataclasses.is_dataclass(section):
            keys.extend(marked_keys(mark, section, f"{prefix}{item.name}."))
        elif item.metadata.get(mark):
            keys.append(prefix + item.name)
    return tuple(keys)


# Keys that change how a run executes, not what it learns from (marked by ``execution_only`` on
# the field): a run may resume under other values, and analysis pools runs that differ in them.
# One of them moves the numbers all the same: train.update_threads reorders the update's float
# sums, so a run repeats bit for bit only with the same value.
EXECUTION_ONLY_KEYS = marked_keys(EXECUTION_ONLY)
