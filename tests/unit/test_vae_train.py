"""task=vae: every hyperparameter is honoured; the run directory holds Figures 3.3/3.4's data."""

import csv
import json

import numpy as np
import pandas as pd
import pytest
import torch

from gaitlab.config import ConfigError, load_config
from gaitlab.vision import dataset, train
from gaitlab.vision.collect import collect
from gaitlab.vision.vae import load_checkpoint

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def tiny_dataset(tmp_path_factory):
    out = tmp_path_factory.mktemp("images")
    cfg = load_config(["env=slope", "collect.images=12", "collect.images_per_path=4",
                       "collect.progress_bar=false", f"collect.out_dir={out}"])
    collect(cfg)
    return out


def _cfg(data_dir, out_dir, *overrides):
    return load_config(
        ["task=vae", f"vae.data_dir={data_dir}", f"vae.out_dir={out_dir}", "vae.train_images=10",
         "vae.val_images=2", "vae.batch_size=4", "vae.epochs=2", "vae.grid_images=2",
         "vae.progress_bar=false", *overrides]
    )


def test_thesis_hyperparameters_are_the_defaults():
    vae = load_config([]).vae
    assert (vae.train_images, vae.val_images, vae.lr, vae.batch_size, vae.kld_weight, vae.epochs) == (
        448, 64, 0.005, 16, 0.00025, 300)
    assert vae.latent_dim == 16 and vae.output_activation == "tanh"


def test_lr_kld_batch_epochs_and_split_are_honoured(tiny_dataset, tmp_path, monkeypatch):
    optimizers, batches = [], []
    make_optimizer, vae_loss = train.make_optimizer, train.vae_loss

    def spy_optimizer(model, cfg):
        optimizers.append(make_optimizer(model, cfg))
        return optimizers[-1]

    def spy_loss(recon, x, mu, logvar, kld_weight):
        batches.append((x.shape[0], kld_weight))
        return vae_loss(recon, x, mu, logvar, kld_weight)

    monkeypatch.setattr(train, "make_optimizer", spy_optimizer)
    monkeypatch.setattr(train, "vae_loss", spy_loss)
    metrics = train.train_vae(_cfg(tiny_dataset, tmp_path, "vae.lr=0.0123", "vae.kld_weight=0.5", "vae.epochs=3",
                                   "vae.val_images=1"))
    assert optimizers[0].param_groups[0]["lr"] == 0.0123
    train_batches = [b for b in batches if b[0] != 1]  # the one validation image is its own batch
    assert [b[0] for b in train_batches] == [4, 4, 2] * 3
    assert {b[1] for b in batches} == {0.5}
    losses = pd.read_csv(tmp_path / "losses.csv")
    assert list(losses.columns) == list(train.LOSS_COLUMNS) and len(losses) == 3
    # Eq 3.1 with the configured weight, in every row (to the CSV's rounding)
    for split in ("train", "val"):
        expected = losses[f"{split}_sse_per_image"] + 0.5 * losses[f"{split}_kld_per_image"]
        assert np.allclose(losses[f"{split}_loss_per_image"], expected, rtol=1e-5)
    assert metrics["val_loss_per_image"] == pytest.approx(losses["val_loss_per_image"].min(), rel=1e-4)
    assert metrics["epoch"] == int(losses["val_loss_per_image"].idxmin()) + 1


def test_run_writes_checkpoints_grid_and_exports(tiny_dataset, tmp_path):
    export = tmp_path / "export"
    metrics = train.train_vae(_cfg(tiny_dataset, tmp_path / "run", f"vae.export_dir={export}",
                                   "vae.output_activation=sigmoid"))
    run = tmp_path / "run"
    for name in ("losses.csv", "vae_full.pt", "encoder.pt", "reconstructions.png", "config.yaml", "metrics.json", "done"):
        assert (run / name).exists(), name
    for name in ("encoder.pt", "losses.csv", "reconstructions.png", "config.yaml", "metrics.json"):
        assert (export / name).exists(), name
    assert not (export / "vae_full.pt").exists()
    data = load_checkpoint(str(export / "encoder.pt"))
    assert data["parts"] == "encoder" and data["output_activation"] == "sigmoid"
    assert data["meta"]["best_epoch"] == metrics["epoch"]
    assert data["meta"]["camera"]["width_px"] == 128 and data["meta"]["coloring"] == "by_kind"
    grid = dataset.read_png(run / "reconstructions.png")
    assert grid.shape == (2 * 128 + 4, 2 * 128 + 4, 3)  # two (input | reconstruction) rows
    assert json.loads((run / "metrics.json").read_text())["epochs"] == 2
    with pytest.raises(ConfigError, match="overwrite=true"):
        train.train_vae(_cfg(tiny_dataset, run))


def test_split_larger_than_the_dataset_is_a_config_error(tiny_dataset, tmp_path):
    with pytest.raises(ConfigError, match=r"vae\.train_images"):
        train.train_vae(_cfg(tiny_dataset, tmp_path, "vae.train_images=448"))


def test_split_is_seeded_and_disjoint():
    a_train, a_val = train.split_indices(20, 15, 5, seed=3)
    b_train, b_val = train.split_indices(20, 15, 5, seed=3)
    assert np.array_equal(a_train, b_train) and np.array_equal(a_val, b_val)
    assert not set(a_train) & set(a_val)


def test_flip_probabilities_are_honoured():
    x = torch.arange(2 * 3 * 2 * 2, dtype=torch.float32).view(2, 3, 2, 2)
    g = torch.Generator().manual_seed(0)
    assert torch.equal(train.random_flips(x, 0.0, 0.0, g), x)
    assert torch.equal(train.random_flips(x, 1.0, 0.0, g), x.flip(-1))
    assert torch.equal(train.random_flips(x, 0.0, 1.0, g), x.flip(-2))


def test_loss_csv_header_names_the_definition(tiny_dataset, tmp_path):
    train.train_vae(_cfg(tiny_dataset, tmp_path, "vae.epochs=1"))
    with (tmp_path / "losses.csv").open() as handle:
        header = next(csv.reader(handle))
    assert "val_loss_per_image" in header and "val_loss_thesis_def" in header
