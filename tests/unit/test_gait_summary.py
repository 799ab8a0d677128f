"""gait_summary.csv: the gait of a synthetic trace against hand-computed numbers, and analysis's
rows from the summary equal to its rows from the trace."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

from analysis.collect import Run
from analysis.gaits import cpg_bounds, gait_row
from analysis.terrain_gaits import terrain_gait_row
from gaitlab import gaits
from gaitlab.runs import TRIAL_COLUMNS

DT = 0.02
CONFIG = {"task": "train", "seed": 0, "method": {"name": "cpg_mod"}, "env": {"name": "slope", "goal_m": 10.0},
          "cpg": {"freq_range": [1.5, 4.0], "duty_range": [0.5, 0.95]}}
LOW = np.array([1.5, 0.0, 0.0, 0.0, 0.5, 0.0, 0.3])  # Table 3.5 with CONFIG's freq and duty ranges
HIGH = np.array([4.0, 1.0, 0.5, 1.0, 0.95, 0.4, 0.7])


def synthetic_trace() -> pd.DataFrame:
    """6 s at 50 Hz: a platform up to t = 4 s (0.5 m/s), then a ramp (0.25 m/s). f is 3 Hz
    before the 2 s settling time and 2 Hz after; A_sw is 0.2 on the platform and 0.5 on the ramp;
    d sits on its high bound (0.95) and o_k on its low one (0.3)."""
    t = np.round(np.arange(1, 301) * DT, 4)
    ramp = t > 4.0
    trace = pd.DataFrame({"t_s": t, "x_m": np.where(ramp, 2.0 + 0.25 * (t - 4.0), 0.5 * t),
                          "terrain": np.where(ramp, gaits.RAMP, gaits.FLAT)})
    values = {"f": np.where(t < 2.0, 3.0, 2.0), "A_h": 0.5, "A_st": 0.25, "A_sw": np.where(ramp, 0.5, 0.2),
              "d": 0.95, "o_h": 0.2, "o_k": 0.3}
    for name, value in values.items():
        trace[name] = value
    return trace


def test_the_terrain_labels_are_the_simulators():
    from gaitlab.sim import terrain

    assert (gaits.FLAT, gaits.RAMP) == (terrain.FLAT, terrain.RAMP)


def test_the_summary_of_a_synthetic_trace_has_the_hand_computed_gait():
    row = gaits.summary_row(synthetic_trace(), LOW, HIGH, goal_m=10.0)
    assert list(row) == [*gaits.GAIT_COLUMNS, *gaits.TERRAIN_COLUMNS]
    # settled: t = 2.00 ... 6.00 s, 201 steps over 4 s; x from 1.0 m to 2.5 m
    assert row["traced_settled_s"] == 4.0 and row["traced_reached_goal"] is False
    assert row["speed_mps"] == pytest.approx(1.5 / 4.0)
    assert row["f"] == pytest.approx(2.0) and row["stride_m"] == pytest.approx(0.375 / 2.0)
    assert row["A_sw"] == pytest.approx((101 * 0.2 + 100 * 0.5) / 201)  # 101 platform steps (t <= 4 s), 100 ramp
    assert row["on_bounds"] == "d=high o_k=low"
    assert row["flat_s"] == pytest.approx(101 * DT) and row["ramp_s"] == pytest.approx(100 * DT)
    assert row["speed_flat_mps"] == pytest.approx(0.5) and row["speed_ramp_mps"] == pytest.approx(0.25)
    assert (row["A_sw_flat"], row["A_sw_ramp"]) == pytest.approx((0.2, 0.5))
    assert row["A_sw_shift"] == pytest.approx(0.3) and row["f_shift"] == pytest.approx(0.0)
    assert row["largest_shift"] == "A_sw" and row["largest_shift_share"] == pytest.approx(0.3)
    assert gaits.summary_row(synthetic_trace(), LOW, HIGH, goal_m=2.5)["traced_reached_goal"] is True


def test_a_trial_with_too_little_ramp_has_empty_terrain_columns(tmp_path):
    trace = synthetic_trace()
    short = trace[trace["t_s"] <= 4.3]  # 0.3 s of ramp: under MIN_TERRAIN_S
    row = gaits.summary_row(short, LOW, HIGH, goal_m=10.0)
    assert all(row[name] is None for name in gaits.TERRAIN_COLUMNS)
    gait, terrain = gaits.read_summary(gaits.write_summary(row, tmp_path))
    assert terrain is None and gait == {name: row[name] for name in gaits.GAIT_COLUMNS}


def _run(root: Path, config: dict[str, Any] = CONFIG) -> Run:
    """A run in ``root`` with three trials (one failed) and :func:`synthetic_trace` as its trace."""
    eval_dir = root / "eval"
    eval_dir.mkdir(parents=True, exist_ok=True)
    trials = pd.DataFrame([[0, 1000, 10.0, 0.2, True, 20.0, False, 20.0, 100.0, 1.0, 500.0],
                           [1, 1001, 4.0, -0.4, False, np.nan, True, 8.0, 30.0, 1.5, 200.0],
                           [2, 1002, 10.0, 0.1, True, 25.0, False, 25.0, 90.0, 1.2, 600.0]], columns=TRIAL_COLUMNS)
    trials.to_csv(eval_dir / "trials.csv", index=False)
    synthetic_trace().to_csv(eval_dir / "trace.csv", index=False, float_format="%.6g")  # as evaluation writes it
    return Run(root=root, base=root.parent, config=config, meta={})


def rows_from_trace_and_summary(run: Run, write_summary) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Analysis's gait and terrain rows of ``run`` from its trace, then (``write_summary(run)``
    writing gait_summary.csv, the trace removed) from its summary."""
    from_trace = [gait_row(run, "t", "L"), terrain_gait_row(run, "t", "L")]
    write_summary(run)
    (run.eval_dir / "trace.csv").unlink()
    return from_trace, [gait_row(run, "t", "L"), terrain_gait_row(run, "t", "L")]


def test_analysis_reads_the_same_rows_from_the_summary_as_from_the_trace(tmp_path):
    def write(run: Run) -> None:
        assert all(np.array_equal(a, b) for a, b in zip(cpg_bounds(run), (LOW, HIGH)))
        gaits.write_summary(gaits.summary_row(run.trace(), LOW, HIGH, 10.0), run.eval_dir)

    from_trace, from_summary = rows_from_trace_and_summary(_run(tmp_path / "seed=0"), write)
    assert from_trace[0]["speed_mps"] == pytest.approx(0.375) and from_trace[0]["success_rate"] == pytest.approx(2 / 3)
    assert from_trace[1]["largest_shift"] == "A_sw"
    assert from_summary == from_trace


def test_evaluation_writes_the_summary_analysis_reads_for_a_cpg_method_only(tmp_path):
    import dataclasses

    from gaitlab.config import load_config
    from gaitlab.learn.evaluate import write_gait_summary

    cfg = load_config(["env=slope", "method=cpg_mod"])
    run = _run(tmp_path / "seed=0", dataclasses.asdict(cfg))
    from_trace, from_summary = rows_from_trace_and_summary(run, lambda run: write_gait_summary(cfg, run.eval_dir))
    assert from_summary == from_trace
    direct = load_config(["env=plain", "method=direct"])
    assert write_gait_summary(direct, _run(tmp_path / "direct").eval_dir) is None
    assert not (tmp_path / "direct" / "eval" / gaits.FILE_NAME).exists()
