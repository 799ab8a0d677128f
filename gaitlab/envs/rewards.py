"""The reward of Eq 3.3 and its variant Eq 4.1: a registry of running terms plus the fall penalty.

A running term is a function of one physics step's :class:`StepContext` and the reward config,
registered with ``@reward_term("name")``; it returns the term's *unweighted* value (a
penalty's is <= 0). ``env.reward.terms`` weighs each term (0 leaves it out) and
:func:`weighted_terms` is the one loop that applies the weights. The final step of an episode
pays no running term: only :func:`termination_penalty` when it ends short of the goal.

Adding a term: one function here and its default weight in ``REWARD_TERM_WEIGHTS``
(gaitlab/config/env.py), which also makes it a known name of ``env.reward.terms``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Optional, Sequence

import numpy as np

from gaitlab.config import ConfigError, RewardConfig
from gaitlab.config.env import REWARD_TERM_WEIGHTS

PENALTY = "penalty"  # the fall penalty's name beside the terms' in the reward's parts


@dataclass(frozen=True, slots=True)
class StepContext:
    """What the running terms read of one physics step (SI units)."""

    dx_m: float  # forward (x) displacement of the base this step
    dt_s: float  # the physics step
    body_rate_radps: Sequence[float]  # roll, pitch, yaw rates (in env.angular_rate_frame)
    falling: bool  # Eq 3.3's flag: see is_falling
    motor_torques_nm: np.ndarray = field(default_factory=lambda: np.zeros(8))
    motor_velocities_radps: np.ndarray = field(default_factory=lambda: np.zeros(8))
    action: np.ndarray = field(default_factory=lambda: np.zeros(0))  # the policy's action held this step
    previous_action: Optional[np.ndarray] = None  # the action of the physics step before; None on an episode's first
    yaw_rad: float = 0.0  # heading of the base (0: along the path, +x)
    y_m: float = 0.0  # lateral offset of the base from the path's centre line

    @property
    def power_w(self) -> float:
        """Mechanical power of the motors, sum |tau * omega| (computed when read)."""
        return float(np.abs(self.motor_torques_nm * self.motor_velocities_radps).sum())


RewardTerm = Callable[[StepContext, RewardConfig], float]
REWARD_TERMS: dict[str, RewardTerm] = {}


def reward_term(name: str) -> Callable[[RewardTerm], RewardTerm]:
    """Register the decorated function as the running term ``name`` (its unweighted value)."""

    def register(term: RewardTerm) -> RewardTerm:
        if name in REWARD_TERMS or name == PENALTY:
            raise ValueError(f"reward term {name!r} is already taken")
        if name not in REWARD_TERM_WEIGHTS:
            raise ValueError(f"reward term {name!r}: give it a default weight in REWARD_TERM_WEIGHTS "
                             "(gaitlab/config/env.py)")
        REWARD_TERMS[name] = term
        return term

    return register


def is_falling(pitch_rate_radps: float, threshold_radps: float) -> bool:
    """Eq 3.3's falling flag: |pitch rate| above the threshold (rad/s)."""
    return abs(pitch_rate_radps) > threshold_radps


@reward_term("progress")
def progress(ctx: StepContext, cfg: RewardConfig) -> float:
    """Forward velocity dx/dt (m/s), 0 while falling (Eq 3.3); at most ``v_max_mps`` when set."""
    if ctx.falling:
        return 0.0
    velocity = ctx.dx_m / ctx.dt_s
    if cfg.v_max_mps is not None and velocity > cfg.v_max_mps:
        return cfg.v_max_mps
    return velocity


@reward_term("angular")
def angular(ctx: StepContext, cfg: RewardConfig) -> float:
    """-(|roll|, |pitch|, |yaw| rates) . ``angular_axes`` (rad/s; Eq 3.3 as written: axes [1, 1, 0])."""
    axes, rates = cfg.angular_axes, ctx.body_rate_radps
    return -(axes[0] * abs(rates[0]) + axes[1] * abs(rates[1]) + axes[2] * abs(rates[2]))


@reward_term("energy")
def energy(ctx: StepContext, cfg: RewardConfig) -> float:
    """-(mechanical work this step): -sum |tau * omega| dt over the motors (J)."""
    return -ctx.power_w * ctx.dt_s


@reward_term("action_rate")
def action_rate(ctx: StepContext, cfg: RewardConfig) -> float:
    """-sum (a - a_previous)^2 over the action's entries: the cost of changing the action. 0 on an
    episode's first step and on the physics steps that hold an action (control.action_repeat)."""
    if ctx.previous_action is None:
        return 0.0
    change = ctx.action - ctx.previous_action
    return -float(np.dot(change, change))


@reward_term("velocity_tracking")
def velocity_tracking(ctx: StepContext, cfg: RewardConfig) -> float:
    """exp(-(dx/dt - tracking_velocity_mps)^2 / tracking_sigma): 1 at the target forward velocity,
    falling off with the squared error (legged_gym's tracking kernel), 0 while falling."""
    if ctx.falling:
        return 0.0
    error = ctx.dx_m / ctx.dt_s - cfg.tracking_velocity_mps
    return math.exp(-error * error / cfg.tracking_sigma)


@reward_term("heading")
def heading(ctx: StepContext, cfg: RewardConfig) -> float:
    """-(|yaw| + lateral_weight |y|) (rad, m): the cost of facing away from the path's line and of
    standing off it; the thesis leaves steering to the camera."""
    return -(abs(ctx.yaw_rad) + cfg.lateral_weight * abs(ctx.y_m))


def active_terms(cfg: RewardConfig) -> tuple[str, ...]:
    """Names of the terms of non-zero weight, in ``env.reward.terms`` order."""
    names = tuple(name for name, weight in cfg.terms.items() if weight)
    for name in names:
        if name not in REWARD_TERMS:
            raise ConfigError(f"env.reward.terms.{name}: no such reward term in gaitlab.envs.rewards; "
                              f"known terms: {', '.join(REWARD_TERMS)}")
    return names


def weighted_terms(ctx: StepContext, cfg: RewardConfig) -> dict[str, float]:
    """Weight x value of each term of non-zero weight this step, by name."""
    return {name: weight * REWARD_TERMS[name](ctx, cfg) for name, weight in cfg.terms.items() if weight}


def termination_penalty(kind: str, scale: float, t_s: float, t_max_s: float, x_m: float, goal_m: float) -> float:
    """Reward of an episode that ends short of the goal: Eq 3.3 (``time``) or Eq 4.1 (``distance``)."""
    if kind == "time":
        return -scale + scale * t_s / t_max_s
    if kind == "distance":
        return -scale + scale * x_m / goal_m
    if kind == "none":
        return 0.0
    raise ValueError(f"env.reward.penalty: unknown penalty {kind!r}; choose time, distance or none")


def step_reward(
    cfg: RewardConfig,
    ctx: StepContext,
    *,
    done: bool,
    reached_goal: bool,
    t_s: float,
    t_max_s: float,
    x_m: float,
    goal_m: float,
) -> tuple[float, dict[str, float]]:
    """Eq 3.3 / Eq 4.1 piecewise: (reward, its parts by name) of one physics step.

    Running, the parts are :func:`weighted_terms`. The final step pays only the fall penalty
    (part ``penalty``) when the episode ends short of the goal, nothing when it reaches it. With
    ``only_positive`` a running step's total is clipped at 0 (its parts are kept as paid before it)."""
    if done:
        if reached_goal:
            return 0.0, {}
        penalty = termination_penalty(cfg.penalty, cfg.penalty_scale, t_s, t_max_s, x_m, goal_m)
        return penalty, {PENALTY: penalty}
    parts = weighted_terms(ctx, cfg)
    total = sum(parts.values(), 0.0)
    return (max(total, 0.0) if cfg.only_positive else total), parts
