"""The one place an environment is built from a config: the env with its vision latent source."""

from __future__ import annotations

from typing import Any, Callable

import gymnasium as gym

from gaitlab.config import Config
from gaitlab.envs.locomotion import LatentSource, LocomotionEnv


def latent_source(cfg: Config) -> LatentSource | None:
    """The frozen VAE encoder's latent when ``env.vision`` is on, else None."""
    if not cfg.env.vision:
        return None
    from gaitlab.vision.encoder import latent_source_for  # torch is imported only by envs that see

    return latent_source_for(cfg)


def make_env(cfg: Config, evaluation: bool = False, **kwargs: Any) -> LocomotionEnv:
    """A :class:`LocomotionEnv` of ``cfg`` with its latent source (``evaluation``: the evaluation
    time limit); ``kwargs`` go to the env (``render_robot``, or a ``latent_source`` of the caller's)."""
    kwargs.setdefault("latent_source", latent_source(cfg))
    return LocomotionEnv(cfg, evaluation=evaluation, **kwargs)


def env_factory(cfg: Config, evaluation: bool = False) -> Callable[[], gym.Env]:
    """A picklable zero-argument constructor of :func:`make_env` (for worker processes)."""

    def make() -> gym.Env:
        return make_env(cfg, evaluation=evaluation)

    return make
