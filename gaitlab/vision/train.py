"""``task=vae``: train the Table 3.1 VAE on a collected dataset (thesis §3.2.1, Table 3.2).

Every hyperparameter comes from ``cfg.vae`` (the original code ignored its lr and kld
arguments; tests pin that ours do not): ``train_images``/``val_images`` split (448/64) drawn
from ``seed + vae.seed_offset``, random horizontal/vertical flips of training images, Adam at
``lr``, ``batch_size``, ``kld_weight``, ``epochs``. Validation images are not flipped and are
encoded to mu (no sampling), so the best-epoch choice is deterministic.

Writes to ``vae.out_dir``:
  losses.csv         one row per epoch (Figure 3.4's data); loss columns are per image:
                     ``*_loss_per_image`` = Eq 3.1, ``*_sse_per_image`` = its pixel-sum squared
                     error, ``*_kld_per_image`` = its KL term; ``val_loss_thesis_def`` is the
                     validation loss in the original code's definition (squared error summed
                     over a batch of ``batch_size`` images on a [0, 1] pixel scale, plus
                     kld_weight * the batch-mean KL), the definition of Table 3.2's 1684.79.
  vae_full.pt        best-validation encoder + decoder (the grid is drawn from it)
  encoder.pt         the same epoch's encoder alone: what ``vae.checkpoint`` points to
  reconstructions.png  validation inputs (left) and reconstructions (right), Figure 3.3
  config.yaml, metrics.json, done
``vae.export_dir`` (e.g. ``models/vae``) additionally receives encoder.pt and the small files.
"""

from __future__ import annotations

import csv
import json
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

from gaitlab.config import Config, ConfigError, to_yaml
from gaitlab.vision import dataset
from gaitlab.vision.vae import VAE, checkpoint_dict, vae_from_checkpoint, vae_loss

LOSS_COLUMNS = (
    "epoch",
    "train_loss_per_image", "train_sse_per_image", "train_kld_per_image",
    "val_loss_per_image", "val_sse_per_image", "val_kld_per_image",
    "val_loss_thesis_def", "epoch_s",
)
SMALL_FILES = ("losses.csv", "reconstructions.png", "config.yaml", "metrics.json")


def split_indices(n: int, n_train: int, n_val: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """A seeded random (train, validation) split of ``range(n)``."""
    if n_train + n_val > n:
        raise ConfigError(
            f"vae.train_images: {n_train} train + {n_val} validation images need {n_train + n_val}, "
            f"but the dataset holds {n}; collect more (collect.images) or lower the split"
        )
    order = np.random.default_rng(seed).permutation(n)
    return order[:n_train], order[n_train:n_train + n_val]


def random_flips(batch: torch.Tensor, hflip_p: float, vflip_p: float, generator: torch.Generator) -> torch.Tensor:
    """Flip each image left-right with probability ``hflip_p`` and upside-down with ``vflip_p``."""
    n = batch.shape[0]
    h = torch.rand(n, generator=generator) < hflip_p
    v = torch.rand(n, generator=generator) < vflip_p
    out = batch.clone()
    out[h] = out[h].flip(-1)
    out[v] = out[v].flip(-2)
    return out


def make_optimizer(model: VAE, cfg: Any) -> torch.optim.Adam:
    """Adam at ``vae.lr`` (the original hard-coded its lr; ours is the config's)."""
    return torch.optim.Adam(model.parameters(), lr=cfg.lr)


def train_epoch(
    model: VAE, optimizer: torch.optim.Optimizer, images: torch.Tensor, cfg: Any, generator: torch.Generator
) -> dict[str, float]:
    """One pass over ``images`` (float, model range) in shuffled batches; per-image mean losses."""
    model.train()
    order = torch.randperm(images.shape[0], generator=generator)
    totals = np.zeros(3)
    for start in range(0, len(order), cfg.batch_size):
        batch = random_flips(images[order[start:start + cfg.batch_size]], cfg.hflip_p, cfg.vflip_p, generator)
        recon, mu, logvar = model(batch)
        terms = vae_loss(recon, batch, mu, logvar, cfg.kld_weight)
        optimizer.zero_grad(set_to_none=True)
        terms.loss.backward()
        optimizer.step()
        totals += batch.shape[0] * np.array([terms.loss.item(), terms.sse.item(), terms.kld.item()])
    totals /= images.shape[0]
    return {"loss": float(totals[0]), "sse": float(totals[1]), "kld": float(totals[2])}


@torch.no_grad()
def evaluate(model: VAE, images: torch.Tensor, cfg: Any) -> dict[str, float]:
    """Per-image Eq 3.1 terms on ``images`` with z = mu, plus the original code's definition."""
    model.eval()
    totals = np.zeros(3)
    for start in range(0, images.shape[0], 64):
        batch = images[start:start + 64]
        recon, mu, logvar = model(batch, sample=False)
        terms = vae_loss(recon, batch, mu, logvar, cfg.kld_weight)
        totals += batch.shape[0] * np.array([terms.loss.item(), terms.sse.item(), terms.kld.item()])
    totals /= images.shape[0]
    low, high = dataset.IMAGE_RANGES[cfg.output_activation]
    sse01 = totals[1] / (high - low) ** 2  # squared error on a [0, 1] pixel scale
    return {
        "loss": float(totals[0]), "sse": float(totals[1]), "kld": float(totals[2]),
        "thesis_def": float(cfg.batch_size * sse01 + cfg.kld_weight * totals[2]),
    }


@torch.no_grad()
def reconstruction_grid(model: VAE, images: torch.Tensor, output_activation: str, path: Path) -> None:
    """Save a PNG of (input | reconstruction from mu) pairs, one pair per row, in two columns from 4 up."""
    model.eval()
    recon, _, _ = model(images, sample=False)
    inputs = dataset.to_pixels(images.numpy(), output_activation)
    outputs = dataset.to_pixels(recon.numpy(), output_activation)
    h, w = inputs.shape[1:3]
    pairs = [np.concatenate([a, np.full((h, 4, 3), 255, np.uint8), b], axis=1) for a, b in zip(inputs, outputs)]
    columns = 2 if len(pairs) >= 4 else 1
    per_column = -(-len(pairs) // columns)
    pairs += [np.full_like(pairs[0], 255)] * (columns * per_column - len(pairs))

    def stack(items: list[np.ndarray], axis: int, gap: int) -> np.ndarray:
        shape = list(items[0].shape)
        shape[axis] = gap
        spacer = np.full(shape, 255, np.uint8)
        return np.concatenate([x for item in items for x in (item, spacer)][:-1], axis=axis)

    cols = [stack(pairs[c * per_column:(c + 1) * per_column], axis=0, gap=4) for c in range(columns)]
    dataset.save_png(stack(cols, axis=1, gap=12), path)


def _prepare(out: Path, overwrite: bool) -> None:
    if (out / "done").exists() and not overwrite:
        raise ConfigError(f"vae.out_dir: {out} holds a finished VAE run; pass overwrite=true or choose another vae.out_dir")
    out.mkdir(parents=True, exist_ok=True)


def train_vae(cfg: Config) -> dict[str, Any]:
    """Train, keep the best-validation epoch, write the run directory; returns metrics."""
    vcfg = cfg.vae
    torch.set_num_threads(vcfg.torch_threads)
    seed = cfg.seed + vcfg.seed_offset
    torch.manual_seed(seed)
    generator = torch.Generator().manual_seed(seed)
    out = dataset.resolve(vcfg.out_dir)
    _prepare(out, cfg.overwrite)

    pixels = dataset.load_images(vcfg.data_dir)
    train_idx, val_idx = split_indices(len(pixels), vcfg.train_images, vcfg.val_images, seed)
    as_input = lambda idx: torch.from_numpy(dataset.to_model_input(pixels[idx], vcfg.output_activation))  # noqa: E731
    train_x, val_x = as_input(train_idx), as_input(val_idx)

    model = VAE(vcfg.latent_dim, vcfg.output_activation, vcfg.leaky_relu_slope)
    optimizer = make_optimizer(model, vcfg)
    (out / "config.yaml").write_text(to_yaml(cfg))
    meta_base = {"data_dir": str(vcfg.data_dir), "seed": seed, **dataset.recorded_setup(vcfg.data_dir),
                 "kld_weight": vcfg.kld_weight,
                 "lr": vcfg.lr, "batch_size": vcfg.batch_size}

    from tqdm import tqdm

    best = {"val_loss_per_image": float("inf"), "epoch": 0}
    start = time.perf_counter()
    with (out / "losses.csv").open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=LOSS_COLUMNS)
        writer.writeheader()
        bar = tqdm(range(1, vcfg.epochs + 1), desc="vae", unit="epoch", disable=not vcfg.progress_bar)
        for epoch in bar:
            t0 = time.perf_counter()
            tr = train_epoch(model, optimizer, train_x, vcfg, generator)
            va = evaluate(model, val_x, vcfg)
            row = {
                "epoch": epoch,
                "train_loss_per_image": tr["loss"], "train_sse_per_image": tr["sse"], "train_kld_per_image": tr["kld"],
                "val_loss_per_image": va["loss"], "val_sse_per_image": va["sse"], "val_kld_per_image": va["kld"],
                "val_loss_thesis_def": va["thesis_def"], "epoch_s": time.perf_counter() - t0,
            }
            writer.writerow({k: (round(v, 6) if isinstance(v, float) else v) for k, v in row.items()})
            handle.flush()
            if va["loss"] < best["val_loss_per_image"] or best["epoch"] == 0:  # epoch 1 even if inf/nan
                best = {"val_loss_per_image": va["loss"], "val_sse_per_image": va["sse"], "val_kld_per_image": va["kld"],
                        "val_loss_thesis_def": va["thesis_def"], "epoch": epoch}
                meta = {**meta_base, "best_epoch": epoch, "val_loss_per_image": va["loss"],
                        "val_loss_thesis_def": va["thesis_def"]}
                torch.save(checkpoint_dict(model, parts="full", meta=meta), out / "vae_full.pt")
                torch.save(checkpoint_dict(model, parts="encoder", meta=meta), out / "encoder.pt")
            bar.set_postfix(train=f"{tr['loss']:.1f}", val=f"{va['loss']:.1f}", best=f"{best['val_loss_per_image']:.1f}")
    total_s = time.perf_counter() - start

    best_model = vae_from_checkpoint(torch.load(out / "vae_full.pt", weights_only=True))
    reconstruction_grid(best_model, val_x[: vcfg.grid_images], vcfg.output_activation, out / "reconstructions.png")
    metrics = {
        **{k: (round(v, 4) if isinstance(v, float) else v) for k, v in best.items()},
        "epochs": vcfg.epochs,
        "train_s": round(total_s, 1),
        "epoch_s_mean": round(total_s / vcfg.epochs, 2),
        "loss_definition": "per image: sum over 3x128x128 pixel values of squared error (pixels in "
        f"{list(dataset.IMAGE_RANGES[vcfg.output_activation])}) + kld_weight * KL; validation with z = mu",
        "thesis_table_3_2_best": 1684.79,
        "out_dir": str(out),
    }
    (out / "metrics.json").write_text(json.dumps(metrics, indent=2) + "\n")
    (out / "done").write_text("")
    if vcfg.export_dir:
        export = dataset.resolve(vcfg.export_dir)
        export.mkdir(parents=True, exist_ok=True)
        for name in ("encoder.pt",) + SMALL_FILES:
            shutil.copy2(out / name, export / name)
        metrics["export_dir"] = str(export)
    return metrics
