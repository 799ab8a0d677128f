"""The frozen VAE encoder as the slope env's latent source (thesis §3.2.1, DESIGN §4.12).

:func:`latent_source_for` is what every env builder calls (``gaitlab.envs.make``, rollout,
bench, the PPO trainer): ``None`` when ``env.vision`` is false, else a :class:`VisionLatent`
that the env calls with ``(client id, robot state)`` at reset and every
``env.latent_every_steps`` steps. It renders the head camera (``gaitlab.sim.camera``), turns
the frame into the VAE's input with the same function the training data went through
(:func:`gaitlab.vision.dataset.to_model_input`: RGB order, scaled to the checkpoint's output
range), and returns the encoder's mean mu (float32, ``env.latent_dim``).

The checkpoint (``vae.checkpoint``; relative paths resolve against the repository root) is
read once per process with ``torch.load(weights_only=True)``, and the encoder is prepared
for single-image CPU inference by :func:`for_inference` (BatchNorm folded into the convs,
channels-last layout: the same mu to float rounding, about 1.3x faster on one thread).
A missing or unreadable file, a latent size other than ``env.latent_dim``, or a camera or path
coloring other than the ones its images were taken with (``meta``; a checkpoint without a coloring
predates the switch: ``by_kind``) is a :class:`~gaitlab.config.ConfigError` naming ``vae.checkpoint`` at start.
"""

from __future__ import annotations

import copy
import dataclasses
import time
from typing import TYPE_CHECKING, Any, Optional

import numpy as np
import torch
from torch import nn
from torch.nn.utils.fusion import fuse_conv_bn_eval

from gaitlab.config import Config, ConfigError
from gaitlab.sim import camera
from gaitlab.vision import dataset
from gaitlab.vision.vae import Encoder, encoder_from_checkpoint, load_checkpoint

if TYPE_CHECKING:
    from gaitlab.sim.robot import RobotState

REBUILD_HINT = (
    "rebuild it with `python -m gaitlab task=collect env=slope && "
    "python -m gaitlab task=vae vae.export_dir=models/vae`, point vae.checkpoint at another file, "
    "or set env.vision=false"
)

_cache: dict[tuple[str, int, int], tuple[Encoder, dict[str, Any]]] = {}


def for_inference(encoder: Encoder) -> Encoder:
    """A frozen copy of ``encoder`` with each eval-mode BatchNorm folded into its conv, channels-last."""
    fused = copy.deepcopy(encoder).eval()
    for block in fused.convs:  # (Conv2d, BatchNorm2d, LeakyReLU), Table 3.1
        block[0] = fuse_conv_bn_eval(block[0], block[1])
        block[1] = nn.Identity()
    for parameter in fused.parameters():
        parameter.requires_grad_(False)
    return fused.to(memory_format=torch.channels_last)


def load_encoder(path_value: str) -> tuple[Encoder, dict[str, Any]]:
    """(frozen encoder, checkpoint header without weights) for ``vae.checkpoint``; cached per file."""
    path = dataset.resolve(path_value)
    if not path.is_file():
        raise ConfigError(f"vae.checkpoint: no VAE checkpoint at {path}; {REBUILD_HINT}")
    stat = path.stat()
    key = (str(path), stat.st_mtime_ns, stat.st_size)
    if key not in _cache:
        try:
            data = load_checkpoint(str(path))
            encoder = for_inference(encoder_from_checkpoint(data))
        except Exception as error:  # torch raises many types for a corrupt or foreign file
            raise ConfigError(
                f"vae.checkpoint: {path} is not a readable gaitlab VAE checkpoint ({type(error).__name__}: "
                f"{str(error).splitlines()[0] if str(error) else ''}); {REBUILD_HINT}"
            ) from error
        header = {k: v for k, v in data.items() if k != "state_dict"}
        _cache[key] = (encoder, header)
    return _cache[key]


class VisionLatent:
    """Callable latent source: head-camera frame -> encoder mu (see the module docstring).

    ``last_frame`` (uint8 RGB) and ``last_input`` (the float tensor the encoder saw) keep the
    latest call's data; ``render_s``, ``encode_s`` and ``calls`` accumulate its cost.
    """

    def __init__(self, cfg: Config) -> None:
        self.camera_cfg = cfg.env.camera
        self.checkpoint = str(dataset.resolve(cfg.vae.checkpoint))
        self.encoder, self.header = load_encoder(cfg.vae.checkpoint)
        latent_dim = int(self.header["latent_dim"])
        if latent_dim != cfg.env.latent_dim:
            raise ConfigError(
                f"vae.checkpoint: {self.checkpoint} encodes a {latent_dim}-d latent but env.latent_dim is "
                f"{cfg.env.latent_dim}; use a matching checkpoint or set env.latent_dim={latent_dim}"
            )
        trained_camera = (self.header.get("meta") or {}).get("camera")
        if trained_camera is not None and trained_camera != dataclasses.asdict(cfg.env.camera):
            raise ConfigError(
                f"vae.checkpoint: {self.checkpoint} was trained on images from camera {trained_camera}, "
                f"but env.camera is {dataclasses.asdict(cfg.env.camera)}; use the same camera or retrain"
            )
        trained_coloring = (self.header.get("meta") or {}).get("coloring", dataset.LEGACY_COLORING)
        if trained_coloring != cfg.env.terrain.coloring:
            raise ConfigError(
                f"vae.checkpoint: {self.checkpoint} was trained on images of a path colored {trained_coloring!r}, "
                f"but env.terrain.coloring is {cfg.env.terrain.coloring!r}; collect images with it "
                f"(task=collect env.terrain.coloring={cfg.env.terrain.coloring}) and retrain (task=vae), "
                "then point vae.checkpoint at the new encoder.pt"
            )
        self.output_activation = str(self.header["output_activation"])
        self.last_frame: Optional[np.ndarray] = None
        self.last_input: Optional[torch.Tensor] = None
        self.render_s = 0.0
        self.encode_s = 0.0
        self.calls = 0

    def frame(self, client: int, state: "RobotState") -> np.ndarray:
        """The head-camera RGB frame for this robot state."""
        return camera.robot_view(client, state.position_m, state.rpy_rad, self.camera_cfg)

    @torch.inference_mode()
    def encode(self, frame: np.ndarray) -> np.ndarray:
        """Encoder mu (float32, latent_dim) of one RGB uint8 frame."""
        x = torch.from_numpy(dataset.to_model_input(frame[None], self.output_activation))
        self.last_input = x
        mu, _ = self.encoder(x.contiguous(memory_format=torch.channels_last))
        return mu[0].numpy().astype(np.float32)

    def __call__(self, client: int, state: "RobotState") -> np.ndarray:
        t0 = time.perf_counter()
        frame = self.frame(client, state)
        t1 = time.perf_counter()
        latent = self.encode(frame)
        self.encode_s += time.perf_counter() - t1
        self.render_s += t1 - t0
        self.calls += 1
        self.last_frame = frame
        return latent


def latent_source_for(cfg: Config) -> Optional[VisionLatent]:
    """The env's latent source for ``cfg``: ``None`` without vision, else a frozen-encoder source."""
    if not cfg.env.vision:
        return None
    if torch.get_num_threads() > cfg.vae.torch_threads:
        torch.set_num_threads(cfg.vae.torch_threads)
    return VisionLatent(cfg)


__all__ = ["VisionLatent", "for_inference", "latent_source_for", "load_encoder"]
