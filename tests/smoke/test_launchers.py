"""Sweeps finish under every documented launcher, and a worker that cannot start or dies fails
the job at once with its reason, never a respawn loop or a hang."""

import os
import signal
import subprocess
import sys
import time

import pytest

from tests.smoke.test_train import TINY, gaitlab

pytestmark = [pytest.mark.slow, pytest.mark.timeout(600)]

POOLED_EVAL = [o for o in TINY if not o.startswith("eval.n_workers")] + ["eval.n_workers=2"]


@pytest.mark.parametrize("launcher", [
    [],
    ["hydra/launcher=joblib", "hydra.launcher.n_jobs=1"],
    ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"],
    ["hydra/launcher=submitit_local"],
], ids=["basic", "joblib-1", "joblib-2", "submitit_local"])
def test_a_two_job_sweep_with_pooled_evaluation_finishes_under_every_launcher(tmp_path, launcher):
    result = gaitlab("--multirun", *launcher, "env=plain", "method=cpg,cpg_mod", "seed=0", *POOLED_EVAL,
                     f"hydra.sweep.dir={tmp_path}", timeout=400)
    assert result.returncode == 0
    for method in ("cpg", "cpg_mod"):
        root = tmp_path / f"plain-{method}" / "seed=0"
        assert (root / "done").is_file(), (root, result.stderr[-2000:])
        assert (root / "eval" / "trials.csv").is_file() and (root / "eval_stochastic" / "trials.csv").is_file()
    assert "cannot find context" not in result.stderr


def test_an_evaluation_worker_that_cannot_start_fails_the_job_in_seconds_with_the_reason_logged(tmp_path):
    root = tmp_path / "run"
    gaitlab("env=plain", "method=cpg", *TINY, f"run_dir={root}")
    for name in ("model.zip", "best_model.zip"):
        (root / name).write_bytes(b"not a zip")  # every worker's initializer fails to load the policy
    started = time.monotonic()
    result = gaitlab("task=evaluate", f"run_dir={root}", "eval.n_workers=2", "overwrite=true", check=False, timeout=120)
    assert result.returncode == 2 and time.monotonic() - started < 90
    assert "cannot load the policy" in result.stderr and "Traceback" not in result.stderr
    assert "cannot load the policy" in (root / "gaitlab.log").read_text()


def test_a_training_worker_that_cannot_build_its_envs_fails_the_job_with_the_reason_logged(tmp_path):
    root = tmp_path / "run"
    started = time.monotonic()
    result = gaitlab("env=plain", "method=cpg_mod", "env.vision=true", f"vae.checkpoint={tmp_path}/missing.pt",
                     "train.vec_env=subproc", "train.n_envs=2", "train.n_workers=2", "ppo.n_steps=256",
                     "ppo.batch_size=64", "train.total_timesteps=256", f"run_dir={root}", check=False, timeout=120)
    assert result.returncode != 0 and time.monotonic() - started < 90
    assert "no VAE checkpoint" in result.stderr
    assert "no VAE checkpoint" in (root / "gaitlab.log").read_text()


def _children(pid: int) -> list[int]:
    listing = subprocess.run(["ps", "-o", "pid=", "--ppid", str(pid)], capture_output=True, text=True).stdout
    return [int(line) for line in listing.split()]


def test_a_training_worker_killed_mid_run_fails_the_job_and_keeps_a_resumable_checkpoint(tmp_path):
    root = tmp_path / "run"
    process = subprocess.Popen(
        [sys.executable, "-m", "gaitlab", "env=plain", "method=cpg", "train.vec_env=subproc", "train.n_envs=2",
         "train.n_workers=2", "ppo.n_steps=256", "ppo.batch_size=64", "ppo.n_epochs=1",
         "train.total_timesteps=10000000", "train.checkpoint_every=256", "train.progress_bar=false",
         f"run_dir={root}"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 240
        while not list((root / "checkpoints").glob("*.zip")) and time.monotonic() < deadline:
            time.sleep(1)
        workers = _children(process.pid)
        assert workers, "no worker processes found"
        os.kill(workers[-1], signal.SIGKILL)
        _, stderr = process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 1, stderr[-3000:]
    assert "died (exit code -9)" in stderr and "train.vec_env=dummy" in stderr
    assert "died (exit code -9)" in (root / "gaitlab.log").read_text()
    assert list((root / "checkpoints").glob("*.zip"))
