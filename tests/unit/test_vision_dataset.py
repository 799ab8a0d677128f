"""task=collect: seeded PNG + index datasets along slope paths; the shared pixel pipeline."""

import csv
import json

import numpy as np
import pytest

from gaitlab.config import CONF_DIR, ConfigError, load_config
from gaitlab.vision import dataset
from gaitlab.vision.collect import collect


def _collect(out_dir, *overrides):
    cfg = load_config(
        ["env=slope", "task=collect", "collect.images=6", "collect.images_per_path=3",
         "collect.progress_bar=false", f"collect.out_dir={out_dir}", *overrides]
    )
    return collect(cfg)


def test_collects_pngs_and_an_index_with_pose_seed_and_terrain_ahead(tmp_path):
    summary = _collect(tmp_path / "a")
    assert summary["images"] == 6 and summary["paths"] == 2 and summary["images_per_s"] > 0
    rows = dataset.read_index(tmp_path / "a")
    assert [r["file"] for r in rows] == [f"{i:05d}.png" for i in range(6)]
    assert set(rows[0]) == set(dataset.INDEX_COLUMNS)
    assert {r["path"] for r in rows} == {"0", "1"} and len({r["path_seed"] for r in rows}) == 2
    assert {r["kind_ahead"] for r in rows} <= {"flat", "ramp"}
    for r in rows:
        assert abs(float(r["base_y_m"])) <= 0.9
        assert 0.40 <= float(r["height_above_surface_m"]) <= 0.50
    images = dataset.load_images(tmp_path / "a")
    assert images.shape == (6, 128, 128, 3) and images.dtype == np.uint8
    camera = json.loads((tmp_path / "a" / dataset.CAMERA_NAME).read_text())
    assert camera["fov_deg"] == 90.0 and camera["forward_offset_m"] == 0.2
    assert dataset.recorded_setup(tmp_path / "a") == {"camera": camera, "coloring": "by_kind"}


def test_the_path_coloring_is_recorded_and_a_dataset_without_the_record_is_by_kind(tmp_path):
    _collect(tmp_path / "u", "env.terrain.coloring=uniform")
    assert dataset.recorded_setup(tmp_path / "u")["coloring"] == "uniform"
    (tmp_path / "u" / dataset.SCENE_NAME).unlink()  # as in datasets collected before the switch
    assert dataset.recorded_setup(tmp_path / "u")["coloring"] == "by_kind"


def test_same_seed_gives_the_same_dataset_and_another_seed_another(tmp_path):
    _collect(tmp_path / "a")
    _collect(tmp_path / "b")
    _collect(tmp_path / "c", "seed=1")
    a, b, c = (dataset.load_images(tmp_path / d) for d in "abc")
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    with (tmp_path / "a" / "index.csv").open() as fa, (tmp_path / "b" / "index.csv").open() as fb:
        assert list(csv.reader(fa)) == list(csv.reader(fb))


def test_collect_refuses_to_overwrite_a_dataset_without_overwrite(tmp_path):
    _collect(tmp_path / "a")
    with pytest.raises(ConfigError, match="overwrite=true"):
        _collect(tmp_path / "a")
    _collect(tmp_path / "a", "overwrite=true", "collect.images=2")
    assert len(list((tmp_path / "a").glob("*.png"))) == 2


def test_collect_needs_the_slope_env(tmp_path):
    cfg = load_config(["task=collect", f"collect.out_dir={tmp_path}"])
    with pytest.raises(ConfigError, match="env=slope"):
        collect(cfg)


def test_model_input_is_rgb_channels_first_scaled_to_the_output_range():
    pixels = np.zeros((2, 2, 3), dtype=np.uint8)
    pixels[0, 0] = (255, 0, 0)  # a red pixel at the top left
    pixels[1, 1] = (0, 0, 255)
    tanh = dataset.to_model_input(pixels, "tanh")
    assert tanh.shape == (3, 2, 2) and tanh.dtype == np.float32
    assert tanh[0, 0, 0] == 1.0 and tanh[1, 0, 0] == -1.0 and tanh[2, 1, 1] == 1.0
    assert dataset.to_model_input(pixels, "sigmoid")[0, 0, 0] == 1.0
    assert dataset.to_model_input(pixels, "sigmoid")[1, 0, 0] == 0.0
    assert np.array_equal(dataset.to_pixels(tanh, "tanh"), pixels)


def test_relative_paths_resolve_against_the_repository_root(tmp_path):
    assert dataset.resolve("models/vae/encoder.pt") == CONF_DIR.parent / "models" / "vae" / "encoder.pt"
    assert dataset.resolve(tmp_path) == tmp_path


def test_missing_dataset_names_the_key_and_the_command(tmp_path):
    with pytest.raises(ConfigError, match=r"vae\.data_dir.*task=collect"):
        dataset.load_images(tmp_path)
