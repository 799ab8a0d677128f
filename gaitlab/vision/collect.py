"""``task=collect``: VAE images rendered along seeded slope paths (or placed by hand in the GUI).

Every ``collect.images_per_path`` images a new path is drawn by the slope env's generator; each
image is the head camera of a sampled base pose on it (:func:`gaitlab.vision.dataset.sample_base_pose`).
The PNGs, ``index.csv`` and recorded setup follow :mod:`gaitlab.vision.dataset`'s format.
"""

from __future__ import annotations

import csv
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from gaitlab.config import Config, ConfigError
from gaitlab.sim import camera, terrain, world
from gaitlab.vision import dataset
from gaitlab.vision.manual import run_gui


def _prepare_out_dir(out: Path, overwrite: bool) -> None:
    if (out / dataset.INDEX_NAME).exists() and not overwrite:
        raise ConfigError(
            f"collect.out_dir: {out} already holds a dataset ({dataset.INDEX_NAME}); "
            "pass overwrite=true to replace it or choose another collect.out_dir"
        )
    out.mkdir(parents=True, exist_ok=True)
    for old in out.glob("*.png"):
        old.unlink()


def collect(cfg: Config) -> dict[str, object]:
    """``task=collect``: render ``collect.images`` frames and write PNGs + index; returns a summary."""
    if cfg.collect.mode == "gui":
        return run_gui(cfg)
    if cfg.env.name != "slope":
        raise ConfigError("env.name: task=collect images the slope path; add env=slope")
    ccfg, cam = cfg.collect, cfg.env.camera
    out = dataset.resolve(ccfg.out_dir)
    _prepare_out_dir(out, cfg.overwrite)
    client = world.connect(cfg.sim)
    rows: list[dict[str, object]] = []
    render_s = 0.0
    start = time.perf_counter()
    try:
        bodies: list[int] = []
        segments: tuple[terrain.Segment, ...] = ()
        rng = np.random.default_rng(0)
        path = -1
        for i in tqdm(range(ccfg.images), desc="collect", unit="img", disable=not ccfg.progress_bar):
            if i % ccfg.images_per_path == 0:
                path += 1
                path_seed = dataset.path_seed_for(cfg.seed, path)
                rng = np.random.default_rng(path_seed)
                terrain.remove_bodies(client, bodies)
                segments = terrain.slope_path(rng, cfg.env.terrain)
                bodies = terrain.build_slope(client, segments, cfg.env.terrain)
            pose = dataset.sample_base_pose(rng, segments, ccfg)
            eye = camera.mount_pose(pose.position_m, pose.rpy_rad, cam)
            t0 = time.perf_counter()
            image = camera.render(client, eye, cam)
            render_s += time.perf_counter() - t0
            name = f"{i:05d}.png"
            dataset.save_png(image, out / name)
            rows.append(dataset.index_row(name, cfg.seed, path, path_seed, pose, eye, segments, ccfg.lookahead_m))
    finally:
        world.disconnect(client)
    total_s = time.perf_counter() - start
    with (out / dataset.INDEX_NAME).open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=dataset.INDEX_COLUMNS)
        writer.writeheader()
        writer.writerows(rows)
    dataset.write_recorded_setup(out, cfg)
    kinds = [str(r["kind_ahead"]) for r in rows]
    return {
        "out_dir": str(out),
        "images": len(rows),
        "paths": path + 1,
        "kind_ahead_ramp_fraction": round(kinds.count(terrain.RAMP) / max(len(kinds), 1), 3),
        "images_per_s": round(len(rows) / total_s, 1),
        "render_ms_per_image": round(1000.0 * render_s / max(len(rows), 1), 2),
        "seconds": round(total_s, 2),
    }
