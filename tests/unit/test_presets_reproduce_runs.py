"""Every experiment=table_* preset, with recipe=thesis pinned, composes to the config of each of its
committed runs: no training key differs (the keys a run may resume under aside)."""

from pathlib import Path

import pytest

from gaitlab.config import load_config
from gaitlab.runs.lifecycle import config_differences

REPO = Path(__file__).resolve().parents[2]
RUNS = sorted(run for table in ("table_4_3", "table_4_5", "table_4_7")
              for run in (REPO / "multirun" / table).glob("*-*/seed=*") if (run / "config.yaml").is_file())


def test_the_committed_table_runs_are_found():
    assert len(RUNS) >= 20


@pytest.mark.parametrize("run", RUNS, ids=[str(r.relative_to(REPO / "multirun")) for r in RUNS])
def test_a_table_preset_reproduces_its_committed_run(run):
    table, method, seed = run.parents[1].name, run.parent.name.split("-", 1)[1], run.name.split("=", 1)[1]
    cfg = load_config([f"experiment={table}", f"method={method}", f"seed={seed}"])
    assert cfg.experiment_name == table
    assert config_differences((run / "config.yaml").read_text(), cfg) == []
    assert config_differences((run / "config.yaml").read_text(), load_config(
        [f"experiment={table}", f"method={method}", f"seed={seed}", "recipe=thesis"])) == []
