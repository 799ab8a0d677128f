"""experiment=robustness: one Hydra sweep evaluates a finished run under each conf/perturb/ setting."""

import json

import pandas as pd
import pytest
from tests.smoke.app_runner import run_gaitlab

pytestmark = pytest.mark.slow

TINY = ["ppo.n_steps=256", "ppo.batch_size=64", "ppo.n_epochs=1", "train.n_envs=2", "train.vec_env=dummy",
        "train.total_timesteps=256", "train.progress_bar=false", "eval.episodes=1", "eval.time_limit_s=0.3",
        "eval.extra_policies=[]", "env.time_limit_s=0.2"]


def gaitlab(*args, cwd=None):
    result = run_gaitlab(*args, cwd=cwd)
    assert result.returncode == 0, result.stderr
    return result


def test_robustness_sweep_keeps_each_setting_in_the_run_and_records_what_it_applied(tmp_path):
    from pathlib import Path

    repo = Path(__file__).resolve().parents[2]
    run = tmp_path / "run"
    gaitlab("method=cpg", *TINY, f"run_dir={run}")
    gaitlab("--multirun", "experiment=robustness", f"run_dir={run}", "perturb=friction_low,latency",
            "eval.episodes=2", "eval.time_limit_s=0.3", "eval.extra_policies=[]", "eval.n_workers=1",
            "hydra/launcher=basic", cwd=repo)
    assert sorted(p.name for p in (run / "robustness").iterdir() if p.is_dir()) == ["friction_0.3", "latency_10ms"]
    friction = json.loads((run / "robustness" / "friction_0.3" / "evaluation.json").read_text())
    assert friction["settings"]["randomize"]["friction"] == [0.3, 0.3]
    assert len(friction["git_commit"]) == 40 and "experiment=robustness" in friction["command"]  # what made it
    assert friction["settings"]["randomize"]["latency_steps"] is None
    latency = json.loads((run / "robustness" / "latency_10ms" / "evaluation.json").read_text())
    assert latency["settings"]["randomize"]["latency_steps"] == [5, 5]
    trials = pd.read_csv(run / "robustness" / "friction_0.3" / "eval" / "trials.csv")
    assert len(trials) == 2 and (trials["drawn_friction"] == 0.3).all()
    assert not (repo / "multirun" / "default").exists()  # Hydra's sweep files stay with the run
