"""train.video_every: training clips as GIFs and tensorboard images, without changing training."""

import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from PIL import Image, ImageSequence
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

from gaitlab.config import load_config
from gaitlab.learn.train import train

pytestmark = pytest.mark.slow

TINY = ["ppo.n_steps=256", "ppo.batch_size=64", "ppo.n_epochs=1", "train.n_envs=2", "train.vec_env=dummy",
        "train.checkpoint_every=256", "train.progress_bar=false", "env.time_limit_s=0.2"]


def gif_frames(path: Path) -> list[np.ndarray]:
    with Image.open(path) as image:
        return [np.asarray(frame.convert("RGB")) for frame in ImageSequence.Iterator(image)]


def test_clips_land_as_gifs_and_tensorboard_images_at_the_first_boundary_after_each_multiple(tmp_path):
    root = tmp_path / "run"
    result = subprocess.run(
        [sys.executable, "-m", "gaitlab", "method=direct", *TINY, "train.total_timesteps=768", "train.video_every=300",
         "train.video_seconds=0.4", "train.video_fps=10", "eval.episodes=1", "eval.time_limit_s=0.5",
         "eval.extra_policies=[]", "eval.n_workers=1", f"run_dir={root}"],
        capture_output=True, text=True, timeout=600,
    )
    assert result.returncode == 0, result.stderr
    clips = root / "train" / "clips"
    # multiples 300 and 600 of video_every: the rollout boundaries at or after them are 512 and 768
    assert sorted(path.name for path in clips.iterdir()) == ["step_512.gif", "step_768.gif"]
    for path in clips.iterdir():
        frames = gif_frames(path)
        assert len(frames) == 5  # t = 0, 0.1, ..., 0.4 s (direct's untrained policy stands that long)
        assert frames[0].shape == (180, 320, 3)  # train.video_width_px x train.video_height_px
        assert frames[0].std() > 5  # a rendered scene, not a blank frame
    accumulator = EventAccumulator(str(root / "tb"), size_guidance={"images": 0})
    accumulator.Reload()
    assert "rollout/clip" in accumulator.Tags()["images"]
    images = accumulator.Images("rollout/clip")
    assert [image.step for image in images] == [512, 768]
    for image in images:
        assert (image.width, image.height) == (320, 180)
        assert image.encoded_image_string == (clips / f"step_{image.step}.gif").read_bytes()
    assert "rollout/clip" not in pd.read_csv(root / "train" / "progress.csv").columns  # an image, not a CSV value


def test_clips_do_not_change_training(tmp_path):
    from stable_baselines3 import PPO

    runs = {}
    for name, every in (("without", "null"), ("with", "256")):
        root = tmp_path / name
        train(load_config([*TINY, "seed=5", "train.total_timesteps=512", f"train.video_every={every}"]), root)
        runs[name] = root
    assert len(list((runs["with"] / "train" / "clips").glob("*.gif"))) == 2  # at 256 (mid-training) and 512
    progress = {name: pd.read_csv(root / "train" / "progress.csv") for name, root in runs.items()}
    columns = [column for column in progress["without"].columns if not column.startswith("time/")]
    assert "rollout/ep_rew_mean" in columns and "reward_terms/progress" in columns
    pd.testing.assert_frame_equal(progress["with"][columns], progress["without"][columns])
    # the second update (its minibatches draw from numpy's RNG) and VecNormalize's statistics too
    params = {name: PPO.load(str(root / "model.zip"), device="cpu").policy.state_dict() for name, root in runs.items()}
    for key, value in params["without"].items():
        assert (params["with"][key] == value).all(), key
    stats = {name: pickle.loads((root / "vecnormalize.pkl").read_bytes()) for name, root in runs.items()}
    for attribute in ("mean", "var", "count"):
        assert np.array_equal(getattr(stats["with"].obs_rms, attribute), getattr(stats["without"].obs_rms, attribute))
        assert np.array_equal(getattr(stats["with"].ret_rms, attribute), getattr(stats["without"].ret_rms, attribute))
