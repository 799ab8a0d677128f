"""Eq 3.3 / Eq 4.1 reward terms on hand-built states."""

import math

import numpy as np
import pytest

from gaitlab.config import RewardConfig
from gaitlab.envs import rewards

DT = 1.0 / 500
TEXT_AXES = [1.0, 1.0, 0.0]  # Eq 3.3 as written: |w_x| + |w_y| (roll, pitch)


def _ctx(dx_m=0.001, rates=(0.1, -0.2, 0.0), falling=None, **kwargs):
    """A step context; ``falling`` from the pitch rate at the plain env's 2 rad/s unless given."""
    falling = rewards.is_falling(rates[1], 2.0) if falling is None else falling
    return rewards.StepContext(dx_m=dx_m, dt_s=DT, body_rate_radps=rates, falling=falling, **kwargs)


def _reward(cfg, ctx=None, **overrides):
    args = dict(done=False, reached_goal=False, t_s=1.0, t_max_s=10.0, x_m=2.0, goal_m=10.0)
    args.update(overrides)
    return rewards.step_reward(cfg, ctx or _ctx(), **args)


def test_progress_is_forward_velocity_and_weighs_ten():
    # 2 mm in one 2 ms step is 1 m/s -> 10 at Eq 3.3's weight.
    cfg = RewardConfig()
    assert rewards.progress(_ctx(dx_m=0.002), cfg) == pytest.approx(1.0)
    assert rewards.progress(_ctx(dx_m=-0.001), cfg) == pytest.approx(-0.5)
    assert rewards.weighted_terms(_ctx(dx_m=0.002, rates=(0.0, 0.0, 0.0)), cfg) == {"progress": pytest.approx(10.0),
                                                                                   "angular": 0.0}


def test_progress_is_nullified_while_falling():
    assert rewards.progress(_ctx(dx_m=0.002, falling=True), RewardConfig()) == 0.0


def test_falling_flag_uses_absolute_pitch_rate_threshold():
    assert rewards.is_falling(2.01, 2.0) and rewards.is_falling(-2.6, 2.5)
    assert not rewards.is_falling(1.99, 2.0) and not rewards.is_falling(-2.4, 2.5)


def test_angular_term_uses_roll_and_yaw_rates_by_default_as_the_thesis_code():
    ctx = _ctx(rates=(0.3, -0.4, 5.0))
    assert rewards.angular(ctx, RewardConfig()) == pytest.approx(-5.3)
    assert rewards.angular(ctx, RewardConfig(angular_axes=TEXT_AXES)) == pytest.approx(-0.7)
    assert rewards.angular(ctx, RewardConfig(angular_axes=[1.0, 1.0, 0.5])) == pytest.approx(-3.2)
    assert rewards.weighted_terms(ctx, RewardConfig(terms={"angular": 2.0}))["angular"] == pytest.approx(-10.6)


def test_time_penalty_of_eq_3_3_shrinks_with_episode_duration():
    assert rewards.termination_penalty("time", 1000.0, 0.0, 10.0, 3.0, 10.0) == pytest.approx(-1000.0)
    assert rewards.termination_penalty("time", 1000.0, 2.5, 10.0, 3.0, 10.0) == pytest.approx(-750.0)
    assert rewards.termination_penalty("time", 1000.0, 10.0, 10.0, 3.0, 10.0) == pytest.approx(0.0)


def test_distance_penalty_of_eq_4_1_shrinks_with_progress_toward_goal():
    assert rewards.termination_penalty("distance", 1000.0, 9.0, 10.0, 0.0, 10.0) == pytest.approx(-1000.0)
    assert rewards.termination_penalty("distance", 1000.0, 9.0, 10.0, 4.0, 10.0) == pytest.approx(-600.0)


def test_unknown_penalty_is_rejected_with_its_key():
    with pytest.raises(ValueError, match="env.reward.penalty"):
        rewards.termination_penalty("speed", 1000.0, 1.0, 10.0, 1.0, 10.0)


def test_step_reward_while_running_is_progress_minus_angular_rates():
    ctx = _ctx(rates=(0.1, -0.2, 0.05))
    total, parts = _reward(RewardConfig(angular_axes=TEXT_AXES), ctx)
    assert parts == {"progress": pytest.approx(5.0), "angular": pytest.approx(-0.3)}
    assert total == pytest.approx(4.7)
    total, parts = _reward(RewardConfig(), ctx)  # the code's roll + yaw
    assert parts["angular"] == pytest.approx(-0.15) and total == pytest.approx(4.85)


def test_step_reward_drops_progress_when_pitch_rate_signals_a_fall():
    ctx = _ctx(rates=(0.0, 3.0, 0.0))
    total, parts = _reward(RewardConfig(angular_axes=TEXT_AXES), ctx)
    assert parts["progress"] == 0.0 and total == pytest.approx(-3.0)
    total, parts = _reward(RewardConfig(), ctx)
    assert parts["progress"] == 0.0 and total == 0.0  # the code's axes do not penalise the pitch rate itself


def test_step_reward_on_failure_is_only_the_penalty():
    total, parts = _reward(RewardConfig(), done=True, t_s=4.0)
    assert parts == {"penalty": pytest.approx(-600.0)} and total == parts["penalty"]
    total, _ = _reward(RewardConfig(penalty="distance"), done=True, x_m=2.5)
    assert total == pytest.approx(-750.0)


def test_reaching_the_goal_gives_zero_and_no_bonus():
    assert _reward(RewardConfig(), done=True, reached_goal=True, x_m=10.0) == (0.0, {})


def test_fall_is_worth_little_progress_at_500_hz():
    # 1 m/s for one step pays 10; a -1000 fall equals 100 steps = 0.2 s at 1 m/s.
    per_step = rewards.weighted_terms(_ctx(dx_m=1.0 * DT, rates=(0.0, 0.0, 0.0)), RewardConfig())["progress"]
    assert math.isclose(1000.0 / per_step * DT * 1.0, 0.2)


def test_velocity_cap_limits_what_progress_pays():
    cfg = RewardConfig(v_max_mps=0.8)
    assert rewards.progress(_ctx(dx_m=0.004), cfg) == pytest.approx(0.8)  # 2 m/s -> 0.8
    assert rewards.progress(_ctx(dx_m=0.001), cfg) == pytest.approx(0.5)  # below the cap
    assert rewards.progress(_ctx(dx_m=-0.002), cfg) == pytest.approx(-1.0)  # backward unchanged


def test_energy_term_charges_each_joule_of_mechanical_work():
    # 8 motors, 30 W in all for one 2 ms step = 0.06 J; weight 2 per J -> -0.12
    ctx = _ctx(motor_torques_nm=np.full(8, 3.0), motor_velocities_radps=np.array([1.25, -1.25] * 4))
    assert ctx.power_w == pytest.approx(30.0) and rewards.energy(ctx, RewardConfig()) == pytest.approx(-0.06)
    total, parts = _reward(RewardConfig(terms={"energy": 2.0}), ctx)
    assert parts["energy"] == pytest.approx(-0.12) and total == pytest.approx(parts["progress"] + parts["angular"] - 0.12)
    assert "energy" not in _reward(RewardConfig(), ctx)[1]  # off by default: the thesis reward
