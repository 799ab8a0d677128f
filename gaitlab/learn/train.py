"""``task=train``: one seeded run (SB3 PPO, or SAC / TD3 with ``algo=``) that resumes, then its
50-trial evaluation.

The run directory follows DESIGN §3. Re-running the same command on an unfinished run
continues from its newest checkpoint to the same total; a finished run is refused
unless ``overwrite=true``.
"""

from __future__ import annotations

import csv
import logging
import shutil
import time
from pathlib import Path
from typing import Optional

import torch
from omegaconf import OmegaConf
from stable_baselines3.common.logger import Logger, TensorBoardOutputFormat
from stable_baselines3.common.on_policy_algorithm import OnPolicyAlgorithm
from stable_baselines3.common.type_aliases import TrainFrequencyUnit
from stable_baselines3.common.utils import set_random_seed
from stable_baselines3.common.vec_env import VecEnv, VecMonitor, VecNormalize

from gaitlab.config import EVAL_POLICIES, EXECUTION_ONLY_KEYS, Config, ConfigError, to_yaml
from gaitlab.envs.factory import env_factory
from gaitlab.learn.algorithms import Model, algorithm_class, build_model, discount
from gaitlab.learn.callbacks import (
    AppendingCSVWriter, BestModel, EpisodeLog, ProgressLog, RolloutCheckpoint, StopOnSignal, UpdateThreads,
    replay_buffer_path,
)
from gaitlab.learn.clips import TrainingClips
from gaitlab.learn.vec_env import make_vec_env
from gaitlab.runs import RunPaths, is_done, latest_checkpoint, now_iso, provenance, read_meta, update_meta

log = logging.getLogger(__name__)

# Keys that may differ between the first launch of a run and its resumption.
# A budget may grow on resume (extending an unfinished run); everything that shapes learning must match.
# Training clips (train.video_*, drawn with video.*) only watch the policy.
RESUMABLE_DIFFERENCES = (
    "task", "overwrite", "run_dir", "eval", "rollout", "bench", "video", "search",
    "train.total_timesteps", "ppo.total_timesteps", *EXECUTION_ONLY_KEYS,
)
RUN_FILES = ("config.yaml", "meta.json", "train", "tb", "checkpoints", "model.zip", "vecnormalize.pkl",
             "best_model.zip", "best_vecnormalize.pkl", "eval", "video", "done")
INFO_KEYWORDS = ("x_m", "reached_goal", "fell")
# Scalars the training loop reads from step infos; the arrays stay in the worker processes.
TRAINING_INFO_KEYS = (*INFO_KEYWORDS, "t_s", "y_m", "terrain", "sim_error", "episode_reward_terms")


def total_timesteps(cfg: Config) -> int:
    """Training budget: ``train.total_timesteps`` or the table's ``ppo.total_timesteps``."""
    return cfg.train.total_timesteps or cfg.ppo.total_timesteps


def _flatten(cfg: Config) -> dict[str, object]:
    container = OmegaConf.to_container(OmegaConf.structured(cfg), resolve=True)
    flat: dict[str, object] = {}

    def walk(node: object, prefix: str) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                walk(value, f"{prefix}{key}.")
        else:
            flat[prefix[:-1]] = node

    walk(container, "")
    return flat


def config_differences(saved_yaml: str, cfg: Config) -> list[str]:
    """Keys (outside RESUMABLE_DIFFERENCES) whose values differ between a saved and a new config."""
    from gaitlab.config import complete_saved_config, to_config

    completed = complete_saved_config(OmegaConf.to_container(OmegaConf.create(saved_yaml), resolve=False))
    saved = to_config(OmegaConf.merge(OmegaConf.structured(Config), completed))
    old, new = _flatten(saved), _flatten(cfg)
    differing = []
    for key in sorted(set(old) | set(new)):
        if any(key == skip or key.startswith(skip + ".") for skip in RESUMABLE_DIFFERENCES):
            continue
        if old.get(key) != new.get(key):
            differing.append(f"{key}: {old.get(key)!r} -> {new.get(key)!r}")
    return differing


def _refuse_if_config_differs(paths: RunPaths, cfg: Config, what: str) -> None:
    differences = config_differences(paths.config.read_text(), cfg)
    if differences:
        raise ConfigError(
            f"run_dir: {paths.root} holds {what} with a different config ("
            + "; ".join(differences)
            + "); rerun with the same settings, pick another run_dir=, or add overwrite=true"
        )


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


def wants_more_steps(cfg: Config, root: Path) -> bool:
    """Whether ``cfg``'s budget exceeds the timesteps the run in ``root`` has done."""
    return total_timesteps(cfg) > int(read_meta(root).get("timesteps_done") or 0)


def _extension_point(cfg: Config, paths: RunPaths) -> Optional[tuple[int, Path, Path]]:
    """For a finished run asked for a larger budget: its final model as the resume point."""
    if not wants_more_steps(cfg, paths.root) or not (paths.model.exists() and paths.vecnormalize.exists()):
        return None
    done_steps = int(read_meta(paths.root)["timesteps_done"])
    _refuse_if_config_differs(paths, cfg, "a finished run")
    return done_steps, paths.model, paths.vecnormalize


def prepare_run_dir(cfg: Config, root: Path) -> Optional[tuple[int, Path, Path]]:
    """Check the run dir before any long work; returns the checkpoint to resume from, if any.

    A finished run is refused, unless ``overwrite=true`` (deleted and retrained) or the
    budget grew (extended from its final model; its old evaluation moves to
    ``eval_at_<steps>/``).
    """
    paths = RunPaths(root)
    if is_done(root) and not cfg.overwrite:
        extension = _extension_point(cfg, paths)
        if extension is None:
            raise ConfigError(
                f"run_dir: {root} already holds a finished run; evaluate it with task=evaluate "
                f"run_dir={root}, raise train.total_timesteps to extend it, or add overwrite=true "
                f"to delete it and train again"
            )
        steps = extension[0]
        for policy in (None, *EVAL_POLICIES):
            if paths.eval_dir(policy).is_dir():
                suffix = "" if policy is None else f"_{policy}"
                paths.eval_dir(policy).rename(root / f"eval_at_{steps}{suffix}")
        paths.done.unlink()
        update_meta(root, status="extending", extended_from=steps)
        log.info(f"extending finished run {root} from {steps:,} to {total_timesteps(cfg):,} timesteps")
        truncate_logs(paths, steps)
        return extension
    if is_done(root):
        for name in (*RUN_FILES, *(f"eval_{policy}" for policy in EVAL_POLICIES)):
            target = root / name
            if target.is_dir():
                shutil.rmtree(target)
            elif target.exists():
                target.unlink()
    checkpoint = latest_checkpoint(root)
    extended_from = read_meta(root).get("extended_from")
    if extended_from is not None and (checkpoint is None or checkpoint[0] < extended_from) and paths.model.exists():
        # an extension that died before its first checkpoint restarts from the final model it
        # extends, not from scratch nor from an older checkpoint of the first budget
        checkpoint = (int(extended_from), paths.model, paths.vecnormalize)
    meta = read_meta(root)
    if meta.get("status") == "trained" and paths.model.exists() and paths.vecnormalize.exists():
        final = int(meta.get("timesteps_done") or 0)
        if final and (checkpoint is None or checkpoint[0] < final):
            # training finished (an adopted copy, task=fork fork.adopt=true, keeps no checkpoints): its final
            # model is where a larger budget resumes, and nothing of the run is thrown away
            checkpoint = (final, paths.model, paths.vecnormalize)
    if (checkpoint is not None or paths.model.exists()) and paths.config.exists():
        _refuse_if_config_differs(paths, cfg, "an unfinished run")
    if checkpoint is None:
        # Nothing to resume: logs of an attempt that died before its first checkpoint go.
        for name in ("train", "tb", "eval", *(f"eval_{policy}" for policy in EVAL_POLICIES)):
            if (root / name).is_dir():
                shutil.rmtree(root / name)
        for path in (paths.best_model, paths.best_vecnormalize):
            path.unlink(missing_ok=True)
    else:
        truncate_logs(paths, checkpoint[0])
        note_best_model_past_checkpoint(paths, checkpoint[0])
    return checkpoint


def note_best_model_past_checkpoint(paths: RunPaths, steps: int) -> None:
    """A best model saved after the checkpoint a run resumes from was trained in steps whose logs were
    just dropped: it is kept (a policy of this run), and meta.json's best_model records the checkpoint."""
    best = read_meta(paths.root).get("best_model") or {}
    if not paths.best_model.exists() or int(best.get("timesteps") or 0) <= steps:
        return
    update_meta(paths.root, best_model={**best, "after_resumed_checkpoint": steps})
    log.warning(f"best_model.zip ({int(best['timesteps']):,} timesteps) comes from the killed process's steps past "
                f"the checkpoint at {steps:,}; it is kept, and stays the bar a resumed best model must beat")


def truncate_logs(paths: RunPaths, steps: int) -> None:
    """Drop log rows written after the checkpoint at ``steps`` (they will be written again)."""
    for path, column in ((paths.progress, "time/total_timesteps"), (paths.monitor, "timesteps")):
        if not path.exists() or path.stat().st_size == 0:
            continue
        with path.open(newline="") as handle:
            rows = list(csv.reader(handle))
        header, body = rows[0], rows[1:]
        index = header.index(column)
        kept = [row for row in body if row[index] == "" or int(float(row[index])) <= steps]
        if len(kept) != len(body):
            with path.open("w", newline="") as handle:
                csv.writer(handle).writerows([header, *kept])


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
        meta = _close_killed_segment(paths, checkpoint[0])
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
        _note_open_segment(paths, start_steps, steps, elapsed_before + time.monotonic() - start_time)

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
    _record_segment(paths, start_steps, int(model.num_timesteps))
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


def _record_segment(paths: RunPaths, from_steps: int, to_steps: int) -> None:
    """Append this process's span of timesteps and its code version to meta.json's segments."""
    meta = read_meta(paths.root)
    segment = _segment_entry(meta, from_steps, to_steps)
    update_meta(paths.root, segments=[*meta.get("segments", []), segment], open_segment=None)


def _segment_entry(meta: dict, from_steps: int, to_steps: int) -> dict:
    """One span of timesteps with the code version (meta.json's provenance) that trained it."""
    return {"from_timesteps": from_steps, "to_timesteps": to_steps, "git_commit": meta.get("git_commit"),
            "git_dirty": meta.get("git_dirty"), "ended": now_iso()}


def _note_open_segment(paths: RunPaths, from_steps: int, checkpoint_steps: int, train_seconds: float) -> None:
    """After each checkpoint: this process's span so far and the training time up to it, so a
    process that dies without recording its stop (SIGKILL, a lost machine) leaves both behind."""
    segment = _segment_entry(read_meta(paths.root), from_steps, checkpoint_steps)
    update_meta(paths.root, open_segment=segment, train_seconds=round(train_seconds, 1))


def _close_killed_segment(paths: RunPaths, resume_steps: int) -> dict:
    """On resume: a span left open by a process that died is closed at the checkpoint resumed
    from and marked ``killed``; returns the updated meta.json content."""
    meta = read_meta(paths.root)
    segment = meta.get("open_segment")
    if not segment:
        return meta
    segment = {**segment, "to_timesteps": resume_steps, "killed": True}
    log.warning(f"the process that trained {segment['from_timesteps']:,}-{resume_steps:,} timesteps "
                f"(at {str(segment['git_commit'])[:7]}) died without recording its stop; resuming from its last checkpoint")
    return update_meta(paths.root, segments=[*meta.get("segments", []), segment], open_segment=None)


def _record_stop(paths, saver, model, start_steps, start_time, elapsed_before, status) -> None:
    """Save the last rollout-boundary checkpoint and note why the run stopped."""
    segment = time.monotonic() - start_time
    if model.num_timesteps > start_steps:
        try:
            saver.save()
        except Exception as error:  # never mask the reason the run stopped
            log.error(f"could not save a checkpoint ({type(error).__name__}: {error})")
    _record_segment(paths, start_steps, int(saver.boundary))
    update_meta(
        paths.root,
        status=status,
        timesteps_done=int(saver.boundary),
        train_seconds=round(elapsed_before + segment, 1),
        stopped=now_iso(),
    )
    log.warning(f"run {status} at {saver.boundary:,} timesteps; rerun the same command to resume")


