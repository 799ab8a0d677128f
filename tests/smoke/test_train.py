"""End-to-end runner: train + evaluate on tiny budgets, the run-directory contract,
resume after a kill, determinism, sweeps and the error cases."""

import dataclasses
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml
import pytest

from gaitlab.runs import TRIAL_COLUMNS, RunPaths
from tests.smoke.app_runner import run_gaitlab

pytestmark = pytest.mark.slow

TINY = [
    "ppo.n_steps=256",
    "ppo.batch_size=64",
    "ppo.n_epochs=2",
    "train.n_envs=2",
    "train.vec_env=dummy",
    "train.total_timesteps=512",
    "train.checkpoint_every=256",
    "train.progress_bar=false",
    "eval.episodes=2",
    "eval.time_limit_s=0.5",
    "env.time_limit_s=0.2",  # training episodes end, so SB3 logs ep_rew_mean and a best model is kept
    "eval.n_workers=1",  # no process pool for 2 tiny trials (test_parallel_evaluation_... covers it)
    "eval.extra_policies=[stochastic]",
]


def gaitlab(*args, check=True, cwd=None, timeout=600):
    """The app in this process (the command line itself is tested by the Popen-based tests below)."""
    result = run_gaitlab(*args, cwd=cwd, timeout=timeout)
    if check and result.returncode != 0:
        raise AssertionError(f"exit {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result


def assert_run_contract(root: Path, total: int):
    paths = RunPaths(root)
    for path in (paths.config, paths.meta, paths.progress, paths.monitor, paths.model, paths.vecnormalize,
                 paths.trials, paths.trace, paths.done):
        assert path.is_file(), path
    assert any(paths.tensorboard.iterdir())
    meta = json.loads(paths.meta.read_text())
    assert meta["timesteps_done"] == total and meta["status"] == "finished"
    assert meta["git_commit"] and "stable-baselines3" in meta["packages"]
    assert meta["command"][:3] == ["python", "-m", "gaitlab"]
    trials = pd.read_csv(paths.trials)
    assert list(trials.columns) == list(TRIAL_COLUMNS)
    assert len(trials) == 2 and (trials["seed"] >= 1_000_000).all()
    trace = pd.read_csv(paths.trace)
    assert {"t_s", "x_m", "terrain", "f", "phase_rad", "target_hip_FL", "angle_knee_BL"} <= set(trace.columns)
    assert set(trace["terrain"]) <= {"flat", "ramp"}
    progress = pd.read_csv(paths.progress)
    assert progress["time/total_timesteps"].tolist() == list(range(256, total + 1, 256))
    # the reward terms each episode was paid (Eq 3.3), per rollout, for tensorboard
    assert {"reward_terms/progress", "reward_terms/angular", "reward_terms/penalty"} <= set(progress.columns)
    # the best model by training reward, as the thesis code kept it, is what was evaluated
    assert paths.best_model.is_file() and paths.best_vecnormalize.is_file()
    best = meta["best_model"]
    assert best["timesteps"] in progress["time/total_timesteps"].tolist()
    logged = progress.loc[progress["time/total_timesteps"] == best["timesteps"], "rollout/ep_rew_mean"]
    assert best["ep_rew_mean"] == pytest.approx(float(logged.iloc[0]), abs=1e-2)
    assert best["ep_rew_mean"] == pytest.approx(progress["rollout/ep_rew_mean"].max(), abs=1e-2)
    assert meta["evaluation"]["model"] == "best" and meta["evaluation"]["policy"] == "deterministic"
    # the extra evaluation (eval.extra_policies, default [stochastic]) sits in eval_stochastic/
    stochastic = pd.read_csv(paths.eval_dir("stochastic") / "trials.csv")
    assert list(stochastic.columns) == list(TRIAL_COLUMNS) and len(stochastic) == 2
    assert meta["evaluations"]["stochastic"]["policy"] == "stochastic"


@pytest.mark.parametrize("env, method", [("plain", "cpg_mod"), ("slope", "direct")])
def test_train_then_evaluate_writes_the_whole_run_directory(tmp_path, env, method):
    root = tmp_path / f"{env}-{method}"
    result = gaitlab(f"env={env}", f"method={method}", *TINY, f"run_dir={root}")
    assert "success rate" in result.stdout and "mean final pose [m]" in result.stdout
    assert_run_contract(root, 512)
    # Hydra's job log keeps what the console showed: the start, progress and the summary
    logged = (root / "gaitlab.log").read_text()
    assert "512 timesteps" in logged and "timesteps 512 / 512 (100 %)" in logged
    assert "success rate" in logged and f"run directory: {root}" in logged
    saved = (root / "config.yaml").read_text()
    assert f"name: {method}" in saved and "${" not in saved  # resolved


def test_finished_run_is_refused_without_overwrite_and_kept(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    model_bytes = (root / "model.zip").read_bytes()
    again = gaitlab(*TINY, f"run_dir={root}", check=False)
    assert again.returncode == 2 and "overwrite=true" in again.stderr and "Traceback" not in again.stderr
    assert (root / "model.zip").read_bytes() == model_bytes and (root / "done").exists()
    gaitlab(*TINY, f"run_dir={root}", "overwrite=true")
    assert (root / "done").exists()


def test_same_seed_twice_gives_identical_trials(tmp_path):
    for name in ("a", "b"):
        gaitlab(*TINY, "seed=3", "train.vec_env=subproc", "train.n_workers=2", f"run_dir={tmp_path / name}")
    first = (tmp_path / "a" / "eval" / "trials.csv").read_text()
    assert first == (tmp_path / "b" / "eval" / "trials.csv").read_text()


def test_resume_after_sigterm_reaches_the_exact_total_without_duplicated_logs(tmp_path):
    root = tmp_path / "resumed"
    args = [*TINY, "train.total_timesteps=4096", "train.checkpoint_every=512", f"run_dir={root}"]
    process = subprocess.Popen([sys.executable, "-m", "gaitlab", *args], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    while not list((root / "checkpoints").glob("model_1024_steps.zip")) and time.time() < deadline:
        time.sleep(0.2)
    process.send_signal(signal.SIGTERM)
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 128 + signal.SIGTERM, stderr
    meta = json.loads((root / "meta.json").read_text())
    assert meta["status"] == "interrupted" and not (root / "done").exists()
    stopped_at = meta["timesteps_done"]
    assert 1024 <= stopped_at < 4096 and (root / "checkpoints" / f"model_{stopped_at}_steps.zip").exists()

    gaitlab(*args)
    meta = json.loads((root / "meta.json").read_text())
    assert meta["timesteps_done"] == 4096 and meta["resumed_from_timesteps"] == stopped_at
    progress = pd.read_csv(root / "train" / "progress.csv")
    assert progress["time/total_timesteps"].tolist() == list(range(256, 4097, 256))
    monitor = pd.read_csv(root / "train" / "monitor.csv")
    assert monitor["timesteps"].is_monotonic_increasing and monitor["timesteps"].max() <= 4096


def test_a_killed_process_leaves_its_span_and_training_time_behind(tmp_path):
    root = tmp_path / "killed"
    args = [*TINY, "train.total_timesteps=2048", "train.checkpoint_every=512", f"run_dir={root}"]
    process = subprocess.Popen([sys.executable, "-m", "gaitlab", *args], stdout=subprocess.DEVNULL,
                               stderr=subprocess.DEVNULL)
    deadline = time.time() + 300
    while time.time() < deadline:  # until meta.json notes the second checkpoint
        meta = json.loads((root / "meta.json").read_text()) if (root / "meta.json").exists() else {}
        if (meta.get("open_segment") or {}).get("to_timesteps", 0) >= 1024:
            break
        time.sleep(0.1)
    process.kill()  # SIGKILL: no handler runs, as when a session or machine ends
    process.wait(timeout=60)
    meta = json.loads((root / "meta.json").read_text())
    assert meta["status"] == "running" and "segments" not in meta
    killed_at, seconds_before = meta["open_segment"]["to_timesteps"], meta["train_seconds"]
    assert 1024 <= killed_at < 2048 and seconds_before > 0

    result = gaitlab(*args)
    assert "died without recording its stop" in result.stderr + result.stdout
    meta = json.loads((root / "meta.json").read_text())
    resumed_from = meta["resumed_from_timesteps"]
    assert resumed_from >= killed_at and meta["open_segment"] is None
    first, second = meta["segments"]
    assert (first["from_timesteps"], first["to_timesteps"], first["killed"]) == (0, resumed_from, True)
    assert (second["from_timesteps"], second["to_timesteps"]) == (resumed_from, 2048) and "killed" not in second
    assert meta["train_seconds"] > seconds_before  # the killed process's time is kept, not restarted


def test_resume_with_a_different_config_is_refused(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    (root / "done").unlink()
    result = gaitlab(*TINY, "ppo.learning_rate=0.001", f"run_dir={root}", check=False)
    assert result.returncode == 2 and "ppo.learning_rate" in result.stderr


def test_corrupt_checkpoint_is_a_clear_error(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    (root / "done").unlink()
    checkpoint = max((root / "checkpoints").glob("model_*_steps.zip"))
    checkpoint.write_bytes(b"not a zip")
    result = gaitlab(*TINY, f"run_dir={root}", check=False)
    assert result.returncode == 2 and "checkpoint" in result.stderr and checkpoint.name in result.stderr


def test_evaluate_task_reevaluates_a_finished_run(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    refused = gaitlab("task=evaluate", f"run_dir={root}", "eval.extra_policies=[stochastic]", check=False)
    assert refused.returncode == 2 and "overwrite=true" in refused.stderr
    result = gaitlab("task=evaluate", f"run_dir={root}", "eval.episodes=3", "eval.time_limit_s=0.5",
                     "eval.deterministic=false", "overwrite=true")
    assert "stochastic policy" in result.stdout
    assert len(pd.read_csv(root / "eval" / "trials.csv")) == 3 and (root / "model.zip").exists()


def _as_if_evaluation_died(paths: RunPaths, remove: tuple[str, ...]) -> dict:
    """Status ``trained``, no done marker, no summaries, the trials of ``remove`` gone; returns the old meta."""
    for name in remove:
        for file in (paths.root / name).iterdir():
            file.unlink()
    paths.done.unlink(missing_ok=True)
    meta = json.loads(paths.meta.read_text())
    paths.meta.write_text(json.dumps({key: value for key, value in meta.items() if key not in ("evaluation", "evaluations")}
                                     | {"status": "trained"}))
    return meta


def test_evaluate_task_completes_a_run_whose_own_evaluation_failed(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    paths = RunPaths(root)
    own_eval = [arg for arg in TINY if arg.startswith("eval.")]
    _as_if_evaluation_died(paths, remove=("eval", "eval_stochastic"))
    differing = gaitlab("task=evaluate", f"run_dir={root}", *own_eval, "eval.episodes=3")
    assert "stays unmarked" in differing.stdout and "eval.episodes=3" in differing.stdout
    assert not paths.done.exists() and len(pd.read_csv(paths.trials)) == 3

    _as_if_evaluation_died(paths, remove=("eval", "eval_stochastic"))
    other_workers = [arg for arg in own_eval if not arg.startswith("eval.n_workers")] + ["eval.n_workers=2"]
    result = gaitlab("task=evaluate", f"run_dir={root}", *other_workers)  # the process count may differ
    assert "marked done" in result.stdout and paths.done.is_file()
    assert_run_contract(root, 512)
    finished = json.loads(paths.meta.read_text())
    assert set(finished["evaluations"]) == {"deterministic", "stochastic"}

    # without eval.* on the command line the run's own settings complete it (not the preset defaults)
    _as_if_evaluation_died(paths, remove=("eval", "eval_stochastic"))
    result = gaitlab("task=evaluate", f"run_dir={root}")
    assert "marked done" in result.stdout and paths.done.is_file()
    episodes = next(int(arg.split("=")[1]) for arg in own_eval if arg.startswith("eval.episodes="))
    assert len(pd.read_csv(paths.trials)) == episodes != 50

    # the stochastic trials were written, the summaries never: they are rebuilt from the trials
    _as_if_evaluation_died(paths, remove=("eval",))
    before = (paths.root / "eval_stochastic" / "trials.csv").read_bytes()
    result = gaitlab("task=evaluate", f"run_dir={root}", *own_eval)
    assert "marked done" in result.stdout and "keeping the existing evaluations stochastic" in result.stdout
    assert (paths.root / "eval_stochastic" / "trials.csv").read_bytes() == before
    rebuilt = json.loads(paths.meta.read_text())["evaluations"]["stochastic"]
    assert rebuilt == finished["evaluations"]["stochastic"]  # policy, model, trials and rates as first written

    # every evaluation there, only the marker and summaries lost: task=evaluate marks it, running nothing
    _as_if_evaluation_died(paths, remove=())
    before = paths.trials.read_bytes()
    result = gaitlab("task=evaluate", f"run_dir={root}", *own_eval)
    assert "marked done" in result.stdout and paths.done.is_file() and paths.trials.read_bytes() == before
    meta = json.loads(paths.meta.read_text())
    assert meta["evaluation"]["model"] == "best" and set(meta["evaluations"]) == {"deterministic", "stochastic"}


def test_parallel_evaluation_gives_the_trials_of_a_serial_one(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, "method=cpg_mod", f"run_dir={root}")
    serial = (root / "eval" / "trials.csv").read_text()
    gaitlab("task=evaluate", f"run_dir={root}", "eval.episodes=2", "eval.time_limit_s=0.5", "eval.n_workers=2",
            "eval.extra_policies=[stochastic]", "overwrite=true")
    assert (root / "eval" / "trials.csv").read_text() == serial  # same seeds, same trials, any worker count


def test_evaluate_task_adds_a_missing_policy_and_keeps_the_others(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, "eval.extra_policies=[stochastic]", f"run_dir={root}")
    before = {name: (root / name / "trials.csv").read_bytes() for name in ("eval", "eval_stochastic")}
    result = gaitlab("task=evaluate", f"run_dir={root}", "eval.episodes=2", "eval.time_limit_s=0.5",
                     "eval.extra_policies=[stochastic,expected]")
    assert "keeping the existing evaluations deterministic, stochastic" in result.stdout
    assert "expected policy" in result.stdout and "deterministic policy" not in result.stdout
    assert {name: (root / name / "trials.csv").read_bytes() for name in before} == before
    assert len(pd.read_csv(root / "eval_expected" / "trials.csv")) == 2
    meta = json.loads((root / "meta.json").read_text())
    assert set(meta["evaluations"]) == {"deterministic", "stochastic", "expected"}
    assert meta["evaluation"]["policy"] == "deterministic"


@pytest.mark.parametrize(
    "args, message",
    [
        (["env=slpe"], "env/slpe"),
        (["train.total_timestep=5"], "train.total_timestep"),
        (["ppo.learning_rate=abc"], "ppo.learning_rate"),
        (["train.total_timesteps=0"], "train.total_timesteps: must be positive"),
        (["ppo.batch_size=4096", "ppo.n_steps=2048"], "ppo.batch_size"),
        (["train.n_envs=3"], "train.n_envs"),
        (["task=evaluate", "run_dir=nonexistent/run"], "not a gaitlab run"),
    ],
)
def test_bad_input_fails_fast_with_a_message_naming_it(tmp_path, args, message):
    start = time.time()
    result = gaitlab(*args, check=False, cwd=tmp_path)
    assert result.returncode != 0 and message in result.stderr
    assert time.time() - start < 60 and not (tmp_path / "outputs" / "plain-cpg" / "seed=0" / "model.zip").exists()


def test_evaluate_of_a_directory_that_is_not_a_run(tmp_path):
    (tmp_path / "empty").mkdir()
    result = gaitlab("task=evaluate", f"run_dir={tmp_path / 'empty'}", check=False)
    assert result.returncode == 2 and "not a gaitlab run" in result.stderr


def test_joblib_multirun_of_two_jobs_writes_the_sweep_layout(tmp_path):
    # Worker processes forked inside loky workers (DESIGN §2).
    gaitlab("--multirun", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2", "method=cpg,direct",
            "experiment_name=sweeptest", *TINY, "train.vec_env=subproc", "train.n_workers=2", cwd=tmp_path)
    for method in ("cpg", "direct"):
        assert (tmp_path / "multirun" / "sweeptest" / f"plain-{method}" / "seed=0" / "done").exists()
    again = gaitlab("--multirun", "method=cpg,direct", "experiment_name=sweeptest", *TINY,
                    "train.vec_env=subproc", "train.n_workers=2", cwd=tmp_path)
    assert again.stdout.count("skipping finished run") == 2


def test_submitit_local_launcher_runs_a_job(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    gaitlab("--multirun", "hydra/launcher=submitit_local", "hydra.launcher.timeout_min=10",
            "experiment_name=submitittest", *TINY, cwd=tmp_path)
    assert (tmp_path / "multirun" / "submitittest" / "plain-cpg" / "seed=0" / "done").exists()


def test_raising_the_budget_extends_a_finished_run_from_its_final_model(tmp_path):
    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    result = gaitlab(*TINY, "train.total_timesteps=1024", f"run_dir={root}")
    assert "extending finished run" in result.stdout
    meta = json.loads((root / "meta.json").read_text())
    assert meta["timesteps_done"] == 1024 and meta["resumed_from_timesteps"] == 512
    assert [s["to_timesteps"] for s in meta["segments"]] == [512, 1024]
    assert (root / "eval_at_512" / "trials.csv").exists() and (root / "done").exists()
    progress = pd.read_csv(root / "train" / "progress.csv")
    assert progress["time/total_timesteps"].tolist() == [256, 512, 768, 1024]


def test_an_extension_killed_before_its_first_checkpoint_restarts_from_the_final_model(tmp_path):
    from gaitlab.learn.policy import load_run_config
    from gaitlab.runs.lifecycle import prepare_run_dir

    root = tmp_path / "run"
    gaitlab(*TINY, f"run_dir={root}")
    saved = load_run_config(root)
    longer = dataclasses.replace(saved, train=dataclasses.replace(saved.train, total_timesteps=1024))
    assert prepare_run_dir(longer, root)[0] == 512  # the extension starts ...
    # ... and its process dies before a checkpoint: the rerun resumes at 512 from model.zip
    steps, model, _ = prepare_run_dir(longer, root)
    assert (steps, model.name) == (512, "model.zip")
    assert pd.read_csv(root / "train" / "progress.csv")["time/total_timesteps"].tolist() == [256, 512]
    gaitlab(*TINY, "train.total_timesteps=1024", f"run_dir={root}")
    meta = json.loads((root / "meta.json").read_text())
    assert meta["timesteps_done"] == 1024 and meta["resumed_from_timesteps"] == 512
    assert pd.read_csv(root / "train" / "progress.csv")["time/total_timesteps"].tolist() == [256, 512, 768, 1024]
    assert (root / "eval_at_512" / "trials.csv").exists() and (root / "done").exists()


def test_an_adopted_copy_takes_the_commands_config_and_is_evaluated_with_its_own_settings(tmp_path):
    source, copy = tmp_path / "source", tmp_path / "copy"
    gaitlab(*TINY, "experiment_name=row_sweep", f"run_dir={source}")
    adopt = ["task=fork", f"fork.source={source}", "fork.why=the table preset run", "fork.adopt=true",
             "experiment_name=table_sweep", f"run_dir={copy}"]
    other = [arg.replace("ppo.n_epochs=2", "ppo.n_epochs=3") for arg in TINY]  # another training setup
    refused = gaitlab(*other, *adopt, check=False)
    assert refused.returncode == 2 and "fork.adopt" in refused.stderr and "ppo.n_epochs" in refused.stderr
    assert not copy.exists() or not (copy / "meta.json").exists()
    gaitlab(*TINY, *adopt, "eval.episodes=3")  # evaluation settings may differ
    assert (copy / "model.zip").read_bytes() == (source / "model.zip").read_bytes()
    assert not (copy / "eval").exists() and not (copy / "done").exists()
    saved = yaml.safe_load((copy / "config.yaml").read_text())
    assert (saved["experiment_name"], saved["task"], saved["eval"]["episodes"]) == ("table_sweep", "train", 3)
    meta = json.loads((copy / "meta.json").read_text())
    assert meta["status"] == "trained" and meta["copied_from"]["adopted"] is True and meta["evaluation"] is None
    result = gaitlab("task=evaluate", f"run_dir={copy}")  # the copy's own eval settings: 3 trials
    assert "marked done" in result.stdout and len(pd.read_csv(copy / "eval" / "trials.csv")) == 3
    assert len(pd.read_csv(source / "eval" / "trials.csv")) == 2  # the source keeps its own

    # the preset's training command on an adopted copy keeps its training and extends it from the final model
    extended = tmp_path / "extended"
    gaitlab(*TINY, *[arg.replace(f"run_dir={copy}", f"run_dir={extended}") for arg in adopt])
    first_episodes = (extended / "train" / "monitor.csv").read_text()
    longer = [arg.replace("train.total_timesteps=512", "train.total_timesteps=1024") for arg in TINY]
    gaitlab(*longer, "experiment_name=table_sweep", f"run_dir={extended}")
    meta = json.loads((extended / "meta.json").read_text())
    assert meta["timesteps_done"] == 1024 and meta["resumed_from_timesteps"] == 512 and (extended / "done").exists()
    assert (extended / "train" / "monitor.csv").read_text().startswith(first_episodes)  # nothing thrown away


def test_a_forked_copy_extends_while_its_source_stays_as_it_was(tmp_path):
    source, copy = tmp_path / "source", tmp_path / "copy"
    gaitlab(*TINY, f"run_dir={source}")
    before = {p.relative_to(source): p.read_bytes() for p in source.rglob("*") if p.is_file()}
    refused = gaitlab("task=fork", f"fork.source={tmp_path / 'none'}", "fork.why=test", f"run_dir={copy}", check=False)
    assert refused.returncode == 2 and "not a finished run" in refused.stderr
    unexplained = gaitlab("task=fork", f"fork.source={source}", f"run_dir={copy}", check=False)
    assert unexplained.returncode == 2 and "fork.why" in unexplained.stderr
    gaitlab("task=fork", f"fork.source={source}", "fork.why=a longer budget", f"run_dir={copy}")
    assert not (copy / "checkpoints").exists() and (copy / "model.zip").read_bytes() == before[Path("model.zip")]
    again = gaitlab("task=fork", f"fork.source={source}", "fork.why=twice", f"run_dir={copy}", check=False)
    assert again.returncode == 2 and "already holds a run" in again.stderr

    gaitlab(*TINY, "train.total_timesteps=1024", f"run_dir={copy}")
    meta = json.loads((copy / "meta.json").read_text())
    assert meta["copied_from"]["run_dir"] == str(source) and meta["copied_from"]["timesteps"] == 512
    assert meta["copied_from"]["why"] == "a longer budget" and meta["timesteps_done"] == 1024
    assert (copy / "eval_at_512" / "trials.csv").exists() and (copy / "done").exists()
    after = {p.relative_to(source): p.read_bytes() for p in source.rglob("*") if p.is_file()}
    assert after == before  # the source is untouched
