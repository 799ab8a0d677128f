"""task=rollout: the open-loop CPG at its documented defaults walks forward (+x)."""

import json
import subprocess
import sys

import pytest

from gaitlab.config import load_config
from gaitlab.rollout import run_rollout


def _cli_rollout(*overrides):
    result = subprocess.run(
        [sys.executable, "-m", "gaitlab", "task=rollout", *overrides],
        capture_output=True, text=True, timeout=300, check=True,
    )
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_default_gait_walks_forward_at_least_a_metre_from_the_command_line():
    summary = _cli_rollout("env=plain", "method=cpg")
    assert {"final_x_m", "fell", "duration_s"} <= summary.keys()
    assert summary["final_x_m"] >= 1.0
    assert abs(summary["final_y_m"]) < 1.0


@pytest.mark.slow
def test_reversing_the_hip_sign_walks_backward():
    # DESIGN §4.8: with the hip mapping flipped the stance sweeps the feet forward.
    forward = run_rollout(load_config(["method=cpg"]))
    backward = run_rollout(load_config(["method=cpg", "cpg.hip_direction=1"]))
    assert forward["final_x_m"] > 1.0 and backward["final_x_m"] < 0.0


@pytest.mark.slow
def test_modulated_method_with_zero_residuals_repeats_the_cpg_rollout():
    cpg_summary = run_rollout(load_config(["method=cpg", "rollout.time_limit_s=2"]))
    mod_summary = run_rollout(load_config(["method=cpg_mod", "rollout.time_limit_s=2"]))
    assert cpg_summary["final_x_m"] == mod_summary["final_x_m"]
    assert cpg_summary["duration_s"] == 2.0
