"""Old runs' configs: keys added since a run was saved get the value it ran with."""

from __future__ import annotations

from typing import Any

from omegaconf import OmegaConf

from gaitlab.config.env import RewardConfig, reward_keys_of_old
from gaitlab.config.schema import Config


# Keys added after runs had been saved, whose default now differs from how those runs behaved:
# a saved config.yaml without one of them gets the value it ran with (the switches that made the thesis code's semantics the default).
LEGACY_VALUES: dict[str, Any] = {
    "method.action_mapping": "affine",
    "method.residual_mapping": "centred",
    "cpg.init_ranges": None,
    "env.clip_observations": True,
}


def with_reward_terms(saved: dict[str, Any]) -> dict[str, Any]:
    """``saved`` with ``env.reward``'s weights as ``terms`` / ``angular_axes`` when it predates
    them (it spelt them progress_weight, angular_weights, energy_weight; those stay, equal in
    meaning). A config that has ``terms`` is returned as it is."""
    env = saved.get("env")
    reward = env.get("reward") if isinstance(env, dict) else None
    if not isinstance(reward, dict) or "terms" in reward:
        return saved
    return {**saved, "env": {**env, "reward": {**reward, **reward_keys_of_old(reward)}}}


def complete_saved_config(saved: dict[str, Any]) -> dict[str, Any]:
    """A run's saved config with every key the current schema has: the reward's weights as terms
    (:func:`with_reward_terms`), :data:`LEGACY_VALUES` for keys that predate it, the schema
    defaults (which keep the old behaviour) for the rest."""
    saved = OmegaConf.to_container(OmegaConf.create(saved), resolve=False) if not isinstance(saved, dict) else saved
    patched = with_reward_terms(saved)
    for dotted, value in LEGACY_VALUES.items():
        node = patched
        parts = dotted.split(".")
        for part in parts[:-1]:
            child = node.get(part)
            if not isinstance(child, dict):
                break
            node[part] = child = dict(child)
            node = child
        else:
            node.setdefault(parts[-1], value)
    merged = OmegaConf.merge(OmegaConf.structured(Config), OmegaConf.create(patched))
    completed: dict[str, Any] = OmegaConf.to_container(merged, resolve=True)  # type: ignore[assignment]
    reward = completed["env"]["reward"]
    # the old spellings as the validated schema mirrors them, so that a saved config reads the same
    # whether it was saved with them, without them (null) or before the terms existed
    completed["env"]["reward"] = {**reward, **RewardConfig(**reward).old_keys()}
    return completed
