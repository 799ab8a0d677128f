"""Every preset composes; bad values fail at start with a message naming the key."""

import dataclasses
import subprocess
import sys

import pytest
from hydra.errors import ConfigCompositionException, MissingConfigException

from gaitlab.config import ConfigError, load_config


@pytest.mark.parametrize("env", ["plain", "slope"])
@pytest.mark.parametrize("method", ["direct", "cpg", "cpg_mod"])
def test_every_env_and_method_composes(env, method):
    cfg = load_config([f"env={env}", f"method={method}"])
    assert cfg.env.name == env and cfg.method.name == method
    assert cfg.cpg.gamma == 10.0 and list(cfg.cpg.freq_range) == [1.5, 4.0]
    assert cfg.sim.frequency_hz == 500


def test_slope_env_has_thesis_friction_and_corridor():
    cfg = load_config(["env=slope"])
    assert cfg.env.terrain.lateral_friction == 0.5
    assert cfg.env.corridor_half_width_m == 1.0
    assert cfg.env.reward.falling_pitch_rate_radps == 2.5
    assert cfg.env.time_limit_s == 20.0


def test_unknown_method_lists_the_options():
    with pytest.raises(MissingConfigException, match="method/walk"):
        load_config(["method=walk"])


def test_reversed_freq_range_names_the_key():
    with pytest.raises(ConfigError, match=r"cpg\.freq_range: low must be below high"):
        load_config(["cpg.freq_range=[4.0,1.5]"])


def test_negative_time_limit_names_the_key():
    with pytest.raises(ConfigError, match=r"env\.time_limit_s: must be positive"):
        load_config(["env.time_limit_s=-1"])


def test_unknown_penalty_names_the_choices():
    with pytest.raises(ConfigError, match=r"env\.reward\.penalty.*time = Eq 3.3"):
        load_config(["env.reward.penalty=speed"])


def test_mistyped_key_and_wrong_type_fail_at_composition():
    with pytest.raises(ConfigCompositionException, match="env.time_limt_s"):
        load_config(["env.time_limt_s=3"])
    with pytest.raises(ConfigCompositionException, match="cpg.gamma"):
        load_config(["cpg.gamma=fast"])


def test_command_line_config_error_exits_nonzero_with_one_message():
    result = subprocess.run(
        [sys.executable, "-m", "gaitlab", "task=rollout", "env.time_limit_s=-2"],
        capture_output=True, text=True, timeout=120,
    )
    assert result.returncode == 2
    assert "env.time_limit_s: must be positive" in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize(
    "override, key",
    [
        ("method.action_mapping=linear", "method.action_mapping"),
        ("method.residual_mapping=zero", "method.residual_mapping"),
        ("cpg.init_ranges=[[1.5,5.0]]", "cpg.init_ranges"),
        ("cpg.init_ranges=[[1.5,5.0],[0.1,0.5],[0.01,0.2],[0.3,0.7],[0.0,0.7],[0,0],[0.7,0.7]]", "cpg.init_ranges"),
        ("cpg.init_ranges=[[5.0,1.5],[0.1,0.5],[0.01,0.2],[0.3,0.7],[0.3,0.7],[0,0],[0.7,0.7]]", "cpg.init_ranges"),
        ("eval.extra_policies=[greedy]", "eval.extra_policies"),
        ("eval.model=last", "eval.model"),
        ("eval.model=-5", "eval.model"),
        ("eval.normalizer=best", "eval.normalizer"),
    ],
)
def test_issue_10_switches_reject_bad_values_by_name(override, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        load_config([override])


def test_defaults_follow_the_thesis_code():
    cfg = load_config(["method=cpg_mod"])
    assert cfg.method.action_mapping == "clip" and cfg.method.residual_mapping == "code"
    assert cfg.cpg.init_ranges[0] == [1.5, 5.0] and cfg.cpg.init_ranges[6] == [0.7, 0.7]
    assert cfg.cpg.phase_offsets_rad == pytest.approx([0.0, 4.712389, 3.141593, 1.570796], abs=1e-6)
    assert cfg.env.clip_observations is False and cfg.train.n_envs == 8
    assert cfg.env.reward.angular_weights == [1.0, 0.0, 1.0]  # roll + yaw rates, as the code
    assert load_config(["env=slope"]).env.reward.angular_weights == [1.0, 0.0, 1.0]
    assert cfg.eval.model == "best" and cfg.train.save_best is True
    assert load_config(["method=direct"]).method.action_mapping == "affine"  # the reproduced baseline
    table = load_config(["experiment=table_4_3", "method=cpg"]).train  # Table 4.3: one env, as the code
    assert (table.n_envs, table.vec_env, table.n_workers) == (1, "dummy", 1)


@pytest.mark.parametrize("variant", ["default", "mapping_affine", "n_envs_32", "n_envs_1", "n_envs_8", "init_table", "phase_lead",
                                     "residual_centred", "angular_code", "angular_text", "corridor_code", "obs_clip",
                                     "start_stand", "time_limit_terminal", "gaitlab_v1", "fall_penalty_x5",
                                     "abduction_free", "code_start", "rates_world", "code_env_mod"])
def test_every_ablation_row_composes_and_names_itself(variant):
    cfg = load_config(["experiment=ablation_cpg", f"ablation={variant}", "method=cpg_mod"])
    assert cfg.variant == variant and cfg.experiment_name == "ablation_cpg_r2"
    assert cfg.env.name == "plain" and cfg.train.total_timesteps == 1_000_000


@pytest.mark.parametrize("variant, method, ppo, changed", [
    ("code_env_slope", "cpg_mod", "slope_small", {}),
    ("code_86pct_run", "cpg_mod", "slope_86pct_run", {}),
    ("duty_code", "cpg", "slope_small", {"duty": [0.05, 0.95]}),
    ("penalty_distance", "cpg_mod", "slope_small", {"penalty": "distance"}),
])
def test_slope_ablation_rows_are_the_thesis_codes_slope_env_plus_one_switch(variant, method, ppo, changed):
    cfg = load_config(["experiment=ablation_slope", f"ablation={variant}", f"method={method}"])
    assert (cfg.variant, cfg.experiment_name, cfg.env.name, cfg.ppo.name) == (variant, "ablation_slope", "slope", ppo)
    assert cfg.env.vision and cfg.train.total_timesteps == 5_000_000 and cfg.train.n_envs == 1
    # utils/ramp.py: 2 or 3 m; environments/*_slope.py: stand start, abduction uncommanded; world rates; gym done
    assert cfg.env.terrain.segment_lengths_m == [2.0, 3.0] and cfg.env.start_pose == "stand"
    assert cfg.sim.hold_abduction is False and cfg.env.angular_rate_frame == "world" and cfg.env.time_limit_terminal
    assert cfg.cpg.duty_range == changed.get("duty", [0.5, 0.95])
    assert cfg.env.reward.penalty == changed.get("penalty", "time")
    if ppo == "slope_86pct_run":  # results/modulating_slopeEnv/even_bigger_updates_max4freq/config.json
        assert (cfg.ppo.n_steps, cfg.ppo.batch_size, cfg.ppo.learning_rate) == (65536, 8192, 2e-4)
        assert cfg.ppo.actor_arch == [200, 100] == cfg.ppo.critic_arch


@pytest.mark.parametrize("switch, section, field, gaitlab_value", [
    ("stand", "env", "start_pose", "pattern"),
    ("abduction_free", "sim", "hold_abduction", True),
    ("rates_world", "env", "angular_rate_frame", "body"),
    ("time_limit_terminal", "env", "time_limit_terminal", False),
])
def test_each_slope_screen_row_puts_back_one_gaitlab_default_into_code_env_slope(switch, section, field, gaitlab_value):
    row = load_config(["experiment=ablation_slope_screen", f"ablation=code_env_slope_minus_{switch}"])
    code = load_config(["experiment=ablation_slope_screen", "ablation=code_env_slope"])
    gaitlab = load_config(["experiment=table_4_7", "method=cpg_mod"])
    assert row.variant == f"code_env_slope_minus_{switch}" and row.experiment_name == "ablation_slope_screen"
    assert row.train.total_timesteps == 1_500_000 and row.env.vision and row.ppo == code.ppo == gaitlab.ppo
    assert getattr(getattr(row, section), field) == gaitlab_value == getattr(getattr(gaitlab, section), field)
    assert getattr(getattr(code, section), field) != gaitlab_value
    restored = dataclasses.replace(getattr(code, section), **{field: gaitlab_value})
    assert getattr(row, section) == restored  # the one switch, nothing else
    other = "sim" if section == "env" else "env"
    assert getattr(row, other) == getattr(code, other)


def test_the_slope_screen_gaitlab_reference_is_table_4_7s_setup_and_default_is_not():
    reference = load_config(["experiment=ablation_slope_screen", "ablation=gaitlab_env_slope"])
    code = load_config(["experiment=ablation_slope_screen", "ablation=code_env_slope"])
    table_4_7 = load_config(["experiment=table_4_7", "method=cpg_mod"])
    assert reference.variant == "gaitlab_env_slope" and reference.train.total_timesteps == 1_500_000
    # Table 4.6's PPO values, as the bundle's: the two references differ in the env switches only
    assert reference.ppo == code.ppo == table_4_7.ppo and reference.ppo.n_steps == 16384
    assert reference.env == table_4_7.env and reference.sim == table_4_7.sim and reference.cpg == table_4_7.cpg
    assert reference.env != code.env and reference.sim != code.sim
    # ablation=default keeps env=slope's Table 4.4 values (the screen's default rows of seeds 1-6)
    default = load_config(["experiment=ablation_slope_screen", "ablation=default"])
    assert default.env == table_4_7.env and (default.ppo.n_steps, default.ppo.batch_size) == (65536, 8192)


def test_the_slope_screen_segments_row_restores_the_thesis_texts_2_3_4_m():
    row = load_config(["experiment=ablation_slope_screen", "ablation=code_env_slope_minus_segments_2_3"])
    code = load_config(["experiment=ablation_slope_screen", "ablation=code_env_slope"])
    assert row.env.terrain.segment_lengths_m == [2.0, 3.0, 4.0] and code.env.terrain.segment_lengths_m == [2.0, 3.0]
    assert row.env == dataclasses.replace(code.env, terrain=dataclasses.replace(code.env.terrain,
                                                                                segment_lengths_m=[2.0, 3.0, 4.0]))
    assert row.sim == code.sim and row.eval.episodes == 10 and row.eval.deterministic is False


@pytest.mark.parametrize("preset, table, vision", [("table_4_7_code_env", "table_4_7", True),
                                                  ("table_4_5_code_env", "table_4_5", True),
                                                  ("vision_ablation_code_env", "vision_ablation", False)])
def test_code_env_presets_are_their_table_in_the_code_env_slope_rows_env(preset, table, vision):
    cfg = load_config([f"experiment={preset}", "method=cpg_mod"])
    thesis_table = load_config([f"experiment={table}", "method=cpg_mod"])
    row = load_config(["experiment=ablation_slope", "ablation=code_env_slope"])
    assert (cfg.experiment_name, cfg.variant) == (preset, "code_env_slope")
    assert cfg.ppo == thesis_table.ppo  # Table 4.4 for 4.5, Table 4.6 for 4.7 and the vision ablation
    assert cfg.sim == row.sim and cfg.env == dataclasses.replace(row.env, vision=vision)
    assert cfg.env.vision is thesis_table.env.vision is vision
    assert (cfg.train, cfg.eval) == (thesis_table.train, thesis_table.eval)  # 5·10^6 steps, one env, 50 trials


def test_the_blind_86pct_row_differs_from_code_86pct_run_only_in_vision():
    blind = load_config(["experiment=ablation_slope", "ablation=code_86pct_run_blind"])
    seeing = load_config(["experiment=ablation_slope", "ablation=code_86pct_run"])
    assert blind.variant == "code_86pct_run_blind" and blind.env.vision is False and seeing.env.vision is True
    assert blind.env == dataclasses.replace(seeing.env, vision=False)
    assert (blind.ppo, blind.sim, blind.cpg, blind.train) == (seeing.ppo, seeing.sim, seeing.cpg, seeing.train)


def test_the_code_env_mod_row_is_the_thesis_codes_plain_cpg_mod_env():
    cfg = load_config(["experiment=ablation_cpg", "ablation=code_env_mod", "method=cpg_mod"])
    assert cfg.env.corridor_half_width_m == 0.5 and cfg.env.start_pose == "stand"  # laikago_mod_plain.is_done / reset
    assert cfg.sim.hold_abduction is False and cfg.env.angular_rate_frame == "world"
    assert cfg.env.time_limit_terminal is True and cfg.train.n_envs == 1


def test_table_4_3_code_env_is_table_4_3_with_the_code_env_mod_switches_evaluated_without_the_corridor():
    preset = load_config(["experiment=table_4_3_code_env"])
    row = load_config(["experiment=ablation_cpg", "ablation=code_env_mod", "method=cpg_mod"])
    assert preset.method.name == "cpg_mod" and preset.experiment_name == "table_4_3_code_env"
    assert preset.variant == "code_env_mod" and preset.train.total_timesteps == 3_000_000
    assert (preset.env, preset.sim) == (row.env, row.sim)  # the same env as the ablation row
    assert preset.eval.ignore_corridor is True and row.eval.ignore_corridor is False


@pytest.mark.parametrize("variant, n_envs", [("default", 1), ("angular_text", 1), ("n_envs_8", 8), ("n_envs_32", 32)])
def test_ablation_round_2_trains_one_env_unless_the_row_changes_the_env_count(variant, n_envs):
    train = load_config(["experiment=ablation_cpg", f"ablation={variant}", "method=cpg"]).train
    assert train.n_envs == n_envs and (train.vec_env == "dummy") == (n_envs == 1)


@pytest.mark.parametrize("experiment", ["table_4_3", "table_4_5", "table_4_7", "vision_ablation", "robust_slope",
                                        "energy_slope", "table_4_7_code_env", "table_4_5_code_env",
                                        "vision_ablation_code_env"])
def test_the_thesis_table_presets_train_one_env_as_the_thesis_code_did(experiment):
    train = load_config([f"experiment={experiment}", "method=cpg_mod"]).train  # train.py: DummyVecEnv([one env])
    assert (train.n_envs, train.vec_env, train.n_workers) == (1, "dummy", 1)


@pytest.mark.parametrize("algo", ["ppo", "sac", "td3"])
def test_every_algorithm_composes_with_every_method(algo):
    for method in ("direct", "cpg", "cpg_mod"):
        cfg = load_config([f"algo={algo}", f"method={method}"])
        assert cfg.algo.name == algo and cfg.algo.off_policy == (algo != "ppo")
        # a sweep over algorithms writes each to its own directory; PPO keeps the thesis layout
        assert cfg.run_dir == f"outputs/plain-{method}{'' if algo == 'ppo' else '-' + algo}/seed=0"


def test_off_policy_learners_need_no_ppo_rollout_split_and_bad_values_name_their_key():
    assert load_config(["algo=sac", "train.n_envs=3", "train.vec_env=dummy"]).train.n_envs == 3
    with pytest.raises(ConfigError, match="train.n_envs"):
        load_config(["train.n_envs=3", "train.vec_env=dummy"])  # PPO: 16,384 is not divisible by 3
    with pytest.raises(ConfigError, match=r"algo\.gradient_steps"):
        load_config(["algo=td3", "algo.gradient_steps=0"])
    with pytest.raises(ConfigError, match=r"algo\.name"):
        load_config(["algo.name=ddpg"])


@pytest.mark.parametrize("experiment, env, noisy, energy", [("robust_plain", "plain", True, 0.0),
                                                            ("energy_plain", "plain", False, 5.0),
                                                            ("robust_slope", "slope", True, 0.0),
                                                            ("energy_slope", "slope", False, 5.0)])
def test_issue_13_training_presets_change_only_what_they_study(experiment, env, noisy, energy):
    cfg = load_config([f"experiment={experiment}"])
    assert (cfg.env.name, cfg.method.name, cfg.experiment_name) == (env, "cpg_mod", experiment)
    assert cfg.env.noise.active == noisy and cfg.env.randomize.active == noisy
    assert cfg.env.reward.energy_weight == energy and cfg.env.push.impulse_ns == 0
    assert cfg.train.n_envs == 1  # as the preset it perturbs (Table 4.3, Table 4.7)
    if noisy:
        assert (cfg.env.noise.imu_angle_std_rad, cfg.env.noise.imu_rate_std_radps) == (0.05, 0.2)
        assert cfg.env.randomize.friction == [0.4, 1.0] and cfg.eval.noise.active is False  # evaluated as trained


@pytest.mark.parametrize("name", ["imu_noise", "imu_noise_x2", "friction", "friction_low", "payload", "latency",
                                  "push_15", "push_30", "target", "motor_noise_003", "motor_noise_008",
                                  "motor_noise_015"])
def test_every_robustness_setting_names_itself_and_perturbs_only_the_evaluation(name):
    cfg = load_config(["task=evaluate", f"perturb={name}"])
    assert cfg.eval.tag
    assert cfg.eval.noise.active or cfg.eval.randomize.active or cfg.eval.push.active
    assert not (cfg.env.noise.active or cfg.env.randomize.active or cfg.env.push.active)


@pytest.mark.parametrize("name, noisy, friction", [("clean", False, None), ("friction_low", False, [0.3, 0.3]),
                                                    ("imu_noise", True, None)])
def test_robustness_sweep_evaluates_a_noisy_run_under_exactly_the_named_setting(name, noisy, friction):
    from gaitlab.learn.evaluate import evaluation_env

    trained = load_config(["experiment=robust_plain"])  # IMU/joint noise, bias, friction [0.4, 1.0], payload, ...
    sweep = load_config(["experiment=robustness", f"perturb={name}", "run_dir=unused"])
    env = evaluation_env(dataclasses.replace(trained, eval=sweep.eval))  # as run_evaluate combines them
    assert env.noise.active == noisy and env.noise.joint_angle_std_rad == 0 and env.noise.imu_bias_std_rad == 0
    assert env.randomize.friction == friction and env.randomize.payload_kg is None and not env.push.active


def test_algorithm_sweeps_put_each_algorithm_in_its_own_sweep_directory():
    from hydra import compose, initialize_config_dir

    from gaitlab.config import CONF_DIR, register_configs

    register_configs()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        subdirs = {algo: compose("config", overrides=[f"algo={algo}", "method=cpg_mod"],
                                 return_hydra_config=True).hydra.sweep.subdir for algo in ("ppo", "sac", "td3")}
    assert subdirs == {"ppo": "plain-cpg_mod/seed=0", "sac": "plain-cpg_mod-sac/seed=0", "td3": "plain-cpg_mod-td3/seed=0"}


@pytest.mark.parametrize("experiment, env, vision, budget", [("table_4_3", "plain", False, 3_000_000),
                                                             ("table_4_5", "slope", True, 5_000_000),
                                                             ("table_4_7", "slope", True, 5_000_000),
                                                             ("vision_ablation", "slope", False, 5_000_000)])
def test_table_presets_carry_the_issues_budgets(experiment, env, vision, budget):
    cfg = load_config([f"experiment={experiment}", "method=cpg_mod"])
    assert (cfg.env.name, cfg.env.vision, cfg.train.total_timesteps) == (env, vision, budget)
    assert cfg.experiment_name == experiment


def test_the_basin_screen_is_round_2_cut_to_half_a_million_steps():
    screen = load_config(["experiment=ablation_screen", "ablation=start_stand"])
    full = load_config(["experiment=ablation_cpg", "ablation=start_stand"])
    assert (screen.experiment_name, screen.train.total_timesteps, screen.eval.episodes) == ("ablation_screen", 500_000, 10)
    assert screen.env == full.env and screen.ppo == full.ppo and screen.method == full.method
    assert screen.train.n_envs == full.train.n_envs == 1 and screen.env.start_pose == "stand"


def test_every_task_has_one_runner_and_the_error_lists_them_all():
    from gaitlab.app import TASK_RUNNERS, run_task
    from gaitlab.config import TASKS

    assert sorted(TASK_RUNNERS) == sorted(TASKS)
    cfg = load_config()
    cfg.task = "unknown"  # past the schema's check, as a stale caller would
    with pytest.raises(ConfigError) as error:
        run_task(cfg)
    assert all(task in str(error.value) for task in TASKS)


def test_execution_only_keys_come_from_the_field_marks():
    import dataclasses

    from gaitlab.config import EXECUTION_ONLY, EXECUTION_ONLY_KEYS, TrainConfig, marked_keys

    assert EXECUTION_ONLY_KEYS == marked_keys(EXECUTION_ONLY)
    marked = {f.name for f in dataclasses.fields(TrainConfig) if f.metadata.get(EXECUTION_ONLY)}
    assert {"progress_bar", "update_threads", "checkpoint_every", "video_every"} <= marked
    assert "n_envs" not in marked and "total_timesteps" not in marked  # they shape what is learnt
    assert {"train.update_threads", "eval.n_workers", "collect.progress_bar"} <= set(EXECUTION_ONLY_KEYS)


def test_flatten_gives_dotted_keys_with_tuples():
    from gaitlab.config import flatten

    flat = flatten(load_config(["env=slope"]))
    assert flat["env.terrain.ramp_pitch_deg"] == (5.0, 10.0)
    assert flat["env.name"] == "slope" and flat["seed"] == 0
