"""Every preset composes; bad values fail at start with a message naming the key."""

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
