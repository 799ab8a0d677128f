"""``task=probe``: does the VAE latent carry the terrain? (issue 11, deliverable 1)

Encodes the collected images (``vae.data_dir``, from ``task=collect``) with the frozen encoder
the env uses (``vae.checkpoint``: the mean mu, same pixel scaling) and fits a logistic
regression from the standardised 16-d mu to each label of ``index.csv`` on a seeded,
stratified split. The held-out accuracy stands beside the majority-class rate (what a probe
that ignores the image gets) and beside the same probe on 16x16 grey pixels (how much a
simple model can read from the image at all).

It also asks whether the latent says where the robot is on the path, which steering needs
(Table 3.3's observation has neither the lateral offset nor the heading): a ridge regression
from mu to the base's lateral offset ``base_y_m`` and heading ``yaw_deg`` of ``index.csv``,
scored by held-out R^2 (0: no better than the mean) and RMSE beside the target's spread.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import torch
from sklearn.linear_model import LogisticRegression, RidgeCV
from sklearn.model_selection import train_test_split
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import StandardScaler

from gaitlab.config import Config, ConfigError
from gaitlab.sim import terrain
from gaitlab.vision import dataset
from gaitlab.vision.encoder import load_encoder

CHANGE_WITHIN_M = 1.0
POSE_TARGETS = ("base_y_m", "yaw_deg")  # where on the path the robot stands and where it heads
RIDGE_ALPHAS = np.logspace(-3, 3, 13)


def labels(rows: list[dict[str, str]]) -> dict[str, np.ndarray]:
    """Binary terrain labels per image: ramp 1 m ahead of the eye, ramp under the base, a
    ramp/platform boundary within 1 m ahead."""
    return {
        "ramp_ahead": np.array([r["kind_ahead"] == terrain.RAMP for r in rows]),
        "ramp_under": np.array([r["kind_under"] == terrain.RAMP for r in rows]),
        "change_within_1m": np.array([float(r["next_change_m"]) < CHANGE_WITHIN_M for r in rows]),
    }


@torch.inference_mode()
def encode_all(images: np.ndarray, checkpoint: str, batch: int = 64) -> np.ndarray:
    """Encoder mu (N, latent_dim) of RGB uint8 images (N, H, W, 3), as the env computes it."""
    encoder, header = load_encoder(checkpoint)
    activation = str(header["output_activation"])
    out = []
    for start in range(0, len(images), batch):
        x = torch.from_numpy(dataset.to_model_input(images[start:start + batch], activation))
        mu, _ = encoder(x.contiguous(memory_format=torch.channels_last))
        out.append(mu.numpy())
    return np.concatenate(out).astype(np.float64)


def grey_pixels(images: np.ndarray, size: int = 16) -> np.ndarray:
    """Each image as ``size`` x ``size`` grey levels (block means), flattened."""
    grey = images.astype(np.float64).mean(axis=-1)
    n, h, w = grey.shape
    return grey.reshape(n, size, h // size, size, w // size).mean(axis=(2, 4)).reshape(n, -1)


def probe_accuracy(features: np.ndarray, target: np.ndarray, seed: int, test_fraction: float) -> float:
    """Held-out accuracy of a standardised logistic regression on a stratified split."""
    x_train, x_test, y_train, y_test = train_test_split(features, target, test_size=test_fraction,
                                                        random_state=seed, stratify=target)
    model = make_pipeline(StandardScaler(), LogisticRegression(max_iter=5000))
    return float(model.fit(x_train, y_train).score(x_test, y_test))


def poses(rows: list[dict[str, str]]) -> dict[str, np.ndarray]:
    """The base's lateral offset [m] and heading [deg] per image (:data:`POSE_TARGETS`)."""
    return {name: np.array([float(r[name]) for r in rows]) for name in POSE_TARGETS}


def probe_regression(features: np.ndarray, target: np.ndarray, seed: int, test_fraction: float) -> tuple[float, float]:
    """Held-out (R^2, RMSE) of a standardised ridge regression (alpha by leave-one-out CV on the
    training part) on a seeded random split."""
    x_train, x_test, y_train, y_test = train_test_split(features, target, test_size=test_fraction, random_state=seed)
    model = make_pipeline(StandardScaler(), RidgeCV(alphas=RIDGE_ALPHAS)).fit(x_train, y_train)
    error = model.predict(x_test) - y_test
    return float(model.score(x_test, y_test)), float(np.sqrt(np.mean(error ** 2)))


def output_path(checkpoint: str, data_dir: str) -> Path:
    """Where a probe's numbers go: ``probe-<data dir>.json`` beside the checkpoint when it sits in a
    finished ``task=vae`` run directory (``losses.csv`` and ``done`` beside it; Table 3.2 reads them
    there), else ``outputs/probe/<checkpoint>-<data dir>.json`` (the shipped ``models/vae/`` among them)."""
    path = dataset.resolve(checkpoint)
    name = Path(data_dir).name
    if (path.parent / "losses.csv").exists() and (path.parent / "done").exists():
        return path.parent / f"probe-{name}.json"
    return Path("outputs/probe") / f"{path.stem}-{name}.json"


def run_probe(cfg: Config) -> dict[str, Any]:
    """Probe every label, write the numbers to :func:`output_path` and return them."""
    rows = dataset.read_index(cfg.vae.data_dir)
    images = dataset.load_images(cfg.vae.data_dir)
    mu = encode_all(images, cfg.vae.checkpoint)
    pixels = grey_pixels(images)
    result: dict[str, Any] = {
        "checkpoint": cfg.vae.checkpoint, "data_dir": cfg.vae.data_dir, "images": len(rows), "seed": cfg.seed,
        "test_fraction": 0.25, "mean_abs_mu": float(np.abs(mu).mean()),
        "fraction_abs_mu_over_10": float((np.abs(mu) > 10).mean()), "labels": {},
    }
    for name, target in labels(rows).items():
        if target.all() or not target.any():
            raise ConfigError(f"vae.data_dir: every image has the same {name} label; collect more paths")
        majority = max(target.mean(), 1 - target.mean())
        result["labels"][name] = {
            "positive_fraction": round(float(target.mean()), 4),
            "majority_rate": round(float(majority), 4),
            "latent_accuracy": round(probe_accuracy(mu, target, cfg.seed, 0.25), 4),
            "pixels_16x16_accuracy": round(probe_accuracy(pixels, target, cfg.seed, 0.25), 4),
        }
    result["pose"] = {}
    for name, target in poses(rows).items():
        latent_r2, latent_rmse = probe_regression(mu, target, cfg.seed, 0.25)
        pixels_r2, pixels_rmse = probe_regression(pixels, target, cfg.seed, 0.25)
        result["pose"][name] = {"std": round(float(target.std()), 4),
                                "latent_r2": round(latent_r2, 4), "latent_rmse": round(latent_rmse, 4),
                                "pixels_16x16_r2": round(pixels_r2, 4), "pixels_16x16_rmse": round(pixels_rmse, 4)}
    out = output_path(cfg.vae.checkpoint, cfg.vae.data_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    result["written"] = str(out)
    return result
