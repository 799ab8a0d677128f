"""Off-policy update-to-data ratio: gradient_steps=-1 makes one update per
``algo.transitions_per_gradient_step`` transitions, whatever the env count."""

import pytest

from gaitlab.config import ConfigError, load_config
from gaitlab.learn.algorithms import gradient_steps


@pytest.mark.parametrize("algo", ["sac", "td3"])
@pytest.mark.parametrize("n_envs", [1, 8, 16])
def test_presets_keep_about_sixty_updates_per_simulated_second_at_any_env_count(algo, n_envs):
    cfg = load_config([f"algo={algo}", f"train.n_envs={n_envs}", "train.vec_env=dummy"])
    transitions = cfg.algo.train_freq * n_envs  # collected per training phase
    updates = gradient_steps(cfg)
    assert updates == max(1, transitions // 8)
    if transitions >= 8:  # the zoo's ~60 per simulated second at 0.0165 s per step, here at 500 Hz
        assert updates / (transitions / cfg.sim.frequency_hz) == pytest.approx(62.5, rel=0.05)


def test_one_transition_per_update_is_sb3s_minus_one_and_a_fixed_count_wins():
    sb3 = load_config(["algo=sac", "algo.transitions_per_gradient_step=1", "train.n_envs=4", "train.vec_env=dummy"])
    assert gradient_steps(sb3) == sb3.algo.train_freq * 4
    fixed = load_config(["algo=sac", "algo.gradient_steps=3", "train.n_envs=4", "train.vec_env=dummy"])
    assert gradient_steps(fixed) == 3
    with pytest.raises(ConfigError, match=r"algo\.transitions_per_gradient_step"):
        load_config(["algo=td3", "algo.transitions_per_gradient_step=0"])
