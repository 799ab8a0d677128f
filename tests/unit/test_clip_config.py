"""train.video_* (training clips): off by default, bad values rejected by name."""

import pytest

from gaitlab.config import ConfigError, load_config


def test_training_clips_are_off_by_default():
    cfg = load_config([])
    assert cfg.train.video_every is None and cfg.train.video_seconds == 5.0
    assert (cfg.train.video_width_px, cfg.train.video_height_px, cfg.train.video_fps) == (320, 180, 15)


@pytest.mark.parametrize("override, key", [
    ("train.video_every=0", "train.video_every"),
    ("train.video_every=-1000", "train.video_every"),
    ("train.video_seconds=0", "train.video_seconds"),
    ("train.video_seconds=-2.5", "train.video_seconds"),
    ("train.video_fps=0", "train.video_fps"),
    ("train.video_width_px=321", "train.video_width_px"),
    ("train.video_height_px=32", "train.video_height_px"),
])
def test_bad_clip_settings_name_their_key(override, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.") + ": must be"):
        load_config([override])


def test_a_clip_interval_composes():
    assert load_config(["train.video_every=100000", "train.video_seconds=2"]).train.video_every == 100_000


def test_clip_settings_may_differ_when_a_run_resumes():
    from gaitlab.config import to_yaml
    from gaitlab.runs.lifecycle import config_differences

    saved = to_yaml(load_config([]))
    watching = load_config(["train.video_every=1000", "train.video_seconds=2", "train.video_fps=10", "video.distance_m=3"])
    assert config_differences(saved, watching) == []
    assert "seed: 0 -> 1" in config_differences(saved, load_config(["seed=1"]))
