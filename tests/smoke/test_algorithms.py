"""algo=sac|td3: each trains, checkpoints with its replay buffer, resumes after SIGTERM to the
exact total, and evaluates through the same pipeline as PPO (tiny budgets and networks)."""

import json
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest

pytestmark = pytest.mark.slow

TINY = ["method=cpg_mod", "train.n_envs=2", "train.vec_env=dummy", "train.total_timesteps=2000",
        "train.checkpoint_every=200", "train.progress_bar=false", "algo.learning_starts=100", "algo.train_freq=4",
        "algo.gradient_steps=2", "algo.buffer_size=5000", "algo.batch_size=32", "algo.net_arch=[16,16]",
        "eval.episodes=2", "eval.time_limit_s=0.5", "env.time_limit_s=0.2", "eval.n_workers=1"]


@pytest.mark.parametrize("algo, policies", [("sac", {"eval", "eval_stochastic"}), ("td3", {"eval"})])
def test_off_policy_learner_resumes_with_its_replay_buffer_and_evaluates(tmp_path, algo, policies):
    root = tmp_path / algo
    args = [f"algo={algo}", *TINY, f"run_dir={root}"]
    process = subprocess.Popen([sys.executable, "-m", "gaitlab", *args], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 400
    while not list((root / "checkpoints").glob("replay_buffer_*_steps.pkl")) and time.time() < deadline:
        time.sleep(0.2)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=400)
    assert process.returncode == 128 + signal.SIGTERM, stderr
    meta = json.loads((root / "meta.json").read_text())
    stopped_at = meta["timesteps_done"]
    assert meta["status"] == "interrupted" and 200 <= stopped_at < 2000
    assert (root / "checkpoints" / f"replay_buffer_{stopped_at}_steps.pkl").exists()

    result = subprocess.run([sys.executable, "-m", "gaitlab", *args], capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "resuming with an empty one" not in result.stdout  # the buffer came back
    meta = json.loads((root / "meta.json").read_text())
    assert meta["timesteps_done"] == 2000 and meta["resumed_from_timesteps"] == stopped_at
    assert json.loads((root / "meta.json").read_text())["evaluation"]["trials"] == 2
    assert {d.name for d in root.iterdir() if d.name.startswith("eval")} == policies
    assert (root / "config.yaml").read_text().count(f"name: {algo}") == 1
    progress = pd.read_csv(root / "train" / "progress.csv")
    assert progress["time/total_timesteps"].is_monotonic_increasing
    if algo == "sac":  # a video of a sampled trial redraws SAC's gSDE noise as its evaluation did
        trial = pd.read_csv(root / "eval_stochastic" / "trials.csv").iloc[1]
        video = subprocess.run([sys.executable, "-m", "gaitlab", "task=video", f"run_dir={root}", "video.policy=stochastic",
                                "video.trial=1", "video.format=gif", "video.fps=10", "video.width_px=64",
                                "video.height_px=64", "video.max_seconds=0.5", "video.progress_bar=false",
                                "eval.time_limit_s=0.5", f"video.out={tmp_path / 'sac.gif'}"],
                               capture_output=True, text=True, timeout=600)
        assert video.returncode == 0, video.stderr
        replayed = json.loads(video.stdout.strip().splitlines()[-1])
        assert replayed["final_x_m"] == pytest.approx(trial["final_x_m"], abs=1e-3)
