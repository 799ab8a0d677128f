"""VAE images: the dataset format (poses, index, recorded setup) and loading; ``task=collect``
is :mod:`gaitlab.vision.collect`.

The thesis (§3.3.2) moved a camera by hand in a GUI over a freshly generated slope path. We
sample the poses instead (DESIGN §4.12), reproducibly from ``seed``: every
``collect.images_per_path`` images a new path is drawn by the slope env's own generator
(:func:`gaitlab.sim.terrain.slope_path` on ``env.terrain``); each image places a virtual robot
base on it (x along the goal stretch, y out to the path's edges, height above the surface in
the standing range, pitch following the slope under it, small roll/pitch jitter and a yaw
spread) and renders that base's head camera (:func:`gaitlab.sim.camera.mount_pose`, the
same mount the env uses). The Laikago itself is not loaded: from its own head camera it is
out of view (checked in the tests), so frames match the env's pixel for pixel.

Output (``collect.out_dir``): ``00000.png`` ... (128x128 RGB) and ``index.csv`` with one row per
image: file, seed, path (index of the path), path_seed, base pose, eye position, terrain kind
under the base and ``lookahead_m`` ahead of the eye, and the distance to the next kind change.
``camera.json`` records the camera settings the env must match, ``scene.json`` the path's
``env.terrain.coloring`` (a dataset without it predates the switch: ``by_kind``).

Loading (:func:`load_images`, :func:`to_model_input`) is the one pipeline both VAE training and
the env's encoder use: RGB uint8 (H, W, 3) -> float32 (3, H, W) scaled to the VAE's output range.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
from pathlib import Path
from typing import Any, Sequence

import numpy as np
from PIL import Image

from gaitlab.config import CONF_DIR, Config, ConfigError
from gaitlab.sim import camera, terrain

INDEX_NAME = "index.csv"
CAMERA_NAME = "camera.json"
SCENE_NAME = "scene.json"
LEGACY_COLORING = "by_kind"
"""The coloring of every dataset and checkpoint made before ``env.terrain.coloring`` existed."""
INDEX_COLUMNS = (
    "file", "seed", "path", "path_seed",
    "base_x_m", "base_y_m", "base_z_m", "roll_deg", "pitch_deg", "yaw_deg",
    "eye_x_m", "eye_y_m", "eye_z_m",
    "height_above_surface_m", "kind_under", "kind_ahead", "next_change_m",
)
IMAGE_RANGES = {"tanh": (-1.0, 1.0), "sigmoid": (0.0, 1.0)}
"""Pixel scaling per VAE output activation: inputs live where the decoder's outputs can."""


def resolve(path: str | Path) -> Path:
    """``path`` itself if absolute, else relative to the repository root (``CONF_DIR.parent``)."""
    path = Path(path).expanduser()
    return path if path.is_absolute() else CONF_DIR.parent / path


# ---------------------------------------------------------------------------------------------
# Pixels <-> model input


def save_png(image: np.ndarray, path: str | Path) -> None:
    """Write an RGB uint8 (H, W, 3) frame losslessly."""
    Image.fromarray(np.asarray(image, dtype=np.uint8), mode="RGB").save(path)


def read_png(path: str | Path) -> np.ndarray:
    """An image file as RGB uint8 (H, W, 3)."""
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"), dtype=np.uint8).copy()


def to_model_input(images: np.ndarray, output_activation: str = "tanh") -> np.ndarray:
    """RGB uint8 (..., H, W, 3) -> float32 (..., 3, H, W) in the activation's range."""
    low, high = IMAGE_RANGES[output_activation]
    array = np.asarray(images, dtype=np.float32) * ((high - low) / 255.0) + low
    return np.ascontiguousarray(np.moveaxis(array, -1, -3))


def to_pixels(model_output: np.ndarray, output_activation: str = "tanh") -> np.ndarray:
    """Inverse of :func:`to_model_input` (rounded, clipped): float (..., 3, H, W) -> uint8."""
    low, high = IMAGE_RANGES[output_activation]
    array = (np.moveaxis(np.asarray(model_output, dtype=np.float64), -3, -1) - low) * (255.0 / (high - low))
    return np.clip(np.rint(array), 0, 255).astype(np.uint8)


def read_index(data_dir: str | Path) -> list[dict[str, str]]:
    """Rows of a dataset's ``index.csv`` (a clear error if there is none)."""
    index = resolve(data_dir) / INDEX_NAME
    if not index.is_file():
        raise ConfigError(
            f"vae.data_dir: no {INDEX_NAME} in {index.parent}; collect images first with "
            "`python -m gaitlab task=collect env=slope` (or point vae.data_dir at a dataset)"
        )
    with index.open(newline="") as handle:
        return list(csv.DictReader(handle))


def load_images(data_dir: str | Path) -> np.ndarray:
    """All images of a dataset in index order, RGB uint8 (N, H, W, 3)."""
    root = resolve(data_dir)
    rows = read_index(root)
    if not rows:
        raise ConfigError(f"vae.data_dir: {root / INDEX_NAME} lists no images")
    return np.stack([read_png(root / row["file"]) for row in rows])


# ---------------------------------------------------------------------------------------------
# Pose sampling


@dataclasses.dataclass(frozen=True)
class BasePose:
    """A virtual robot base: position (m) and roll/pitch/yaw (rad)."""

    position_m: tuple[float, float, float]
    rpy_rad: tuple[float, float, float]


def _surface_pitch_rad(segments: Sequence[terrain.Segment], x_m: float) -> float:
    """Pitch (rad, uphill positive) of the segment under ``x_m``; 0 off the path."""
    for seg in segments:
        if seg.start_x_m <= x_m < seg.end_x_m:
            return math.radians(seg.pitch_deg)
    return 0.0


def sample_base_pose(rng: np.random.Generator, segments: Sequence[terrain.Segment], cfg: Any) -> BasePose:
    """A base pose on the path: standing height above the surface, pitched with the slope."""
    x = float(rng.uniform(*cfg.x_range_m))
    y = float(rng.uniform(-cfg.lateral_m, cfg.lateral_m))
    z = terrain.height_at(segments, x) + float(rng.uniform(*cfg.base_height_m))
    yaw = math.radians(float(rng.uniform(-cfg.yaw_deg, cfg.yaw_deg)))
    # pybullet: positive pitch about +y tips +x down, so nose-up on an uphill ramp is negative.
    pitch = -_surface_pitch_rad(segments, x) + math.radians(float(rng.uniform(-cfg.pitch_jitter_deg, cfg.pitch_jitter_deg)))
    roll = math.radians(float(rng.uniform(-cfg.roll_jitter_deg, cfg.roll_jitter_deg)))
    return BasePose((x, y, z), (roll, pitch, yaw))


def _next_change_m(segments: Sequence[terrain.Segment], x_m: float) -> float:
    """Distance from ``x_m`` to the next segment boundary ahead (inf past the path)."""
    for seg in segments:
        if seg.end_x_m > x_m and seg.start_x_m <= x_m:
            return seg.end_x_m - x_m
        if seg.start_x_m > x_m:
            return seg.start_x_m - x_m
    return math.inf


def index_row(
    file: str, seed: int, path: int, path_seed: int, pose: BasePose, eye: camera.CameraPose,
    segments: Sequence[terrain.Segment], lookahead_m: float,
) -> dict[str, object]:
    """One ``index.csv`` row (see :data:`INDEX_COLUMNS`)."""
    x, y, z = pose.position_m
    roll, pitch, yaw = (math.degrees(a) for a in pose.rpy_rad)
    ex, ey, ez = eye.eye_m
    return {
        "file": file, "seed": seed, "path": path, "path_seed": path_seed,
        "base_x_m": round(x, 5), "base_y_m": round(y, 5), "base_z_m": round(z, 5),
        "roll_deg": round(roll, 4), "pitch_deg": round(pitch, 4), "yaw_deg": round(yaw, 4),
        "eye_x_m": round(ex, 5), "eye_y_m": round(ey, 5), "eye_z_m": round(ez, 5),
        "height_above_surface_m": round(z - terrain.height_at(segments, x), 5),
        "kind_under": terrain.kind_at(segments, x),
        "kind_ahead": terrain.kind_at(segments, ex + lookahead_m),
        "next_change_m": round(_next_change_m(segments, ex), 4),
    }


def path_seed_for(seed: int, path: int) -> int:
    """A per-path seed derived from the run seed (recorded in the index)."""
    return int(np.random.SeedSequence([seed, path]).generate_state(1)[0])


def write_recorded_setup(out: Path, cfg: Config) -> None:
    """Record beside the images what their look depends on: the camera and the path's coloring."""
    (out / CAMERA_NAME).write_text(json.dumps(dataclasses.asdict(cfg.env.camera), indent=2) + "\n")
    (out / SCENE_NAME).write_text(json.dumps({"coloring": cfg.env.terrain.coloring}, indent=2) + "\n")


def recorded_setup(data_dir: str | Path) -> dict[str, Any]:
    """``{"camera": dict | None, "coloring": str}`` recorded in ``data_dir`` (see :func:`write_recorded_setup`)."""
    root = resolve(data_dir)
    camera_json, scene_json = root / CAMERA_NAME, root / SCENE_NAME
    scene = json.loads(scene_json.read_text()) if scene_json.is_file() else {}
    return {"camera": json.loads(camera_json.read_text()) if camera_json.is_file() else None,
            "coloring": str(scene.get("coloring", LEGACY_COLORING))}
