"""Reward terms of Eq 3.3 and its variant Eq 4.1 (DESIGN §4.2, §4.3, §4.5).

Each term is a small function of plain numbers so tests can check it on hand-built states.
"""

from __future__ import annotations

from gaitlab.config import RewardConfig


def is_falling(pitch_rate_radps: float, threshold_radps: float) -> bool:
    """Eq 3.3's falling flag: |pitch rate| above the threshold (rad/s)."""
    return abs(pitch_rate_radps) > threshold_radps


def progress_reward(dx_m: float, dt_s: float, weight: float, falling: bool) -> float:
    """``weight * dx/dt``: forward velocity reward (m/s scaled), zero while falling."""
    return 0.0 if falling else weight * dx_m / dt_s


def angular_penalty(body_rate_radps, weights) -> float:
    """Weighted sum of |roll, pitch, yaw rates| (Eq 3.3 uses roll and pitch: [1, 1, 0])."""
    return (
        weights[0] * abs(body_rate_radps[0])
        + weights[1] * abs(body_rate_radps[1])
        + weights[2] * abs(body_rate_radps[2])
    )


def termination_penalty(kind: str, scale: float, t_s: float, t_max_s: float, x_m: float, goal_m: float) -> float:
    """Reward of an episode that ends short of the goal: Eq 3.3 (``time``) or Eq 4.1 (``distance``)."""
    if kind == "time":
        return -scale + scale * t_s / t_max_s
    if kind == "distance":
        return -scale + scale * x_m / goal_m
    raise ValueError(f"env.reward.penalty: unknown penalty {kind!r}; choose time or distance")


def step_reward(
    cfg: RewardConfig,
    *,
    dx_m: float,
    dt_s: float,
    body_rate_radps,
    done: bool,
    reached_goal: bool,
    t_s: float,
    t_max_s: float,
    x_m: float,
    goal_m: float,
) -> tuple[float, float, float, float]:
    """Eq 3.3 / 4.1 piecewise reward; returns (reward, progress, angular, penalty) terms."""
    if done:
        if reached_goal:
            return 0.0, 0.0, 0.0, 0.0
        penalty = termination_penalty(cfg.penalty, cfg.penalty_scale, t_s, t_max_s, x_m, goal_m)
        return penalty, 0.0, 0.0, penalty
    falling = is_falling(body_rate_radps[1], cfg.falling_pitch_rate_radps)
    progress = progress_reward(dx_m, dt_s, cfg.progress_weight, falling)
    angular = -angular_penalty(body_rate_radps, cfg.angular_weights)
    return progress + angular, progress, angular, 0.0
