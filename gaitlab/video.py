"""``task=video``: one evaluation trial of a finished run rendered to MP4 or GIF, headless.

The trial replays the evaluation exactly (same seed, policy, model and seeding of the
policy's noise), with the robot's visual meshes loaded and a chase camera following the
base (:mod:`gaitlab.learn.render` draws the frames and writes the file).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from tqdm import tqdm

from gaitlab.config import Config, ConfigError
from gaitlab.envs.factory import make_env
from gaitlab.learn.evaluate import evaluation_env
from gaitlab.learn.policy import action_fn, load_policy, load_run_config, resolve_model_choice
from gaitlab.learn.render import write_rollout
from gaitlab.runs import RunPaths

def video_path(cfg: Config, root: Path) -> Path:
    """Where the video goes: ``video.out``, else ``<run_dir>/video/trial<k>-<policy>.<format>``."""
    if cfg.video.out:
        return Path(cfg.video.out)
    return root / "video" / f"trial{cfg.video.trial}-{cfg.video.policy}.{cfg.video.format}"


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
    env = make_env(run_cfg, evaluation=True, render_robot=True)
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


__all__ = ["record", "run_video", "video_path"]
