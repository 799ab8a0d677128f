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
    from gaitlab.envs.factory import make_env  # the simulator loads only when an env is made

    return make_env(load_config([f"env={env_name}", f"method={method}", *overrides]), **kwargs)


ENV_IDS = {"plain": "gaitlab/Plain-v0", "slope": "gaitlab/Slope-v0"}

for _name, _id in ENV_IDS.items():
    if _id not in gym.registry:
        gym.register(id=_id, entry_point="gaitlab.envs:make", kwargs={"env_name": _name})
