"""task=probe: the shipped encoder's latent predicts the terrain better than the majority class."""

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.slow


def test_latent_probe_beats_the_majority_class_on_fresh_paths(tmp_path):
    data = tmp_path / "images"
    run = lambda *args: subprocess.run([sys.executable, "-m", "gaitlab", *args], capture_output=True, text=True,
                                       timeout=600, cwd=tmp_path, check=True)
    run("task=collect", "env=slope", "seed=7", "collect.images=160", f"collect.out_dir={data}",
        "collect.progress_bar=false")
    result = run("task=probe", "env=slope", "seed=7", f"vae.data_dir={data}")
    report = json.loads(result.stdout[result.stdout.index("{"):])
    assert report["images"] == 160
    for name in ("ramp_ahead", "ramp_under", "change_within_1m"):
        numbers = report["labels"][name]
        assert 0.5 <= numbers["majority_rate"] <= 1.0 and 0.0 <= numbers["latent_accuracy"] <= 1.0
        assert numbers["majority_rate"] == pytest.approx(max(numbers["positive_fraction"], 1 - numbers["positive_fraction"]))
    # the terrain under the base is about half ramp: the latent reads it far above chance
    assert report["labels"]["ramp_under"]["latent_accuracy"] > report["labels"]["ramp_under"]["majority_rate"] + 0.15
    assert (tmp_path / "outputs" / "probe" / "encoder-images.json").exists()
