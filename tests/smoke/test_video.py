"""task=video: a playable MP4/GIF of one evaluation trial, decoded back frame by frame."""

import json
import subprocess
import sys

import imageio.v2 as imageio
import numpy as np
import pytest
from tests.smoke.app_runner import run_gaitlab

pytestmark = pytest.mark.slow

TINY = ["ppo.n_steps=256", "ppo.batch_size=64", "ppo.n_epochs=1", "train.n_envs=2", "train.vec_env=dummy",
        "train.total_timesteps=256", "train.progress_bar=false", "eval.episodes=1", "eval.time_limit_s=0.5",
        "eval.extra_policies=[]", "env.time_limit_s=0.2"]


def gaitlab(*args):
    result = run_gaitlab(*args)
    assert result.returncode == 0, result.stderr
    return result


@pytest.fixture(scope="module")
def trained_run(tmp_path_factory):
    root = tmp_path_factory.mktemp("video") / "run"
    gaitlab("method=direct", *TINY, f"run_dir={root}")  # direct: no random start gait, it stands 0.5 s
    return root


@pytest.mark.parametrize("fmt", ["mp4", "gif"])
def test_video_task_writes_a_playable_file_with_the_expected_frames(trained_run, fmt, tmp_path):
    out = tmp_path / f"clip.{fmt}"
    result = gaitlab("task=video", f"run_dir={trained_run}", f"video.format={fmt}", "video.fps=10",
                     "video.width_px=160", "video.height_px=96", "video.max_seconds=0.5", f"video.out={out}",
                     "video.progress_bar=false")
    summary = json.loads(result.stdout.strip().splitlines()[-1])
    frames = [np.asarray(frame) for frame in imageio.get_reader(out)]
    assert summary["frames"] == len(frames) == 6  # t = 0, 0.1, ..., 0.5 s
    assert frames[0].shape[:2] == (96, 160)
    assert frames[0][..., :3].std() > 5  # a rendered scene, not a blank frame
    assert summary["video"] == str(out) and not summary["fell"]


def test_video_of_a_directory_that_is_not_a_run_is_a_clear_error(tmp_path):
    result = subprocess.run([sys.executable, "-m", "gaitlab", "task=video", f"run_dir={tmp_path}"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "not a gaitlab run" in result.stderr


@pytest.mark.parametrize("name", ["plain_cpg", "plain_cpg_mod"])
def test_shipped_policies_resolve_and_evaluate_without_touching_their_run(name, tmp_path):
    from pathlib import Path

    import pandas as pd
    import yaml

    preset = yaml.safe_load((Path(__file__).parents[2] / "conf" / "policy" / f"{name}.yaml").read_text())
    run = Path(__file__).parents[2] / preset["run_dir"]
    meta_before = (run / "meta.json").read_bytes()
    out = tmp_path / name
    gaitlab("task=evaluate", f"policy={name}", "eval.episodes=1", "eval.time_limit_s=0.5",
            f"eval.out_dir={out}", f"hydra.run.dir={out}")
    for sub in ("eval", *(f"eval_{p}" for p in preset["eval"]["extra_policies"])):
        assert len(pd.read_csv(out / sub / "trials.csv")) == 1
    summary = json.loads((out / "evaluation.json").read_text())
    assert summary["evaluation"]["model"] == "best" and summary["run_dir"].endswith(preset["run_dir"])
    assert (run / "meta.json").read_bytes() == meta_before


def test_video_replays_the_evaluation_trial_under_the_same_push(trained_run, tmp_path):
    """eval.push (like eval.noise/randomize) applies to the rendered trial as it does to task=evaluate."""
    import pandas as pd

    push = ["eval.push.impulse_ns=60", "eval.push.time_s=[0.1,0.1]", "eval.push.direction_deg=0"]
    common = ["video.format=gif", "video.fps=10", "video.width_px=64", "video.height_px=64", "video.max_seconds=0.5",
              "video.progress_bar=false", "eval.time_limit_s=0.5"]
    pushed = json.loads(gaitlab("task=video", f"run_dir={trained_run}", *common, *push,
                                f"video.out={tmp_path / 'pushed.gif'}").stdout.strip().splitlines()[-1])
    still = json.loads(gaitlab("task=video", f"run_dir={trained_run}", *common,
                               f"video.out={tmp_path / 'still.gif'}").stdout.strip().splitlines()[-1])
    out = tmp_path / "eval"
    gaitlab("task=evaluate", f"run_dir={trained_run}", "eval.episodes=1", "eval.time_limit_s=0.5",
            "eval.extra_policies=[]", *push, f"eval.out_dir={out}", f"hydra.run.dir={out}")
    evaluated_x = float(pd.read_csv(out / "eval" / "trials.csv")["final_x_m"].iloc[0])
    assert pushed["final_x_m"] == pytest.approx(evaluated_x, abs=1e-3)
    assert pushed["final_x_m"] > still["final_x_m"] + 0.1  # 60 N·s forward on a ~25 kg base moves it
