"""``task=rollout``: one open-loop episode with the CPG held at fixed parameters, no policy.

It proves the sign conventions end to end: with ``cpg.rollout_params`` the Laikago must
walk forward (+x). ``method=direct`` holds the stand pose instead.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from gaitlab import cpg
from gaitlab.config import Config
from gaitlab.envs.factory import make_env
from gaitlab.envs.locomotion import LocomotionEnv


def held_action(env: LocomotionEnv, params: np.ndarray) -> np.ndarray:
    """The constant policy action that holds ``params`` (CPG) or the stand pose (direct)."""
    return env.actions.hold_action(params if env.uses_cpg else None).astype(np.float32)


def run_rollout(cfg: Config) -> dict[str, Any]:
    """Run one episode open loop; returns a summary (final pose, fell, duration, return)."""
    if cfg.rollout.time_limit_s is not None:
        cfg = dataclasses.replace(cfg, env=dataclasses.replace(cfg.env, time_limit_s=cfg.rollout.time_limit_s))
    env = make_env(cfg)
    try:
        params = cpg.as_param_array(cfg.cpg.rollout_params)
        _, info = env.reset(seed=cfg.seed, options={"cpg_params": params})
        action = held_action(env, params)
        total = 0.0
        terminated = truncated = False
        while not (terminated or truncated):
            _, reward, terminated, truncated, info = env.step(action)
            total += reward
        return {
            "env": cfg.env.name,
            "method": cfg.method.name,
            "cpg_params": dict(zip(cpg.PARAM_NAMES, params.round(4).tolist())) if env.uses_cpg else None,
            "final_x_m": round(info["x_m"], 4),
            "final_y_m": round(info["y_m"], 4),
            "fell": info["fell"],
            "reached_goal": info["reached_goal"],
            "sim_error": info["sim_error"],
            "duration_s": round(info["t_s"], 4),
            "return": round(total, 3),
        }
    finally:
        env.close()
