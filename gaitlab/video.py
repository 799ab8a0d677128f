"""``task=video``: one evaluation trial of a finished run rendered to MP4 or GIF, headless.

The trial replays the evaluation exactly (same seed, policy, model and seeding of the
policy's noise), with the robot's visual meshes loaded and a chase camera following the
base. Frames come from pybullet's CPU renderer at ``video.fps``; the overlay shows time,
distance, forward speed and the current CPG frequency. MP4 is written by imageio-ffmpeg
(its wheel ships the encoder), GIF by Pillow.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pybullet as p
from PIL import Image, ImageDraw
from stable_baselines3.common.vec_env import VecNormalize
from tqdm import tqdm

from gaitlab.config import Config, ConfigError
from gaitlab.envs.locomotion import LocomotionEnv
from gaitlab.learn.evaluate import (ActionFn, action_fn, evaluation_env, load_policy, load_run_config,
                                    resolve_model_choice, start_trial)
from gaitlab.runs import RunPaths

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


def video_path(cfg: Config, root: Path) -> Path:
    """Where the video goes: ``video.out``, else ``<run_dir>/video/trial<k>-<policy>.<format>``."""
    if cfg.video.out:
        return Path(cfg.video.out)
    return root / "video" / f"trial{cfg.video.trial}-{cfg.video.policy}.{cfg.video.format}"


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


def active_perturbations(env_cfg: Any) -> list[str]:
    """Names of the perturbations the trial runs under (sensor noise, randomised physics, a push), for the title."""
    names = []
    if env_cfg.noise.sensor_active:
        names.append("sensor noise")
    if env_cfg.noise.motor_active:
        names.append(f"motor-target noise {env_cfg.noise.motor_target_std_rad:g} rad")
    if env_cfg.randomize.active:
        names.append("randomised physics")
    if env_cfg.push.active:
        names.append(f"push {env_cfg.push.impulse_ns:g} N·s")
    return names


def record(cfg: Config, root: Path) -> dict[str, Any]:
    """Render the trial; returns a summary (path, frames, duration, final pose)."""
    run_cfg = load_run_config(root)
    run_cfg = dataclasses.replace(run_cfg, eval=cfg.eval, video=cfg.video, run_dir=str(root))
    env_cfg = evaluation_env(run_cfg)  # as task=evaluate: eval.time_limit_s, eval.noise/randomize/push
    limit = env_cfg.eval_time_limit_s
    if cfg.video.max_seconds is not None:
        limit = min(limit, cfg.video.max_seconds)
    run_cfg = dataclasses.replace(run_cfg, env=dataclasses.replace(env_cfg, eval_time_limit_s=limit))
    model_choice = resolve_model_choice(root, cfg.eval.model)
    model, normalizer = load_policy(root, model_choice, cfg.eval.normalizer)
    from gaitlab.learn.train import latent_source_for

    env = LocomotionEnv(run_cfg, latent_source=latent_source_for(run_cfg), evaluation=True, render_robot=True)
    if env.observation_space.shape != model.observation_space.shape:
        env.close()
        raise ConfigError(f"run_dir: the policy in {root} does not fit its own env's observations")
    act = action_fn(model, cfg.video.policy)
    seed = cfg.eval.seed_base + cfg.video.trial
    path = video_path(cfg, root)
    title = f"{run_cfg.env.name}-{run_cfg.method.name} seed={run_cfg.seed} | trial {cfg.video.trial} | " \
            f"{cfg.video.policy} policy, {model_choice} model"
    perturbations = active_perturbations(run_cfg.env)
    if perturbations:
        title += " | " + ", ".join(perturbations)
    progress = tqdm(total=int(round(limit * cfg.video.fps)) + 1, desc="rendering", unit="frame",
                    disable=not cfg.video.progress_bar)
    try:
        frames, info = write_rollout(path, env, act, normalizer, seed, cfg.video, title, on_frame=progress.update)
    finally:
        progress.close()
        env.close()
    return {"video": str(path), "frames": frames, "seconds": round(frames / cfg.video.fps, 3),
            "final_x_m": round(info["x_m"], 4), "reached_goal": bool(info["reached_goal"]), "fell": bool(info["fell"])}


def run_video(cfg: Config) -> dict[str, Any]:
    """``task=video``: needs ``run_dir=`` naming a trained run."""
    if not cfg.run_dir:
        raise ConfigError("run_dir: name a trained run, e.g. task=video \"run_dir='multirun/.../seed=0'\"")
    root = Path(cfg.run_dir)
    if not RunPaths(root).config.exists():
        raise ConfigError(f"run_dir: {root} is not a gaitlab run (no config.yaml); train one with task=train")
    return record(cfg, root)


__all__ = ["record", "run_video", "video_path", "render_frame", "render_rollout", "write_rollout", "chase_view",
           "overlay_text", "open_writer"]
