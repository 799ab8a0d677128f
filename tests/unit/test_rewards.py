"""Eq 3.3 / Eq 4.1 reward terms on hand-built states."""

import math

import pytest

from gaitlab.config import RewardConfig
from gaitlab.envs import rewards

DT = 1.0 / 500


def test_progress_reward_is_ten_times_forward_velocity():
    # 2 mm in one 2 ms step is 1 m/s -> 10 (DESIGN §4.2).
    assert rewards.progress_reward(0.002, DT, 10.0, falling=False) == pytest.approx(10.0)
    assert rewards.progress_reward(-0.001, DT, 10.0, falling=False) == pytest.approx(-5.0)


def test_progress_reward_is_nullified_while_falling():
    assert rewards.progress_reward(0.002, DT, 10.0, falling=True) == 0.0


def test_falling_flag_uses_absolute_pitch_rate_threshold():
    assert rewards.is_falling(2.01, 2.0) and rewards.is_falling(-2.6, 2.5)
    assert not rewards.is_falling(1.99, 2.0) and not rewards.is_falling(-2.4, 2.5)


def test_angular_penalty_uses_roll_and_yaw_rates_by_default_as_the_thesis_code():
    weights = RewardConfig().angular_weights  # the code's |w_roll| + |w_yaw|; the text's roll + pitch is [1, 1, 0]
    assert rewards.angular_penalty((0.3, -0.4, 5.0), weights) == pytest.approx(5.3)
    assert rewards.angular_penalty((0.3, -0.4, 5.0), [1.0, 1.0, 0.0]) == pytest.approx(0.7)
    assert rewards.angular_penalty((0.3, -0.4, 5.0), [1.0, 1.0, 0.5]) == pytest.approx(3.2)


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


def _reward(cfg, **overrides):
    args = dict(dx_m=0.001, dt_s=DT, body_rate_radps=(0.1, -0.2, 0.0), done=False, reached_goal=False,
                t_s=1.0, t_max_s=10.0, x_m=2.0, goal_m=10.0)
    args.update(overrides)
    return rewards.step_reward(cfg, **args)


TEXT_AXES = [1.0, 1.0, 0.0]  # Eq 3.3 as written: |w_x| + |w_y| (roll, pitch)


def test_step_reward_while_running_is_progress_minus_angular_rates():
    rates = (0.1, -0.2, 0.05)
    total, progress, angular, penalty, _ = _reward(RewardConfig(angular_weights=TEXT_AXES), body_rate_radps=rates)
    assert progress == pytest.approx(5.0) and angular == pytest.approx(-0.3) and penalty == 0.0
    assert total == pytest.approx(4.7)
    total, _, angular, _, _ = _reward(RewardConfig(), body_rate_radps=rates)  # the code's roll + yaw
    assert angular == pytest.approx(-0.15) and total == pytest.approx(4.85)


def test_step_reward_drops_progress_when_pitch_rate_signals_a_fall():
    total, progress, _, _, _ = _reward(RewardConfig(angular_weights=TEXT_AXES), body_rate_radps=(0.0, 3.0, 0.0))
    assert progress == 0.0 and total == pytest.approx(-3.0)
    total, progress, _, _, _ = _reward(RewardConfig(), body_rate_radps=(0.0, 3.0, 0.0))
    assert progress == 0.0 and total == 0.0  # the code's axes do not penalise the pitch rate itself


def test_step_reward_on_failure_is_only_the_penalty():
    total, progress, angular, penalty, _ = _reward(RewardConfig(), done=True, t_s=4.0)
    assert (progress, angular) == (0.0, 0.0)
    assert total == penalty == pytest.approx(-600.0)
    total, *_ = _reward(RewardConfig(penalty="distance"), done=True, x_m=2.5)
    assert total == pytest.approx(-750.0)


def test_reaching_the_goal_gives_zero_and_no_bonus():
    assert _reward(RewardConfig(), done=True, reached_goal=True, x_m=10.0) == (0.0, 0.0, 0.0, 0.0, 0.0)


def test_fall_is_worth_little_progress_at_500_hz():
    # DESIGN §5: 1 m/s for one step pays 10; a -1000 fall equals 100 steps = 0.2 s at 1 m/s.
    per_step = rewards.progress_reward(1.0 * DT, DT, 10.0, falling=False)
    assert math.isclose(1000.0 / per_step * DT * 1.0, 0.2)


def test_velocity_cap_limits_what_progress_pays():
    cfg = RewardConfig(v_max_mps=0.8)
    assert rewards.progress_reward(0.004, DT, 10.0, False, cfg.v_max_mps) == pytest.approx(8.0)  # 2 m/s -> 0.8
    assert rewards.progress_reward(0.001, DT, 10.0, False, cfg.v_max_mps) == pytest.approx(5.0)  # below the cap
    assert rewards.progress_reward(-0.002, DT, 10.0, False, cfg.v_max_mps) == pytest.approx(-10.0)  # backward unchanged


def test_energy_term_charges_each_joule_of_mechanical_work():
    # 8 motors, 30 W in all for one 2 ms step = 0.06 J; weight 2 per J -> -0.12
    total, progress, angular, _, energy = _reward(RewardConfig(energy_weight=2.0), power_w=30.0)
    assert energy == pytest.approx(-0.12) and total == pytest.approx(progress + angular - 0.12)
    assert _reward(RewardConfig(), power_w=30.0)[4] == 0.0  # off by default: the thesis reward
