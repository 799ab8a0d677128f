"""Every ``python -m gaitlab`` command written in README.md, docs/ and conf/ comments runs to the
end on a tiny budget: a sweep as its first job, placeholders (``'...'``, ``'<run>'``) as a tiny
finished run, in a scratch folder so nothing committed is touched."""

import shutil
import subprocess
from pathlib import Path

import pytest

from tests.smoke.app_runner import run_gaitlab
from tests.smoke.documented import (
    REPO, TASK_TINY, Documented, documented_commands, first_of_each_sweep, is_placeholder, override_value, sweep_params,
    sweeps_into_multirun,
)

pytestmark = [pytest.mark.slow, pytest.mark.timeout(400)]
COMMANDS = documented_commands()
PATH_KEYS = ("run_dir", "fork.source", "vae.export_dir", "eval.out_dir", "video.out")


def gaitlab(args, cwd: Path) -> subprocess.CompletedProcess:
    """The documented command line, run by the app in this process (or, with a launcher that starts
    processes of its own, in a fresh one)."""
    return run_gaitlab(*args, cwd=cwd, timeout=360)


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory) -> Path:
    """A tiny finished plain PPO+CPG+mod run, for the commands that name the user's own."""
    root = tmp_path_factory.mktemp("finished") / "run"
    done = gaitlab(["env=plain", "method=cpg_mod", *TASK_TINY["train"], f"run_dir={root}"], cwd=root.parent)
    assert done.returncode == 0, done.stderr[-3000:]
    return root


@pytest.fixture(scope="module")
def images(tmp_path_factory) -> Path:
    """A tiny VAE image set (task=collect), for the commands that train the VAE."""
    out = tmp_path_factory.mktemp("images") / "vae_images"
    done = gaitlab(["task=collect", "env=slope", *TASK_TINY["collect"], "collect.images=6",
                    f"collect.out_dir={out}"], cwd=out.parent)
    assert done.returncode == 0, done.stderr[-3000:]
    return out


def _task(args: tuple[str, ...]) -> str:
    if any(a.startswith("hparams_search=") for a in args):
        return "search"
    return override_value(args, "task") or "train"


def tiny_command(command: Documented, cwd: Path, finished: Path, images: Path) -> list[str]:
    """The documented arguments, each sweep at its first value, paths moved into ``cwd``, and the
    task's tiny budget appended."""
    args = [first_of_each_sweep(a) for a in command.args]
    task = _task(command.args)
    extra: list[str] = []
    for index, argument in enumerate(args):
        key = argument.split("=", 1)[0]
        if key not in PATH_KEYS:
            if is_placeholder(override_value((argument,), key)):  # e.g. fork.why=<why>: the user's words
                args[index] = f"{key}='a documented command, run on a tiny budget'"
            continue
        value = override_value((argument,), key)
        if key in ("run_dir", "fork.source") and (is_placeholder(value) or (REPO / value).exists()
                                                  or value.startswith("outputs/")):
            if task == "fork" and key == "run_dir":
                args[index] = f"run_dir={cwd / 'copy'}"
            else:
                copy = cwd / f"user_run_{index}"
                shutil.copytree(finished, copy)
                args[index] = f"{key}={copy}"
        elif is_placeholder(value) or not value.startswith("/"):
            args[index] = f"{key}={cwd / 'out' / Path(value).name}"
    if "hydra/launcher=submitit_slurm" in args:  # no cluster here: the same plugin's local launcher
        args[args.index("hydra/launcher=submitit_slurm")] = "hydra/launcher=submitit_local"
    if command.multirun:
        single = tuple(a for a in args if not a.startswith("-"))
        if sweeps_into_multirun(single):  # a sweep that files its jobs inside the run it names stays there
            extra.append(f"hydra.sweep.dir={cwd / 'sweep'}")
        if task != "search":
            extra += [f"hydra.sweeper.params.{key}={first_of_each_sweep('x=' + value)[2:]}"
                      for key, value in sweep_params(single).items()]
    if task == "search":
        extra.append(f"hydra.sweeper.storage=sqlite:///{cwd / 'study.db'}")
    if task == "collect" and override_value(tuple(args), "collect.out_dir") is None:
        extra.append(f"collect.out_dir={cwd / 'vae_images'}")  # the default, data/vae_images, is the repo's
    if task == "vae" or any(a.startswith("experiment=table_3_2") for a in args):
        extra += [*TASK_TINY["vae"], f"vae.data_dir={images}", f"vae.out_dir={cwd / 'vae'}"]
    else:
        extra += TASK_TINY[task]
    if task in ("fork",) and override_value(command.args, "fork.adopt") == "true":
        extra += TASK_TINY["train"]
    return [*args, *extra]


def _source_for_adoption(args: list[str], cwd: Path) -> list[str]:
    """A fork that adopts its source needs one trained exactly as the command would: train it."""
    source = cwd / "source"
    train = [a for a in args if not a.startswith(("-", "task=", "fork.", "hydra."))]
    done = gaitlab([*train, "task=train", f"run_dir={source}"], cwd=cwd)
    assert done.returncode == 0, done.stderr[-3000:]
    return [a if not a.startswith("fork.source=") else f"fork.source={source}" for a in args]


@pytest.mark.parametrize("command", COMMANDS, ids=[" ".join(c.args) for c in COMMANDS])
def test_a_documented_command_runs_on_a_tiny_budget(command, tmp_path, finished_run, images):
    (tmp_path / "multirun").symlink_to(REPO / "multirun")  # the shipped policies' runs, read only
    args = tiny_command(command, tmp_path, finished_run, images)
    if override_value(command.args, "fork.adopt") == "true":
        args = _source_for_adoption(args, tmp_path)
    done = gaitlab(args, cwd=tmp_path)
    assert done.returncode == 0, f"{command}\nran: {' '.join(args)}\n{done.stderr[-4000:]}"
    assert "Traceback" not in done.stderr


def test_every_kind_of_command_is_found():
    tasks = {_task(c.args) for c in COMMANDS}
    assert {"train", "evaluate", "video", "rollout", "bench", "collect", "vae", "fork", "search"} <= tasks
    assert any(c.multirun for c in COMMANDS) and len(COMMANDS) >= 40
