"""Gymnasium environments: ``gaitlab/Plain-v0`` and ``gaitlab/Slope-v0``.

``gym.make("gaitlab/Slope-v0", method="cpg_mod")`` works once this package is imported;
``gym.make("gaitlab.envs:gaitlab/Plain-v0")`` imports it for you (e.g. in loky workers).
"""

from __future__ import annotations

from typing import Any, Sequence

import gymnasium as gym

from gaitlab.config import load_config


def make(env_name: str, method: str = "cpg", overrides: Sequence[str] = (), **kwargs: Any):
    """A :class:`LocomotionEnv` from ``conf/`` with ``env=env_name method=method`` and overrides."""
    from gaitlab.envs.locomotion import LocomotionEnv

    cfg = load_config([f"env={env_name}", f"method={method}", *overrides])
    if "latent_source" not in kwargs:  # vision (issue 4): the frozen VAE encoder when env.vision
        from gaitlab.vision.encoder import latent_source_for

        kwargs["latent_source"] = latent_source_for(cfg)
    return LocomotionEnv(cfg, **kwargs)


ENV_IDS = {"plain": "gaitlab/Plain-v0", "slope": "gaitlab/Slope-v0"}

for _name, _id in ENV_IDS.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point="gaitlab.envs:make", kwargs={"env_name": _name})
