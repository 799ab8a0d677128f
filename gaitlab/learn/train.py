"""``task=train``: one seeded run (SB3 PPO, or SAC / TD3 with ``algo=``): build the envs and the
model, learn, save. The run directory's rules (resume, extend, refuse) are
:mod:`gaitlab.runs.lifecycle`'s.
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Optional

import torch
from stable_baselines3.common.logger import Logger, TensorBoardOutputFormat
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.type_aliases import TrainFrequencyUnit
from stable_baselines3.common.utils import set_random_seed
from stable_baselines3.common.vec_env import VecEnv, VecMonitor, VecNormalize

from gaitlab.config import Config, ConfigError, to_yaml
from gaitlab.envs.factory import env_factory
from gaitlab.learn.algorithms import Model, algorithm_class, build_model, discount
from gaitlab.learn.callbacks import (
    AppendingCSVWriter, BestModel, EpisodeLog, ProgressLog, RolloutCheckpoint, StopOnSignal, UpdateThreads,
    replay_buffer_path,
)
from gaitlab.learn.clips import TrainingClips
from gaitlab.learn.vec_env import make_vec_env
from gaitlab.runs import RunPaths, now_iso, provenance, read_meta, update_meta
from gaitlab.runs.lifecycle import (
    close_killed_segment, note_open_segment, prepare_run_dir, record_segment, total_timesteps, wants_more_steps,
)

log = logging.getLogger(__name__)

INFO_KEYWORDS = ("x_m", "reached_goal", "fell")
# Scalars the training loop reads from step infos; the arrays stay in the worker processes.
TRAINING_INFO_KEYS = (*INFO_KEYWORDS, "t_s", "y_m", "terrain", "sim_error", "episode_reward_terms")


def rollout_size(model: Model) -> Optional[int]:
    """Timesteps one rollout collects: stable-baselines3 learns in whole rollouts (PPO: ``n_steps``
    per env; SAC/TD3: ``train_freq`` steps per env); None when rollouts are counted in episodes."""
    if isinstance(model, OnPolicyAlgorithm):
        return model.n_steps * model.n_envs
    if model.train_freq.unit == TrainFrequencyUnit.STEP:
        return model.train_freq.frequency * model.n_envs
    return None


def trained_budget(model: Model, asked: int) -> int:
    """The timesteps ``model.learn`` reaches when asked for ``asked``: whole rollouts past the
    model's own timesteps."""
    rollout = rollout_size(model)
    if rollout is None:
        return asked
    remaining = max(asked - model.num_timesteps, 0)
    return model.num_timesteps + -(-remaining // rollout) * rollout


def build_venv(cfg: Config) -> VecNormalize:
    """Training envs: n_envs envs (dummy or worker processes), VecMonitor, VecNormalize."""
    factories = [env_factory(cfg) for _ in range(cfg.train.n_envs)]
    venv: VecEnv = make_vec_env(
        factories, cfg.train.vec_env, cfg.train.n_workers, info_keys=TRAINING_INFO_KEYS, spin_ms=cfg.train.worker_spin_ms
    )
    venv = VecMonitor(venv, info_keywords=INFO_KEYWORDS)
    return VecNormalize(venv, norm_obs=cfg.train.normalize_obs, norm_reward=cfg.train.normalize_reward, gamma=discount(cfg))


def _load_checkpoint(cfg: Config, checkpoint: tuple[int, Path, Path]) -> tuple[Model, VecNormalize]:
    steps, model_path, vecnorm_path = checkpoint
    venv = build_venv(cfg)
    try:
        loaded = VecNormalize.load(str(vecnorm_path), venv.venv)
        model = algorithm_class(cfg.algo.name).load(str(model_path), env=loaded, device="cpu")
        buffer = replay_buffer_path(model_path)
        if cfg.algo.off_policy:
            if buffer.exists():
                model.load_replay_buffer(str(buffer))
            else:  # a documented warm restart: the policy and critics resume, the buffer refills
                log.warning(f"no replay buffer beside {model_path.name}; resuming with an empty one")
    except Exception as error:  # a truncated zip or pickle
        venv.close()
        raise ConfigError(
            f"checkpoint: cannot load {model_path.name} / {vecnorm_path.name} ({type(error).__name__}: {error}); "
            f"delete both files to resume from an older checkpoint, or add overwrite=true to start over"
        ) from error
    if model.num_timesteps != steps:
        raise ConfigError(f"checkpoint: {model_path} says {model.num_timesteps} steps, its name {steps}")
    return model, loaded


def train(cfg: Config, root: Path) -> Path:
    """Train (or resume) the run in ``root``; writes model.zip + vecnormalize.pkl; returns root."""
    root.mkdir(parents=True, exist_ok=True)
    paths = RunPaths(root)
    checkpoint = prepare_run_dir(cfg, root)
    torch.set_num_threads(cfg.train.torch_threads)
    set_random_seed(cfg.seed)
    budget = total_timesteps(cfg)
    paths.config.write_text(to_yaml(cfg))
    meta = read_meta(root)
    if (meta.get("status") == "trained" and paths.model.exists() and paths.vecnormalize.exists()
            and not wants_more_steps(cfg, root)):
        log.info(f"{root} is already trained ({meta.get('timesteps_done')} timesteps); evaluating it")
        return root
    if checkpoint:
        meta = close_killed_segment(paths, checkpoint[0])
    elapsed_before = float(meta.get("train_seconds", 0.0)) if checkpoint else 0.0
    update_meta(
        root,
        **provenance(),
        status="running",
        started=meta.get("started", now_iso()) if checkpoint else now_iso(),
        resumed_from_timesteps=checkpoint[0] if checkpoint else None,
        total_timesteps=budget,
    )
    if checkpoint:
        log.info(f"resuming {root} from its checkpoint at {checkpoint[0]:,} of {budget:,} timesteps")
        model, venv = _load_checkpoint(cfg, checkpoint)
        venv.seed(cfg.seed + checkpoint[0])  # fresh env RNGs for the resumed segment, still seeded
    else:
        log.info(f"training {root}: {cfg.algo.name}, {budget:,} timesteps, {cfg.train.n_envs} env(s)")
        venv = build_venv(cfg)
        model = build_model(cfg, venv)
    model.set_logger(
        Logger(str(paths.progress.parent), [AppendingCSVWriter(paths.progress), TensorBoardOutputFormat(str(paths.tensorboard))])
    )
    start_steps, start_time = model.num_timesteps, time.monotonic()
    reached = trained_budget(model, budget)
    if reached != budget:
        log.warning(f"{budget:,} timesteps asked; one rollout is {rollout_size(model):,}, so training "
                    f"stops at {reached:,}")

    def note_checkpoint(steps: int) -> None:
        note_open_segment(paths, start_steps, steps, elapsed_before + time.monotonic() - start_time)

    saver = RolloutCheckpoint(paths, cfg.train.checkpoint_every, save_replay_buffer=cfg.algo.off_policy,
                              on_save=note_checkpoint)
    callbacks = [saver, EpisodeLog(paths.monitor, elapsed_before), ProgressLog(reached),
                 UpdateThreads(cfg.train.update_threads, cfg.train.torch_threads)]
    if cfg.train.save_best:
        best_so_far = (meta.get("best_model") or {}).get("ep_rew_mean") if (checkpoint and paths.best_model.exists()) else None
        callbacks.insert(1, BestModel(paths, best_so_far, check_every=cfg.ppo.n_steps))
    if cfg.train.video_every is not None:  # after UpdateThreads: clips render with the rollout's torch threads
        callbacks.append(TrainingClips(cfg, paths.progress.parent / "clips"))
    try:
        with StopOnSignal(saver):
            model.learn(
                total_timesteps=max(budget - model.num_timesteps, 0),
                callback=callbacks,
                reset_num_timesteps=checkpoint is None,
                progress_bar=cfg.train.progress_bar,
            )
    except BaseException:
        _record_stop(paths, saver, model, start_steps, start_time, elapsed_before, "failed")
        venv.close()
        raise
    if saver.stop_signal is not None:
        _record_stop(paths, saver, model, start_steps, start_time, elapsed_before, "interrupted")
        venv.close()
        raise SystemExit(128 + saver.stop_signal)
    seconds = elapsed_before + time.monotonic() - start_time
    record_segment(paths, start_steps, int(model.num_timesteps))
    model.save(str(paths.model))
    venv.save(str(paths.vecnormalize))
    venv.close()
    update_meta(
        root,
        status="trained",
        timesteps_done=int(model.num_timesteps),
        train_seconds=round(seconds, 1),
        mean_steps_per_s=round((model.num_timesteps - start_steps) / max(time.monotonic() - start_time, 1e-9), 1),
        trained=now_iso(),
    )
    return root


def _record_stop(paths, saver, model, start_steps, start_time, elapsed_before, status) -> None:
    """Save the last rollout-boundary checkpoint and note why the run stopped."""
    segment = time.monotonic() - start_time
    if model.num_timesteps > start_steps:
        try:
            saver.save()
        except Exception as error:  # never mask the reason the run stopped
            log.error(f"could not save a checkpoint ({type(error).__name__}: {error})")
    record_segment(paths, start_steps, int(saver.boundary))
    update_meta(
        paths.root,
        status=status,
        timesteps_done=int(saver.boundary),
        train_seconds=round(elapsed_before + segment, 1),
        stopped=now_iso(),
    )
    log.warning(f"run {status} at {saver.boundary:,} timesteps; rerun the same command to resume")


