"""task=bench measures real costs: env slower than the physics inside it, vision dearer, PPO rows."""

import pytest

from gaitlab.bench import run_bench
from gaitlab.config import ConfigError, load_config
from gaitlab.learn.throughput import parse_setting, training_rate

pytestmark = pytest.mark.slow  # real trainings through the worker pool and SB3's off-policy updates


def test_bench_env_rows_compare_each_env_with_its_own_physics():
    rows = run_bench(load_config(["task=bench", "bench.steps=200", "bench.repeats=1", "bench.train_timesteps=0"]))
    plain_and_slope = [row for row in rows if not row.get("vision")]
    assert {(row["env"], row["method"]) for row in plain_and_slope} == {
        (env, method) for env in ("plain", "slope") for method in ("direct", "cpg", "cpg_mod")}
    for row in plain_and_slope:
        assert 1.0 < row["cost_ratio"] < 3.0  # the env adds work on top of stepSimulation, not orders of it
        assert row["physics_steps_per_s"] > row["env_steps_per_s"] > 0
    (vision,) = [row for row in rows if row.get("vision")]
    assert vision["vision_cost_ratio"] > 1.0 and vision["render_ms"] > 0 and vision["encode_ms"] > 0


def test_training_rate_runs_real_ppo_updates_through_the_worker_pool():
    cfg = load_config(["env=plain", "method=cpg_mod", "ppo.n_steps=128", "ppo.batch_size=64",
                       "train.n_envs=4", "train.n_workers=2"])
    assert training_rate(cfg, 256) > 0


def test_train_settings_must_name_envs_vec_env_and_workers():
    assert parse_setting("32/subproc/2") == (32, "subproc", 2)
    with pytest.raises(ConfigError, match="bench.train_settings"):
        parse_setting("32-subproc")


@pytest.mark.parametrize("algo", ["sac", "td3"])
def test_training_rate_runs_real_off_policy_updates(algo):
    cfg = load_config(["env=plain", "method=cpg_mod", f"algo={algo}", "train.n_envs=2", "train.vec_env=dummy",
                       "algo.learning_starts=50", "algo.train_freq=4", "algo.gradient_steps=4",
                       "algo.net_arch=[16,16]", "algo.batch_size=32"])
    assert training_rate(cfg, 200) > 0
