"""Composing ``conf/`` into a validated :class:`~gaitlab.config.schema.Config`."""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Sequence

from omegaconf import OmegaConf

from gaitlab.config.schema import Config, register_configs, to_config


CONF_DIR = Path(__file__).resolve().parents[2] / "conf"


def digest(text: str) -> str:
    """A short stable name for ``text`` (``${digest:...}`` in conf/: a search trial's folder)."""
    return hashlib.sha1(str(text).encode()).hexdigest()[:10]


OmegaConf.register_new_resolver("digest", digest, replace=True)  # at import: joblib workers resolve it too


def load_config(overrides: Sequence[str] = ()) -> Config:
    """Compose ``conf/`` with Hydra-style overrides (e.g. ``["env=slope", "method=cpg_mod"]``)."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    register_configs()
    if GlobalHydra.instance().is_initialized():
        return to_config(compose(config_name="config", overrides=list(overrides)))
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return to_config(compose(config_name="config", overrides=list(overrides)))
