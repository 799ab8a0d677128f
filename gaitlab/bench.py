"""``task=bench``: environment cost against raw PyBullet physics, measured in one run.

For each env x method the env runs ``bench.steps`` steps with random actions while every
``stepSimulation`` call inside it is timed, so the reported ratio (env step time / physics
time) compares the two on exactly the same simulated motion. A standalone raw
``stepSimulation`` rate (robot standing on the floor) is printed for reference.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np
import pybullet as p
from rich.console import Console
from rich.table import Table

from gaitlab.config import ENV_NAMES, METHOD_NAMES, Config, ConfigError, load_config
from gaitlab.envs.factory import latent_source, make_env
from gaitlab.learn.throughput import training_rows
from gaitlab.sim import terrain, world
from gaitlab.sim.robot import STAND_POSE_RAD, Laikago


def raw_physics_rate(cfg: Config, steps: int) -> float:
    """stepSimulation calls per second with the Laikago standing on the plain floor."""
    client = world.connect(cfg.sim)
    try:
        terrain.build_plain(client, cfg.env.terrain)
        robot = Laikago(client, cfg.sim, visuals=False)  # as in the env
        robot.reset((0.0, 0.0, 0.48), STAND_POSE_RAD)
        for _ in range(200):  # settle onto the floor
            p.stepSimulation(physicsClientId=client)
        start = time.perf_counter()
        for _ in range(steps):
            p.stepSimulation(physicsClientId=client)
        return steps / (time.perf_counter() - start)
    finally:
        world.disconnect(client)


def median_raw_physics_rate(cfg: Config) -> float:
    """Median of ``bench.repeats`` raw rates over ``bench.steps`` steps each."""
    return float(np.median([raw_physics_rate(cfg, cfg.bench.steps) for _ in range(cfg.bench.repeats)]))


class _TimedPhysics:
    """Replaces ``world.step`` to accumulate the time spent inside stepSimulation."""

    def __init__(self) -> None:
        self.seconds = 0.0
        self._original = world.step

    def __enter__(self) -> "_TimedPhysics":
        def timed(client: int) -> None:
            start = time.perf_counter()
            p.stepSimulation(physicsClientId=client)
            self.seconds += time.perf_counter() - start

        world.step = timed
        return self

    def __exit__(self, *exc: object) -> None:
        world.step = self._original


def env_rates(cfg: Config, steps: int, seed: int) -> dict[str, float]:
    """Env steps/s, physics share and reset cost for one env x method (random actions)."""
    latent = latent_source(cfg)
    env = make_env(cfg, latent_source=latent)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(steps, env.action_space.shape[0])).astype(np.float32)
    try:
        env.reset(seed=seed)
        step_seconds = reset_seconds = 0.0
        resets = 0
        with _TimedPhysics() as physics:
            for action in actions:
                start = time.perf_counter()
                _, _, terminated, truncated, _ = env.step(action)
                step_seconds += time.perf_counter() - start
                if terminated or truncated:
                    start = time.perf_counter()
                    env.reset()
                    reset_seconds += time.perf_counter() - start
                    resets += 1
        rates = {
            "env_steps_per_s": steps / step_seconds,
            "physics_steps_per_s": steps / physics.seconds,
            "cost_ratio": step_seconds / physics.seconds,
            "reset_ms": 1000.0 * reset_seconds / max(resets, 1),
            "resets": float(resets),
        }
        if latent is not None:  # vision: camera + encoder cost per latent refresh
            rates["render_ms"] = 1000.0 * latent.render_s / max(latent.calls, 1)
            rates["encode_ms"] = 1000.0 * latent.encode_s / max(latent.calls, 1)
        return rates
    finally:
        env.close()


def run_bench(cfg: Config) -> list[dict[str, object]]:
    """Measure and print the table; returns its rows (medians over ``bench.repeats``)."""
    rows: list[dict[str, object]] = []
    raw = median_raw_physics_rate(cfg)
    for env_name in ENV_NAMES:
        for method in METHOD_NAMES:
            run_cfg = load_config([f"env={env_name}", f"method={method}", "env.vision=false"])
            run_cfg = dataclasses.replace(run_cfg, sim=cfg.sim)
            samples = [env_rates(run_cfg, cfg.bench.steps, cfg.seed + r) for r in range(cfg.bench.repeats)]
            row: dict[str, object] = {"env": env_name, "method": method}
            for key in samples[0]:
                row[key] = float(np.median([s[key] for s in samples]))
            rows.append(row)
    rows.extend(_vision_rows(cfg, rows))
    table = Table(title=f"gaitlab env cost vs raw physics ({cfg.bench.steps} steps x {cfg.bench.repeats}, medians)")
    for column in ("env", "method", "env steps/s", "physics-in-env steps/s", "env/physics cost", "reset ms"):
        table.add_column(column, justify="right")
    for row in rows:
        table.add_row(
            str(row["env"]) + ("+vision" if row.get("vision") else ""),
            str(row["method"]),
            f"{row['env_steps_per_s']:.0f}",
            f"{row['physics_steps_per_s']:.0f}",
            f"{row['cost_ratio']:.3f}x",
            f"{row['reset_ms']:.1f}",
        )
    console = Console()
    console.print(f"raw stepSimulation (Laikago standing, plain floor): {raw:.0f} steps/s")
    console.print(table)
    if cfg.bench.train_timesteps > 0:
        training = training_rows(cfg)
        # the machine is shared: the ratios use raw physics measured before and after the rows
        raw_after = median_raw_physics_rate(cfg)
        console.print(f"raw stepSimulation before / after the training rows: {raw:.0f} / {raw_after:.0f} steps/s")
        raw = (raw + raw_after) / 2
        train_table = Table(title=f"end-to-end training, cpg_mod ({cfg.bench.train_timesteps} steps from scratch)")
        for column in ("env", "algo", "envs/vec_env/workers", "policy steps/s", "x raw physics (1 core, mean)",
                       "hours for 1e7 steps"):
            train_table.add_column(column, justify="right")
        for row in training:
            row["x_raw_physics"] = float(row["physics_steps_per_s"]) / raw
            train_table.add_row(
                str(row["env"]), str(row["algo"]), str(row["setting"]), f"{row['steps_per_s']:.0f}",
                f"{row['x_raw_physics']:.2f}x", f"{row['hours_for_1e7']:.2f}",
            )
        console.print(train_table)
        rows.extend(training)
    for row in rows:
        if row.get("vision"):
            console.print(
                f"{row['env']}+vision {row['method']}: a step costs {row['vision_cost_ratio']:.3f}x the same env "
                f"without vision (camera {row['render_ms']:.1f} ms + encoder {row['encode_ms']:.1f} ms per latent, "
                f"every {row['latent_every_steps']} steps)"
            )
    return rows


def _vision_rows(cfg: Config, rows: list[dict[str, object]]) -> list[dict[str, object]]:
    """Slope + vision (camera and frozen encoder every 50 steps) next to its no-vision row."""
    method = "cpg_mod"
    try:
        run_cfg = load_config(["env=slope", f"method={method}", "env.vision=true", f"vae.checkpoint={cfg.vae.checkpoint}"])
        run_cfg = dataclasses.replace(run_cfg, sim=cfg.sim)
        samples = [env_rates(run_cfg, cfg.bench.steps, cfg.seed + r) for r in range(cfg.bench.repeats)]
    except ConfigError as error:
        Console().print(f"slope+vision row skipped: {error}")
        return []
    row: dict[str, object] = {"env": "slope", "method": method, "vision": True,
                              "latent_every_steps": run_cfg.env.latent_every_steps}
    for key in samples[0]:
        row[key] = float(np.median([s[key] for s in samples]))
    base = next(r for r in rows if r["env"] == "slope" and r["method"] == method)
    row["vision_cost_ratio"] = float(base["env_steps_per_s"]) / float(row["env_steps_per_s"])
    return [row]
