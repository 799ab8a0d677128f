"""Reward terms of Eq 3.3 and its variant Eq 4.1 (DESIGN §4.2, §4.3, §4.5).

Each term is a small function of plain numbers so tests can check it on hand-built states.
"""

from __future__ import annotations

from typing import Optional

from gaitlab.config import RewardConfig


def is_falling(pitch_rate_radps: float, threshold_radps: float) -> bool:
    """Eq 3.3's falling flag: |pitch rate| above the threshold (rad/s)."""
    return abs(pitch_rate_radps) > threshold_radps


def progress_reward(dx_m: float, dt_s: float, weight: float, falling: bool, v_max_mps: Optional[float] = None) -> float:
    """``weight * dx/dt``: forward velocity reward (m/s scaled), zero while falling; the
    velocity capped at ``v_max_mps`` when given (an extension)."""
    if falling:
        return 0.0
    velocity = dx_m / dt_s
    if v_max_mps is not None and velocity > v_max_mps:
        velocity = v_max_mps
    return weight * velocity


def energy_cost(power_w: float, dt_s: float, weight: float) -> float:
    """``-weight * power * dt``: the cost of this step's mechanical work (J), an extension."""
    return -weight * power_w * dt_s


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
    power_w: float = 0.0,
) -> tuple[float, float, float, float, float]:
    """Eq 3.3 / 4.1 piecewise reward; returns (reward, progress, angular, penalty, energy) terms.

    The energy term (``cfg.energy_weight`` x joules this step) is 0 unless configured; like the
    other running terms it is not paid on the final step, which is only the penalty (Eq 3.3)."""
    if done:
        if reached_goal:
            return 0.0, 0.0, 0.0, 0.0, 0.0
        penalty = termination_penalty(cfg.penalty, cfg.penalty_scale, t_s, t_max_s, x_m, goal_m)
        return penalty, 0.0, 0.0, penalty, 0.0
    falling = is_falling(body_rate_radps[1], cfg.falling_pitch_rate_radps)
    progress = progress_reward(dx_m, dt_s, cfg.progress_weight, falling, cfg.v_max_mps)
    angular = -angular_penalty(body_rate_radps, cfg.angular_weights)
    energy = energy_cost(power_w, dt_s, cfg.energy_weight) if cfg.energy_weight else 0.0
    return progress + angular + energy, progress, angular, 0.0, energy
