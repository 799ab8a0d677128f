"""task=probe (issue 11, deliverable 1): the terrain labels, the probe's accuracy and where it writes."""

from pathlib import Path

import numpy as np
import pytest

from gaitlab.vision import probe


def _row(under: str, ahead: str, next_change_m: float) -> dict[str, str]:
    return {"kind_under": under, "kind_ahead": ahead, "next_change_m": str(next_change_m)}


def test_labels_read_the_index_as_the_issue_defines_them():
    rows = [_row("platform", "ramp", 0.4), _row("ramp", "ramp", 2.5), _row("ramp", "platform", 1.0)]
    labels = probe.labels(rows)
    assert labels["ramp_ahead"].tolist() == [True, True, False]
    assert labels["ramp_under"].tolist() == [False, True, True]
    assert labels["change_within_1m"].tolist() == [True, False, False]  # strictly within 1 m


def test_probe_reads_a_label_the_features_carry_and_not_one_they_do_not():
    rng = np.random.default_rng(0)
    target = rng.random(400) < 0.6
    carried = np.column_stack([target + rng.normal(0, 0.1, 400), rng.normal(size=(400, 15))])
    assert probe.probe_accuracy(carried, target, seed=0, test_fraction=0.25) == 1.0
    noise = rng.normal(size=(400, 16))
    # 100 held-out images: an uninformative probe lands near the 60 % majority rate, far below 1
    assert probe.probe_accuracy(noise, target, seed=0, test_fraction=0.25) < 0.75


def test_pose_probe_reads_the_lateral_offset_and_heading_of_the_index_and_scores_them_by_held_out_r2():
    rows = [{"base_y_m": "0.25", "yaw_deg": "-12.5"}, {"base_y_m": "-0.9", "yaw_deg": "3.0"}]
    poses = probe.poses(rows)
    assert poses["base_y_m"].tolist() == [0.25, -0.9] and poses["yaw_deg"].tolist() == [-12.5, 3.0]
    rng = np.random.default_rng(0)
    y = rng.uniform(-0.9, 0.9, 400)  # the collector's lateral range
    carried = np.column_stack([2.0 * y + rng.normal(0, 0.01, 400), rng.normal(size=(400, 15))])
    r2, rmse = probe.probe_regression(carried, y, seed=0, test_fraction=0.25)
    assert r2 > 0.99 and rmse < 0.02  # linear in one feature: read almost exactly
    r2, rmse = probe.probe_regression(rng.normal(size=(400, 16)), y, seed=0, test_fraction=0.25)
    # features unrelated to the offset: no better than its mean (R^2 near or below 0, RMSE near its std 0.52)
    assert r2 < 0.1 and rmse > 0.45


def test_probe_of_a_vae_run_is_written_into_the_run_directory(tmp_path):
    run = tmp_path / "table_3_2_row1" / "seed=0"
    run.mkdir(parents=True)
    (run / "losses.csv").write_text("epoch\n1\n")
    (run / "done").write_text("")
    assert probe.output_path(str(run / "encoder.pt"), "data/vae_probe_seed1") == run / "probe-vae_probe_seed1.json"
    # a checkpoint outside a finished run directory (the shipped models/vae/ keeps a losses.csv but is
    # no run): outputs/probe/, named by checkpoint and images
    loose = probe.output_path(str(tmp_path / "my_encoder.pt"), "data/vae_probe_seed1")
    assert loose == Path("outputs/probe/my_encoder-vae_probe_seed1.json")
    shipped = probe.output_path("models/vae/encoder.pt", "data/vae_probe_seed1")
    assert shipped == Path("outputs/probe/encoder-vae_probe_seed1.json")
