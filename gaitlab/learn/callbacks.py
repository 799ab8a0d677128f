"""Training-time callbacks and the resumable CSV logger.

Checkpoints are taken at rollout boundaries (when the policy weights and the timestep
counter agree), so a resumed run reaches exactly the total an uninterrupted run reaches.
"""

from __future__ import annotations

import csv
import logging
import math
import signal
import time
from pathlib import Path
from typing import Any, Callable, Optional

import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import KVWriter
from stable_baselines3.common.vec_env import VecNormalize

from gaitlab.runs import MONITOR_COLUMNS, RunPaths, update_meta

log = logging.getLogger(__name__)


class AppendingCSVWriter(KVWriter):
    """SB3 logger output to a CSV that survives resumes: rows are appended, never rewritten,
    except when a new key appears (then the file is rewritten once with the wider header)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.keys: list[str] = []
        if path.exists() and path.stat().st_size > 0:
            with path.open(newline="") as handle:
                self.keys = next(csv.reader(handle), [])

    def write(self, key_values: dict[str, Any], key_excluded: dict[str, Any], step: int = 0) -> None:
        row = {
            key: value
            for key, value in key_values.items()
            if "csv" not in (key_excluded.get(key) or ()) and not hasattr(value, "shape")
        }
        new_keys = [key for key in sorted(row) if key not in self.keys]
        if new_keys:
            old_rows = []
            if self.path.exists() and self.keys:
                with self.path.open(newline="") as handle:
                    old_rows = list(csv.DictReader(handle))
            self.keys = self.keys + new_keys
            with self.path.open("w", newline="") as handle:
                writer = csv.DictWriter(handle, fieldnames=self.keys)
                writer.writeheader()
                writer.writerows(old_rows)
        with self.path.open("a", newline="") as handle:
            csv.DictWriter(handle, fieldnames=self.keys).writerow(row)

    def close(self) -> None:
        pass


class EpisodeLog(BaseCallback):
    """Appends one row per finished training episode to ``train/monitor.csv`` and logs the
    episode's reward terms (Eq 3.3: progress, angular, penalty) as ``reward_terms/*``."""

    def __init__(self, path: Path, elapsed_before_s: float = 0.0) -> None:
        super().__init__()
        self.path = path
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._start = time.monotonic() - elapsed_before_s
        self._handle: Any = None
        self._writer: Any = None

    def _on_training_start(self) -> None:
        is_new = not self.path.exists() or self.path.stat().st_size == 0
        self._handle = self.path.open("a", newline="")
        self._writer = csv.writer(self._handle)
        if is_new:
            self._writer.writerow(MONITOR_COLUMNS)

    def _on_step(self) -> bool:
        for info in self.locals["infos"]:
            terms = info.get("episode_reward_terms")
            if terms is not None:  # tensorboard + progress.csv: mean per rollout of each term's episode sum
                for name, value in terms.items():
                    self.logger.record_mean(f"reward_terms/{name}", float(value))
            episode = info.get("episode")
            if episode is not None:
                self._writer.writerow(
                    [
                        round(float(episode["r"]), 4),
                        int(episode["l"]),
                        round(time.monotonic() - self._start, 2),
                        self.num_timesteps,
                        round(float(info.get("x_m", float("nan"))), 4),
                        bool(info.get("reached_goal", False)),
                        bool(info.get("fell", False)),
                    ]
                )
        return True

    def _on_rollout_end(self) -> None:
        self._handle.flush()

    def _on_training_end(self) -> None:
        if self._handle is not None:
            self._handle.close()


def progress_line(done: int, total: int, steps_per_s: float, ep_rew_mean: Optional[float],
                  ep_len_mean: Optional[float]) -> str:
    """One line on a training run's progress: timesteps, SB3's mean training reward and
    episode length (last 100 episodes), speed and the time left at that speed."""
    parts = [f"timesteps {done:,} / {total:,} ({min(100.0, 100.0 * done / max(total, 1)):.0f} %)"]
    if ep_rew_mean is not None:
        parts.append(f"ep_rew_mean {ep_rew_mean:,.0f}")
    if ep_len_mean is not None:
        parts.append(f"ep_len_mean {ep_len_mean:,.0f}")
    parts.append(f"{steps_per_s:,.0f} steps/s")
    if steps_per_s > 0 and done < total:
        parts.append(f"{(total - done) / steps_per_s / 60.0:.0f} min left")
    return " | ".join(parts)


class ProgressLog(BaseCallback):
    """Logs :func:`progress_line` about ``lines`` times per run, at rollout ends, to the
    ``gaitlab`` logger: Hydra sends it to the console and to the run's ``gaitlab.log``, so a
    run trained without a progress bar can be followed with ``tail -f``."""

    def __init__(self, total_timesteps: int, lines: int = 20) -> None:
        super().__init__()
        self.total = int(total_timesteps)
        self.every = max(self.total // max(lines, 1), 1)
        self._next = 0
        self._start_steps = 0
        self._start_time = 0.0

    def _on_training_start(self) -> None:
        self._start_steps, self._start_time = self.num_timesteps, time.monotonic()
        self._next = (self.num_timesteps // self.every + 1) * self.every

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        if self.num_timesteps < self._next:
            return
        self._next = (self.num_timesteps // self.every + 1) * self.every
        speed = (self.num_timesteps - self._start_steps) / max(time.monotonic() - self._start_time, 1e-9)
        episodes = list(self.model.ep_info_buffer or ())
        reward = sum(e["r"] for e in episodes) / len(episodes) if episodes else None
        length = sum(e["l"] for e in episodes) / len(episodes) if episodes else None
        log.info(progress_line(self.num_timesteps, self.total, speed, reward, length))


class RolloutCheckpoint(BaseCallback):
    """Saves model + VecNormalize every ``every`` timesteps, at rollout boundaries, and
    stops training cleanly (returning False) once a stop signal was received."""

    def __init__(self, paths: RunPaths, every: int, keep: int = 2, save_replay_buffer: bool = False,
                 on_save: Optional[Callable[[int], None]] = None) -> None:
        super().__init__()
        self.paths = paths
        self.every = every
        self.keep = keep
        self.save_replay_buffer = save_replay_buffer
        self.on_save = on_save  # called with the checkpoint's timesteps once its files are complete
        self.boundary = 0
        self._last_saved: Optional[int] = None
        self.stop_signal: Optional[int] = None

    def _on_training_start(self) -> None:
        self.boundary = self.num_timesteps
        self._last_saved = self.num_timesteps

    def _on_rollout_start(self) -> None:
        self.boundary = self.num_timesteps
        if self.num_timesteps - (self._last_saved or 0) >= self.every:
            self.save()

    def _on_step(self) -> bool:
        return self.stop_signal is None

    def save(self) -> Path:
        """Write the checkpoint of the last rollout boundary; returns the model path."""
        self.model.num_timesteps = self.boundary
        self.paths.checkpoints.mkdir(parents=True, exist_ok=True)
        model_path, vecnorm_path = self.paths.checkpoint(self.boundary)
        vecnorm = self.model.get_vec_normalize_env()
        assert isinstance(vecnorm, VecNormalize)
        vecnorm.save(str(vecnorm_path.with_suffix(".tmp")))
        vecnorm_path.with_suffix(".tmp").replace(vecnorm_path)
        if self.save_replay_buffer:  # off-policy learners resume with their replay buffer
            buffer = replay_buffer_path(model_path)
            self.model.save_replay_buffer(str(buffer.with_suffix(".tmp.pkl")))
            buffer.with_suffix(".tmp.pkl").replace(buffer)
        self.model.save(str(model_path.with_suffix(".tmp.zip")))
        model_path.with_suffix(".tmp.zip").replace(model_path)
        self._last_saved = self.boundary
        self._prune()
        if self.on_save is not None:
            self.on_save(self.boundary)
        return model_path

    def _prune(self) -> None:
        steps = sorted(
            int(p.name.split("_")[1]) for p in self.paths.checkpoints.glob("model_*_steps.zip")
        )
        for old in steps[: -self.keep]:
            model_path, vecnorm_path = self.paths.checkpoint(old)
            for path in (model_path, vecnorm_path, replay_buffer_path(model_path)):
                path.unlink(missing_ok=True)


def replay_buffer_path(model_path: Path) -> Path:
    """Where an off-policy checkpoint keeps its replay buffer, beside ``model_<steps>_steps.zip``."""
    return model_path.with_name(model_path.name.replace("model_", "replay_buffer_").replace(".zip", ".pkl"))


class BestModel(BaseCallback):
    """Keeps the policy (and its VecNormalize) with the best mean training reward.

    As the thesis code did: once per rollout (before the update) the mean episode reward of
    SB3's last 100 training episodes is compared with the best so far; a better one saves
    ``best_model.zip`` and ``best_vecnormalize.pkl`` and records itself in meta.json.
    """

    def __init__(self, paths: RunPaths, best_reward: Optional[float] = None, check_every: int = 1) -> None:
        super().__init__()
        self.paths = paths
        self.best_reward = -math.inf if best_reward is None else float(best_reward)
        self.check_every = check_every  # timesteps; PPO: its rollout, so every rollout
        self._next_check = 0

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        if self.num_timesteps < self._next_check:  # off-policy rollouts are a few steps long
            return
        buffer = self.model.ep_info_buffer
        if not buffer:
            return
        self._next_check = self.num_timesteps + self.check_every
        mean_reward = float(sum(episode["r"] for episode in buffer) / len(buffer))
        if mean_reward <= self.best_reward:
            return
        self.best_reward = mean_reward
        vecnorm = self.model.get_vec_normalize_env()
        assert isinstance(vecnorm, VecNormalize)
        vecnorm.save(str(self.paths.best_vecnormalize.with_suffix(".tmp")))
        self.model.save(str(self.paths.best_model.with_suffix(".tmp.zip")))
        self.paths.best_vecnormalize.with_suffix(".tmp").replace(self.paths.best_vecnormalize)
        self.paths.best_model.with_suffix(".tmp.zip").replace(self.paths.best_model)
        update_meta(self.paths.root, best_model={"timesteps": int(self.num_timesteps), "ep_rew_mean": round(mean_reward, 3),
                                                 "episodes": len(buffer)})


class StopOnSignal:
    """Context manager: the first SIGINT/SIGTERM asks ``checkpoint`` to stop at the next
    step; a second one interrupts at once (Python's default)."""

    def __init__(self, checkpoint: RolloutCheckpoint) -> None:
        self.checkpoint = checkpoint
        self._previous: dict[int, Any] = {}

    def _handle(self, signum: int, frame: Any) -> None:
        if self.checkpoint.stop_signal is not None:
            raise KeyboardInterrupt
        self.checkpoint.stop_signal = signum
        print(f"\ngaitlab: signal {signum} received, saving a checkpoint and stopping (again to abort)", flush=True)

    def __enter__(self) -> "StopOnSignal":
        for signum in (signal.SIGINT, signal.SIGTERM):
            self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


class UpdateThreads(BaseCallback):
    """Gives PPO's gradient updates ``update_threads`` torch threads and rollouts ``rollout_threads``.

    During an update the worker processes have nothing to simulate, so a second thread
    uses an otherwise idle core; during rollouts torch keeps to ``rollout_threads`` so it
    never competes with the physics (DESIGN §5: oversubscribed threads stalled a run).
    SB3 calls ``on_rollout_end`` right before each update and ``on_rollout_start`` after it.
    """

    def __init__(self, update_threads: int, rollout_threads: int) -> None:
        super().__init__()
        self.update_threads = update_threads
        self.rollout_threads = rollout_threads

    def _on_rollout_start(self) -> None:
        torch.set_num_threads(self.rollout_threads)

    def _on_rollout_end(self) -> None:
        torch.set_num_threads(self.update_threads)

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        torch.set_num_threads(self.rollout_threads)
