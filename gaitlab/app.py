"""Hydra entry point: validate the config, seed, dispatch ``task``."""

from __future__ import annotations

import json
import sys

import hydra
from omegaconf import DictConfig

from gaitlab.config import CONF_DIR, Config, ConfigError, register_configs, to_config


def run_task(cfg: Config) -> None:
    """Run ``cfg.task``; tasks print their results."""
    if cfg.task == "rollout":
        from gaitlab.rollout import run_rollout

        print(json.dumps(run_rollout(cfg)))
    elif cfg.task == "bench":
        from gaitlab.bench import run_bench

        run_bench(cfg)
    else:
        raise ConfigError(f"task: task={cfg.task!r} is not available in this version; use task=rollout or task=bench")


@hydra.main(version_base="1.3", config_path=str(CONF_DIR), config_name="config")
def _hydra_main(dict_cfg: DictConfig) -> None:
    try:
        cfg = to_config(dict_cfg)
        run_task(cfg)
    except ConfigError as error:
        print(f"gaitlab: config error: {error}", file=sys.stderr)
        sys.exit(2)


def main() -> None:
    """Console entry (``gaitlab`` / ``python -m gaitlab``)."""
    register_configs()
    _hydra_main()
