"""End-to-end training throughput (collection + updates) of each algorithm, for ``task=bench``."""

from __future__ import annotations

import time

import torch

from gaitlab.config import Config, ConfigError, load_config
from gaitlab.learn.callbacks import UpdateThreads
from gaitlab.learn.algorithms import build_model
from gaitlab.learn.train import build_venv


def parse_setting(setting: str) -> tuple[int, str, int]:
    """``"16/subproc/2"`` -> (n_envs, vec_env, n_workers)."""
    try:
        n_envs, vec_env, n_workers = setting.split("/")
        return int(n_envs), vec_env, int(n_workers)
    except ValueError as error:
        raise ConfigError(f"bench.train_settings: {setting!r} is not 'n_envs/vec_env/n_workers', e.g. '16/subproc/2'") from error


def training_rate(cfg: Config, timesteps: int) -> float:
    """Policy steps per second of ``model.learn(timesteps)`` from scratch (at least one update)."""
    torch.set_num_threads(cfg.train.torch_threads)
    venv = build_venv(cfg)
    try:
        model = build_model(cfg, venv)
        start = time.perf_counter()
        model.learn(timesteps, callback=UpdateThreads(cfg.train.update_threads, cfg.train.torch_threads))
        return model.num_timesteps / (time.perf_counter() - start)
    finally:
        venv.close()


def training_rows(cfg: Config) -> list[dict[str, object]]:
    """Throughput of plain cpg_mod at each ``bench.train_settings``, of the shipped slope setup,
    and of each off-policy learner of ``bench.algos`` at the default env setting."""
    rows: list[dict[str, object]] = []
    default = f"{cfg.train.n_envs}/{cfg.train.vec_env}/{cfg.train.n_workers}"
    cases = [("plain", setting, []) for setting in cfg.bench.train_settings]
    cases.append(("slope", default, []))
    cases += [("plain", default, [f"algo={algo}"]) for algo in cfg.bench.algos if algo != "ppo"]
    for env_name, setting, extra in cases:
        n_envs, vec_env, n_workers = parse_setting(setting)
        overrides = [f"env={env_name}", "method=cpg_mod", f"train.n_envs={n_envs}", f"train.vec_env={vec_env}",
                     f"train.n_workers={n_workers}", f"control.action_repeat={cfg.control.action_repeat}", *extra]
        run_cfg = load_config(overrides)
        rate = training_rate(run_cfg, cfg.bench.train_timesteps)
        rows.append({"env": env_name + ("+vision" if run_cfg.env.vision else ""), "setting": setting,
                     "algo": run_cfg.algo.name,
                     "steps_per_s": rate, "physics_steps_per_s": rate * cfg.control.action_repeat,
                     "hours_for_1e7": 1e7 / rate / 3600})
    return rows
