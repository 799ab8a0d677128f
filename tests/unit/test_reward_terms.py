"""The reward-term registry: names, weights in env.reward.terms, old spellings, old runs' configs."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from omegaconf import OmegaConf

from gaitlab.config import Config, ConfigError, RewardConfig, complete_saved_config, load_config, to_config
from gaitlab.config.env import REWARD_TERM_WEIGHTS
from gaitlab.envs import rewards

DT = 1.0 / 500
OLD_RUN = Path(__file__).parent.parent / "fixtures" / "analysis" / "multirun" / "table_4_3" / "plain-cpg" / "seed=0"


def _ctx(**kwargs):
    values = dict(dx_m=0.003, dt_s=DT, body_rate_radps=(0.4, -0.7, 0.2), falling=False,
                  motor_torques_nm=np.linspace(-4.0, 4.0, 8), motor_velocities_radps=np.linspace(3.0, -2.0, 8))
    return rewards.StepContext(**{**values, **kwargs})


def _old_formula(ctx, progress_weight, angular_weights, energy_weight):
    """The reward before the registry: w_p v - w . |rates| - w_e P dt."""
    rates = np.abs(ctx.body_rate_radps)
    return progress_weight * ctx.dx_m / ctx.dt_s - float(np.dot(angular_weights, rates)) - energy_weight * ctx.power_w * DT


def _saved_old_config(**reward):
    saved = yaml.safe_load((OLD_RUN / "config.yaml").read_text())
    saved["env"]["reward"].update(reward)
    return saved


def test_every_registered_term_has_a_default_weight_and_every_weight_a_term():
    assert list(rewards.REWARD_TERMS) == list(REWARD_TERM_WEIGHTS)
    assert rewards.PENALTY not in rewards.REWARD_TERMS  # the fall penalty stays outside the terms


def test_a_term_needs_a_free_name_with_a_default_weight():
    with pytest.raises(ValueError, match="already taken"):
        rewards.reward_term("progress")(lambda ctx, cfg: 0.0)
    with pytest.raises(ValueError, match="REWARD_TERM_WEIGHTS"):
        rewards.reward_term("not_configured")(lambda ctx, cfg: 0.0)


def test_the_defaults_are_eq_3_3_with_the_thesis_codes_axes():
    reward = load_config([]).env.reward
    weighted = {name: weight for name, weight in reward.terms.items() if weight}  # the extensions are off
    assert weighted == {"progress": 10.0, "angular": 1.0} and reward.angular_axes == [1.0, 0.0, 1.0]
    assert rewards.active_terms(reward) == ("progress", "angular")


def test_unknown_term_names_and_negative_weights_fail_by_key():
    with pytest.raises(ConfigError, match=r"env\.reward\.terms\.speed: unknown reward term; known terms: progress, angular"):
        load_config(["+env.reward.terms.speed=1.0"])
    with pytest.raises(ConfigError, match=r"env\.reward\.terms\.energy: must be >= 0"):
        load_config(["env.reward.terms.energy=-1.0"])


def test_weighted_terms_weigh_skip_zero_weights_and_sum_to_the_step_reward():
    cfg = RewardConfig(terms={"progress": 3.0, "angular": 0.0, "energy": 2.0})
    ctx = _ctx()
    parts = rewards.weighted_terms(ctx, cfg)
    assert list(parts) == ["progress", "energy"]
    assert parts["progress"] == 3.0 * rewards.progress(ctx, cfg) and parts["energy"] == 2.0 * rewards.energy(ctx, cfg)
    total, step_parts = rewards.step_reward(cfg, ctx, done=False, reached_goal=False, t_s=1.0, t_max_s=10.0,
                                            x_m=1.0, goal_m=10.0)
    assert step_parts == parts and total == parts["progress"] + parts["energy"]


@pytest.mark.parametrize("override, terms, axes", [
    ("env.reward.energy_weight=0.5", {"energy": 0.5}, [1.0, 0.0, 1.0]),
    ("env.reward.progress_weight=20", {"progress": 20.0}, [1.0, 0.0, 1.0]),
    ("env.reward.angular_weights=[1.0,1.0,0.0]", {"angular": 1.0}, [1.0, 1.0, 0.0]),
])
def test_old_spellings_on_the_command_line_set_their_terms_and_mirror_them(override, terms, axes):
    reward = load_config([override]).env.reward
    assert reward.terms == {**REWARD_TERM_WEIGHTS, **terms} and reward.angular_axes == axes
    assert (reward.progress_weight, reward.angular_weights, reward.energy_weight) == (
        reward.terms["progress"], axes, reward.terms["energy"])


def test_an_old_spelling_that_contradicts_its_set_term_fails():
    assert load_config(["experiment=energy_plain", "env.reward.energy_weight=5"]).env.reward.terms["energy"] == 5.0
    with pytest.raises(ConfigError, match=r"env\.reward\.energy_weight: .*set only env\.reward\.terms\.energy"):
        load_config(["experiment=energy_plain", "env.reward.energy_weight=3"])


def test_the_schema_holds_no_old_spelling_so_a_composed_config_shows_only_the_terms():
    from hydra import compose, initialize_config_dir

    from gaitlab.config import CONF_DIR, register_configs

    register_configs()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        reward = compose(config_name="config", overrides=["ablation=angular_text", "experiment=ablation_cpg"]).env.reward
    assert reward.angular_axes == [1.0, 1.0, 0.0]
    assert (reward.progress_weight, reward.angular_weights, reward.energy_weight) == (None, None, None)


@pytest.mark.parametrize("old", [
    {},  # the fixture as saved (gaitlab's first version): the text's axes, no energy
    {"angular_weights": [1.0, 0.0, 1.0]},  # the thesis code's axes
    {"energy_weight": 5.0, "progress_weight": 10.0},  # experiment=energy_plain
])
def test_an_old_runs_config_loads_with_its_weights_as_terms_and_pays_the_same(old):
    saved = _saved_old_config(**old)
    completed = complete_saved_config(saved)
    assert "terms" not in saved["env"]["reward"]
    reward = to_config(OmegaConf.merge(OmegaConf.structured(Config), completed)).env.reward
    before = saved["env"]["reward"]
    assert reward.terms == {**REWARD_TERM_WEIGHTS, "progress": before["progress_weight"], "angular": 1.0,
                            "energy": before["energy_weight"]}
    assert reward.angular_axes == before["angular_weights"]
    assert completed["env"]["reward"]["energy_weight"] == before["energy_weight"]  # analysis reads the old keys still
    ctx = _ctx()
    total, _ = rewards.step_reward(reward, ctx, done=False, reached_goal=False, t_s=1.0, t_max_s=10.0, x_m=1.0, goal_m=10.0)
    assert total == pytest.approx(_old_formula(ctx, before["progress_weight"], before["angular_weights"],
                                               before["energy_weight"]), rel=1e-12)


def test_a_saved_config_with_terms_is_read_as_saved():
    saved = _saved_old_config(terms={"progress": 10.0, "angular": 2.0, "energy": 1.0}, angular_axes=[0.0, 1.0, 0.0],
                              progress_weight=10.0, angular_weights=[0.0, 2.0, 0.0], energy_weight=1.0)
    reward = to_config(OmegaConf.merge(OmegaConf.structured(Config), complete_saved_config(saved))).env.reward
    assert reward.terms == {**REWARD_TERM_WEIGHTS, "progress": 10.0, "angular": 2.0, "energy": 1.0}
    assert reward.angular_axes == [0.0, 1.0, 0.0]


def test_action_rate_is_minus_the_squared_change_of_the_action():
    cfg = RewardConfig()
    ctx = _ctx(action=np.array([0.5, -0.5, 1.0]), previous_action=np.array([0.0, 0.5, 1.0]))
    assert rewards.action_rate(ctx, cfg) == pytest.approx(-1.25)  # 0.5^2 + 1^2
    assert rewards.action_rate(_ctx(action=np.array([0.5, -0.5, 1.0])), cfg) == 0.0  # an episode's first step
    assert "action_rate" not in rewards.weighted_terms(ctx, cfg)  # weight 0 by default
    assert rewards.weighted_terms(ctx, RewardConfig(terms={"action_rate": 0.1}))["action_rate"] == pytest.approx(-0.125)


def _rollout(*overrides, steps=25):
    from gaitlab.envs.locomotion import LocomotionEnv

    env = LocomotionEnv(load_config(["method=cpg", "env.time_limit_s=0.05", *overrides]))
    actions = np.random.default_rng(0).uniform(-1, 1, size=(steps, 7)).astype(np.float32)
    try:
        env.reset(seed=0)
        rewards_ = [env.step(action)[1] for action in actions]
    finally:
        env.close()
    return np.array(rewards_), actions.astype(np.float64)


def test_action_rate_at_weight_0_leaves_the_rewards_as_they_were_and_is_paid_per_change():
    default, actions = _rollout()
    np.testing.assert_array_equal(_rollout("env.reward.terms.action_rate=0.0")[0], default)
    weighted, _ = _rollout("env.reward.terms.action_rate=0.1")
    change = -0.1 * (np.diff(actions, axis=0) ** 2).sum(axis=1)  # from the second step on
    np.testing.assert_allclose(weighted[1:-1], default[1:-1] + change[:-1], rtol=0, atol=1e-12)
    assert weighted[0] == default[0] and weighted[-1] == default[-1]  # no previous action; the final step pays the penalty only


def test_velocity_tracking_is_legged_gyms_exp_kernel():
    cfg = load_config(["env.reward.terms.velocity_tracking=1", "env.reward.tracking_velocity_mps=1.0",
                       "env.reward.tracking_sigma=0.25"]).env.reward
    at_target = rewards.velocity_tracking(_ctx(dx_m=1.0 * DT), cfg)
    slow = rewards.velocity_tracking(_ctx(dx_m=0.5 * DT), cfg)
    assert at_target == pytest.approx(1.0)
    assert slow == pytest.approx(np.exp(-0.25 / 0.25))  # error 0.5 m/s: exp(-1)
    assert rewards.velocity_tracking(_ctx(dx_m=1.0 * DT, falling=True), cfg) == 0.0
    assert "velocity_tracking" in rewards.weighted_terms(_ctx(), cfg)


def test_termination_zero_and_only_positive_rewards():
    thesis = load_config().env.reward
    legged = load_config(["env.reward.penalty=none", "env.reward.only_positive=true"]).env.reward
    done = dict(done=True, reached_goal=False, t_s=2.0, t_max_s=10.0, x_m=1.0, goal_m=10.0)
    assert rewards.step_reward(thesis, _ctx(), **done)[0] == pytest.approx(-1000 + 1000 * 2.0 / 10.0)  # Eq 3.3
    assert rewards.step_reward(legged, _ctx(), **done) == (0.0, {"penalty": 0.0})
    running = dict(done=False, reached_goal=False, t_s=2.0, t_max_s=10.0, x_m=1.0, goal_m=10.0)
    backwards = _ctx(dx_m=-0.002)  # 10 * -1 m/s minus the angular term: negative
    assert rewards.step_reward(thesis, backwards, **running)[0] < 0
    total, parts = rewards.step_reward(legged, backwards, **running)
    assert total == 0.0 and parts["progress"] < 0  # the total is clipped, the parts say what each paid
    forwards = _ctx(dx_m=0.003)
    assert rewards.step_reward(legged, forwards, **running)[0] == rewards.step_reward(thesis, forwards, **running)[0]


def test_the_new_reward_settings_are_checked_by_key():
    for override, key in (("env.reward.tracking_sigma=0", "tracking_sigma"), ("env.reward.penalty=zero", "penalty"),
                          ("env.reward.tracking_velocity_mps=-1", "tracking_velocity_mps")):
        with pytest.raises(ConfigError, match=key):
            load_config([override])


def test_heading_costs_the_yaw_and_the_offset_from_the_line():
    cfg = load_config(["env.reward.terms.heading=2", "env.reward.lateral_weight=0.5"]).env.reward
    assert rewards.heading(_ctx(), cfg) == 0.0  # facing +x on the centre line
    assert rewards.heading(_ctx(yaw_rad=-0.3, y_m=0.4), cfg) == pytest.approx(-(0.3 + 0.5 * 0.4))
    assert rewards.weighted_terms(_ctx(yaw_rad=0.1), cfg)["heading"] == pytest.approx(-0.2)
