"""Training clips (``train.video_every``): how the gait evolves while a run trains.

At the first rollout boundary at or after each multiple of ``train.video_every`` timesteps
(the end of training included), the current policy plays one deterministic episode of at most
``train.video_seconds`` in an evaluation env of its own, from evaluation trial 0's seed so
every clip starts alike, drawn by ``task=video``'s chase camera and overlay (``video.*``) at
``train.video_width_px`` x ``train.video_height_px``, ``train.video_fps``. The clip goes to
``train/clips/step_<timesteps>.gif`` and, when the run logs to tensorboard, to the image
``rollout/clip`` (tensorboard's image dashboard animates GIFs).

A clip does not change training: observations are normalised with the training VecNormalize's
current statistics, which it never updates; the training envs are not touched; and the
global random states (Python, numpy, torch) are restored afterwards.
"""

from __future__ import annotations

import dataclasses
import random
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator, Optional

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import Logger, TensorBoardOutputFormat
from stable_baselines3.common.vec_env import VecNormalize
from tensorboard.compat.proto.summary_pb2 import Summary

from gaitlab.config import Config, VideoConfig
from gaitlab.envs.factory import make_env
from gaitlab.learn.algorithms import Model
from gaitlab.learn.evaluate import evaluation_env
from gaitlab.learn.policy import action_fn
from gaitlab.learn.render import write_rollout

CLIP_TAG = "rollout/clip"


@contextmanager
def preserved_rng() -> Iterator[None]:
    """Run the body, then put Python's, numpy's and torch's global random states back."""
    states = random.getstate(), np.random.get_state(), torch.get_rng_state()
    try:
        yield
    finally:
        random.setstate(states[0])
        np.random.set_state(states[1])
        torch.set_rng_state(states[2])


def clip_camera(cfg: Config) -> VideoConfig:
    """``video.*`` (camera pose, overlay) at the training clips' size and rate, as GIF."""
    train = cfg.train
    return dataclasses.replace(cfg.video, format="gif", fps=train.video_fps, width_px=train.video_width_px,
                               height_px=train.video_height_px)


def write_clip(cfg: Config, model: Model, normalizer: VecNormalize, path: Path, steps: int) -> int:
    """Render the current policy's deterministic clip to the GIF ``path``; returns its frame count."""

    env_cfg = dataclasses.replace(evaluation_env(cfg), eval_time_limit_s=cfg.train.video_seconds)
    clip_cfg = dataclasses.replace(cfg, env=env_cfg)
    env = make_env(clip_cfg, evaluation=True, render_robot=True)
    title = f"step {steps:,} | {cfg.env.name}-{cfg.method.name} seed={cfg.seed} | deterministic"
    try:
        frames, _ = write_rollout(path, env, action_fn(model, "deterministic"), normalizer, cfg.eval.seed_base,
                                  clip_camera(cfg), title)
    finally:
        env.close()
    return frames


def tensorboard_writer(logger: Logger) -> Optional[Any]:
    """The SummaryWriter of ``logger``'s tensorboard output, or None when it has none."""
    for output in logger.output_formats:
        if isinstance(output, TensorBoardOutputFormat):
            return output.writer
    return None


def log_gif(writer: Any, gif: bytes, width_px: int, height_px: int, steps: int) -> None:
    """Write ``gif`` as the image summary :data:`CLIP_TAG` at ``steps`` (animated in tensorboard)."""
    image = Summary.Image(height=height_px, width=width_px, colorspace=3, encoded_image_string=gif)
    writer._get_file_writer().add_summary(Summary(value=[Summary.Value(tag=CLIP_TAG, image=image)]), steps)
    writer.flush()


class TrainingClips(BaseCallback):
    """Writes a training clip (see the module docstring) every ``train.video_every`` timesteps."""

    def __init__(self, cfg: Config, clips_dir: Path) -> None:
        super().__init__()
        assert cfg.train.video_every is not None
        self.cfg = cfg
        self.clips_dir = clips_dir
        self.every = cfg.train.video_every
        self._due = self.every
        self._after_update = False  # training ended after an update, not mid-rollout (stop signal)

    def _on_training_start(self) -> None:
        self._due = (self.num_timesteps // self.every + 1) * self.every  # a resumed run: the next multiple

    def _on_step(self) -> bool:
        self._after_update = False
        return True

    def _on_rollout_end(self) -> None:
        self._after_update = True  # SB3 updates the policy next, then starts a rollout or ends training

    def _on_rollout_start(self) -> None:
        self._record_if_due()

    def _on_training_end(self) -> None:
        if self._after_update:
            self._record_if_due()

    def _record_if_due(self) -> None:
        if self.num_timesteps >= self._due:
            self.record(self.num_timesteps)
            self._due = (self.num_timesteps // self.every + 1) * self.every

    def record(self, steps: int) -> Path:
        """Write ``step_<steps>.gif`` and its tensorboard image now; returns the GIF's path."""
        normalizer = self.model.get_vec_normalize_env()
        assert isinstance(normalizer, VecNormalize)
        path = self.clips_dir / f"step_{steps}.gif"
        with preserved_rng():
            write_clip(self.cfg, self.model, normalizer, path, steps)
        writer = tensorboard_writer(self.logger)
        if writer is not None:
            log_gif(writer, path.read_bytes(), self.cfg.train.video_width_px, self.cfg.train.video_height_px, steps)
        return path
