"""Evaluation policies: the expected clipped action (closed form), the evaluation order, and
the latent ablations of eval.latent."""

import numpy as np
import pytest

from gaitlab.config import load_config
from gaitlab.learn.evaluate import evaluation_policies
from gaitlab.learn.policy import expected_clipped


def test_expected_clipped_action_matches_monte_carlo():
    rng = np.random.default_rng(0)
    mean = np.array([0.0, 0.3, -2.0, 1.4, 0.5])
    std = np.array([1.0, 0.1, 0.5, 2.0, 0.3])
    low, high = np.array([0.0, 0.0, -1.0, 0.5, 0.5]), np.array([1.0, 0.5, 1.0, 0.95, 0.7])
    samples = np.clip(mean + std * rng.standard_normal((400_000, 5)), low, high)
    np.testing.assert_allclose(expected_clipped(mean, std, low, high), samples.mean(axis=0), atol=3e-3)


def test_expected_clipped_action_of_an_untrained_policy_sits_above_the_low_corner():
    # mean 0, std 1 on [0, 1]: half the mass clips to 0; E = P(X > 1) + phi(0) - phi(1)
    value = expected_clipped(np.zeros(1), np.ones(1), np.zeros(1), np.ones(1))[0]
    assert value == pytest.approx(0.1586553 + 0.3989423 - 0.2419707, abs=1e-6)


def test_expected_clipped_action_tends_to_the_clipped_mean_as_std_vanishes():
    mean = np.array([-0.5, 0.2, 3.0])
    low, high = np.zeros(3), np.ones(3)
    np.testing.assert_allclose(expected_clipped(mean, np.full(3, 1e-6), low, high), np.clip(mean, low, high), atol=1e-6)


def test_main_policy_comes_first_and_extras_do_not_repeat_it():
    assert evaluation_policies(load_config([])) == ["deterministic", "stochastic", "expected"]
    cfg = load_config(["eval.deterministic=false", "eval.extra_policies=[stochastic,expected,expected]"])
    assert evaluation_policies(cfg) == ["stochastic", "expected"]



def test_a_worker_that_cannot_load_the_run_fails_the_evaluation_instead_of_respawning(tmp_path):
    # multiprocessing.Pool restarts a worker whose initializer raised, for ever; the error must
    # reach the parent (here: a run directory with no trained policy in it). A subprocess, so a
    # regression fails on the timeout instead of hanging the test session.
    import subprocess
    import sys

    (tmp_path / "config.yaml").write_text("seed: 0\n")
    script = (
        "import sys; from pathlib import Path; from gaitlab.config import load_config; "
        "from gaitlab.learn.evaluate import run_trials; "
        "cfg = load_config(['env=plain', 'method=cpg', 'eval.episodes=2', 'eval.n_workers=2']); "
        "run_trials(cfg, Path(sys.argv[1]), 'final', 'deterministic')"
    )
    done = subprocess.run([sys.executable, "-c", script, str(tmp_path)], capture_output=True, text=True, timeout=120)
    assert done.returncode != 0
    assert "ConfigError" in done.stderr and "has not finished training" in done.stderr


class CountingLatent:
    """A latent source that counts its calls and returns the call number in every entry."""

    def __init__(self, dim: int = 16) -> None:
        self.calls, self.dim = 0, dim

    def __call__(self, client, state):
        self.calls += 1
        return np.full(self.dim, float(self.calls))


def _latent_calls(latent: str, steps: int = 120) -> tuple[int, np.ndarray]:
    import dataclasses

    from gaitlab.envs.locomotion import LocomotionEnv
    from gaitlab.learn.evaluate import evaluation_env

    cfg = load_config(["env=slope", "method=cpg_mod", f"eval.latent={latent}"])
    cfg = dataclasses.replace(cfg, env=evaluation_env(cfg))
    source = CountingLatent(cfg.env.latent_dim)
    env = LocomotionEnv(cfg, latent_source=source, evaluation=True)
    try:
        env.reset(seed=0)
        for _ in range(steps):
            obs, _, terminated, truncated, _ = env.step(np.zeros(env.action_space.shape))
            assert not (terminated or truncated)
        return source.calls, obs[-cfg.env.latent_dim:]
    finally:
        env.close()


def test_reset_only_latent_is_the_first_images_for_the_whole_trial():
    assert load_config(["env=slope"]).env.latent_every_steps == 50  # the thesis's refresh period
    calls, latent = _latent_calls("live")
    assert calls == 1 + 120 // 50 and np.all(latent == 3.0)  # reset, then steps 50 and 100
    calls, latent = _latent_calls("reset_only")
    assert calls == 1 and np.all(latent == 1.0)


def test_mean_latent_zeroes_only_the_normalised_latent_and_leaves_the_caller_s_array_alone():
    from gaitlab.learn.policy import WithoutLatent

    seen = []
    blind = WithoutLatent(lambda obs: seen.append(obs) or obs[:2], latent_dim=3)
    obs = np.arange(1.0, 8.0)[None]  # one env: 4 state entries, then a 3-d latent
    blind(obs)
    assert seen[0].tolist() == [[1.0, 2.0, 3.0, 4.0, 0.0, 0.0, 0.0]]
    assert obs.tolist() == [[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]]


def test_latent_ablation_of_a_blind_run_or_an_unknown_mode_is_a_config_error():
    from gaitlab.config import ConfigError
    from gaitlab.learn.evaluate import evaluation_env

    with pytest.raises(ConfigError, match="eval.latent=mean: the run has no vision"):
        evaluation_env(load_config(["env=plain", "eval.latent=mean"]))
    with pytest.raises(ConfigError, match="eval.latent"):
        load_config(["eval.latent=shuffled"])


# ------------------------------------------------------------------------------------------
# gSDE (SAC's preset): stochastic trials redraw the exploration noise as training did


class _Unnormalized:
    @staticmethod
    def normalize_obs(obs):
        return obs


def _sac(env, **kwargs):
    from stable_baselines3 import SAC

    return SAC("MlpPolicy", env, use_sde=True, buffer_size=100, learning_starts=0,
               policy_kwargs={"net_arch": [8, 8]}, seed=0, device="cpu", **kwargs)


def test_gsde_noise_is_redrawn_at_trainings_rollout_period():
    from stable_baselines3 import PPO, TD3

    from gaitlab.learn.policy import GsdeSampledPolicy, WithoutLatent, action_fn, gsde_resample_steps, start_trial

    sac = _sac("Pendulum-v1", train_freq=8)
    assert gsde_resample_steps(sac) == 8  # one draw per collect_rollouts call of train_freq steps
    assert gsde_resample_steps(_sac("Pendulum-v1", train_freq=8, sde_sample_freq=3)) == 3
    assert gsde_resample_steps(PPO("MlpPolicy", "Pendulum-v1", n_steps=64, batch_size=64, use_sde=True)) == 64
    assert not isinstance(action_fn(sac, "deterministic"), GsdeSampledPolicy)
    assert not isinstance(action_fn(TD3("MlpPolicy", "Pendulum-v1", buffer_size=100), "stochastic"), GsdeSampledPolicy)

    obs = np.array([1.0, 0.0, 0.5], dtype=np.float32)
    first = sac.predict(obs, deterministic=False)[0]
    assert np.array_equal(first, sac.predict(obs, deterministic=False)[0])  # predict alone never redraws
    act = action_fn(sac, "stochastic")
    assert isinstance(act, GsdeSampledPolicy)
    start_trial(act, seed=4)
    draws = [act(obs) for _ in range(17)]
    changed = [i for i in range(1, 17) if not np.array_equal(draws[i], draws[i - 1])]
    assert changed == [8, 16]  # redrawn at steps 0, 8 and 16 only
    assert not np.array_equal(draws[0], first)

    blind = WithoutLatent(act, latent_dim=1)  # eval.latent=mean keeps the schedule: a new trial redraws at once
    start_trial(blind, seed=4)
    assert act.steps == 0
    assert np.array_equal(blind(obs[None]), act.model.predict(np.array([[1.0, 0.0, 0.0]], dtype=np.float32),
                                                             deterministic=False)[0])
    assert act.steps == 1


def test_stochastic_sac_trials_differ_by_seed_and_repeat_with_it():
    # direct control on plain resets the same way for every seed, so before the redraw all 50
    # stochastic trials of a SAC run were one trial (multirun/offpolicy/plain-direct-sac/seed=0)
    from gaitlab.envs.locomotion import LocomotionEnv
    from gaitlab.learn.evaluate import run_trial
    from gaitlab.learn.policy import action_fn

    env = LocomotionEnv(load_config(["method=direct", "env.eval_time_limit_s=0.2"]), evaluation=True)
    try:
        model = _sac(env, train_freq=8)
        act = action_fn(model, "stochastic")
        final = [run_trial(env, act, _Unnormalized(), seed)[0]["final_x_m"] for seed in (1, 2, 1)]
        frozen_act = lambda obs: model.predict(obs, deterministic=False)[0]  # noqa: E731 - predict alone, no redraw
        frozen = [run_trial(env, frozen_act, _Unnormalized(), seed)[0]["final_x_m"] for seed in (1, 2)]
    finally:
        env.close()
    assert final[0] == final[2] and final[0] != final[1]
    assert frozen[0] == frozen[1]


@pytest.mark.parametrize("mapping", ["code", "centred"])
def test_zero_residuals_keep_the_cpg_part_of_the_action_and_command_no_residual(mapping):
    from gaitlab.envs.actions import make_action_model
    from gaitlab.learn.policy import WithoutResiduals

    cfg = load_config(["method=cpg_mod", f"method.residual_mapping={mapping}", "eval.residuals=zero"])
    actions = make_action_model(cfg.method, cfg.cpg, 0.002)
    raw = np.random.default_rng(0).uniform(-1.0, 1.0, (1, 15))
    assert np.abs(actions.residuals(raw[0])).max() > 0.01  # the policy's own residuals are not zero
    wrapped = WithoutResiduals(lambda obs: raw, actions.spec.residual_block, actions.zero_residual_action())(np.zeros((1, 3)))
    np.testing.assert_array_equal(wrapped[:, :7], raw[:, :7])
    np.testing.assert_array_equal(actions.residuals(wrapped[0]), np.zeros(8))
    assert np.abs(actions.residuals(raw[0])).max() > 0.01  # the caller's action is left alone


def test_zero_residuals_of_a_method_without_them_or_an_unknown_mode_is_a_config_error():
    from gaitlab.config import ConfigError
    from gaitlab.learn.evaluate import evaluation_env

    with pytest.raises(ConfigError, match="eval.residuals=zero: method cpg has no residuals"):
        evaluation_env(load_config(["method=cpg", "eval.residuals=zero"]))
    with pytest.raises(ConfigError, match="eval.residuals"):
        load_config(["method=cpg_mod", "eval.residuals=halved"])
    assert evaluation_env(load_config(["method=cpg_mod", "perturb=residuals_zero"])).name == "plain"


def _saved_normalizer(path, mean: float) -> None:
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    normalizer = VecNormalize(DummyVecEnv([lambda: gym.make("Pendulum-v1")]))
    normalizer.obs_rms.mean[:] = mean
    path.parent.mkdir(parents=True, exist_ok=True)
    normalizer.save(str(path))


def test_a_checkpoint_policy_loads_with_its_own_or_the_runs_final_statistics(tmp_path):
    # eval.model=<timesteps> names checkpoints/model_<N>_steps.zip; eval.normalizer=final pairs it with
    # vecnormalize.pkl, as the thesis code's early runs paired their best policy with the last statistics
    import gymnasium as gym
    from stable_baselines3 import PPO

    from gaitlab.config import ConfigError
    from gaitlab.learn.evaluate import model_timesteps
    from gaitlab.learn.policy import load_policy, resolve_model_choice
    from gaitlab.runs import RunPaths, checkpoint_steps

    (tmp_path / "config.yaml").write_text("seed: 0\n")
    paths = RunPaths(tmp_path)
    model_path, vecnorm_path = paths.checkpoint(4096)
    model_path.parent.mkdir(parents=True)
    PPO("MlpPolicy", gym.make("Pendulum-v1"), n_steps=64, batch_size=64, device="cpu").save(str(model_path))
    _saved_normalizer(vecnorm_path, 1.0)
    _saved_normalizer(paths.vecnormalize, 2.0)
    (paths.checkpoints / "model_8192_steps.zip").write_bytes(model_path.read_bytes())  # no statistics: incomplete

    assert checkpoint_steps(tmp_path) == [4096]
    assert resolve_model_choice(tmp_path, "4096") == "4096"
    _, own = load_policy(tmp_path, "4096")
    _, final = load_policy(tmp_path, "4096", "final")
    assert own.obs_rms.mean == pytest.approx([1.0, 1.0, 1.0]) and final.obs_rms.mean == pytest.approx([2.0, 2.0, 2.0])
    assert own.training is False and final.norm_reward is False
    with pytest.raises(ConfigError, match=r"eval\.model=8192: .* holds 4096"):
        resolve_model_choice(tmp_path, "8192")
    assert model_timesteps({"timesteps_done": 5_013_504}, "4096") == 4096
    assert model_timesteps({"timesteps_done": 5_013_504, "best_model": {"timesteps": 4_571_136}}, "best") == 4_571_136
    assert model_timesteps({"timesteps_done": 5_013_504}, "final") == 5_013_504


def test_summary_line_names_the_statistics_only_when_they_are_not_the_policys_own():
    from gaitlab.learn.evaluate import format_summary

    row = {"mean_final_x_m": 1.49, "mean_goal_time_s": float("nan"), "success_rate": 0.0, "trials": 50,
           "policy": "deterministic", "model": "best"}
    assert format_summary(row).endswith("(50 trials, deterministic policy, best model)")
    assert format_summary({**row, "normalizer": "final"}).endswith("best model, final statistics)")
