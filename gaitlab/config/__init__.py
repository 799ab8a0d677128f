"""gaitlab's config: structured schemas (validated by Hydra/OmegaConf) and their loading.

The YAML files under ``conf/`` are the single source of values; the dataclasses give them
types, reject unknown keys and check cross-field constraints in ``__post_init__`` (run by
:func:`to_config`, i.e. ``OmegaConf.to_object``). One schema module per group:

- :mod:`~gaitlab.config.sim` (``sim``, ``control``), :mod:`~gaitlab.config.env` (``env``),
  :mod:`~gaitlab.config.method` (``method``, ``cpg``), :mod:`~gaitlab.config.learning`
  (``ppo``, ``algo``, ``train``), :mod:`~gaitlab.config.evaluation` (``eval``),
  :mod:`~gaitlab.config.vision` (``collect``, ``vae``), :mod:`~gaitlab.config.tasks` (the other
  tasks' sections) and :mod:`~gaitlab.config.schema` (the root :class:`Config`);
- :mod:`~gaitlab.config.migration` completes the configs of runs saved before a key existed;
- :mod:`~gaitlab.config.loading` composes ``conf/``.

This index is the package's public surface: import from ``gaitlab.config``.
"""

from gaitlab.config.checks import EXECUTION_ONLY, ConfigError, execution_only
from gaitlab.config.choices import (
    ACTION_MAPPINGS, ACTIVATIONS, ALGOS, ENV_NAMES, EXTRA_OBSERVATIONS, EVAL_LATENTS, EVAL_MODELS, EVAL_NORMALIZERS, EVAL_POLICIES,
    EVAL_RESIDUALS, LR_SCHEDULES, PENALTIES, PPO_DISTRIBUTIONS, RESIDUAL_MAPPINGS, START_POSES, TASKS, VAE_ACTIVATIONS, VEC_ENVS, VIDEO_FORMATS,
)
from gaitlab.config.env import (
    CameraConfig, EnvConfig, NoiseConfig, PushConfig, RandomizeConfig, RewardConfig, TerrainConfig,
)
from gaitlab.config.evaluation import EvalConfig
from gaitlab.config.learning import AlgoConfig, PPOConfig, TrainConfig
from gaitlab.config.loading import CONF_DIR, digest, load_config
from gaitlab.config.method import CODE_INIT_RANGES, CPGConfig, CPGParamsConfig, MethodConfig
from gaitlab.config.migration import LEGACY_VALUES, complete_saved_config
from gaitlab.config.schema import (
    EXECUTION_ONLY_KEYS, Config, flatten, marked_keys, register_configs, to_config, to_yaml,
)
from gaitlab.config.sim import ControlConfig, SimConfig
from gaitlab.config.tasks import BenchConfig, ForkConfig, RolloutConfig, SearchConfig, VideoConfig
from gaitlab.config.vision import CollectConfig, VAEConfig
from gaitlab.methods import METHOD_NAMES, METHODS

__all__ = [
    "ACTION_MAPPINGS", "ACTIVATIONS", "ALGOS", "CODE_INIT_RANGES", "CONF_DIR", "ENV_NAMES", "EVAL_LATENTS", "EXTRA_OBSERVATIONS",
    "EVAL_MODELS", "EVAL_NORMALIZERS", "EVAL_POLICIES", "EVAL_RESIDUALS", "EXECUTION_ONLY", "EXECUTION_ONLY_KEYS",
    "LEGACY_VALUES", "LR_SCHEDULES", "METHODS", "PPO_DISTRIBUTIONS", "METHOD_NAMES", "PENALTIES", "RESIDUAL_MAPPINGS", "START_POSES", "TASKS",
    "VAE_ACTIVATIONS", "VEC_ENVS", "VIDEO_FORMATS",
    "AlgoConfig", "BenchConfig", "CPGConfig", "CPGParamsConfig", "CameraConfig", "CollectConfig", "Config",
    "ConfigError", "ControlConfig", "EnvConfig", "EvalConfig", "ForkConfig", "MethodConfig", "NoiseConfig",
    "PPOConfig", "PushConfig", "RandomizeConfig", "RewardConfig", "RolloutConfig", "SearchConfig", "SimConfig",
    "TerrainConfig", "TrainConfig", "VAEConfig", "VideoConfig",
    "complete_saved_config", "digest", "execution_only", "flatten", "load_config", "marked_keys",
    "register_configs", "to_config", "to_yaml",
]
