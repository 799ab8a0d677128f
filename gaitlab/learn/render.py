"""Rendering a rollout: chase-camera frames, the text overlay, and MP4/GIF writers.

Frames come from pybullet's CPU renderer at ``fps`` of simulated time; the overlay shows time,
distance, forward speed and the current CPG frequency. MP4 is written by imageio-ffmpeg (its
wheel ships the encoder), GIF by Pillow.
"""

from __future__ import annotations

import math
from collections import deque
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pybullet as p
from PIL import Image, ImageDraw
from stable_baselines3.common.vec_env import VecNormalize

from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.learn.policy import ActionFn, start_trial

MACRO_BLOCK_PX = 2  # frames stay at the requested size (even sizes suit yuv420p)
SPEED_WINDOW_S = 0.5  # the overlay's speed: forward displacement over the last half second
FIELD_GAP = "   "  # between the overlay's fields; a line too wide for the frame wraps there


def chase_view(target_m: np.ndarray, cfg: Any) -> tuple[list[float], list[float]]:
    """(view, projection) matrices of a camera behind and to the right of ``target_m``."""
    yaw, pitch = math.radians(cfg.yaw_deg), math.radians(cfg.pitch_deg)
    offset = cfg.distance_m * np.array([-math.cos(pitch) * math.cos(yaw), -math.cos(pitch) * math.sin(yaw), math.sin(pitch)])
    view = p.computeViewMatrix(cameraEyePosition=(target_m + offset).tolist(), cameraTargetPosition=target_m.tolist(),
                               cameraUpVector=[0.0, 0.0, 1.0])
    projection = p.computeProjectionMatrixFOV(fov=cfg.fov_deg, aspect=cfg.width_px / cfg.height_px,
                                              nearVal=0.05, farVal=60.0)
    return view, projection


def render_frame(client: int, target_m: np.ndarray, cfg: Any) -> np.ndarray:
    """RGB frame (height, width, 3) uint8 from the chase camera."""
    view, projection = chase_view(target_m, cfg)
    _, _, rgba, _, _ = p.getCameraImage(cfg.width_px, cfg.height_px, viewMatrix=view, projectionMatrix=projection,
                                        renderer=p.ER_TINY_RENDERER, flags=p.ER_NO_SEGMENTATION_MASK,
                                        physicsClientId=client)
    frame = np.asarray(rgba, dtype=np.uint8).reshape(cfg.height_px, cfg.width_px, 4)
    return np.ascontiguousarray(frame[:, :, :3])


def _wrap(draw: ImageDraw.ImageDraw, line: str, width_px: float) -> list[str]:
    """``line`` split at its three-space field gaps into lines at most ``width_px`` wide."""
    fields = line.split(FIELD_GAP)
    wrapped = [fields[0]]
    for text in fields[1:]:
        joined = wrapped[-1] + FIELD_GAP + text
        if draw.textlength(joined) <= width_px:
            wrapped[-1] = joined
        else:
            wrapped.append(text)
    return wrapped


def overlay_text(frame: np.ndarray, lines: list[str]) -> np.ndarray:
    """``frame`` with ``lines`` written top left on a translucent dark box (wrapped to fit small frames)."""
    image = Image.fromarray(frame)
    draw = ImageDraw.Draw(image, "RGBA")
    lines = [part for line in lines for part in _wrap(draw, line, frame.shape[1] - 20)]
    height = 14 * len(lines) + 8
    width = max(draw.textlength(line) for line in lines) + 12
    draw.rectangle([4, 4, 4 + width, 4 + height], fill=(0, 0, 0, 140))
    for i, line in enumerate(lines):
        draw.text((10, 8 + 14 * i), line, fill=(255, 255, 255, 255))
    return np.asarray(image)


def open_writer(path: Path, cfg: Any):
    """An imageio writer for MP4 (H.264) or GIF (looping) at ``cfg.fps``."""
    import imageio.v2 as imageio

    path.parent.mkdir(parents=True, exist_ok=True)
    if cfg.format == "gif":
        # GIF delays are whole centiseconds and Pillow truncates: round to the nearest instead
        return imageio.get_writer(path, mode="I", duration=10.0 * max(1, round(100.0 / cfg.fps)), loop=0)
    return imageio.get_writer(path, fps=cfg.fps, codec="libx264", quality=7, pixelformat="yuv420p",
                              macro_block_size=MACRO_BLOCK_PX, ffmpeg_log_level="error")


def render_rollout(env: LocomotionEnv, act: ActionFn, normalizer: VecNormalize, seed: int, camera: Any, title: str,
                   emit: Callable[[np.ndarray], None]) -> tuple[int, dict[str, Any]]:
    """Play one episode of ``env`` from ``reset(seed=seed)`` under ``act`` and hand ``emit`` a chase-camera
    frame every 1/``camera.fps`` s of simulated time (with the overlay if ``camera.overlay``), the first at
    t = 0 and the last when the episode ends; returns (frames emitted, the last step's info). The trial
    starts as :func:`gaitlab.learn.evaluate.run_trial`'s does, so a sampled policy draws the same noise."""
    frames, frame_dt = 0, 1.0 / camera.fps
    start_trial(act, seed)
    obs, info = env.reset(seed=seed)
    history: deque[tuple[float, float]] = deque()
    terminated = truncated = False
    next_frame_s = 0.0
    while True:
        if info["t_s"] + 1e-9 >= next_frame_s:
            history.append((info["t_s"], info["x_m"]))
            while history[0][0] < info["t_s"] - SPEED_WINDOW_S:
                history.popleft()
            span = history[-1][0] - history[0][0]
            speed = (history[-1][1] - history[0][1]) / span if span > 0 else 0.0
            frame = render_frame(env.client, env.robot.state.position_m.copy(), camera)
            if camera.overlay:
                freq = f"{info['cpg_params'][0]:.2f} Hz" if info["cpg_params"] is not None else "n/a (direct)"
                status = FIELD_GAP.join([f"t {info['t_s']:5.2f} s", f"x {info['x_m']:5.2f} m", f"v {speed:4.2f} m/s",
                                         f"CPG f {freq}", f"terrain {info['terrain']}"])
                frame = overlay_text(frame, [title, status])
            emit(frame)
            frames += 1
            next_frame_s += frame_dt
        if terminated or truncated:
            return frames, info
        obs, _, terminated, truncated, info = env.step(act(normalizer.normalize_obs(obs)))


def write_rollout(path: Path, env: LocomotionEnv, act: ActionFn, normalizer: VecNormalize, seed: int, camera: Any,
                  title: str, on_frame: Callable[[], Any] = lambda: None) -> tuple[int, dict[str, Any]]:
    """:func:`render_rollout` into the MP4 or GIF ``path`` (``camera.format``, ``camera.fps``), calling
    ``on_frame`` after each frame; returns (frames written, the last step's info)."""
    writer = open_writer(path, camera)

    def emit(frame: np.ndarray) -> None:
        writer.append_data(frame)
        on_frame()

    try:
        return render_rollout(env, act, normalizer, seed, camera, title, emit)
    finally:
        writer.close()
