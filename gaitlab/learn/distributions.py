"""The PPO policy's action distribution (``ppo.distribution``): one entry per choice, each the
stable-baselines3 settings that make it and whether evaluation's ``expected`` policy applies.

The CPG parameters live on a bounded Box. SB3's Gaussian is clipped to it, which biases the
gradient and lets the mean sit where the policy never acts; gSDE (Raffin et al. 2022) explores
with state-dependent noise, and squashing it through tanh keeps every action, the deterministic
one included, inside the Box.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from gaitlab.config import PPOConfig


@dataclass(frozen=True)
class Distribution:
    """How a policy distribution is built in SB3, and what evaluation may ask of it."""

    use_sde: bool
    squash_output: bool

    @property
    def clipped_gaussian(self) -> bool:
        """Whether actions are a Gaussian clipped to the Box, so that E[clip(a)] has a closed form."""
        return not self.squash_output


DISTRIBUTIONS: dict[str, Distribution] = {
    "gaussian": Distribution(use_sde=False, squash_output=False),
    "gsde": Distribution(use_sde=True, squash_output=False),
    "squashed_gsde": Distribution(use_sde=True, squash_output=True),
}


def learning_rate(ppo: PPOConfig) -> float | Callable[[float], float]:
    """``ppo.learning_rate``, constant or decaying linearly with SB3's remaining progress (1 -> 0)."""
    if ppo.lr_schedule == "constant":
        return ppo.learning_rate
    start = ppo.learning_rate
    return lambda progress_remaining: start * progress_remaining


def ppo_distribution_kwargs(ppo: PPOConfig) -> tuple[dict[str, Any], dict[str, Any]]:
    """(PPO keyword arguments, policy keyword arguments) of ``ppo.distribution``."""
    distribution = DISTRIBUTIONS[ppo.distribution]
    algorithm: dict[str, Any] = {"use_sde": distribution.use_sde}
    if distribution.use_sde:
        algorithm["sde_sample_freq"] = ppo.sde_sample_freq
    policy = {"squash_output": True} if distribution.squash_output else {}
    return algorithm, policy
