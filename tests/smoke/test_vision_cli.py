"""The vision commands end to end: task=collect, and experiment=table_3_2 as a Hydra multirun."""

import json
import subprocess
import sys

import pytest
import yaml

ROWS = {  # Table 3.2: lr, kld weight, batch size, output activation
    1: (0.005, 0.00025, 32, "tanh"),
    2: (0.005, 0.001, 16, "tanh"),
    3: (0.005, 0.00025, 16, "tanh"),
    4: (0.005, 0.00025, 16, "sigmoid"),
    5: (0.0005, 0.00025, 16, "sigmoid"),
    6: (0.0005, 0.00025, 16, "tanh"),
    7: (0.005, 0.00025, 16, "tanh"),
}


def _gaitlab(*args):
    return subprocess.run([sys.executable, "-m", "gaitlab", *args], capture_output=True, text=True,
                          timeout=300, check=True)


@pytest.mark.slow
def test_collect_then_table_3_2_multirun_trains_the_seven_rows(tmp_path):
    images = tmp_path / "images"
    result = _gaitlab("task=collect", "env=slope", "collect.images=4", "collect.images_per_path=2",
                      "collect.progress_bar=false", f"collect.out_dir={images}")
    assert json.loads(result.stdout.strip().splitlines()[-1])["images"] == 4
    assert len(list(images.glob("*.png"))) == 4

    sweep = tmp_path / "multirun"
    _gaitlab("-m", "experiment=table_3_2", f"vae.data_dir={images}", "vae.epochs=1", "vae.train_images=2",
             "vae.val_images=1", "vae.grid_images=1", "vae.progress_bar=false", f"hydra.sweep.dir={sweep}",
             f'vae.out_dir="{sweep}/' + '${vae.name}/seed=${seed}"')
    for row, (lr, kld, batch, activation) in ROWS.items():
        run = sweep / f"table_3_2_row{row}" / "seed=0"
        assert (run / "done").exists() and (run / "losses.csv").exists(), row
        vae = yaml.safe_load((run / "config.yaml").read_text())["vae"]
        assert (vae["lr"], vae["kld_weight"], vae["batch_size"], vae["output_activation"]) == (lr, kld, batch, activation)
